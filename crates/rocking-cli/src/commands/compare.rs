//! `rocking compare`: the rocking pier against its fixed-base twin at several PGA levels,
//! in parallel, in the layout of the paper's Table II.

use crate::args::CompareArgs;
use crate::commands::simulate::{partial_name, warn_if_coarse, write_atomically};
use crate::error::bad;
use crate::model_source;
use crate::motion;
use anyhow::{Context, Result};
use rocking::analysis::{compare, fixed_twin, Level, Outcome, Peaks, Reductions, Twin};
use rocking::dynamics::System;
use rocking::excitation::{GroundMotion, Record};
use rocking::model::Kind;
use rocking_io::output::{peaks_json, summary_json, CsvObserver};
use serde_json::{json, Value};
use std::fs::{self, File};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

type Csv = CsvObserver<BufWriter<File>, BufWriter<File>>;

/// A row of the table.
struct Row {
    label: &'static str,
    /// The value of one run.
    value: fn(&Peaks) -> Option<f64>,
    /// Whether the row applies to the conventional pier (θ/θcr does not).
    conventional: bool,
    /// The reduction, for the rows that have one.
    reduction: Option<fn(&Reductions) -> Option<f64>>,
}

const ROWS: [Row; 6] = [
    Row {
        label: "deck acceleration (g)",
        value: |p| Some(p.deck_accel_g),
        conventional: true,
        reduction: Some(|r| r.deck_accel),
    },
    Row {
        label: "v_p/v_cr",
        value: |p| p.v_over_v_cr,
        conventional: true,
        reduction: Some(|r| r.v_over_v_cr),
    },
    Row {
        label: "OM/OM_cr",
        value: |p| Some(p.om_over_om_cr),
        conventional: true,
        reduction: Some(|r| r.om_over_om_cr),
    },
    Row {
        label: "θ/θcr",
        value: |p| Some(p.theta_over_theta_cr),
        conventional: false,
        reduction: None,
    },
    Row {
        label: "P/P_cr",
        value: |p| p.p_over_p_cr,
        conventional: true,
        reduction: Some(|r| r.p_over_p_cr),
    },
    Row {
        label: "Tension",
        value: |p| p.tension_over_p_cr,
        conventional: true,
        reduction: None,
    },
];

impl Row {
    /// (conventional, rocking, reduction) at one level.
    fn cells(&self, l: &Level<Option<Csv>>) -> [Option<f64>; 3] {
        let c = if self.conventional {
            (self.value)(&l.conventional.summary.peaks)
        } else {
            None
        };
        let r = (self.value)(&l.rocking.summary.peaks);
        [c, r, self.reduction.and_then(|f| f(&l.reductions))]
    }
}

fn level_dir(out: &Path, pga: f64, twin: Twin) -> PathBuf {
    out.join(format!("{pga}")).join(twin.name())
}

/// The CSV observer of one run, writing `history.csv.partial` and `events.csv.partial`.
fn run_files(dir: &Path, g: f64) -> Result<Csv> {
    fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let open = |name: &str| {
        let p = partial_name(&dir.join(name));
        File::create(&p).with_context(|| format!("cannot write {}", p.display()))
    };
    Ok(CsvObserver::new(
        BufWriter::new(open("history.csv")?),
        BufWriter::new(open("events.csv")?),
        g,
    ))
}

pub fn run(a: &CompareArgs) -> Result<()> {
    execute(a, true)
}

