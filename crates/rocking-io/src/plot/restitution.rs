//! The coefficient of restitution against the aspect ratio h/b for several W/P (the paper's
//! Fig. 4), from one or more `restitution*.csv` tables of one folder: the momentum rule
//! solid, a table whose name mentions `eq9` dashed.

use std::path::PathBuf;

use super::style::{self, series_color, PlotError};
use super::Figure;
use crate::results::RestitutionTable;

/// The figure of the tables (path, table) of one folder.
pub fn figure(file: &str, tables: &[(PathBuf, RestitutionTable)]) -> Result<(Figure, String), PlotError> {
    let x = tables
        .iter()
        .flat_map(|(_, t)| t.aspect.iter().copied())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !x.0.is_finite() || x.1 <= x.0 {
        return Err(PlotError::nothing(
            "the restitution tables have fewer than two aspect ratios",
        ));
    }
    let svg = style::svg(520, |root| {
        let mut ch = style::chart(
            root,
            Some("Coefficient of restitution against the aspect ratio (Fig. 4)"),
            x,
            (0.0, 1.0),
            ("aspect ratio h/b [-]", "restitution γ [-]"),
        )?;
        for (path, t) in tables {
            let eq9 = path.file_name().is_some_and(|n| n.to_string_lossy().contains("eq9"));
            let rule = if eq9 { "Eq. 9 as printed" } else { "momentum" };
            for (i, (name, g)) in t.series.iter().enumerate() {
                let wp = name.trim_start_matches("w_over_p_");
                let pts: Vec<(f64, f64)> = t.aspect.iter().copied().zip(g.iter().copied()).collect();
                let label = format!("W/P = {wp}, {rule}");
                style::line(&mut ch, &pts, series_color(i), eq9, Some(&label))?;
            }
        }
        style::legend_at(&mut ch, plotters::chart::SeriesLabelPosition::LowerRight)?;
        Ok(())
    })?;
    let fig = Figure {
        file: file.to_string(),
        title: "Coefficient of restitution against the aspect ratio h/b".into(),
        paper_figure: Some("Fig. 4".into()),
        quantities: vec!["restitution".into(), "h_over_b".into()],
    };
    Ok((fig, svg))
}
