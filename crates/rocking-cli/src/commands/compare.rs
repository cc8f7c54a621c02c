//! `rocking compare`: the rocking pier against its fixed-base twin at several PGA levels,
//! in parallel, in the layout of the paper's Table II.

use super::compare_motion::{self, Motion};
use crate::args::CompareArgs;
use crate::budget::{self, Estimate};
use crate::commands::simulate::{warn_capacity, warn_if_coarse, warn_if_impact_ends_rocking};
use crate::error::bad;
use crate::history::{Csv, HistoryPlan};
use crate::outdir::Replacement;
use crate::progress::{self, Ticked};
use crate::timestep::{self, Step};
use crate::{model_source, motion, outdir};
use anyhow::{Context, Result};
use rocking::analysis::convergence::peak_changes;
use rocking::analysis::timestep::at_dt;
use rocking::analysis::{compare, fixed_twin, Level, NoHistory, Twin, TwinRun};
use rocking::dynamics::System;
use rocking::model::Kind;
use rocking_io::compare_table::{table_csv, table_json};
use rocking_io::model_file::ModelFile;
use rocking_io::output::summary_json;
use serde_json::json;
use std::collections::HashMap;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

fn level_dir(out: &Path, pga: f64, twin: Twin) -> PathBuf {
    out.join(format!("{pga}")).join(twin.name())
}

/// The CSV observer of one run, writing `history.csv.partial` and `events.csv.partial`.
fn run_files(dir: &Path, plan: &HistoryPlan, g: f64) -> Result<Csv> {
    fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let h = outdir::create_partial(&dir.join("history.csv"))?;
    let e = outdir::create_partial(&dir.join("events.csv"))?;
    Ok(plan.observer(h, e, g))
}

/// Refuses `--history-*` without `--out`.
fn check_history(a: &CompareArgs) -> Result<()> {
    if a.out.is_none() && (a.history.history_every.is_some() || a.history.history_columns.is_some()) {
        return Err(bad(
            "--history-every and --history-columns apply to the histories written with --out DIR",
        ));
    }
    Ok(())
}

/// Drops the progress bar's wrapper of a run's observer.
fn unticked(l: Level<Ticked<Option<Csv>>>) -> Level<Option<Csv>> {
    let un = |r: TwinRun<Ticked<Option<Csv>>>| TwinRun {
        summary: r.summary,
        observer: r.observer.inner,
    };
    Level {
        level: l.level,
        conventional: un(l.conventional),
        rocking: un(l.rocking),
        reductions: l.reductions,
    }
}

/// The model, its name and the rocking pier's system; refuses a pier without a twin.
fn rocking_system(a: &CompareArgs) -> Result<(ModelFile, String, System)> {
    let (mut m, name) = model_source::load(&a.model)?;
    model_source::apply(&mut m, &a.analysis)?;
    if m.analysis.kind == Kind::Fixed {
        return Err(bad(
            "--kind fixed: the rocking pier of a comparison is flexible or rigid; its fixed-base twin is always run",
        ));
    }
    let sys = System::new(&m.structure, &m.analysis).with_context(|| format!("model {name}"))?;
    fixed_twin(&sys).map_err(|e| {
        bad(format!(
            "model {name}: the fixed-base twin needs an elastic A-frame with a column stiffness ({e})"
        ))
    })?;
    warn_if_impact_ends_rocking(&sys, &name);
    Ok((m, name, sys))
}

/// Every run's files under DIR/<pga>/<twin>/, created before the runs start (none without
/// `--out`), kept by the case (level index, twin) that the library passes, not by position;
/// and the replacement of an earlier run in DIR that they make once all are complete.
fn open_runs(
    out: Option<&Path>,
    levels: &[f64],
    history: &HistoryPlan,
    g: f64,
) -> Result<(Observers, Option<Replacement>)> {
    let mut observers = Observers::new();
    let Some(out) = out else {
        return Ok((observers, None));
    };
    let replacement = Replacement::begin(out)?;
    for (i, &pga) in levels.iter().enumerate() {
        for twin in [Twin::Conventional, Twin::Rocking] {
            let csv = run_files(&level_dir(out, pga, twin), history, g)?;
            observers.insert((i, twin), Mutex::new(Some(csv)));
        }
    }
    Ok((observers, Some(replacement)))
}

