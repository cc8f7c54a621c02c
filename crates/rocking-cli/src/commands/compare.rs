//! `rocking compare`: the rocking pier against its fixed-base twin at several PGA levels,
//! in parallel, in the layout of the paper's Table II.

use crate::applies::{self, Excitation};
use crate::args::CompareArgs;
use crate::budget::{self, Estimate};
use crate::commands::simulate::{warn_capacity, warn_if_coarse, warn_if_impact_ends_rocking};
use crate::error::bad;
use crate::history::{Csv, HistoryPlan};
use crate::progress::{self, Ticked};
use crate::timestep::{self, Step};
use crate::{model_source, motion, outdir, show};
use anyhow::{Context, Result};
use rocking::analysis::convergence::peak_changes;
use rocking::analysis::timestep::{at_dt, ExcitationScales};
use rocking::analysis::{compare, fixed_twin, Level, NoHistory, Outcome, Twin, TwinRun};
use rocking::dynamics::System;
use rocking::excitation::{GroundMotion, Record};
use rocking::model::Kind;
use rocking::units::from_g;
use rocking_io::compare_table::{table_csv, table_json, ROWS};
use rocking_io::model_file::ModelFile;
use rocking_io::output::summary_json;
use serde_json::{json, Value};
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

/// Refuses the options that do not apply to the motion.
fn check_options(a: &CompareArgs) -> Result<()> {
    let e = if a.motion.record.is_some() {
        Excitation::Record
    } else {
        Excitation::Synthetic
    };
    applies::check(e, &applies::record_options(&a.record))?;
    if let Some(spec) = a.motion.synthetic.filter(|s| s.pga_given) {
        return Err(bad(format!(
            "--synthetic {},{}: the PGA of a comparison is each --pga level; give --synthetic SEED[,,DURATION_S]",
            spec.seed, spec.pga_g
        )));
    }
    if a.out.is_none() && (a.history.history_every.is_some() || a.history.history_columns.is_some()) {
        return Err(bad(
            "--history-every and --history-columns apply to the histories written with --out DIR",
        ));
    }
    Ok(())
}

