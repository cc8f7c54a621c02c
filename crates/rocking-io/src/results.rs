//! Readers of the files a run leaves in its output folder (`history.csv`, `events.csv`,
//! `summary.json`, compare's `table.json`, a study's `study.json`), for the figures and the
//! report, which are drawn from these files only.
//!
//! Every error names the file, the line where there is one, and what was expected. A folder
//! that holds none of these files is an error too ([`find_runs`]).

use std::fmt;
use std::fs;
use std::path::{Path, PathBuf};

use rocking::dynamics::{Phase, Side};
use serde_json::Value;

use crate::history_columns::{Column, ALL as ALL_COLUMNS};
use crate::output::{EVENTS_HEADER, EVENTS_HEADER_WITHOUT_IMPULSES, SUMMARY_FORMAT_VERSION};

/// A file of a run's outputs that cannot be read or does not hold what it should.
#[derive(Debug, Clone, PartialEq)]
pub struct ResultsError {
    /// The file (or folder).
    pub file: PathBuf,
    /// The line, from 1, where there is one.
    pub line: Option<u64>,
    /// What is wrong and what was expected.
    pub message: String,
}

impl fmt::Display for ResultsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "{}, line {l}: {}", self.file.display(), self.message),
            None => write!(f, "{}: {}", self.file.display(), self.message),
        }
    }
}

impl std::error::Error for ResultsError {}

/// A results file that cannot be read is bad input to the figure or report.
impl rocking::Kinded for ResultsError {
    fn kind(&self) -> rocking::ErrorKind {
        rocking::ErrorKind::Input
    }
}

fn err(file: &Path, line: Option<u64>, message: impl Into<String>) -> ResultsError {
    ResultsError {
        file: file.to_path_buf(),
        line,
        message: message.into(),
    }
}

/// A run's `history.csv`, column by column; empty fields are NaN. Units as written:
/// time \[s\], accelerations \[g\], angles \[rad\], rates \[rad/s\], lengths \[m\], forces \[N\],
/// moment \[N·m\]. A column the file does not have (`--history-columns`) is NaN
/// throughout, and no phase at all; [`History::columns`] says which it has.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct History {
    /// The columns of the file, in its order (always `t_s`).
    pub columns: Vec<Column>,
    /// t \[s\].
    pub t: Vec<f64>,
    /// Ground acceleration \[g\].
    pub ground_accel_g: Vec<f64>,
    /// Vertical ground acceleration a_v/g \[g\], positive upward (NaN throughout in a file
    /// written before the column existed).
    pub ground_accel_v_g: Vec<f64>,
    /// Phases (written as `stick`, `rock+`, `rock-`, `rest`, `overturned`).
    pub phase: Vec<Phase>,
    /// θ \[rad\].
    pub theta: Vec<f64>,
    /// θ̇ \[rad/s\].
    pub theta_dot: Vec<f64>,
    /// u1 \[m\].
    pub u1: Vec<f64>,
    /// u2 \[m\].
    pub u2: Vec<f64>,
    /// v \[m\] (NaN while sticking).
    pub v: Vec<f64>,
    /// Deck displacement \[m\].
    pub deck_disp: Vec<f64>,
    /// Deck absolute acceleration \[g\].
    pub deck_accel_g: Vec<f64>,
    /// Left column's foot-end force, compression positive \[N\] (NaN for a rigid frame).
    pub axial_left: Vec<f64>,
    /// Right column's foot-end force \[N\].
    pub axial_right: Vec<f64>,
    /// Base overturning moment \[N·m\].
    pub om: Vec<f64>,
    /// The ground's total horizontal reaction H \[N\] (NaN where not written).
    pub reaction_h: Vec<f64>,
    /// The ground's total vertical reaction V \[N\].
    pub reaction_v: Vec<f64>,
    /// |H|/V \[-\] (NaN where V ≤ 0).
    pub friction_demand: Vec<f64>,
    /// The most demanding foot's |H_j|/V_j \[-\].
    pub foot_friction_demand: Vec<f64>,
}

impl History {
    /// The number of rows.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Whether the file has column `c`.
    pub fn has(&self, c: Column) -> bool {
        self.columns.contains(&c)
    }