/// The observers of the runs, by case.
type Observers = HashMap<(usize, Twin), Mutex<Option<Csv>>>;

/// Warns of every run whose column forces exceed the capacity.
fn warn_capacities(sys: &System, conventional: &System, results: &[Level<Option<Csv>>]) {
    for l in results {
        warn_capacity(
            conventional,
            &l.conventional.summary.peaks,
            &format!("at {} g, the conventional pier", l.level),
        );
        warn_capacity(
            sys,
            &l.rocking.summary.peaks,
            &format!("at {} g, the rocking pier", l.level),
        );
    }
}

/// Runs the pier and its fixed-base twin at every PGA level, writes the outputs and prints
/// the Table II comparison.
pub fn run(a: &CompareArgs) -> Result<()> {
    execute(a, true)
}

/// Runs the comparison and writes its files; `show` prints the table and what was written.
pub fn execute(a: &CompareArgs, show: bool) -> Result<()> {
    let e = compare_motion::excitation(a)?;
    compare_motion::check_options(a, e)?;
    check_history(a)?;
    let (m, name, sys) = rocking_system(a)?;
    let g = sys.gravity();
    let tail = motion::tail(&a.record)?;
    let time_scale = a.record.time_scale.unwrap_or(1.0);
    if let Some(spec) = &a.motion.synthetic {
        // The size check before the motion is generated (a long one takes time and memory).
        let n = a.pga.as_ref().map_or(1, |l| l.0.len());
        let e = Estimate::new(2 * n, spec.duration_s * time_scale + tail, sys.analysis().dt, 0.0, 1);
        budget::check(&e, &a.budget, "this comparison")?;
    }
    let mo = compare_motion::build(a, e, g, tail)?;
    let (sys, step) = timestep::resolve_twins(&sys, &mo.scales, a.analysis.dt, m.dt.as_ref())?;
    eprintln!("{}", step.line());
    let history = a.history.plan()?;
    let row_bytes = if a.out.is_some() { history.row_bytes() } else { 0.0 };
    let estimate = Estimate::new(
        2 * mo.levels.len(),
        mo.end_s + tail,
        sys.analysis().dt,
        row_bytes,
        history.every,
    );
    budget::check(&estimate, &a.budget, "this comparison")?;
    warn_if_coarse(&sys, &mo.scales);
    let run = Runs {
        sys: &sys,
        motion: &mo,
        tail,
        history: &history,
        steps: estimate.steps,
    };
    let (results, replacement) = run.all(a.out.as_deref())?;
    let conventional = fixed_twin(&sys)?;
    // The files first: printing may meet a closed pipe, which ends the program. The
    // folder's lock is kept until the figures are drawn and the run ends.
    let (drawn, _lock) = match &a.out {
        Some(out) => {
            write_outputs(out, &sys, &conventional, &results, &mo, &step)?;
            let lock = replacement.map(Replacement::finish).transpose()?;
            (
                a.plot.then(|| crate::commands::plot::draw_and_write(out)).transpose()?,
                lock,
            )
        }
        None => (None, None),
    };
    if show {
        print_table(&name, &mo.what, time_scale, &sys, &results);
    }
    if a.check_convergence {
        check_convergence(&sys, &results, &mo, tail)?;
    }
    warn_capacities(&sys, &conventional, &results);
    say_written(a.out.as_deref(), show, drawn.as_ref())
}

/// The lines of what was written into `out`: its files when the table is shown, then the
/// figures of `--plot`.
fn say_written(out: Option<&Path>, show: bool, drawn: Option<&rocking_io::plot::Drawn>) -> Result<()> {
    let Some(out) = out else { return Ok(()) };
    if show {
        let shown = outdir::shown(out);
        println!(
            "wrote {shown}/{{table.csv, table.json}} and each run's files under {shown}/<pga>/<conventional|rocking>/"
        );
    }
    drawn.map_or(Ok(()), |d| crate::commands::plot::say_drawn(out, d))
}

/// The replacement of an earlier run in `--out` (none without it), finished once the
/// outputs are written.
type Opened = Option<Replacement>;