/// Runs the comparison and writes its files; `show` prints the table and what was written.
pub fn execute(a: &CompareArgs, show: bool) -> Result<()> {
    let (mut m, name) = model_source::load(&a.model)?;
    model_source::apply(&mut m, &a.analysis)?;
    if m.analysis.kind == Kind::Fixed {
        return Err(bad(
            "--kind fixed: the rocking pier of a comparison is flexible or rigid; its fixed-base twin is always run",
        ));
    }
    let sys = System::new(&m.structure, &m.analysis).with_context(|| format!("model {name}"))?;
    let conventional = fixed_twin(&sys).map_err(|e| {
        bad(format!(
            "model {name}: the fixed-base twin needs an elastic A-frame with a column stiffness ({e})"
        ))
    })?;
    let g = sys.gravity();
    let levels = &a.pga.0;
    let tail = motion::tail(&a.record)?;

    // The unscaled motion, read once; each level rescales it.
    let time_scale = a.record.time_scale.unwrap_or(1.0);
    let (base, what, mut details): (Record, String, Value) = match (&a.motion.record, &a.motion.synthetic) {
        (Some(path), _) => {
            let (gr, rec, d) = motion::record(path, &a.record)?;
            let what = format!("{} ({}, {})", path.display(), gr.format.name(), gr.units.name());
            (motion::play(rec, &a.record, None, None)?, what, d)
        }
        (None, Some(spec)) => {
            let rec = motion::synthetic(spec, spec.pga_g * g)?;
            let what = format!("synthetic motion, seed {}", spec.seed);
            let d = json!({"type": "synthetic", "seed": spec.seed, "duration_s": spec.duration_s});
            (motion::play(rec, &a.record, None, None)?, what, d)
        }
        (None, None) => return Err(bad("give --record FILE or --synthetic SEED")),
    };
    details["time_scale"] = json!(time_scale);
    details["end_s"] = json!(base.end_time());
    details["tail_s"] = json!(tail);
    let motion_at = |pga_g: f64| base.clone().scaled_to_pga(pga_g * g);
    warn_if_coarse(&sys);

    // Observers: every run's files under DIR/<pga>/<twin>/, created before the runs start.
    let mut observers: Vec<Mutex<Option<Csv>>> = Vec::new();
    if let Some(out) = &a.out {
        for &pga in levels {
            for twin in [Twin::Conventional, Twin::Rocking] {
                observers.push(Mutex::new(Some(run_files(&level_dir(out, pga, twin), g)?)));
            }
        }
    }
    let mut results = compare(&sys, levels, motion_at, tail, |i, twin| {
        let k = 2 * i + usize::from(twin == Twin::Rocking);
        observers.get(k).and_then(|m| m.lock().ok()?.take())
    })?;
    for l in &mut results {
        for run in [&mut l.conventional, &mut l.rocking] {
            if let Some(o) = run.observer.take() {
                o.finish().context("cannot write a run's history")?;
            }
        }
    }
    if show {
        print_table(&name, &what, time_scale, &sys, &results);
    }

    if let Some(out) = &a.out {
        write_outputs(out, &sys, &conventional, &results, &details)?;
        show.then(|| {
            println!(
                "wrote {}/{{table.csv, table.json}} and each run's files under {}/<pga>/<conventional|rocking>/",
                out.display(),
                out.display()
            )
        });
        if a.plot {
            crate::commands::plot::plot_after_run(out)?;
        }
    }
    Ok(())
}

fn write_outputs(
    out: &Path,
    sys: &System,
    conventional: &System,
    results: &[Level<Option<Csv>>],
    details: &Value,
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
            value["command_line"] = json!(crate::commands::command_line());
            let text = serde_json::to_string_pretty(&value)?;
            write_atomically(&dir.join("summary.json"), |w| writeln!(w, "{text}"))?;
            for name in ["history.csv", "events.csv"] {
                let file = dir.join(name);
                fs::rename(partial_name(&file), &file).with_context(|| format!("cannot write {}", file.display()))?;
            }
        }
    }
    let table: Vec<Value> = results
        .iter()
        .map(|l| {
            let mut rocking = peaks_json(&l.rocking.summary.peaks);
            rocking["outcome"] = json!(l.rocking.summary.outcome.name());
            rocking["overturn_time_s"] = json!(l.rocking.summary.outcome.overturn_time());
            json!({
                "pga_g": l.level,
                "conventional": peaks_json(&l.conventional.summary.peaks),
                "rocking": rocking,
                "reduction_percent": {
                    "deck_accel": l.reductions.deck_accel,
                    "v_over_v_cr": l.reductions.v_over_v_cr,
                    "om_over_om_cr": l.reductions.om_over_om_cr,
                    "p_over_p_cr": l.reductions.p_over_p_cr,
                },
            })
        })
        .collect();
    let text = serde_json::to_string_pretty(&Value::Array(table))?;
    write_atomically(&out.join("table.json"), |w| writeln!(w, "{text}"))?;

    let mut csv = String::from("quantity");
    for l in results {
        let p = l.level;
        csv += &format!(",conventional_{p}g,rocking_{p}g,reduction_{p}g_percent");
    }
    csv.push('\n');
    for row in &ROWS {
        csv += row.label;
        for l in results {
            for x in row.cells(l) {
                csv.push(',');
                if let Some(x) = x {
                    csv += &x.to_string();
                }
            }
        }
        csv.push('\n');
    }
    write_atomically(&out.join("table.csv"), |w| w.write_all(csv.as_bytes()))?;
    Ok(())
}

fn print_table(name: &str, what: &str, time_scale: f64, sys: &System, results: &[Level<Option<Csv>>]) {
    println!(
        "{name} under {what}{}: fixed-base twin (Conventional) against the rocking pier (RPS, kind {}, law {}, dt {} s)",
        if time_scale != 1.0 { format!(", time scale {time_scale}") } else { String::new() },
        sys.analysis().kind.name(),
        sys.analysis().law.name(),
        sys.analysis().dt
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
