//! The modes of `rocking identify arx --window`: frequency and damping ratio of each mode
//! against the middle time of its window, from the windows' CSV
//! (`t_start_s,t_end_s,t_mid_s,mode,frequency_hz,damping_ratio,note`).

use std::path::Path;

use plotters::prelude::*;

use super::csv_table::{range, Table};
use super::style::{self, series_color, PlotError, PANEL_HEIGHT};
use super::Figure;
use crate::results::ResultsError;

/// Each mode's (t_mid \[s\], frequency \[Hz\], damping ratio \[-\]) by window, mode 1 first.
#[derive(Debug, Clone, PartialEq)]
pub struct Windows(pub Vec<Vec<(f64, f64, f64)>>);

/// Reads the windows' CSV; windows without a mode are left out.
pub fn read(path: &Path) -> Result<Windows, ResultsError> {
    let t = Table::read(path, &["t_mid_s", "mode", "frequency_hz", "damping_ratio"])?;
    let mut modes: Vec<Vec<(f64, f64, f64)>> = Vec::new();
    for i in 0..t.rows.len() {
        let (Some(m), Some(f), Some(z)) = (t.num(i, "mode")?, t.num(i, "frequency_hz")?, t.num(i, "damping_ratio")?)
        else {
            continue;
        };
        let k = (m.max(1.0) as usize) - 1;
        if modes.len() <= k {
            modes.resize(k + 1, Vec::new());
        }
        modes[k].push((t.num(i, "t_mid_s")?.unwrap_or(f64::NAN), f, z));
    }
    Ok(Windows(modes))
}

/// The two-panel figure (frequency, damping ratio), drawn as `file`.
pub fn figure(file: &str, w: &Windows) -> Result<(Figure, String), PlotError> {
    let all = || w.0.iter().flatten();
    let x = range(all().map(|p| p.0)).ok_or_else(|| PlotError::nothing("no window gave a mode"))?;
    let fr = range(all().map(|p| p.1)).unwrap_or((0.0, 1.0));
    let zr = range(all().map(|p| p.2)).unwrap_or((0.0, 1.0));
    // At least 2 % of the frequency, 0.02 of ζ: a mode that does not change is a flat line,
    // not a spread of rounding errors.
    let pad = |r: (f64, f64), least: f64| {
        let (mid, half) = (0.5 * (r.0 + r.1), (0.58 * (r.1 - r.0)).max(0.5 * least));
        (mid - half, mid + half)
    };
    let svg = style::svg(2 * PANEL_HEIGHT + 60, |root| {
        let (head, body) = root.split_vertically(30);
        head.draw(&Text::new(
            "Identified modes against time (sliding ARX windows)",
            (12, 8),
            (style::FONT, 16).into_font(),
        ))?;
        let panels = body.split_evenly((2, 1));
        for (k, (area, (yr, ylab))) in panels
            .iter()
            .zip([
                (pad(fr, 0.02 * 0.5 * (fr.0 + fr.1).abs()), "frequency [Hz]"),
                (pad(zr, 0.02), "damping ratio ζ [-]"),
            ])
            .enumerate()
        {
            let xlab = if k == 1 { "window middle time [s]" } else { "" };
            let mut ch = style::chart(area, None, x, yr, (xlab, ylab))?;
            for (m, pts) in w.0.iter().enumerate() {
                let color = series_color(m);
                let xy: Vec<(f64, f64)> = pts.iter().map(|p| (p.0, if k == 0 { p.1 } else { p.2 })).collect();
                let label = format!("mode {}", m + 1);
                style::line(&mut ch, &xy, color, false, (k == 0).then_some(label.as_str()))?;
                ch.draw_series(xy.iter().map(|&c| Circle::new(c, 3, color.filled())))?;
            }
            if k == 0 {
                style::legend(&mut ch)?;
            }
        }
        Ok(())
    })?;
    let fig = Figure {
        file: file.to_string(),
        title: "Identified frequency and damping ratio against time".into(),
        paper_figure: None,
        quantities: vec!["frequency_hz".into(), "damping_ratio".into()],
    };
    Ok((fig, svg))
}
