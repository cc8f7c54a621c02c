//! `rocking simulate`: one analysis, its history, events and summary.

use crate::args::SimulateArgs;
use crate::error::bad;
use crate::model_source;
use crate::motion;
use anyhow::{Context, Result};
use rocking::analysis::{simulate, Initial, NoHistory, Outcome, Summary};
use rocking::dynamics::System;
use rocking::excitation::{GroundMotion, Harmonic, Pulse, PulseShape, Quiet};
use rocking::model::Kind;
use rocking_io::output::{summary_json, CsvObserver};
use serde_json::{json, Value};
use std::fs::{self, File};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// The longest default run of free rocking [s].
const FREE_ROCKING_LIMIT: f64 = 60.0;
/// Free vibration after the excitation, by default [s].
const DEFAULT_TAIL: f64 = motion::DEFAULT_TAIL;

/// A ground motion, how the run starts, its default length and a description.
pub struct Excitation {
    pub ground: Box<dyn GroundMotion + Sync>,
    pub initial: Initial,
    pub default_duration: f64,
    pub description: String,
    /// What the excitation is, for summary.json.
    pub details: Value,
}

pub fn excitation(args: &SimulateArgs, sys: &System) -> Result<Excitation> {
    let a = &args.excitation;
    let g = sys.gravity();
    let record_only = args.pga.is_some() || args.scale.is_some() || args.record.time_scale.is_some();
    if record_only && a.record.is_none() && a.synthetic.is_none() {
        return Err(bad("--pga, --scale and --time-scale apply to --record or --synthetic"));
    }
    if let Some(path) = &a.record {
        let (gr, rec, mut details) = motion::record(path, &args.record)?;
        let played = motion::play(rec, &args.record, args.scale, args.pga.map(|p| p * g))?;
        let tail = motion::tail(&args.record)?;
        let end = played.end_time();
        details["time_scale"] = json!(args.record.time_scale.unwrap_or(1.0));
        details["played_dt_s"] = json!(played.dt());
        details["pga_g"] = json!(played.pga() / g);
        details["end_s"] = json!(end);
        details["tail_s"] = json!(tail);
        let description = format!(
            "record {} ({}, {}{}): {} points at {} s{}, PGA {:.4} g, ends at {:.4} s; then {} s at rest",
            path.display(),
            gr.format.name(),
            gr.units.name(),
            if gr.units_stated_in_file {
                " from the file"
            } else {
                " as given"
            },
            gr.npts(),
            gr.dt,
            args.record
                .time_scale
                .map(|f| format!(" played ×{f} in time (dt {} s)", played.dt()))
                .unwrap_or_default(),
            played.pga() / g,
            end,
            tail
        );
        return Ok(Excitation {
            ground: Box::new(played),
            initial: Initial::AtRest,
            default_duration: end + tail,
            description,
            details,
        });
    }
    if let Some(spec) = &a.synthetic {
        let pga = args.pga.unwrap_or(spec.pga_g);
        let rec = motion::synthetic(spec, pga * g)?;
        let played = motion::play(rec, &args.record, args.scale, None)?;
        let tail = motion::tail(&args.record)?;
        let end = played.end_time();
        let pga_played = played.pga() / g;
        return Ok(Excitation {
            ground: Box::new(played),
            initial: Initial::AtRest,
            default_duration: end + tail,
            description: format!(
                "synthetic Clough-Penzien motion, seed {}, PGA {:.4} g, {} s; then {} s at rest",
                spec.seed, pga_played, end, tail
            ),
            details: json!({"type": "synthetic", "seed": spec.seed, "pga_g": pga_played, "end_s": end, "tail_s": tail,
                "time_scale": args.record.time_scale.unwrap_or(1.0)}),
        });
    }
    if let Some(ratio) = a.free {
        let theta0 = ratio * sys.theta_cr();
        let ov = sys.overturn_angle();
        if !(ratio != 0.0 && theta0.abs() < ov) {
            return Err(bad(format!(
                "--free {ratio}: θ0 = {:.6} rad is not inside the overturning angle {:.6} rad ({}); expected 0 < |RATIO| < {:.4}",
                theta0.abs(),
                ov,
                sys.analysis().overturn_angle.name(),
                ov / sys.theta_cr()
            )));
        }
        return Ok(Excitation {
            ground: Box::new(Quiet),
            initial: Initial::Free { theta0 },
            default_duration: FREE_ROCKING_LIMIT,
            description: format!("free rocking from θ0 = {ratio}·θcr = {theta0:.6} rad"),
            details: json!({"type": "free", "theta0_rad": theta0, "theta0_over_theta_cr": ratio}),
        });
    }
    if let Some(theta0) = a.free_rad {
        return Ok(Excitation {
            ground: Box::new(Quiet),
            initial: Initial::Free { theta0 },
            default_duration: FREE_ROCKING_LIMIT,
            description: format!("free rocking from θ0 = {theta0} rad"),
            details: json!({"type": "free", "theta0_rad": theta0}),
        });
    }
    if let Some(h) = a.harmonic {
        let m = Harmonic::new(h.amp_g * g, h.freq_hz, h.duration_s, h.phase_rad).context("--harmonic")?;
        return Ok(Excitation {
            ground: Box::new(m),
            initial: Initial::AtRest,
            default_duration: h.duration_s + DEFAULT_TAIL,
            description: format!(
                "harmonic {} g at {} Hz for {} s (phase {} rad)",
                h.amp_g, h.freq_hz, h.duration_s, h.phase_rad
            ),
            details: json!({"type": "harmonic", "amplitude_g": h.amp_g, "frequency_hz": h.freq_hz,
                "duration_s": h.duration_s, "phase_rad": h.phase_rad}),
        });
    }
    if let Some(p) = a.pulse {
        let m = Pulse::new(p.shape, p.amp_g * g, p.period_s).context("--pulse")?;
        let name = match p.shape {
            PulseShape::Sine => "one-sine",
            PulseShape::Cosine => "one-cosine",
            PulseShape::Ricker => "Ricker",
        };
        let end = m.end_time();
        return Ok(Excitation {
            ground: Box::new(m),
            initial: Initial::AtRest,
            default_duration: end + DEFAULT_TAIL,
            description: format!("{name} pulse, {} g, period {} s", p.amp_g, p.period_s),
            details: json!({"type": "pulse", "shape": name, "amplitude_g": p.amp_g, "period_s": p.period_s}),
        });
    }
    Err(bad("no excitation given"))
}

