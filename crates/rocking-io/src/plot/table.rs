//! The comparison of a `compare` folder (`table.json`, the paper's Table II) as grouped
//! bars: one panel per quantity, a pair of bars (conventional, rocking) per PGA level, the
//! reduction 100·(1 − rocking/conventional) in percent written over each pair with the
//! table's sign (`70 %` a reduction, `-146 %` an increase). At a level where the rocking
//! pier overturned, its bar is replaced by `overturned at T s` and no reduction is written.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde_json::Value;

use super::style::{self, PlotError, BLUE, FONT, ORANGE, RED};
use super::Figure;

/// (key in the peaks, key in reduction_percent, axis label).
const PANELS: [(&str, &str, &str); 4] = [
    ("deck_accel_g", "deck_accel", "deck accel. [g]"),
    ("v_over_v_cr", "v_over_v_cr", "v_p/v_cr [-]"),
    ("om_over_om_cr", "om_over_om_cr", "OM/OM_cr [-]"),
    ("p_over_p_cr", "p_over_p_cr", "(N_max−N0)/P_cr [-]"),
];

/// One level of the table.
struct LevelRow {
    /// The PGA \[g\].
    pga: f64,
    /// The time \[s\] at which the rocking pier overturned, if it did.
    overturned_at: Option<f64>,
    /// (conventional, rocking, reduction %) per panel; the rocking value `None` where the
    /// pier overturned.
    cells: Vec<[Option<f64>; 3]>,
}

fn rows(table: &Value) -> Result<Vec<LevelRow>, PlotError> {
    let levels = table
        .as_array()
        .filter(|a| !a.is_empty())
        .ok_or_else(|| PlotError::nothing("table.json holds no levels"))?;
    levels
        .iter()
        .map(|l| {
            let pga = l["pga_g"]
                .as_f64()
                .ok_or_else(|| PlotError::nothing("a level has no pga_g"))?;
            let overturned_at = l["rocking"]["overturn_time_s"].as_f64();
            let cells = PANELS
                .iter()
                .map(|(k, r, _)| {
                    [
                        l["conventional"][k].as_f64(),
                        l["rocking"][k].as_f64().filter(|_| overturned_at.is_none()),
                        l["reduction_percent"][r].as_f64(),
                    ]
                })
                .collect();
            Ok(LevelRow {
                pga,
                overturned_at,
                cells,
            })
        })
        .collect()
}

/// The figure of a comparison's `table.json`.
pub fn figure(file: &str, table: &Value) -> Result<(Figure, String), PlotError> {
    let rows = rows(table)?;
    let panels: Vec<usize> = (0..PANELS.len())
        .filter(|&p| {
            rows.iter()
                .any(|l| l.cells[p][0].is_some() || l.cells[p][1].is_some() || l.overturned_at.is_some())
        })
        .collect();
    let svg = style::svg(40 + 260 * panels.len().div_ceil(2) as u32, |root| {
        let (top, body) = root.split_vertically(40);
        top.draw(&Text::new(
            "Conventional against rocking pier, peak values at each PGA (Table II); reduction in % (negative: an increase)",
            (20, 12),
            (FONT, 17).into_font(),
        ))?;
        let areas = body.split_evenly((panels.len().div_ceil(2), 2));
        for (&p, area) in panels.iter().zip(areas.iter()) {
            panel(area, p, &rows)?;
        }
        Ok(())
    })?;
    let fig = Figure {
        file: file.to_string(),
        title: "Table II: conventional against rocking pier".into(),
        paper_figure: Some("Table II".into()),
        quantities: panels.iter().map(|&p| PANELS[p].0.to_string()).collect(),
    };
    Ok((fig, svg))
}

/// The reduction's label, with the table's sign: `70 %`, `-146 %` (never `-0 %`).
fn reduction_label(r: f64) -> String {
    let r = r.round();
    format!("{} %", if r == 0.0 { 0.0 } else { r })
}

fn panel(area: &DrawingArea<SVGBackend, plotters::coord::Shift>, p: usize, rows: &[LevelRow]) -> Result<(), PlotError> {
    let n = rows.len();
    let top = rows
        .iter()
        .flat_map(|l| [l.cells[p][0], l.cells[p][1]])
        .flatten()
        .fold(0.0_f64, f64::max);
    let y1 = if top > 0.0 { top * 1.4 } else { 1.0 };
    let labels: Vec<String> = rows.iter().map(|l| format!("{} g", l.pga)).collect();
    let fmt = move |x: &f64| {
        let i = x.round();
        if (x - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < labels.len() {
            labels[i as usize].clone()
        } else {
            String::new()
        }
    };
    let dy = if y1 >= 6.0 {
        0
    } else if y1 >= 0.6 {
        1
    } else {
        2
    };
    let fy = move |v: &f64| style::tick(*v, dy);
    let mut ch = ChartBuilder::on(area)
        .margin(10)
        .x_label_area_size(34)
        .y_label_area_size(60)
        .build_cartesian_2d(-0.5..(n as f64 - 0.5), 0.0..y1)?;
    ch.configure_mesh()
        .disable_x_mesh()
        .x_labels(n)
        .x_label_formatter(&fmt)
        .y_labels(6)
        .y_label_formatter(&fy)
        .y_desc(PANELS[p].2)
        .x_desc("PGA")
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 14))
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(style::GREY.mix(0.15))
        .draw()?;
    for (name, color) in [("conventional", ORANGE), ("rocking", BLUE)] {
        ch.draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())?
            .label(name)
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], color.filled()));
    }
    for (i, l) in rows.iter().enumerate() {
        level_bars(&mut ch, i as f64, l, p, y1)?;
    }
    style::legend_at(&mut ch, SeriesLabelPosition::UpperLeft)?;
    Ok(())
}

/// The pair of bars of one level at x, with its reduction over it (or, where the rocking
/// pier overturned, that text upright in the place of its bar).
fn level_bars(ch: &mut style::Chart, x: f64, l: &LevelRow, p: usize, y1: f64) -> Result<(), PlotError> {
    let [conv, rps, red] = l.cells[p];
    for (v, x0, color) in [(conv, x - 0.36, ORANGE), (rps, x + 0.02, BLUE)] {
        if let Some(v) = v {
            ch.draw_series(std::iter::once(Rectangle::new(
                [(x0, 0.0), (x0 + 0.34, v)],
                color.filled(),
            )))?;
        }
    }
    if let Some(t) = l.overturned_at {
        let font = (FONT, 13)
            .into_font()
            .transform(FontTransform::Rotate270)
            .color(&RED)
            .pos(Pos::new(HPos::Left, VPos::Center));
        ch.draw_series(std::iter::once(Text::new(
            format!("overturned at {t:.2} s"),
            (x + 0.19, 0.02 * y1),
            font,
        )))?;
    }
    if let Some(r) = red {
        let y = conv.unwrap_or(0.0).max(rps.unwrap_or(0.0));
        let font = (FONT, 13)
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Center, VPos::Bottom));
        ch.draw_series(std::iter::once(Text::new(reduction_label(r), (x, y + 0.03 * y1), font)))?;
    }
    Ok(())
}