    /// The values of a numeric column (`None` for the phase).
    fn column_mut(&mut self, c: Column) -> Option<&mut Vec<f64>> {
        Some(match c {
            Column::Time => &mut self.t,
            Column::GroundAccel => &mut self.ground_accel_g,
            Column::GroundAccelV => &mut self.ground_accel_v_g,
            Column::Phase => return None,
            Column::Theta => &mut self.theta,
            Column::ThetaDot => &mut self.theta_dot,
            Column::U1 => &mut self.u1,
            Column::U2 => &mut self.u2,
            Column::V => &mut self.v,
            Column::DeckDisp => &mut self.deck_disp,
            Column::DeckAccel => &mut self.deck_accel_g,
            Column::AxialLeft => &mut self.axial_left,
            Column::AxialRight => &mut self.axial_right,
            Column::OverturningMoment => &mut self.om,
            Column::ReactionH => &mut self.reaction_h,
            Column::ReactionV => &mut self.reaction_v,
            Column::FrictionDemand => &mut self.friction_demand,
            Column::FootFrictionDemand => &mut self.foot_friction_demand,
        })
    }
}

/// One row of `events.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    /// Time \[s\].
    pub t: f64,
    /// `uplift+`, `uplift-`, `impact`, `overturn`, `rest`.
    pub kind: String,
    /// θ̇ just before \[rad/s\].
    pub theta_dot_before: f64,
    /// θ̇ just after \[rad/s\].
    pub theta_dot_after: f64,
    /// The phase entered.
    pub outcome: String,
}

/// Everything one run wrote.
#[derive(Debug, Clone)]
pub struct Run {
    /// The folder that holds its files.
    pub dir: PathBuf,
    /// `history.csv`.
    pub history: History,
    /// `events.csv`.
    pub events: Vec<Event>,
    /// `summary.json`, checked for its format version.
    pub summary: Value,
}

impl Run {
    /// The model's kind (`flexible`, `rigid`, `fixed`).
    pub fn kind(&self) -> &str {
        self.summary["kind"].as_str().unwrap_or("")
    }

    /// θcr \[rad\].
    pub fn theta_cr(&self) -> f64 {
        self.summary["theta_cr_rad"].as_f64().unwrap_or(f64::NAN)
    }

    /// OM_cr \[N·m\] from the derived constants.
    pub fn om_cr(&self) -> f64 {
        self.summary["constants"]["om_cr_n_m"].as_f64().unwrap_or(f64::NAN)
    }
}

fn read_text(path: &Path) -> Result<String, ResultsError> {
    fs::read_to_string(path).map_err(|e| err(path, None, format!("cannot be read ({e})")))
}

fn field(path: &Path, line: u64, name: &str, s: &str) -> Result<f64, ResultsError> {
    if s.is_empty() {
        return Ok(f64::NAN);
    }
    s.parse::<f64>()
        .map_err(|_| err(path, Some(line), format!("{name} = `{s}` is not a number")))
}

/// The error of a header that is not `expected`.
fn header_error(path: &Path, first: &str, expected: &str) -> ResultsError {
    err(path, Some(1), format!("the header is `{first}`; expected `{expected}`"))
}

/// Reads a CSV file whose first line `header` accepts (and reads into its columns),
/// handing the columns, each record and its line to `row`; returns the columns. A file
/// that does not end in a newline was cut short: an error.
fn read_csv<C>(
    path: &Path,
    header: impl FnOnce(&str) -> Result<C, ResultsError>,
    mut row: impl FnMut(&C, u64, &csv::StringRecord) -> Result<(), ResultsError>,
) -> Result<C, ResultsError> {
    let text = read_text(path)?;
    let columns = header(text.lines().next().unwrap_or(""))?;
    if !text.ends_with('\n') {
        let n = text.lines().count() as u64;
        return Err(err(path, Some(n), "the last line has no end: the file was cut short"));
    }
    let mut reader = csv::ReaderBuilder::new().from_reader(text.as_bytes());
    for rec in reader.records() {
        let rec = rec.map_err(|e| {
            let line = e.position().map(|p| p.line());
            err(
                path,
                line,
                format!("{e}: the file is truncated or not a rocking output"),
            )
        })?;
        let line = rec.position().map_or(0, |p| p.line());
        row(&columns, line, &rec)?;
    }
    Ok(columns)
}

/// The phase written as `name` ([`Phase::name`]).
fn parse_phase(name: &str) -> Option<Phase> {
    [
        Phase::Stick,
        Phase::Rest,
        Phase::Rock(Side::Plus),
        Phase::Rock(Side::Minus),
        Phase::Overturned,
    ]
    .into_iter()
    .find(|p| p.name() == name)
}

/// The columns of a `history.csv` header: names of the full header, each at most once, in
/// any order, `t_s` among them.
fn history_columns(path: &Path, first: &str) -> Result<Vec<Column>, ResultsError> {
    let full: Vec<&str> = ALL_COLUMNS.iter().map(|c| c.name()).collect();
    let mut columns: Vec<Column> = Vec::new();
    for name in first.split(',') {
        let c = ALL_COLUMNS.iter().copied().find(|c| c.name() == name);
        match c {
            Some(c) if !columns.contains(&c) => columns.push(c),
            Some(_) => return Err(err(path, Some(1), format!("the column `{name}` appears twice in the header"))),
            None => {
                return Err(err(
                    path,
                    Some(1),
                    format!(
                        "the header is `{first}`; expected `{}` or some of these columns, `t_s` among them (`{name}` is not one)",
                        full.join(",")
                    ),
                ))
            }
        }
    }
    if !columns.contains(&Column::Time) {
        return Err(err(
            path,
            Some(1),
            format!("the header `{first}` has no column `t_s` (the time, needed to draw anything)"),
        ));
    }
    Ok(columns)
}

