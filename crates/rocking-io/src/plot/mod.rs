//! SVG figures drawn from the files of an output folder (plotters, SVG backend; text is SVG
//! text in the viewer's sans-serif font, so no font file is needed).
//!
//! [`plot_folder`] finds every run, comparison, study and restitution table under a folder
//! ([`crate::results::find_runs`]) and draws every figure they support, one kind per
//! module. A figure that cannot be drawn is reported as a [`Failure`] and the others are
//! still drawn. The caller writes the SVG texts and [`index_json`] into `DIR/figures/`.

pub mod about;
pub mod csv_table;
pub mod fine_line;
pub mod fragility;
pub mod history;
pub mod modes;
pub mod panels;
pub mod quantity;
pub mod response_spectrum;
pub mod restitution;
pub mod spectrum;
pub mod study;
pub mod style;
pub mod table;
pub mod twin;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde_json::{json, Value};

use crate::results::{find_runs, read_json, read_restitution, read_run, ResultsError, Run};

/// One figure, as listed in `figures/index.json`.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The file name inside `figures/`.
    pub file: String,
    /// What it shows.
    pub title: String,
    /// The paper's figure or table it reproduces (`Fig. 4`, `Table II`), if any.
    pub paper_figure: Option<String>,
    /// The quantities drawn (machine names, see [`quantity::Quantity::key`]).
    pub quantities: Vec<String>,
}

/// A figure that could not be drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// Which figure (its file name).
    pub figure: String,
    /// Why, naming the file at fault.
    pub error: String,
    /// Whether an input file is at fault (bad input) rather than the drawing.
    pub bad_input: bool,
}

/// The figures of a folder and those that failed.
#[derive(Debug, Clone, Default)]
pub struct Drawn {
    /// (figure, SVG text), in a stable order.
    pub figures: Vec<(Figure, String)>,
    /// The figures that could not be drawn.
    pub failures: Vec<Failure>,
    /// The runs that could be read, by folder.
    pub runs: BTreeMap<PathBuf, Run>,
    /// What a figure left out for want of columns in `history.csv`, by figure file.
    pub left_out: BTreeMap<String, String>,
}

/// `figures/index.json`: a list of `{file, title, paper_figure, quantities}`.
pub fn index_json(figures: &[Figure]) -> Value {
    Value::Array(
        figures
            .iter()
            .map(|f| json!({"file": f.file, "title": f.title, "paper_figure": f.paper_figure, "quantities": f.quantities}))
            .collect(),
    )
}

/// The path of `sub` below `root` as a file-name prefix: `0.2/rocking` gives `0.2-rocking-`,
/// the root itself gives the empty string.
pub(crate) fn prefix(root: &Path, sub: &Path) -> String {
    let rel = sub.strip_prefix(root).unwrap_or(sub);
    let parts: Vec<String> = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if parts.is_empty() {
        String::new()
    } else {
        parts.join("-") + "-"
    }
}

/// The name of a run for titles: its path below the root, or the root's own name.
fn run_name(root: &Path, dir: &Path) -> String {
    let rel = dir.strip_prefix(root).unwrap_or(dir);
    if rel.as_os_str().is_empty() {
        root.file_name()
            .map_or("run".into(), |n| n.to_string_lossy().into_owned())
    } else {
        rel.display().to_string()
    }
}

impl Drawn {
    fn add(&mut self, file: String, r: Result<(Figure, String), style::PlotError>) {
        match r {
            Ok(f) => self.figures.push(f),
            Err(e) => self.failures.push(Failure {
                figure: file,
                error: e.to_string(),
                bad_input: rocking::Kinded::kind(&e) == rocking::ErrorKind::Input,
            }),
        }
    }

    fn input_failure(&mut self, file: String, e: &ResultsError) {
        self.failures.push(Failure {
            figure: file,
            error: e.to_string(),
            bad_input: true,
        });
    }
}

/// Draws every figure that the outputs under `dir` support. Errors only when `dir` holds
/// no outputs at all; every other problem is a [`Failure`] of the figures it concerns.
pub fn plot_folder(dir: &Path) -> Result<Drawn, ResultsError> {
    let found = find_runs(dir)?;
    let mut d = Drawn::default();
    let mut unreadable: BTreeMap<PathBuf, ResultsError> = BTreeMap::new();
    for r in &found.runs {
        match read_run(r) {
            Ok(run) => {
                d.runs.insert(r.clone(), run);
            }
            Err(e) => {
                unreadable.insert(r.clone(), e);
            }
        }
    }
    restitution_figures(dir, &found.restitution, &mut d);
    for c in &found.curves {
        curve_figure(dir, c, &mut d);
    }
    for s in &found.studies {
        let file = prefix(dir, s) + "study.svg";
        match study::read(s) {
            Ok(mut st) => {
                st.file = prefix(dir, s) + &st.file;
                let f = st.file.clone();
                d.add(f, study::figure(&st));
            }
            Err(e) => d.input_failure(file, &e),
        }
    }
    for c in &found.compares {
        compare_figures(dir, c, &mut d, &unreadable);
    }
    for r in &found.runs {
        let file = prefix(dir, r) + "history.svg";
        if let Some(e) = unreadable.get(r) {
            d.input_failure(file, e);
            continue;
        }
        let run = &d.runs[r];
        let twin = twin_of(r).and_then(|t| d.runs.get(&t));
        let res = history::figure(&file, &run_name(dir, r), run, twin);
        if let (Ok(_), Some(note)) = (&res, history::left_out(run, twin)) {
            d.left_out.insert(file.clone(), note);
        }
        d.add(file, res);
    }
    Ok(d)
}

