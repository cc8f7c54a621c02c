//! `rocking simulate`: one analysis, its history, events and summary.

use crate::args::{HarmonicSpec, PulseSpec, SimulateArgs, SyntheticSpec};
use crate::budget::{self, Estimate};
use crate::error::bad;
use crate::history::HistoryPlan;
use crate::progress::{self, Ticked};
use crate::timestep::{self, Step};
use crate::vertical::{self, Vertical};
use crate::{applies, model_source, motion, outdir, show};
use anyhow::{Context, Result};
use indicatif::ProgressBar;
use rocking::analysis::convergence::peak_changes;
use rocking::analysis::timestep::{at_dt, ExcitationScales};
use rocking::analysis::{simulate, Initial, NoHistory, Observer, Peaks, Summary};
use rocking::dynamics::System;
use rocking::excitation::{GroundMotion, Harmonic, Pulse, PulseShape, Quiet};
use rocking::model::{Kind, Structure};
use rocking::units::{from_g, to_g};
use rocking_io::output::summary_json;
use serde_json::{json, Value};
use std::io::Write;
use std::path::Path;

/// The longest default run of free rocking [s].
const FREE_ROCKING_LIMIT: f64 = 60.0;

/// A ground motion, how the run starts, its default length and a description.
pub struct Excitation {
    /// The ground acceleration \[m/s²\] against time.
    pub ground: Box<dyn GroundMotion + Sync>,
    /// At rest, or released from a rotation (free rocking).
    pub initial: Initial,
    /// The run's length without `--duration` \[s\]: the motion plus its tail, or the
    /// free-rocking limit.
    pub default_duration: f64,
    /// What the excitation is, in one line of the printed summary.
    pub description: String,
    /// What the excitation is, for summary.json.
    pub details: Value,
    /// The time scales that the time step must resolve.
    pub scales: ExcitationScales,
}

/// Refuses the options that do not apply to the excitation, and `--pga`/`--scale` out of
/// range, in the units typed.
fn check_options(args: &SimulateArgs) -> Result<applies::Excitation> {
    let e = applies::Excitation::of(&args.excitation, &args.vertical).ok_or_else(|| {
        bad(
            "no excitation given: expected one of --record, --synthetic, --harmonic, --pulse, --free, --free-rad, \
             or a vertical motion alone (--vertical FILE or --vertical-harmonic)",
        )
    })?;
    vertical::check(&args.vertical)?;
    let mut given = applies::record_options(&args.record);
    given.extend(
        [("--pga", args.pga.is_some()), ("--scale", args.scale.is_some())]
            .iter()
            .filter(|x| x.1)
            .map(|x| x.0),
    );
    applies::check(e, &given)?;
    if let (Some(spec), Some(p)) = (&args.excitation.synthetic, args.pga) {
        if spec.pga_given {
            return Err(bad(format!(
                "--pga {p} conflicts with the PGA {} g given in --synthetic: give one of them",
                spec.pga_g
            )));
        }
    }
    for (name, v) in [("--pga", args.pga), ("--scale", args.scale)] {
        if let Some(v) = v.filter(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(bad(format!("{name} {v}: expected a finite number > 0")));
        }
    }
    Ok(e)
}

/// A record as played: read, time-scaled, scaled; with the factor its accelerations were
/// multiplied by \[-\].
fn record_excitation(args: &SimulateArgs, path: &Path, g: f64) -> Result<(Excitation, f64)> {
    let (gr, rec, mut details) = motion::record(path, &args.record, g)?;
    let recorded_pga = rec.pga();
    let played = motion::play(rec, &args.record, args.scale, args.pga.map(|p| from_g(p, g)))?;
    let factor = match (args.scale, args.pga) {
        (Some(f), _) => f,
        (None, Some(p)) => from_g(p, g) / recorded_pga,
        (None, None) => 1.0,
    };
    let tail = motion::tail(&args.record)?;
    let end = played.end_time();
    details["time_scale"] = json!(args.record.time_scale.unwrap_or(1.0));
    details["played_dt_s"] = json!(played.dt());
    details["pga_g"] = json!(to_g(played.pga(), g));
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
        show::num(gr.dt),
        args.record
            .time_scale
            .map(|f| format!(" played ×{f} in time (dt {} s)", show::num(played.dt())))
            .unwrap_or_default(),
        to_g(played.pga(), g),
        end,
        tail
    );
    let ex = Excitation {
        scales: ExcitationScales::sampled(played.dt()),
        ground: Box::new(played),
        initial: Initial::AtRest,
        default_duration: end + tail,
        description,
        details,
    };
    Ok((ex, factor))
}

