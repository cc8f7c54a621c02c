//! `rocking identify arx` and `rocking identify restitution`.

use super::arx_warnings::{rocking_share, warnings, ArxWarning};
use crate::args::{ArxArgs, IdentifyArgs, IdentifyCommand};
use crate::error::bad;
use crate::outdir::write_atomically;
use anyhow::Result;
use rocking::identify::prefilter::{decimate, low_pass};
use rocking::identify::{
    fit_arx, select_order, sliding_windows, ArxFit, ArxOrder, IdentifyError, Mode, OrderSelection, WindowEstimate,
};
use rocking::model::{Restitution, Structure};
use rocking_io::records::{read_record, ReadOptions};
use rocking_io::table::read_columns;
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufReader, Write};
use std::path::Path;

/// Runs `identify arx` (an ARX model from input and output signals) or `identify
/// restitution` (γ from the impacts of a free-rocking record).
pub fn run(a: &IdentifyArgs) -> Result<()> {
    match &a.what {
        IdentifyCommand::Arx(x) => arx(x),
        IdentifyCommand::Restitution(x) => super::identify_restitution::run(x),
    }
}

/// Two signals on one time step, and what was done to them.
struct Signals {
    u: Vec<f64>,
    y: Vec<f64>,
    dt: f64,
    source: String,
    notes: Vec<String>,
    /// The fraction of the time a history.csv's phase was rocking, if it says.
    rocking_share: Option<f64>,
}

fn arx(a: &ArxArgs) -> Result<()> {
    let mut s = load_signals(a)?;
    prefilter(a, &mut s)?;
    let ctx = |e: IdentifyError| bad(format!("{}: {e}", s.source));
    let (fit, selection) = if a.order.trim() == "auto" {
        let sel = select_order(&s.u, &s.y, s.dt, a.delay, a.max_order).map_err(ctx)?;
        (sel.fit().clone(), Some(sel))
    } else {
        let order = parse_order(&a.order, a.delay)?;
        (fit_arx(&s.u, &s.y, s.dt, order).map_err(ctx)?, None)
    };
    if let (Some(w), Some(out)) = (a.window, &a.window_out) {
        let est = sliding_windows(&s.u, &s.y, s.dt, fit.order, w).map_err(ctx)?;
        write_windows(out, &est)?;
        s.notes
            .push(format!("{} windows of {w} s written to {}", est.len(), out.display()));
        s.notes.push(draw_windows(out)?);
    }
    let warnings = warnings(s.rocking_share, selection.as_ref());
    for w in &warnings {
        eprintln!("warning: {}: {}", s.source, w.message);
    }
    if a.json {
        let mut v = arx_json(&fit, selection.as_ref(), &s);
        v["warnings"] = warnings.iter().map(ArxWarning::json).collect();
        emit(&(serde_json::to_string_pretty(&v)? + "\n"))
    } else {
        emit(&arx_text(&fit, selection.as_ref(), &s))
    }
}

/// The sliding-window estimates as CSV, one row per window and mode; a window without a
/// mode has empty mode fields and a note saying why.
fn write_windows(out: &Path, est: &[WindowEstimate]) -> Result<()> {
    write_atomically(out, |f| {
        writeln!(f, "t_start_s,t_end_s,t_mid_s,mode,frequency_hz,damping_ratio,note")?;
        for e in est {
            let mid = 0.5 * (e.t_start + e.t_end);
            if e.modes.is_empty() {
                let why = e.failure.as_deref().unwrap_or("no physical mode").replace('"', "'");
                writeln!(f, "{},{},{},,,,\"{why}\"", e.t_start, e.t_end, mid)?;
            }
            for (i, m) in e.modes.iter().enumerate() {
                let (fr, z) = (m.frequency_hz, m.damping_ratio);
                writeln!(f, "{},{},{},{},{fr},{z},", e.t_start, e.t_end, mid, i + 1)?;
            }
        }
        Ok(())
    })
}