/// The conventional run beside a rocking run of a comparison (`.../<pga>/rocking`).
fn twin_of(run: &Path) -> Option<PathBuf> {
    (run.file_name()? == "rocking").then(|| run.with_file_name("conventional"))
}

fn compare_figures(root: &Path, c: &Path, d: &mut Drawn, unreadable: &BTreeMap<PathBuf, ResultsError>) {
    let p = prefix(root, c);
    let file = p.clone() + "table.svg";
    match read_json(&c.join("table.json")) {
        Ok(t) => d.add(file.clone(), table::figure(&file, &t)),
        Err(e) => d.input_failure(file, &e),
    }
    let mut levels: Vec<(f64, PathBuf)> = std::fs::read_dir(c)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            name.parse::<f64>().ok().map(|g| (g, e.path()))
        })
        .collect();
    levels.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (g, level) in levels {
        let file = format!("{p}{g}-twin.svg");
        let (rk, cv) = (level.join("rocking"), level.join("conventional"));
        if let Some(e) = unreadable.get(&rk).or_else(|| unreadable.get(&cv)) {
            d.input_failure(file, e);
            continue;
        }
        if let (Some(r), Some(v)) = (d.runs.get(&rk), d.runs.get(&cv)) {
            let res = twin::figure(&file, &format!("PGA = {g} g"), r, v);
            d.add(file, res);
        }
    }
}

fn restitution_figures(root: &Path, files: &[PathBuf], d: &mut Drawn) {
    let mut by_dir: BTreeMap<PathBuf, Vec<PathBuf>> = BTreeMap::new();
    for f in files {
        by_dir
            .entry(f.parent().unwrap_or(root).to_path_buf())
            .or_default()
            .push(f.clone());
    }
    for (dir, files) in by_dir {
        let file = prefix(root, &dir) + "restitution.svg";
        let tables: Result<Vec<_>, _> = files
            .iter()
            .map(|f| read_restitution(f).map(|t| (f.clone(), t)))
            .collect();
        match tables {
            Ok(t) => d.add(file.clone(), restitution::figure(&file, &t)),
            Err(e) => d.input_failure(file, &e),
        }
    }
}

/// The figure of a table of `rocking spectrum`, `rocking fragility` or `rocking record-info
/// --spectrum` (`table`, by name).
fn curve_figure(root: &Path, table: &Path, d: &mut Drawn) {
    let folder = table.parent().unwrap_or(root);
    let p = prefix(root, folder);
    let name = table.file_name().map(|n| n.to_string_lossy().into_owned());
    match name.as_deref() {
        Some("rocking-spectrum.csv") => {
            let file = p + "rocking-spectrum.svg";
            let about = about::read(&folder.join("rocking-spectrum.json"));
            match spectrum::read_rocking(table).and_then(|s| Ok((s, about?))) {
                Ok((s, a)) => d.add(file.clone(), spectrum::rocking_figure(&file, &s, a.as_ref())),
                Err(e) => d.input_failure(file, &e),
            }
        }
        Some("overturning-spectrum.csv") => {
            let file = p + "overturning-spectrum.svg";
            let about = about::read(&folder.join("overturning-spectrum.json"));
            match spectrum::read_overturning(folder).and_then(|s| Ok((s, about?))) {
                Ok((s, a)) => d.add(file.clone(), spectrum::overturning_figure(&file, &s, a.as_ref())),
                Err(e) => d.input_failure(file, &e),
            }
        }
        Some("spectrum.csv") => {
            let file = p + "spectrum.svg";
            match response_spectrum::read(table) {
                Ok(s) => d.add(file.clone(), response_spectrum::figure(&file, &s)),
                Err(e) => d.input_failure(file, &e),
            }
        }
        _ => {
            let file = p + "fragility.svg";
            let about = about::read(&folder.join("fragility.json"));
            match fragility::read(folder).and_then(|c| Ok((c, about?))) {
                Ok((c, a)) => d.add(file.clone(), fragility::figure(&file, &c, a.as_ref())),
                Err(e) => d.input_failure(file, &e),
            }
        }
    }
}