fn synthetic_excitation(args: &SimulateArgs, spec: &SyntheticSpec, g: f64) -> Result<Excitation> {
    let pga = args.pga.unwrap_or(spec.pga_g);
    let rec = motion::synthetic(spec, from_g(pga, g))?;
    let played = motion::play(rec, &args.record, args.scale, None)?;
    let tail = motion::tail(&args.record)?;
    let end = played.end_time();
    let pga_played = to_g(played.pga(), g);
    Ok(Excitation {
        scales: ExcitationScales::sampled(played.dt()),
        ground: Box::new(played),
        initial: Initial::AtRest,
        default_duration: end + tail,
        description: format!(
            "synthetic Clough-Penzien motion, seed {}, PGA {:.4} g, {} s; then {} s at rest",
            spec.seed, pga_played, end, tail
        ),
        details: json!({"type": "synthetic", "seed": spec.seed, "pga_g": pga_played, "end_s": end, "tail_s": tail,
            "time_scale": args.record.time_scale.unwrap_or(1.0)}),
    })
}

fn free_excitation(ratio: f64, sys: &System) -> Result<Excitation> {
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
    Ok(Excitation {
        ground: Box::new(Quiet),
        initial: Initial::Free { theta0 },
        default_duration: FREE_ROCKING_LIMIT,
        description: format!("free rocking from θ0 = {ratio}·θcr = {theta0:.6} rad"),
        details: json!({"type": "free", "theta0_rad": theta0, "theta0_over_theta_cr": ratio}),
        scales: ExcitationScales::none(),
    })
}

fn harmonic_excitation(h: &HarmonicSpec, tail: f64, g: f64) -> Result<Excitation> {
    let m = Harmonic::new(from_g(h.amp_g, g), h.freq_hz, h.duration_s, h.phase_rad).context("--harmonic")?;
    Ok(Excitation {
        ground: Box::new(m),
        initial: Initial::AtRest,
        default_duration: h.duration_s + tail,
        description: format!(
            "harmonic {} g at {} Hz for {} s (phase {} rad); then {} s at rest",
            h.amp_g, h.freq_hz, h.duration_s, h.phase_rad, tail
        ),
        details: json!({"type": "harmonic", "amplitude_g": h.amp_g, "frequency_hz": h.freq_hz,
            "duration_s": h.duration_s, "phase_rad": h.phase_rad, "tail_s": tail}),
        scales: ExcitationScales::periodic(1.0 / h.freq_hz),
    })
}

fn pulse_excitation(p: &PulseSpec, tail: f64, g: f64) -> Result<Excitation> {
    let m = Pulse::new(p.shape, from_g(p.amp_g, g), p.period_s).context("--pulse")?;
    let name = match p.shape {
        PulseShape::Sine => "one-sine",
        PulseShape::Cosine => "one-cosine",
        PulseShape::Ricker => "Ricker",
    };
    let end = m.end_time();
    Ok(Excitation {
        ground: Box::new(m),
        initial: Initial::AtRest,
        default_duration: end + tail,
        description: format!(
            "{name} pulse, {} g, period {} s; then {} s at rest",
            p.amp_g, p.period_s, tail
        ),
        details: json!({"type": "pulse", "shape": name, "amplitude_g": p.amp_g, "period_s": p.period_s, "tail_s": tail}),
        scales: ExcitationScales::periodic(p.period_s),
    })
}

/// No horizontal ground motion: a vertical motion alone.
fn no_horizontal() -> Excitation {
    Excitation {
        ground: Box::new(Quiet),
        initial: Initial::AtRest,
        default_duration: 0.0,
        description: "no horizontal ground motion".into(),
        details: json!({"type": "none"}),
        scales: ExcitationScales::none(),
    }
}

