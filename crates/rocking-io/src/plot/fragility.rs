//! Fragility curves (`rocking fragility`): for each limit, the observed fraction of cases
//! that exceed it at each intensity level (`fragility.csv`) and the fitted lognormal
//! P = Φ(ln(IM/θ)/β) (`fragility-fit.csv`).

use std::path::Path;

use plotters::prelude::*;
use rocking::analysis::fragility::normal_cdf;
use serde_json::Value;

use super::csv_table::{range, Table};
use super::style::{self, series_color, PlotError};
use super::Figure;
use crate::results::ResultsError;

/// One limit's observations and fit.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// The limit as written (`0.5`, `overturned`).
    pub limit: String,
    /// (IM, observed fraction \[-\]) per level.
    pub observed: Vec<(f64, f64)>,
    /// The fitted median θ (in the IM's unit) and dispersion β \[-\], if a fit exists.
    pub fit: Option<(f64, f64)>,
}

/// Reads `fragility.csv` and `fragility-fit.csv` of folder `dir`, limits in order.
pub fn read(dir: &Path) -> Result<Vec<Curve>, ResultsError> {
    let t = Table::read(&dir.join("fragility.csv"), &["limit", "im", "observed_fraction"])?;
    let f = Table::read(&dir.join("fragility-fit.csv"), &["limit", "median", "beta"])?;
    let mut curves: Vec<Curve> = Vec::new();
    for i in 0..t.rows.len() {
        let limit = t.text(i, "limit");
        let point = (
            t.num(i, "im")?.unwrap_or(f64::NAN),
            t.num(i, "observed_fraction")?.unwrap_or(f64::NAN),
        );
        match curves.iter_mut().find(|c| c.limit == limit) {
            Some(c) => c.observed.push(point),
            None => curves.push(Curve {
                limit: limit.to_string(),
                observed: vec![point],
                fit: None,
            }),
        }
    }
    for i in 0..f.rows.len() {
        if let (Some(m), Some(b)) = (f.num(i, "median")?, f.num(i, "beta")?) {
            if let Some(c) = curves.iter_mut().find(|c| c.limit == f.text(i, "limit")) {
                c.fit = Some((m, b));
            }
        }
    }
    Ok(curves)
}

/// The figure of the curves, drawn as `file`, the x-axis named by the intensity measure of
/// `about` (`fragility.json`) when known.
pub fn figure(file: &str, curves: &[Curve], about: Option<&Value>) -> Result<(Figure, String), PlotError> {
    let x = range(curves.iter().flat_map(|c| c.observed.iter().map(|p| p.0)))
        .ok_or_else(|| PlotError::nothing("the fragility table has no level"))?;
    let x = (0.0_f64.min(x.0), x.1);
    let im = about
        .and_then(|a| a["im"].as_str())
        .map_or_else(|| "intensity measure IM".to_string(), super::about::im_label);
    let svg = style::svg(480, |root| {
        let mut ch = style::chart(
            root,
            Some("Fragility: probability of exceeding each limit"),
            x,
            (0.0, 1.05),
            (im.as_str(), "probability of exceedance [-]"),
        )?;
        for (i, c) in curves.iter().enumerate() {
            let color = series_color(i);
            let name = format!("limit {}", c.limit);
            match c.fit {
                Some((median, beta)) => {
                    let pts: Vec<(f64, f64)> = (1..=200)
                        .map(|k| x.0 + (x.1 - x.0) * k as f64 / 200.0)
                        .map(|im| (im, normal_cdf((im / median).ln() / beta)))
                        .collect();
                    let label = format!("{name}: θ = {median:.3}, β = {beta:.3}");
                    style::line(&mut ch, &pts, color, false, Some(&label))?;
                }
                None => {
                    let label = format!("{name}: observed (no lognormal fit)");
                    style::line(&mut ch, &c.observed, color, true, Some(&label))?;
                }
            }
            ch.draw_series(c.observed.iter().map(|&p| Circle::new(p, 3, color.filled())))?;
        }
        style::legend_at(&mut ch, SeriesLabelPosition::LowerRight)?;
        Ok(())
    })?;
    let fig = Figure {
        file: file.to_string(),
        title: "Fragility curves: observed fractions and lognormal fits".into(),
        paper_figure: None,
        quantities: vec!["probability_of_exceedance".into(), "im".into()],
    };
    Ok((fig, svg))
}
