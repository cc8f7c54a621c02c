//! A study: several runs drawn together, as `study.json` in their parent folder describes
//! (the paper's Figs. 5, 6, 7, 8, 9, 14, 15 in the demo).
//!
//! `study.json`: `{"title": "...", "file": "NAME.svg", "paper_figure": "Fig. 5" | null,
//! "quantities": ["theta_over_theta_cr", ...], "runs": [{"dir": "SUB", "label": "...",
//! "dashed": false}, ...]}`, `dir` relative to the study's folder; quantity names as in
//! [`Quantity::key`].

use std::path::Path;

use serde_json::Value;

use super::panels::{self, Trace};
use super::quantity::Quantity;
use super::style::{series_color, PlotError};
use super::Figure;
use crate::results::{read_json, read_run, ResultsError, Run};

/// A study read from its folder, with its runs.
#[derive(Debug, Clone)]
pub struct Study {
    /// The figure's file name.
    pub file: String,
    /// Its title.
    pub title: String,
    /// The paper's figure it reproduces.
    pub paper_figure: Option<String>,
    /// The panels.
    pub quantities: Vec<Quantity>,
    /// (run, label, dashed).
    pub runs: Vec<(Run, String, bool)>,
}

fn bad(path: &Path, message: String) -> ResultsError {
    ResultsError {
        file: path.to_path_buf(),
        line: None,
        message,
    }
}

fn text(v: &Value, key: &str, path: &Path) -> Result<String, ResultsError> {
    v[key]
        .as_str()
        .map(str::to_string)
        .ok_or_else(|| bad(path, format!("`{key}` is missing or not a string")))
}

/// Reads `dir/study.json` and the runs it names.
pub fn read(dir: &Path) -> Result<Study, ResultsError> {
    let path = dir.join("study.json");
    let v = read_json(&path)?;
    let quantities = v["quantities"]
        .as_array()
        .ok_or_else(|| bad(&path, "`quantities` is missing or not a list".into()))?
        .iter()
        .map(|q| {
            let k = q.as_str().unwrap_or("");
            Quantity::from_key(k).ok_or_else(|| bad(&path, format!("unknown quantity `{k}`")))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut runs = Vec::new();
    for r in v["runs"]
        .as_array()
        .ok_or_else(|| bad(&path, "`runs` is missing or not a list".into()))?
    {
        let sub = text(r, "dir", &path)?;
        let run = read_run(&dir.join(&sub))?;
        let label = r["label"].as_str().unwrap_or(&sub).to_string();
        runs.push((run, label, r["dashed"].as_bool().unwrap_or(false)));
    }
    Ok(Study {
        file: text(&v, "file", &path)?,
        title: text(&v, "title", &path)?,
        paper_figure: v["paper_figure"].as_str().map(str::to_string),
        quantities,
        runs,
    })
}

/// The study's figure.
pub fn figure(study: &Study) -> Result<(Figure, String), PlotError> {
    let traces: Vec<Trace> = study
        .runs
        .iter()
        .enumerate()
        .map(|(i, (run, label, dashed))| Trace {
            run,
            label,
            color: series_color(i),
            dashed: *dashed,
        })
        .collect();
    let title = match &study.paper_figure {
        Some(f) => format!("{} ({f})", study.title),
        None => study.title.clone(),
    };
    let svg = panels::stacked(&title, &traces, &study.quantities)?;
    let fig = Figure {
        file: study.file.clone(),
        title: study.title.clone(),
        paper_figure: study.paper_figure.clone(),
        quantities: panels::drawable(&traces, &study.quantities)
            .iter()
            .map(|q| q.key().to_string())
            .collect(),
    };
    Ok((fig, svg))
}