/// `ex` with the vertical motion `v` beside it (its horizontal record played at `factor`
/// times its recorded amplitude), or `ex` as it is: the run's default length covers the
/// later of the two ends, its step resolves both, and summary.json's `excitation.vertical`
/// describes it (null without one).
fn with_vertical(ex: Excitation, v: Option<&Vertical>, factor: f64, tail: f64, g: f64) -> Result<Excitation> {
    let Some(v) = v else {
        let mut ex = ex;
        ex.details["vertical"] = Value::Null;
        return Ok(ex);
    };
    let motion = v.motion(factor, g).context("--vertical")?;
    let mut details = ex.details;
    details["vertical"] = v.details(factor, g);
    Ok(Excitation {
        ground: vertical::pair(ex.ground, Some(motion)),
        initial: ex.initial,
        default_duration: ex.default_duration.max(v.end_s() + tail),
        description: format!("{}; vertical {}", ex.description, v.description(factor, g)),
        details,
        scales: ex.scales.with_vertical(v.scales()),
    })
}

/// The excitation `args` chose, built for `sys` (amplitudes in g are multiples of its
/// gravity), with its vertical motion: after refusing the options that do not apply to
/// it, and, for a synthetic motion, a run over the size budget before the motion is
/// generated.
pub fn excitation(args: &SimulateArgs, sys: &System) -> Result<Excitation> {
    check_options(args)?;
    let g = sys.gravity();
    let v = Vertical::of(&args.vertical, args.record.time_scale, g)?;
    let (ex, factor) = horizontal(args, sys)?;
    with_vertical(ex, v.as_ref(), factor, motion::tail(&args.record)?, g)
}

/// The horizontal excitation `args` chose, and the factor its record's (or synthetic
/// motion's) accelerations are multiplied by \[-\] (1 for the others).
fn horizontal(args: &SimulateArgs, sys: &System) -> Result<(Excitation, f64)> {
    let a = &args.excitation;
    let g = sys.gravity();
    if let Some(path) = &a.record {
        return record_excitation(args, path, g);
    }
    if let Some(spec) = &a.synthetic {
        // The size check before the motion is generated (a long one takes time and memory).
        let played = spec.duration_s * args.record.time_scale.unwrap_or(1.0) + motion::tail(&args.record)?;
        let duration = args.duration.unwrap_or(played);
        budget::check(
            &Estimate::new(1, duration, sys.analysis().dt, 0.0, 1),
            &args.budget,
            "this run",
        )?;
        return Ok((synthetic_excitation(args, spec, g)?, args.scale.unwrap_or(1.0)));
    }
    if let Some(ratio) = a.free {
        return Ok((free_excitation(ratio, sys)?, 1.0));
    }
    if let Some(theta0) = a.free_rad {
        let ex = Excitation {
            ground: Box::new(Quiet),
            initial: Initial::Free { theta0 },
            default_duration: FREE_ROCKING_LIMIT,
            description: format!("free rocking from θ0 = {theta0} rad"),
            details: json!({"type": "free", "theta0_rad": theta0}),
            scales: ExcitationScales::none(),
        };
        return Ok((ex, 1.0));
    }
    let tail = motion::tail(&args.record)?;
    if let Some(h) = &a.harmonic {
        return Ok((harmonic_excitation(h, tail, g)?, 1.0));
    }
    if let Some(p) = &a.pulse {
        return Ok((pulse_excitation(p, tail, g)?, 1.0));
    }
    Ok((no_horizontal(), 1.0))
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
            "warning: dt = {} s is coarse for the fastest mode of the {} model ({:.1} Hz, ω·dt = {:.2} > 0.5); use --dt {nice:.2e} or less to resolve it",
            show::num(dt),
            sys.analysis().kind.name(),
            w / std::f64::consts::TAU,
            w * dt
        );
    }
}

