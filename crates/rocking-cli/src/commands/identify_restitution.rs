//! `rocking identify restitution`: the impacts of a free-rocking record, their ratios
//! θ̇⁺/θ̇⁻, and the warnings of what the record cannot support (`rocking::identify::quality`),
//! on stderr and in the JSON.

use super::identify::{emit, gamma_of};
use crate::args::RestitutionIdArgs;
use crate::error::bad;
use crate::model_source;
use anyhow::Result;
use rocking::identify::quality::{check_estimate, ground_moves, Warning};
use rocking::identify::{identify_restitution, RestitutionEstimate, Signal};
use rocking_io::table::read_columns;
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufRead, BufReader};
use std::path::Path;

/// The record as read: times, values, the ground column if the file has one, and the rows
/// dropped at repeated times.
struct Record {
    t: Vec<f64>,
    x: Vec<f64>,
    ground: Option<Vec<f64>>,
    repeated: usize,
}

/// Runs `identify restitution`.
pub fn run(a: &RestitutionIdArgs) -> Result<()> {
    let shown = a.input.display().to_string();
    let names: Vec<&str> = a.columns.split(',').map(str::trim).collect();
    if names.len() != 2 {
        return Err(bad(format!("--columns `{}`: expected TIME,VALUE", a.columns)));
    }
    let signal = a
        .quantity
        .unwrap_or(if names[1].starts_with("theta") && !names[1].contains("dot") {
            Signal::Theta
        } else {
            Signal::ThetaDot
        });
    let ground = a.ground.as_deref().unwrap_or("ground_accel_g");
    let rec = read(&a.input, &shown, &names, ground, a.ground.is_some())?;
    let est = identify_restitution(&rec.t, &rec.x, signal, &shown)?;
    let mut warnings = check_estimate(&est, signal, median_step(&rec.t));
    warnings.extend(rec.ground.as_deref().and_then(|g| ground_moves(g, ground)));
    for w in &warnings {
        eprintln!("warning: {shown}: {}", w.message);
    }
    let gamma = model_gamma(a)?;
    if a.json {
        let v = as_json(&est, gamma, &rec, &warnings, &shown);
        return emit(&(serde_json::to_string_pretty(&v)? + "\n"));
    }
    emit(&as_text(&est, gamma, &rec, &shown))
}

/// The columns `names` of `path`, and the ground column `ground` when the header has it
/// (or, `required`, always: its absence is then an error naming the file and the column).
fn read(path: &Path, shown: &str, names: &[&str], ground: &str, required: bool) -> Result<Record> {
    let with_ground = (required || has_column(path, shown, ground)?) && !names.contains(&ground);
    let mut wanted = names.to_vec();
    if with_ground {
        wanted.push(ground);
    }
    let f = File::open(path).map_err(|e| bad(format!("{shown}: cannot open: {e}")))?;
    let cols = read_columns(BufReader::new(f), shown, &wanted)?;
    let keep = first_at_each_time(&cols[0]);
    let pick = |c: &Vec<f64>| -> Vec<f64> { c.iter().zip(&keep).filter(|p| *p.1).map(|p| *p.0).collect() };
    Ok(Record {
        t: pick(&cols[0]),
        x: pick(&cols[1]),
        ground: with_ground.then(|| pick(&cols[2])),
        repeated: keep.iter().filter(|k| !**k).count(),
    })
}

/// Whether the header of the CSV file `path` (its first line that is neither blank nor a
/// `#` comment) names `column`.
fn has_column(path: &Path, shown: &str, column: &str) -> Result<bool> {
    let f = File::open(path).map_err(|e| bad(format!("{shown}: cannot open: {e}")))?;
    for line in BufReader::new(f).lines() {
        let line = line.map_err(|e| bad(format!("{shown}: cannot be read: {e}")))?;
        let l = line.trim();
        if !l.is_empty() && !l.starts_with('#') {
            return Ok(l.split(',').any(|f| f.trim() == column));
        }
    }
    Ok(false)
}

/// For each row, whether its time differs from the previous row's (history.csv writes an
/// event's state before and after at the same time; the first is kept).
fn first_at_each_time(t: &[f64]) -> Vec<bool> {
    (0..t.len()).map(|k| k == 0 || t[k] != t[k - 1]).collect()
}

/// The median time step \[s\].
fn median_step(t: &[f64]) -> f64 {
    let mut d: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    d.sort_by(f64::total_cmp);
    d.get(d.len() / 2).copied().unwrap_or(f64::NAN)
}

fn warnings_json(warnings: &[Warning]) -> Vec<Value> {
    warnings
        .iter()
        .map(|w| json!({ "code": w.code.name(), "message": w.message }))
        .collect()
}

fn as_json(est: &RestitutionEstimate, gamma: Option<f64>, rec: &Record, warnings: &[Warning], shown: &str) -> Value {
    let impacts: Vec<Value> = est
        .impacts
        .iter()
        .map(|i| {
            json!({
                "t_s": i.t,
                "theta_dot_before_rad_s": i.theta_dot_before,
                "theta_dot_after_rad_s": i.theta_dot_after,
                "ratio": i.ratio,
                "half_period_after_s": i.half_period_after,
                "samples": i.samples,
            })
        })
        .collect();
    json!({
        "impacts": impacts,
        "mean_ratio": est.mean_ratio,
        "std_ratio": est.std_ratio,
        "model_gamma": gamma,
        "skipped_slow": est.skipped,
        "missed": est.missed.len(),
        "fewest_samples": est.fewest_samples,
        "noise": est.noise,
        "rows_at_repeated_times_dropped": rec.repeated,
        "warnings": warnings_json(warnings),
        "source": shown,
    })
}

fn as_text(est: &RestitutionEstimate, gamma: Option<f64>, rec: &Record, shown: &str) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "{shown}: {} impacts", est.impacts.len());
    if rec.repeated > 0 {
        let _ = writeln!(
            o,
            "  {} rows at a repeated time dropped (the after-event rows of history.csv)",
            rec.repeated
        );
    }
    let _ = writeln!(
        o,
        "       t (s)   θ̇⁻ (rad/s)   θ̇⁺ (rad/s)      ratio   half-period after (s)"
    );
    for i in &est.impacts {
        let hp = i.half_period_after.map(|h| format!("{h:.5}")).unwrap_or_default();
        let _ = writeln!(
            o,
            "  {:>10.5}  {:>11.6}  {:>11.6}  {:>9.6}   {hp}",
            i.t, i.theta_dot_before, i.theta_dot_after, i.ratio
        );
    }
    let _ = writeln!(
        o,
        "mean ratio {:.6}, standard deviation {:.6}",
        est.mean_ratio, est.std_ratio
    );
    let _ = writeln!(
        o,
        "left out: {} slower than a tenth of the fastest; missed: {}",
        est.skipped,
        est.missed.len()
    );
    if let Some(g) = gamma {
        let _ = writeln!(o, "model γ {g:.6}");
    }
    o
}

fn model_gamma(a: &RestitutionIdArgs) -> Result<Option<f64>> {
    if a.preset.is_none() && a.model.is_none() {
        return Ok(None);
    }
    let args = crate::args::ModelArgs {
        preset: a.preset.clone(),
        model: a.model.clone(),
    };
    let (m, _) = model_source::load(&args)?;
    Ok(Some(gamma_of(&m.structure, m.analysis.restitution)))
}
