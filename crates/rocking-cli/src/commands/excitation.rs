//! The excitation of `rocking simulate`: the horizontal ground motion (a record, a
//! synthetic motion, a harmonic, a pulse), free rocking or none, with the vertical motion
//! beside it, each built for the model's g, with its default length, time scales and
//! descriptions.

use crate::args::{HarmonicSpec, PulseSpec, SimulateArgs, SyntheticSpec};
use crate::budget::{self, Estimate};
use crate::error::bad;
use crate::vertical::{self, Vertical};
use crate::{applies, motion, show};
use anyhow::{Context, Result};
use rocking::analysis::timestep::ExcitationScales;
use rocking::analysis::Initial;
use rocking::dynamics::System;
use rocking::excitation::{GroundMotion, Harmonic, Pulse, PulseShape, Quiet};
use rocking::units::{from_g, to_g};
use serde_json::{json, Value};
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