/// The runs of a comparison: the pier, its motion and what each run records.
struct Runs<'a> {
    sys: &'a System,
    motion: &'a Motion,
    tail: f64,
    history: &'a HistoryPlan,
    /// The steps of all runs, for the progress bar.
    steps: f64,
}

impl Runs<'_> {
    /// Every run, its files under `out` closed (none without it); on a failure, no partial
    /// file is left.
    fn all(&self, out: Option<&Path>) -> Result<(Vec<Level<Option<Csv>>>, Opened)> {
        let levels = &self.motion.levels;
        let g = self.sys.gravity();
        let motion_at = |level: f64| self.motion.at(level);
        let (observers, replacement) = open_runs(out, levels, self.history, g)?;
        let take = |i: usize, twin: Twin| observers.get(&(i, twin)).and_then(|m| m.lock().ok()?.take());
        let results = match progress::bar(self.steps) {
            None => compare(self.sys, levels, motion_at, self.tail, take),
            Some(b) => {
                let dt = self.sys.analysis().dt;
                let r = compare(self.sys, levels, motion_at, self.tail, |i, t| {
                    Ticked::new(take(i, t), b.clone(), dt)
                });
                b.finish_and_clear();
                r.map(|v| v.into_iter().map(unticked).collect())
            }
        };
        // On a failure the replacement, dropped, removes the runs' partial files.
        let mut results = results?;
        close_runs(&mut results)?;
        Ok((results, replacement))
    }
}

/// Finishes every run's history and events files (still partial until the replacement is
/// finished).
fn close_runs(results: &mut [Level<Option<Csv>>]) -> Result<()> {
    for l in results.iter_mut() {
        for run in [&mut l.conventional, &mut l.rocking] {
            if let Some(o) = run.observer.take() {
                let (h, e) = o.finish().finish().context("cannot write a run's history")?;
                outdir::close(h)?;
                outdir::close(e)?;
            }
        }
    }
    Ok(())
}

fn write_outputs(
    out: &Path,
    sys: &System,
    conventional: &System,
    results: &[Level<Option<Csv>>],
    motion: &Motion,
    step: &Step,
) -> Result<()> {
    for l in results {
        for (twin, run, s) in [
            (Twin::Conventional, &l.conventional, conventional),
            (Twin::Rocking, &l.rocking, sys),
        ] {
            let dir = level_dir(out, l.level, twin);
            let mut value = summary_json(&run.summary, s);
            value["excitation"] = motion.details_at(l.level);
            value["time_step"] = step.json();
            value["command_line"] = json!(crate::commands::command_line());
            let text = serde_json::to_string_pretty(&value)?;
            outdir::write_atomically(&dir.join("summary.json"), |w| writeln!(w, "{text}"))?;
            for name in ["history.csv", "events.csv"] {
                outdir::commit(&dir.join(name))?;
            }
        }
    }
    outdir::write_atomically(&out.join("table.json"), |w| w.write_all(table_json(results).as_bytes()))?;
    outdir::write_atomically(&out.join("table.csv"), |w| w.write_all(table_csv(results).as_bytes()))?;
    Ok(())
}

/// Runs every level again at dt/2 and prints each run's peaks at both steps.
fn check_convergence(sys: &System, results: &[Level<Option<Csv>>], motion: &Motion, tail: f64) -> Result<()> {
    let dt = sys.analysis().dt;
    let half = at_dt(sys, dt / 2.0)?;
    let motion_at = |level: f64| motion.at(level);
    let fine = compare(&half, &motion.levels, motion_at, tail, |_, _| None::<NoHistory>)?;
    for (l, f) in results.iter().zip(&fine) {
        for (twin, coarse, fine) in [
            (Twin::Conventional, &l.conventional.summary, &f.conventional.summary),
            (Twin::Rocking, &l.rocking.summary, &f.rocking.summary),
        ] {
            let title = format!("PGA = {} g, {}", l.level, twin.name());
            let changes = peak_changes(&coarse.peaks, &fine.peaks);
            timestep::print_convergence(&title, dt, &changes, [coarse.outcome.name(), fine.outcome.name()]);
        }
    }
    Ok(())
}

fn print_table(name: &str, what: &str, time_scale: f64, sys: &System, results: &[Level<Option<Csv>>]) {
    for line in super::compare_print::lines(name, what, time_scale, sys, results) {
        println!("{line}");
    }
}