/// The unscaled motion, read once (each level rescales it), a description and its details.
fn base_motion(a: &CompareArgs, g: f64) -> Result<(Record, String, Value)> {
    match (&a.motion.record, &a.motion.synthetic) {
        (Some(path), _) => {
            let (gr, rec, d) = motion::record(path, &a.record, g)?;
            let what = format!("{} ({}, {})", path.display(), gr.format.name(), gr.units.name());
            Ok((motion::play(rec, &a.record, None, None)?, what, d))
        }
        (None, Some(spec)) => {
            let rec = motion::synthetic(spec, from_g(spec.pga_g, g))?;
            let what = format!("synthetic motion, seed {}", spec.seed);
            let d = json!({"type": "synthetic", "seed": spec.seed, "duration_s": spec.duration_s});
            Ok((motion::play(rec, &a.record, None, None)?, what, d))
        }
        (None, None) => Err(bad("give --record FILE or --synthetic SEED")),
    }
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
/// `--out`), kept by the case (level index, twin) that the library passes, not by position.
fn open_runs(out: Option<&Path>, levels: &[f64], history: &HistoryPlan, g: f64) -> Result<Observers> {
    let mut observers = Observers::new();
    if let Some(out) = out {
        outdir::prepare(out)?;
        for (i, &pga) in levels.iter().enumerate() {
            for twin in [Twin::Conventional, Twin::Rocking] {
                let csv = run_files(&level_dir(out, pga, twin), history, g)?;
                observers.insert((i, twin), Mutex::new(Some(csv)));
            }
        }
    }
    Ok(observers)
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
    check_options(a)?;
    let (m, name, sys) = rocking_system(a)?;
    let g = sys.gravity();
    let levels = &a.pga.0;
    let tail = motion::tail(&a.record)?;
    let history = a.history.plan()?;
    let time_scale = a.record.time_scale.unwrap_or(1.0);
    if let Some(spec) = &a.motion.synthetic {
        // The size check before the motion is generated (a long one takes time and memory).
        let e = Estimate::new(
            2 * levels.len(),
            spec.duration_s * time_scale + tail,
            sys.analysis().dt,
            0.0,
            1,
        );
        budget::check(&e, &a.budget, "this comparison")?;
    }
    let (base, what, mut details) = base_motion(a, g)?;
    details["time_scale"] = json!(time_scale);
    details["end_s"] = json!(base.end_time());
    details["tail_s"] = json!(tail);
    let scales = ExcitationScales::sampled(base.dt());
    let (sys, step) = timestep::resolve_twins(&sys, &scales, a.analysis.dt, m.dt.as_ref())?;
    let conventional = fixed_twin(&sys)?;
    eprintln!("{}", step.line());
    let row_bytes = if a.out.is_some() { history.row_bytes() } else { 0.0 };
    let estimate = Estimate::new(
        2 * levels.len(),
        base.end_time() + tail,
        sys.analysis().dt,
        row_bytes,
        history.every,
    );
    budget::check(&estimate, &a.budget, "this comparison")?;
    let motion_at = |pga_g: f64| base.clone().scaled_to_pga(from_g(pga_g, g));
    warn_if_coarse(&sys);

    let observers = open_runs(a.out.as_deref(), levels, &history, g)?;
    let take = |i: usize, twin: Twin| observers.get(&(i, twin)).and_then(|m| m.lock().ok()?.take());
    let results = match progress::bar(estimate.steps) {
        None => compare(&sys, levels, motion_at, tail, take),
        Some(b) => {
            let dt = sys.analysis().dt;
            let r = compare(&sys, levels, motion_at, tail, |i, t| {
                Ticked::new(take(i, t), b.clone(), dt)
            });
            b.finish_and_clear();
            r.map(|v| v.into_iter().map(unticked).collect())
        }
    };
    let mut results = match results {
        Ok(r) => r,
        Err(e) => {
            discard_runs(a.out.as_deref(), levels);
            return Err(e.into());
        }
    };
    if let Err(e) = close_runs(&mut results) {
        discard_runs(a.out.as_deref(), levels);
        return Err(e);
    }
    // The files first: printing may meet a closed pipe, which ends the program.
    if let Some(out) = &a.out {
        write_outputs(out, &sys, &conventional, &results, &details, &step)?;
        if a.plot {
            crate::commands::plot::plot_after_run(out)?;
        }
    }
    if show {
        print_table(&name, &what, time_scale, &sys, &results);
    }
    if a.check_convergence {
        check_convergence(&sys, &results, levels, motion_at, tail)?;
    }
    warn_capacities(&sys, &conventional, &results);
    if let (Some(out), true) = (&a.out, show) {
        let shown = outdir::shown(out);
        println!(
            "wrote {shown}/{{table.csv, table.json}} and each run's files under {shown}/<pga>/<conventional|rocking>/"
        );
    }
    Ok(())
}

/// Finishes every run's history and events files (still partial until `write_outputs`).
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

/// Removes the partial files of every run after a failure.
fn discard_runs(out: Option<&Path>, levels: &[f64]) {
    let Some(out) = out else { return };
    for &pga in levels {
        for twin in [Twin::Conventional, Twin::Rocking] {
            let dir = level_dir(out, pga, twin);
            outdir::discard(&dir.join("history.csv"));
            outdir::discard(&dir.join("events.csv"));
        }
    }
}

fn write_outputs(
    out: &Path,
    sys: &System,
    conventional: &System,
    results: &[Level<Option<Csv>>],
    details: &Value,
    step: &Step,
) -> Result<()> {
    for l in results {
        for (twin, run, s) in [
            (Twin::Conventional, &l.conventional, conventional),
            (Twin::Rocking, &l.rocking, sys),
        ] {
            let dir = level_dir(out, l.level, twin);
            let mut value = summary_json(&run.summary, s);
            let mut ex = details.clone();
            ex["pga_g"] = json!(l.level);
            value["excitation"] = ex;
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
fn check_convergence<M>(
    sys: &System,
    results: &[Level<Option<Csv>>],
    levels: &[f64],
    motion_at: M,
    tail: f64,
) -> Result<()>
where
    M: Fn(f64) -> Result<Record, rocking::ModelError> + Sync,
{
    let dt = sys.analysis().dt;
    let half = at_dt(sys, dt / 2.0)?;
    let fine = compare(&half, levels, motion_at, tail, |_, _| None::<NoHistory>)?;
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
    println!(
        "{name} under {what}{}: fixed-base twin (Conventional) against the rocking pier (RPS, kind {}, law {}, dt {} s)",
        if time_scale != 1.0 { format!(", time scale {time_scale}") } else { String::new() },
        sys.analysis().kind.name(),
        sys.analysis().law.name(),
        show::num(sys.analysis().dt)
    );
    let mut head = format!("{:<22}", "");
    let mut sub = format!("{:<22}", "");
    for l in results {
        head += &format!("| {:^30}", format!("PGA = {} g", l.level));
        sub += &format!("| {:>8} {:>8} {:>12}", "Conv.", "RPS", "Reduct. (%)");
    }
    println!("{head}");
    println!("{sub}");
    let cell = |x: Option<f64>, width: usize, digits: usize| match x {
        Some(x) => format!("{x:>width$.digits$}"),
        None => format!("{:>width$}", "—"),
    };
    for row in &ROWS {
        if results.iter().all(|l| row.cells(l)[..2].iter().all(Option::is_none)) {
            continue;
        }
        let mut line = format!("{:<22}", row.label);
        for l in results {
            let [c, r, red] = row.cells(l);
            line += &format!("| {} {} {}", cell(c, 8, 3), cell(r, 8, 3), cell(red, 12, 1));
        }
        println!("{line}");
    }
    let mut line = format!("{:<22}", "RPS outcome");
    for l in results {
        let o = match l.rocking.summary.outcome {
            Outcome::Overturned { t } => format!("OVERTURNED at {t:.3} s"),
            _ => "not overturned".to_string(),
        };
        line += &format!("| {o:^30}");
    }
    println!("{line}");
}