/// Warns on stderr, once, when the restitution rule gives γ ≤ 0, so that every impact ends
/// the rocking (docs/model.md#restitution-nonpositive).
pub fn warn_if_impact_ends_rocking(sys: &System, name: &str) {
    if sys.impact_ends_rocking() {
        eprintln!(
            "warning: {name}: the restitution rule gives γ = {:.6} <= 0 for this structure: every impact ends the rocking \
             (θ̇⁺ = 0: a flexible frame sticks at rest, a rigid one comes to rest)",
            sys.restitution()
        );
    }
}

/// Runs `sys` with `obs`, with a progress bar when one is given.
pub fn simulate_with<O: Observer>(
    sys: &System,
    ex: &Excitation,
    duration: f64,
    obs: O,
    bar: Option<ProgressBar>,
) -> Result<(Summary, O)> {
    match bar {
        None => {
            let mut o = obs;
            let s = simulate(sys, &*ex.ground, ex.initial, duration, &mut o)?;
            Ok((s, o))
        }
        Some(b) => {
            let mut t = Ticked::new(obs, b.clone(), sys.analysis().dt);
            let s = simulate(sys, &*ex.ground, ex.initial, duration, &mut t);
            b.finish_and_clear();
            Ok((s?, t.inner))
        }
    }
}

/// What a run writes, and whether it shows a bar.
pub struct Plan<'a> {
    pub out: Option<&'a Path>,
    /// The time step and why, for summary.json.
    pub step: &'a Step,
    pub history: HistoryPlan,
    pub bar: Option<ProgressBar>,
}

/// Runs `sys` and, with an output folder, writes history.csv, events.csv and summary.json
/// there. The files appear complete or not at all: in an open [`outdir::Replacement`] of
/// the folder, when it is finished.
pub fn run_and_write(sys: &System, ex: &Excitation, duration: f64, plan: Plan) -> Result<Summary> {
    let Some(dir) = plan.out else {
        return Ok(simulate_with(sys, ex, duration, NoHistory, plan.bar)?.0);
    };
    let (hist, events, summary_path) = (
        dir.join("history.csv"),
        dir.join("events.csv"),
        dir.join("summary.json"),
    );
    let result = (|| -> Result<Summary> {
        let obs = plan.history.observer(
            outdir::create_partial(&hist)?,
            outdir::create_partial(&events)?,
            sys.gravity(),
        );
        let (summary, obs) = simulate_with(sys, ex, duration, obs, plan.bar)?;
        let (h, e) = obs.finish().finish().context("cannot write the history")?;
        outdir::close(h)?;
        outdir::close(e)?;
        let mut value = summary_json(&summary, sys);
        value["excitation"] = ex.details.clone();
        value["time_step"] = plan.step.json();
        value["history"] = json!({"every": plan.history.every,
            "columns": plan.history.columns.iter().map(|c| c.name()).collect::<Vec<_>>()});
        value["command_line"] = json!(crate::commands::command_line());
        let json = serde_json::to_string_pretty(&value)?;
        outdir::write_atomically(&summary_path, |w| writeln!(w, "{json}"))?;
        outdir::commit(&hist)?;
        outdir::commit(&events)?;
        Ok(summary)
    })();
    if result.is_err() {
        outdir::discard(&hist);
        outdir::discard(&events);
    }
    result
}