/// Reads `history.csv`: all the columns of the full header
/// ([`crate::output::HISTORY_HEADER`]) or some of them (`--history-columns`), `t_s` always.
pub fn read_history(path: &Path) -> Result<History, ResultsError> {
    let mut h = History::default();
    let columns = read_csv(
        path,
        |first| history_columns(path, first),
        |columns, line, rec| {
            for (c, s) in columns.iter().zip(rec.iter()) {
                if *c == Column::Phase {
                    let p = parse_phase(s).ok_or_else(|| {
                        err(
                            path,
                            Some(line),
                            format!("phase = `{s}`; expected stick, rock+, rock-, rest or overturned"),
                        )
                    })?;
                    h.phase.push(p);
                    continue;
                }
                let x = field(path, line, c.name(), s)?;
                h.column_mut(*c).expect("a numeric column").push(x);
            }
            Ok(())
        },
    )?;
    if h.t.iter().any(|t| !t.is_finite()) {
        return Err(err(path, None, "a row has no time t_s"));
    }
    let n = h.len();
    for c in ALL_COLUMNS.iter().filter(|c| !columns.contains(c)) {
        if let Some(v) = h.column_mut(*c) {
            *v = vec![f64::NAN; n];
        }
    }
    h.columns = columns;
    Ok(h)
}

/// Reads `events.csv` (header [`EVENTS_HEADER`]).
pub fn read_events(path: &Path) -> Result<Vec<Event>, ResultsError> {
    let mut out = Vec::new();
    let header = |first: &str| {
        if first == EVENTS_HEADER || first == EVENTS_HEADER_WITHOUT_IMPULSES {
            Ok(())
        } else {
            Err(header_error(path, first, EVENTS_HEADER))
        }
    };
    read_csv(path, header, |_, line, r| {
        out.push(Event {
            t: field(path, line, "t_s", &r[0])?,
            kind: r[1].to_string(),
            theta_dot_before: field(path, line, "theta_dot_before_rad_s", &r[2])?,
            theta_dot_after: field(path, line, "theta_dot_after_rad_s", &r[3])?,
            outcome: r[4].to_string(),
        });
        Ok(())
    })?;
    Ok(out)
}

/// Reads a JSON file.
pub fn read_json(path: &Path) -> Result<Value, ResultsError> {
    let text = read_text(path)?;
    serde_json::from_str(&text).map_err(|e| {
        err(
            path,
            Some(e.line() as u64),
            format!("not valid JSON ({e}); the file is truncated or not a rocking output"),
        )
    })
}

/// Reads `summary.json` and checks that this program's version of the layout wrote it.
pub fn read_summary(path: &Path) -> Result<Value, ResultsError> {
    let v = read_json(path)?;
    let written_by = v["rocking_version"].as_str().unwrap_or("an unknown version");
    match v["format_version"].as_u64() {
        Some(SUMMARY_FORMAT_VERSION) => Ok(v),
        Some(n) => Err(err(
            path,
            None,
            format!(
                "format_version {n} (written by rocking {written_by}); this rocking {} reads format_version {SUMMARY_FORMAT_VERSION}: run the analysis again",
                env!("CARGO_PKG_VERSION")
            ),
        )),
        None => Err(err(
            path,
            None,
            format!(
                "no format_version: written by another version of rocking; this rocking {} reads format_version {SUMMARY_FORMAT_VERSION}: run the analysis again",
                env!("CARGO_PKG_VERSION")
            ),
        )),
    }
}

/// Reads the run in `dir` (its three files), and checks that the history covers the time
/// the summary says was simulated.
pub fn read_run(dir: &Path) -> Result<Run, ResultsError> {
    let summary = read_summary(&dir.join("summary.json"))?;
    let hist_path = dir.join("history.csv");
    let history = read_history(&hist_path)?;
    let events = read_events(&dir.join("events.csv"))?;
    let simulated = summary["simulated_time_s"].as_f64().unwrap_or(f64::NAN);
    let last = history.t.last().copied().unwrap_or(f64::NAN);
    let covered = (last - simulated).abs() <= 1e-9 * simulated.abs().max(1.0);
    if !covered {
        return Err(err(
            &hist_path,
            Some(history.len() as u64 + 1),
            format!("the history ends at t = {last} s but summary.json says {simulated} s were simulated: the file is truncated"),
        ));
    }
    Ok(Run {
        dir: dir.to_path_buf(),
        history,
        events,
        summary,
    })
}