/// Draws the windows' modes against time beside their CSV `out` (`FILE.svg`); what was
/// drawn, or why nothing was (no window gave a mode).
fn draw_windows(out: &Path) -> Result<String> {
    let w = rocking_io::plot::modes::read(out).map_err(|e| anyhow::anyhow!("{e}"))?;
    let svg_path = out.with_extension("svg");
    let name = svg_path
        .file_name()
        .map_or(String::new(), |n| n.to_string_lossy().into_owned());
    match rocking_io::plot::modes::figure(&name, &w) {
        Ok((_, svg)) => {
            write_atomically(&svg_path, |f| f.write_all(svg.as_bytes()))?;
            Ok(format!(
                "their frequencies and damping ratios drawn in {}",
                svg_path.display()
            ))
        }
        Err(e) => Ok(format!("no figure of the windows: {e}")),
    }
}

fn parse_order(s: &str, nk: usize) -> Result<ArxOrder> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let nums: Option<Vec<usize>> = parts.iter().map(|p| p.parse().ok()).collect();
    match nums.as_deref() {
        Some([na, nb]) => {
            let o = ArxOrder { na: *na, nb: *nb, nk };
            o.validate().map_err(|e| bad(format!("--order {s}: {e}")))?;
            Ok(o)
        }
        _ => Err(bad(format!(
            "--order `{s}`: expected NA,NB (two whole numbers) or auto"
        ))),
    }
}

fn load_signals(a: &ArxArgs) -> Result<Signals> {
    if let Some(spec) = &a.columns {
        return from_columns(spec);
    }
    let (ip, op) = (a.input.as_ref().expect("clap"), a.output.as_ref().expect("clap"));
    let opts = a.file.read_options();
    let (u, du) = read_signal(ip, &opts)?;
    let (y, dy) = read_signal(op, &opts)?;
    let source = format!("{} → {}", ip.display(), op.display());
    let same_dt = (du - dy).abs() <= 1e-9 * du.max(dy);
    if same_dt && u.len() == y.len() {
        return Ok(Signals {
            u,
            y,
            dt: du,
            source,
            notes: Vec::new(),
            rocking_share: None,
        });
    }
    if !a.resample {
        let what = if same_dt {
            format!(
                "{} has {} samples and {} has {}",
                ip.display(),
                u.len(),
                op.display(),
                y.len()
            )
        } else {
            format!("{} has dt = {du} s and {} has dt = {dy} s", ip.display(), op.display())
        };
        return Err(bad(format!(
            "{what}: expected the same time step and length (or give --resample)"
        )));
    }
    let dt = du.min(dy);
    let duration = ((u.len() - 1) as f64 * du).min((y.len() - 1) as f64 * dy);
    let n = (duration / dt + 1e-9).floor() as usize + 1;
    let note = format!("resampled to dt = {dt} s over {duration} s ({n} samples, linear interpolation)");
    Ok(Signals {
        u: resample(&u, du, dt, n),
        y: resample(&y, dy, dt, n),
        dt,
        source,
        notes: vec![note],
        rocking_share: None,
    })
}

fn read_signal(path: &Path, opts: &ReadOptions) -> Result<(Vec<f64>, f64)> {
    let shown = path.display().to_string();
    let file = File::open(path).map_err(|e| bad(format!("{shown}: cannot open the record: {e}")))?;
    let gr = read_record(BufReader::new(file), &shown, opts)?;
    let rec = gr.to_record().map_err(|e| bad(format!("{shown}: {e}")))?;
    Ok((rec.samples().collect(), rec.dt()))
}

/// x sampled every `from` resampled every `to` at n points, linearly.
fn resample(x: &[f64], from: f64, to: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| {
            let s = k as f64 * to / from;
            let i = (s.floor() as usize).min(x.len() - 1);
            let f = s - i as f64;
            if i + 1 < x.len() {
                x[i] + f * (x[i + 1] - x[i])
            } else {
                x[i]
            }
        })
        .collect()
}

