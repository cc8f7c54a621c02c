//! The rigid block's spectra (`rocking spectrum`): the rocking spectrum, peak θ/α against
//! the frequency parameter p (`rocking-spectrum.csv`), and the overturning spectrum, the
//! amplitudes a_p/a_up (a_up the block's uplift acceleration under its law: g·tanα, or g·α
//! under Housner's) where the outcome flips against ωp/p, with the least that
//! overturns (`overturning-spectrum.csv` with `overturning-minimum.csv`).

use std::path::Path;

use plotters::prelude::*;
use serde_json::Value;

use super::about::spectrum_words;
use super::csv_table::{range, Table};
use super::style::{self, PlotError, BLUE, GREY, RED};
use super::Figure;
use crate::results::ResultsError;

/// A rocking spectrum: (p \[rad/s\], θmax/α \[-\] or `None` when overturned).
#[derive(Debug, Clone, PartialEq)]
pub struct RockingSpectrum(pub Vec<(f64, Option<f64>)>);

/// Reads `rocking-spectrum.csv`.
pub fn read_rocking(path: &Path) -> Result<RockingSpectrum, ResultsError> {
    let t = Table::read(path, &["p_rad_s", "theta_max_over_alpha", "overturned"])?;
    let mut out = Vec::new();
    for i in 0..t.rows.len() {
        let p = t.num(i, "p_rad_s")?.unwrap_or(f64::NAN);
        let theta = t.num(i, "theta_max_over_alpha")?;
        let over = t.text(i, "overturned") == "true";
        out.push((p, if over { None } else { theta }));
    }
    Ok(RockingSpectrum(out))
}

/// The figure of a rocking spectrum, drawn as `file`, titled with what it was computed for
/// (`about`, `rocking-spectrum.json`) when known.
pub fn rocking_figure(file: &str, s: &RockingSpectrum, about: Option<&Value>) -> Result<(Figure, String), PlotError> {
    let x = range(s.0.iter().map(|p| p.0)).ok_or_else(|| PlotError::nothing("the spectrum has no point"))?;
    let top = s.0.iter().filter_map(|p| p.1).fold(1.0_f64, f64::max) * 1.08;
    let title = match spectrum_words(about) {
        Some(w) => format!("Rocking spectrum, {w}: peak θ/α against p"),
        None => "Rocking spectrum of the rigid block: peak θ/α against p".into(),
    };
    let svg = style::svg(480, |root| {
        let mut ch = style::chart(
            root,
            Some(&title),
            x,
            (0.0, top),
            ("frequency parameter p [rad/s]", "peak θ/α [-]"),
        )?;
        // A gap where the block overturned.
        let pts: Vec<(f64, f64)> = s.0.iter().map(|&(p, t)| (p, t.unwrap_or(f64::NAN))).collect();
        style::line(&mut ch, &pts, BLUE, false, Some("peak θ/α"))?;
        let over: Vec<(f64, f64)> = s.0.iter().filter(|p| p.1.is_none()).map(|p| (p.0, 1.0)).collect();
        if !over.is_empty() {
            ch.draw_series(over.iter().map(|&c| Cross::new(c, 5, RED.stroke_width(2))))?
                .label("overturned (drawn at θ/α = 1)")
                .legend(|(x, y)| Cross::new((x + 10, y), 5, RED.stroke_width(2)));
        }
        ch.draw_series(LineSeries::new(vec![(x.0, 1.0), (x.1, 1.0)], GREY.mix(0.6)))?;
        style::legend_at(&mut ch, SeriesLabelPosition::UpperLeft)?;
        Ok(())
    })?;
    let fig = Figure {
        file: file.to_string(),
        title,
        paper_figure: None,
        quantities: vec!["theta_max_over_alpha".into(), "p_rad_s".into()],
    };
    Ok((fig, svg))
}

/// An overturning spectrum: the boundaries (ωp/p, a_p/a_up, outcome above it) and
/// the least overturning amplitude per ωp/p (`None` when none on the grid).
#[derive(Debug, Clone, PartialEq)]
pub struct OverturningSpectrum {
    /// (ωp/p \[-\], amplitude \[-\], whether the block overturns above it).
    pub boundaries: Vec<(f64, f64, bool)>,
    /// (ωp/p \[-\], least overturning amplitude \[-\]).
    pub minimum: Vec<(f64, Option<f64>)>,
}