/// Warns on stderr when dt is coarse for the fastest mode the kind excites (ω·dt > 0.5).
pub fn warn_if_coarse(sys: &System) {
    let dt = sys.analysis().dt;
    let w = sys.fastest_omega();
    if w * dt > 0.5 {
        let suggest = 0.5 / w;
        let mag = 10f64.powf(suggest.log10().floor());
        let nice = (suggest / mag * 10.0).floor() / 10.0 * mag;
        eprintln!(
            "warning: dt = {dt} s is coarse for the fastest mode of the {} model ({:.1} Hz, ω·dt = {:.2} > 0.5); use --dt {nice:.2e} or less to resolve it",
            sys.analysis().kind.name(),
            w / std::f64::consts::TAU,
            w * dt
        );
    }
}

/// Writes `path` through `path.partial`, renamed only once complete.
pub fn write_atomically(path: &Path, f: impl FnOnce(&mut BufWriter<File>) -> std::io::Result<()>) -> Result<()> {
    let partial = partial_name(path);
    let result = (|| -> std::io::Result<()> {
        let mut w = BufWriter::new(File::create(&partial)?);
        f(&mut w)?;
        w.into_inner().map_err(|e| e.into_error())?.sync_all()?;
        fs::rename(&partial, path)
    })();
    if let Err(e) = result {
        let _ = fs::remove_file(&partial);
        return Err(anyhow::Error::new(e).context(format!("cannot write {}", path.display())));
    }
    Ok(())
}

pub fn partial_name(path: &Path) -> PathBuf {
    let mut s = path.as_os_str().to_owned();
    s.push(".partial");
    PathBuf::from(s)
}