/// What a folder of outputs holds.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Found {
    /// Folders with a `summary.json` (runs), sorted.
    pub runs: Vec<PathBuf>,
    /// Folders with a `table.json` (comparisons), sorted.
    pub compares: Vec<PathBuf>,
    /// Folders with a `study.json` (groups of runs to draw together), sorted.
    pub studies: Vec<PathBuf>,
    /// `restitution*.csv` files, sorted.
    pub restitution: Vec<PathBuf>,
    /// The tables of `rocking spectrum`, `rocking fragility` and `rocking record-info
    /// --spectrum` (`rocking-spectrum.csv`, `overturning-spectrum.csv`, `fragility.csv`,
    /// `spectrum.csv`), sorted.
    pub curves: Vec<PathBuf>,
}

impl Found {
    /// Whether nothing was found.
    pub fn is_empty(&self) -> bool {
        self.runs.is_empty()
            && self.compares.is_empty()
            && self.studies.is_empty()
            && self.restitution.is_empty()
            && self.curves.is_empty()
    }
}

/// The outputs under `dir`, recursively (the folder `figures/` is skipped). Errors when
/// `dir` cannot be read or holds no run outputs at all.
pub fn find_runs(dir: &Path) -> Result<Found, ResultsError> {
    if !dir.is_dir() {
        return Err(err(dir, None, "not a folder"));
    }
    let mut found = Found::default();
    walk(dir, &mut found, 0)?;
    if found.is_empty() {
        return Err(err(
            dir,
            None,
            "no run outputs here (expected summary.json with history.csv and events.csv, or compare's table.json, in it or a sub-folder)",
        ));
    }
    for v in [
        &mut found.runs,
        &mut found.compares,
        &mut found.studies,
        &mut found.restitution,
        &mut found.curves,
    ] {
        v.sort();
    }
    Ok(found)
}

fn walk(dir: &Path, found: &mut Found, depth: usize) -> Result<(), ResultsError> {
    if depth > 8 {
        return Ok(());
    }
    let entries = fs::read_dir(dir).map_err(|e| err(dir, None, format!("cannot be read ({e})")))?;
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name();
        if path.is_dir() {
            if name != "figures" {
                walk(&path, found, depth + 1)?;
            }
            continue;
        }
        match name.to_str() {
            Some("summary.json") => found.runs.push(dir.to_path_buf()),
            Some("table.json") => found.compares.push(dir.to_path_buf()),
            Some("study.json") => found.studies.push(dir.to_path_buf()),
            Some(n) if n.starts_with("restitution") && n.ends_with(".csv") => found.restitution.push(path),
            Some("rocking-spectrum.csv" | "overturning-spectrum.csv" | "fragility.csv" | "spectrum.csv") => {
                found.curves.push(path)
            }
            _ => {}
        }
    }
    Ok(())
}

/// A table of γ against h/b (`rocking restitution --out`, the demo's `restitution.csv`):
/// header `h_over_b,w_over_p_R1,...`.
#[derive(Debug, Clone, PartialEq)]
pub struct RestitutionTable {
    /// h/b \[-\].
    pub aspect: Vec<f64>,
    /// (W/P, γ at each aspect ratio).
    pub series: Vec<(String, Vec<f64>)>,
}

/// Reads a restitution table.
pub fn read_restitution(path: &Path) -> Result<RestitutionTable, ResultsError> {
    let text = read_text(path)?;
    let header = text.lines().next().unwrap_or("");
    let cols: Vec<&str> = header.split(',').collect();
    if cols.first() != Some(&"h_over_b") || cols.len() < 2 {
        return Err(err(
            path,
            Some(1),
            format!("the header is `{header}`; expected `h_over_b,w_over_p_...`"),
        ));
    }
    let mut t = RestitutionTable {
        aspect: Vec::new(),
        series: cols[1..].iter().map(|c| (c.to_string(), Vec::new())).collect(),
    };
    for (i, line) in text.lines().enumerate().skip(1) {
        let vals: Vec<&str> = line.split(',').collect();
        if vals.len() != cols.len() {
            return Err(err(
                path,
                Some(i as u64 + 1),
                format!("{} fields; expected {}", vals.len(), cols.len()),
            ));
        }
        t.aspect.push(field(path, i as u64 + 1, "h_over_b", vals[0])?);
        for (k, s) in vals[1..].iter().enumerate() {
            let x = field(path, i as u64 + 1, cols[k + 1], s)?;
            t.series[k].1.push(x);
        }
    }
    Ok(t)
}