/// Reads `overturning-spectrum.csv` and `overturning-minimum.csv` of folder `dir`.
pub fn read_overturning(dir: &Path) -> Result<OverturningSpectrum, ResultsError> {
    let b = read_amplitudes(
        &dir.join("overturning-spectrum.csv"),
        &["omega_p_over_p", "amplitude_over_a_up", "direction"],
    )?;
    let m = read_amplitudes(
        &dir.join("overturning-minimum.csv"),
        &["omega_p_over_p", "minimum_amplitude_over_a_up"],
    )?;
    let mut s = OverturningSpectrum {
        boundaries: Vec::new(),
        minimum: Vec::new(),
    };
    for i in 0..b.rows.len() {
        let r = b.num(i, "omega_p_over_p")?.unwrap_or(f64::NAN);
        let a = b.num(i, "amplitude_over_a_up")?.unwrap_or(f64::NAN);
        s.boundaries.push((r, a, b.text(i, "direction") == "overturns"));
    }
    for i in 0..m.rows.len() {
        let r = m.num(i, "omega_p_over_p")?.unwrap_or(f64::NAN);
        s.minimum.push((r, m.num(i, "minimum_amplitude_over_a_up")?));
    }
    Ok(s)
}

/// Reads `path` with the columns `needed`, taking an amplitude column also under its name
/// in the folders of earlier versions (`..._over_g_tan_alpha`: the same unit, a_up, for the
/// laws they had).
fn read_amplitudes(path: &Path, needed: &[&str]) -> Result<Table, ResultsError> {
    Table::read(path, needed).or_else(|e| {
        let old: Vec<String> = needed
            .iter()
            .map(|n| n.replace("_over_a_up", "_over_g_tan_alpha"))
            .collect();
        let old: Vec<&str> = old.iter().map(String::as_str).collect();
        let mut t = Table::read(path, &old).map_err(|_| e)?;
        for h in &mut t.header {
            *h = h.replace("_over_g_tan_alpha", "_over_a_up");
        }
        Ok(t)
    })
}

/// The figure of an overturning spectrum, drawn as `file`, titled with what it was
/// computed for (`about`, `overturning-spectrum.json`) when known.
pub fn overturning_figure(
    file: &str,
    s: &OverturningSpectrum,
    about: Option<&Value>,
) -> Result<(Figure, String), PlotError> {
    let x = range(s.minimum.iter().map(|m| m.0).chain(s.boundaries.iter().map(|b| b.0)))
        .ok_or_else(|| PlotError::nothing("the spectrum has no point"))?;
    let y = range(s.boundaries.iter().map(|b| b.1)).unwrap_or((0.0, 1.0));
    let title = match spectrum_words(about) {
        Some(w) => format!("Overturning spectrum of the rigid block, {w}"),
        None => "Overturning spectrum of the rigid block under a pulse".into(),
    };
    let svg = style::svg(480, |root| {
        let mut ch = style::chart(
            root,
            Some(&title),
            x,
            (0.0, y.1 * 1.1),
            ("pulse frequency over p, ωp/p [-]", "amplitude a_p/a_up [-]"),
        )?;
        let least: Vec<(f64, f64)> = s.minimum.iter().map(|&(r, m)| (r, m.unwrap_or(f64::NAN))).collect();
        style::line(&mut ch, &least, BLUE, false, Some("least amplitude that overturns"))?;
        for (over, color, label) in [(true, RED, "flip: overturns above"), (false, GREY, "flip: safe above")] {
            let pts: Vec<(f64, f64)> = s
                .boundaries
                .iter()
                .filter(|b| b.2 == over)
                .map(|b| (b.0, b.1))
                .collect();
            if pts.is_empty() {
                continue;
            }
            ch.draw_series(pts.iter().map(|&c| Circle::new(c, 3, color.filled())))?
                .label(label)
                .legend(move |(x, y)| Circle::new((x + 10, y), 3, color.filled()));
        }
        style::legend_at(&mut ch, SeriesLabelPosition::UpperLeft)?;
        Ok(())
    })?;
    let fig = Figure {
        file: file.to_string(),
        title,
        paper_figure: None,
        quantities: vec!["amplitude_over_a_up".into(), "omega_p_over_p".into()],
    };
    Ok((fig, svg))
}