fn from_columns(spec: &str) -> Result<Signals> {
    let (file, names) = spec
        .rsplit_once(':')
        .ok_or_else(|| bad(format!("--columns `{spec}`: expected FILE:TIME,INPUT,OUTPUT")))?;
    let names: Vec<&str> = names.split(',').map(str::trim).collect();
    if names.len() != 3 {
        return Err(bad(format!(
            "--columns `{spec}`: expected three column names TIME,INPUT,OUTPUT"
        )));
    }
    let f = File::open(file).map_err(|e| bad(format!("{file}: cannot open: {e}")))?;
    let cols = read_columns(BufReader::new(f), file, &names)?;
    let (cols, dropped) = on_grid(cols);
    let dt = uniform_dt(&cols[0], file, names[0])?;
    let mut notes = Vec::new();
    if dropped > 0 {
        notes.push(format!(
            "{dropped} rows off the {dt} s sample grid dropped (the event rows of history.csv)"
        ));
    }
    Ok(Signals {
        u: cols[1].clone(),
        y: cols[2].clone(),
        dt,
        source: file.to_string(),
        notes,
        rocking_share: rocking_share(file, names[0])?,
    })
}

/// The rows of `cols` (time first) whose time lies on the grid t0 + k·Δ of the median
/// step Δ, once each: a history.csv adds a row at each event's time between two grid
/// rows, and repeats it for the state after the event. How many rows were dropped.
fn on_grid(cols: Vec<Vec<f64>>) -> (Vec<Vec<f64>>, usize) {
    let keep = grid_mask(&cols[0]);
    let dropped = keep.iter().filter(|k| !**k).count();
    let cols = cols
        .into_iter()
        .map(|c| c.into_iter().zip(&keep).filter(|(_, k)| **k).map(|(x, _)| x).collect())
        .collect();
    (cols, dropped)
}

/// For each time of `t`, whether it lies on the grid t0 + k·Δ of the median step Δ and is
/// the first row there.
pub(super) fn grid_mask(t: &[f64]) -> Vec<bool> {
    let mut steps: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    if steps.is_empty() {
        return vec![true; t.len()];
    }
    steps.sort_by(f64::total_cmp);
    let (dt, t0) = (steps[steps.len() / 2], t[0]);
    let mut last = None;
    t.iter()
        .map(|&ti| {
            let k = ((ti - t0) / dt).round();
            let on = dt > 0.0 && ((ti - t0) / dt - k).abs() < 1e-6 && last != Some(k);
            if on {
                last = Some(k);
            }
            on
        })
        .collect()
}

/// The time step of a uniform time column (within 1e-6 relative).
fn uniform_dt(t: &[f64], file: &str, name: &str) -> Result<f64> {
    if t.len() < 2 {
        return Err(bad(format!(
            "{file}: {} rows: expected a record of many samples",
            t.len()
        )));
    }
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    if let Some(k) = t.windows(2).position(|w| ((w[1] - w[0]) - dt).abs() > 1e-6 * dt) {
        return Err(bad(format!(
            "{file}: column `{name}` is not uniform: {} after {} (row {}), expected steps of {dt} s",
            t[k + 1],
            t[k],
            k + 2
        )));
    }
    Ok(dt)
}

fn prefilter(a: &ArxArgs, s: &mut Signals) -> Result<()> {
    let Some(fc) = a.low_pass else { return Ok(()) };
    let e = |e: IdentifyError| bad(format!("--low-pass: {e}"));
    s.u = low_pass(&s.u, s.dt, fc).map_err(e)?;
    s.y = low_pass(&s.y, s.dt, fc).map_err(e)?;
    s.notes
        .push(format!("both signals low-passed at {fc} Hz (Butterworth, order 4)"));
    if let Some(n) = a.decimate {
        if n == 0 {
            return Err(bad("--decimate 0: expected a whole number >= 1"));
        }
        s.u = decimate(&s.u, n);
        s.y = decimate(&s.y, n);
        s.dt *= n as f64;
        s.notes.push(format!("decimated by {n} to dt = {} s", s.dt));
    }
    Ok(())
}

fn mode_json(m: &Mode) -> Value {
    json!({
        "frequency_hz": m.frequency_hz,
        "damping_ratio": m.damping_ratio,
        "peak_gain": m.peak_gain,
        "pole": [m.pole.re, m.pole.im],
        "flag": m.flag.name(),
    })
}