/// Runs `sys` and, with `out`, writes history.csv, events.csv and summary.json there. The
/// files appear complete or not at all.
pub fn run_and_write(sys: &System, ex: &Excitation, duration: f64, out: Option<&Path>) -> Result<Summary> {
    let Some(dir) = out else {
        return Ok(simulate(sys, &*ex.ground, ex.initial, duration, &mut NoHistory)?);
    };
    fs::create_dir_all(dir).with_context(|| format!("cannot create the output folder {}", dir.display()))?;
    let (hist, events) = (dir.join("history.csv"), dir.join("events.csv"));
    let (hp, ep) = (partial_name(&hist), partial_name(&events));
    let result = (|| -> Result<Summary> {
        let h = BufWriter::new(File::create(&hp).with_context(|| format!("cannot write {}", hp.display()))?);
        let e = BufWriter::new(File::create(&ep).with_context(|| format!("cannot write {}", ep.display()))?);
        let mut obs = CsvObserver::new(h, e, sys.gravity());
        let summary = simulate(sys, &*ex.ground, ex.initial, duration, &mut obs)?;
        let (h, e) = obs.finish().context("cannot write the history")?;
        for w in [h, e] {
            w.into_inner().map_err(|e| e.into_error())?.sync_all()?;
        }
        let mut value = summary_json(&summary, sys);
        value["excitation"] = ex.details.clone();
        value["command_line"] = json!(crate::commands::command_line());
        let json = serde_json::to_string_pretty(&value)?;
        write_atomically(&dir.join("summary.json"), |w| writeln!(w, "{json}"))?;
        fs::rename(&hp, &hist)?;
        fs::rename(&ep, &events)?;
        Ok(summary)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&hp);
        let _ = fs::remove_file(&ep);
    }
    result
}

pub fn run(a: &SimulateArgs) -> Result<()> {
    let (mut m, name) = model_source::load(&a.model)?;
    model_source::apply(&mut m, &a.analysis)?;
    let sys = System::new(&m.structure, &m.analysis).with_context(|| format!("model {name}"))?;
    let ex = excitation(a, &sys)?;
    let duration = a.duration.unwrap_or(ex.default_duration);
    if !(duration.is_finite() && duration >= 0.0) {
        return Err(bad(format!("--duration {duration}: expected a finite number >= 0 [s]")));
    }
    warn_if_coarse(&sys);
    let summary = run_and_write(&sys, &ex, duration, a.out.as_deref())?;
    print_summary(&name, &sys, &ex.description, &summary);
    if let Some(dir) = &a.out {
        println!("wrote {}/{{history.csv, events.csv, summary.json}}", dir.display());
        if a.plot {
            crate::commands::plot::plot_after_run(dir)?;
        }
    }
    Ok(())
}

fn print_summary(name: &str, sys: &System, excitation: &str, s: &Summary) {
    let an = sys.analysis();
    println!(
        "{name}: kind {}, law {}, dt {} s, restitution γ = {:.6}",
        an.kind.name(),
        an.law.name(),
        an.dt,
        s.restitution
    );
    println!("excitation: {excitation}; simulated {:.4} s", s.simulated_time_s);
    let outcome = match s.outcome {
        Outcome::EndOfExcitation => "end of the run, standing".to_string(),
        Outcome::AtRest { t } => format!("came to rest at t = {t:.6} s"),
        Outcome::Overturned { t } => format!("OVERTURNED at t = {t:.6} s"),
    };
    println!("outcome: {outcome}");
    if an.kind != Kind::Fixed {
        println!(
            "uplifts {}, impacts {}, rocking {:.1} % of the time",
            s.uplifts,
            s.impacts,
            100.0 * s.rocking_time_fraction
        );
    }
    let p = &s.peaks;
    println!("peak deck acceleration  {:>12.5} g", p.deck_accel_g);
    println!("peak deck displacement  {:>12.5} mm", 1e3 * p.deck_disp_m);
    if an.kind != Kind::Fixed {
        println!(
            "peak θ/θcr              {:>12.5}   (θ = {:.6} rad)",
            p.theta_over_theta_cr, p.theta_rad
        );
        println!("peak θ̇                  {:>12.5} rad/s", p.theta_dot_rad_s);
    }
    println!("peak OM/OM_cr           {:>12.5}", p.om_over_om_cr);
    if let Some(v) = p.v_over_v_cr {
        println!("peak v_p/v_cr           {:>12.5}", v);
    }
    if let Some(n) = p.axial_force_max_n {
        println!("peak column force       {:>12.5} kN", n / 1e3);
    }
    if let (Some(pp), Some(t)) = (p.p_over_p_cr, p.tension_over_p_cr) {
        println!("P/P_cr, tension/P_cr    {:>12.5}, {:.5}", pp, t);
    }
    if s.support_tension_flag {
        println!("note: the supporting column went into tension while rocking; the model does not cover lift-off of both feet");
    }
}