/// Runs one analysis of the model under the excitation and prints its peaks; with `--out`
/// writes history.csv, events.csv and summary.json (and the figures with `--plot`).
pub fn run(a: &SimulateArgs) -> Result<()> {
    let (mut m, name) = model_source::load(&a.model)?;
    model_source::apply(&mut m, &a.analysis)?;
    let sys = System::new(&m.structure, &m.analysis).with_context(|| format!("model {name}"))?;
    let ex = excitation(a, &sys)?;
    let (sys, step) = timestep::resolve(&sys, &ex.scales, a.analysis.dt, m.dt.as_ref())?;
    eprintln!("{}", step.line());
    let duration = a.duration.unwrap_or(ex.default_duration);
    if !(duration.is_finite() && duration >= 0.0) {
        return Err(bad(format!("--duration {duration}: expected a finite number >= 0 [s]")));
    }
    let history = a.history.plan()?;
    if a.out.is_none() {
        for (given, name) in [
            (a.history.history_every.is_some(), "--history-every"),
            (a.history.history_columns.is_some(), "--history-columns"),
        ] {
            if given {
                return Err(bad(format!("{name} applies to the history written with --out DIR")));
            }
        }
    }
    let row_bytes = if a.out.is_some() { history.row_bytes() } else { 0.0 };
    let estimate = Estimate::new(1, duration, sys.analysis().dt, row_bytes, history.every);
    budget::check(&estimate, &a.budget, "this run")?;
    warn_if_coarse(&sys);
    warn_if_impact_ends_rocking(&sys, &name);
    // The run replaces an earlier one in the folder only once complete.
    let replacement = a.out.as_deref().map(outdir::Replacement::begin).transpose()?;
    let plan = Plan {
        out: a.out.as_deref(),
        step: &step,
        history,
        bar: progress::bar(estimate.steps),
    };
    let summary = run_and_write(&sys, &ex, duration, plan)?;
    // The folder's lock kept until the figures are drawn.
    let _lock = replacement.map(outdir::Replacement::finish).transpose()?;
    // The figures before anything is printed, as printing may meet a closed pipe; their
    // line after the run's summary.
    let drawn = match (&a.out, a.plot) {
        (Some(dir), true) => Some(crate::commands::plot::draw_and_write(dir)?),
        _ => None,
    };
    print_summary(&name, &sys, &ex.description, &summary);
    warn_capacity(&sys, &summary.peaks, "the pier");
    if a.check_convergence {
        let half = at_dt(&sys, step.dt / 2.0)?;
        let fine = simulate(&half, &*ex.ground, ex.initial, duration, &mut NoHistory)?;
        let title = format!("{name}, kind {}", sys.analysis().kind.name());
        let changes = peak_changes(&summary.peaks, &fine.peaks);
        let outcomes = [summary.outcome.name(), fine.outcome.name()];
        timestep::print_convergence(&title, step.dt, &changes, outcomes);
    }
    if let Some(dir) = &a.out {
        println!("wrote {}/{{history.csv, events.csv, summary.json}}", outdir::shown(dir));
        if let Some(d) = &drawn {
            crate::commands::plot::say_drawn(dir, d)?;
        }
    }
    Ok(())
}

/// Warns when the largest column force exceeds the column's capacity P_cr.
pub fn warn_capacity(sys: &System, p: &Peaks, who: &str) {
    let Structure::AFrame(f) = sys.structure() else {
        return;
    };
    if let (Some(cap), Some(n)) = (f.column_capacity, p.axial_force_max_n) {
        if n > cap {
            eprintln!(
                "warning: {who}'s largest column force, {:.1} kN, exceeds the column capacity P_cr = {:.1} kN ({:.2} P_cr): the column would fail, which the model does not follow",
                n / 1e3,
                cap / 1e3,
                n / cap
            );
        }
    }
}

fn print_summary(name: &str, sys: &System, excitation: &str, s: &Summary) {
    let an = sys.analysis();
    // A fixed-base pier never impacts: no γ to show.
    let gamma = if an.kind == Kind::Fixed {
        String::new()
    } else if s.impact_ends_rocking {
        format!(
            ", restitution γ = {:.6} (<= 0: an impact ends the rocking)",
            s.restitution
        )
    } else {
        format!(", restitution γ = {:.6}", s.restitution)
    };
    println!(
        "{name}: kind {}, law {}, dt {} s{gamma}",
        an.kind.name(),
        an.law.name(),
        show::num(an.dt),
    );
    println!("excitation: {excitation}; simulated {:.4} s", s.simulated_time_s);
    println!(
        "outcome: {}",
        s.outcome.describe(s.simulated_time_s, s.excitation_end_s > 0.0)
    );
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
        // Changes from the static column force N0, not totals.
        println!("(N_max − N0)/P_cr       {:>12.5}", pp);
        println!("(N0 − N_min)/P_cr       {:>12.5}   (tension: the drop from N0)", t);
    }
    if s.support_tension_flag {
        println!("note: the supporting column went into tension while rocking; the model does not cover lift-off of both feet");
    }
}