fn arx_json(fit: &ArxFit, sel: Option<&OrderSelection>, s: &Signals) -> Value {
    let candidates: Vec<Value> = sel
        .map(|sel| {
            sel.candidates
                .iter()
                .map(|c| {
                    json!({
                        "na": c.order.na, "nb": c.order.nb, "nk": c.order.nk,
                        "aic": c.aic, "mdl": c.mdl,
                        "residual_rms": c.fit.as_ref().map(|f| f.residual_rms),
                        "physical_modes": c.fit.as_ref().map(|f| f.physical_modes().count()),
                        "spurious_poles": c.has_spurious_poles(),
                        "unstable": c.is_unstable(),
                        "rank_deficient": c.fit.is_none(),
                    })
                })
                .collect()
        })
        .unwrap_or_default();
    json!({
        "modes": fit.physical_modes().map(mode_json).collect::<Vec<_>>(),
        "other_poles": fit.modes.iter().filter(|m| !m.is_physical()).map(mode_json).collect::<Vec<_>>(),
        "order": { "na": fit.order.na, "nb": fit.order.nb, "nk": fit.order.nk },
        "fit": {
            "residual_rms": fit.residual_rms,
            "variance_explained": fit.variance_explained,
            "condition_number": fit.condition_number,
            "rows": fit.rows,
        },
        "dt_s": s.dt,
        "decided_by": sel.map(|x| x.decided_by.name()),
        "aic_choice": sel.map(|x| { let o = x.candidates[x.aic_choice].order; json!({"na": o.na, "nb": o.nb}) }),
        "candidates": candidates,
        "source": s.source,
        "notes": s.notes,
    })
}

fn arx_text(fit: &ArxFit, sel: Option<&OrderSelection>, s: &Signals) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "{}", s.source);
    for n in &s.notes {
        let _ = writeln!(o, "  {n}");
    }
    let ord = fit.order;
    let _ = writeln!(
        o,
        "ARX(na = {}, nb = {}, nk = {}), dt = {} s, {} rows",
        ord.na, ord.nb, ord.nk, s.dt, fit.rows
    );
    if let Some(sel) = sel {
        let aic = sel.candidates[sel.aic_choice].order;
        let _ = writeln!(
            o,
            "order chosen by {} (AIC would choose na = {}, nb = {})",
            sel.decided_by.name(),
            aic.na,
            aic.nb
        );
    }
    let _ = writeln!(
        o,
        "residual RMS {:.6e}   variance explained {:.6}   condition number {:.3e}",
        fit.residual_rms, fit.variance_explained, fit.condition_number
    );
    let _ = writeln!(o, "  mode   frequency (Hz)   damping ratio   peak gain   flag");
    for (i, m) in fit.modes.iter().enumerate() {
        let _ = writeln!(
            o,
            "  {:>4}   {:>14.6}   {:>13.6}   {:>9.3}   {}",
            i + 1,
            m.frequency_hz,
            m.damping_ratio,
            m.peak_gain,
            m.flag.name()
        );
    }
    if let Some(sel) = sel {
        let _ = writeln!(
            o,
            "candidates:\n    na   nb          MDL          AIC   residual RMS   physical   marked"
        );
        for (i, c) in sel.candidates.iter().enumerate() {
            let mark = if i == sel.chosen { "*" } else { " " };
            let _ = match &c.fit {
                Some(f) => writeln!(
                    o,
                    "  {mark}{:>3}  {:>3}  {:>11.1}  {:>11.1}   {:>12.4e}   {:>8}   {}",
                    c.order.na,
                    c.order.nb,
                    c.mdl.unwrap_or(f64::NAN),
                    c.aic.unwrap_or(f64::NAN),
                    f.residual_rms,
                    f.physical_modes().count(),
                    if c.is_unstable() {
                        "unstable"
                    } else if c.has_spurious_poles() {
                        "spurious poles"
                    } else {
                        ""
                    }
                ),
                None => writeln!(o, "  {mark}{:>3}  {:>3}  rank deficient", c.order.na, c.order.nb),
            };
        }
    }
    o
}

/// Writes `text` to stdout; a reader that has gone (`| head`) is not an error.
pub fn emit(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(anyhow::Error::new(e).context("cannot write to stdout"))
        }
        _ => Ok(()),
    }
}

/// The γ a model uses.
pub fn gamma_of(s: &Structure, r: Restitution) -> f64 {
    match r {
        Restitution::Momentum => s.restitution_momentum(),
        Restitution::Paper => s.restitution_paper().unwrap_or_else(|| s.restitution_momentum()),
        Restitution::Value(v) => v,
    }
}
