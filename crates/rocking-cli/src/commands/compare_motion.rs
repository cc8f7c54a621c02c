//! The ground motion of `rocking compare` and its levels.
//!
//! A record or synthetic motion is scaled to each `--pga` level (the list is required). A
//! harmonic `A·g·sin(2πft + φ)` or a pulse of amplitude A has A as its PGA: it is
//! compared at A, or with `--pga LIST` at each level in place of A. Free rocking has no
//! comparison: the rocking pier is released from a rotation about a foot, which its
//! fixed-base twin cannot make (it has no rocking release; released instead from the same
//! deck displacement it would start at its peak column forces, and its peaks would be
//! those of the release, not of a response).
//!
//! Both piers of a level get the same vertical motion, if one is given: a vertical record
//! scaled with the horizontal motion (by the level over the horizontal motion's own PGA or
//! amplitude, so that V/H is kept at every level) or by `--vertical-scale`; a vertical
//! harmonic at its own amplitude.

use crate::applies::{self, Excitation};
use crate::args::{CompareArgs, HarmonicSpec, PulseSpec};
use crate::error::bad;
use crate::motion;
use crate::vertical::{self, Ground, Vertical};
use anyhow::Result;
use rocking::analysis::timestep::ExcitationScales;
use rocking::excitation::{GroundMotion, PulseShape, Record};
use rocking::units::from_g;
use serde_json::{json, Value};

/// What the ground does at each level.
pub enum Shape {
    /// A record or synthetic motion as played (time-scaled), scaled to each PGA.
    Sampled(Record),
    /// A harmonic of amplitude the level.
    Harmonic(HarmonicSpec),
    /// A pulse of amplitude the level.
    Pulse(PulseSpec),
}

/// The motion of a comparison.
pub struct Motion {
    /// What the ground does.
    pub shape: Shape,
    /// The levels \[g\] (each > 0): the PGA of each pair of runs.
    pub levels: Vec<f64>,
    /// The motion in the title of the printed table.
    pub what: String,
    /// The motion for summary.json, without its level.
    details: Value,
    /// The time scales that the time step must resolve.
    pub scales: ExcitationScales,
    /// The time \[s\] after which the ground is at rest (the same at every level), the
    /// vertical motion's end included.
    pub end_s: f64,
    /// The vertical motion beside the horizontal one, if any.
    pub vertical: Option<Vertical>,
    /// The horizontal motion's PGA (a harmonic's or a pulse's amplitude) as built \[g\]:
    /// a level over it is the factor of the horizontal motion, and of a vertical record.
    base_g: f64,
    /// The model's g \[m/s²\].
    gravity: f64,
}

impl Motion {
    /// The motion at `level` \[g\] for summary.json (`pga_g`, and `amplitude_g` for a
    /// harmonic or a pulse; `vertical`, null without a vertical motion).
    pub fn details_at(&self, level: f64) -> Value {
        let mut d = self.details.clone();
        d["pga_g"] = json!(level);
        if !matches!(self.shape, Shape::Sampled(_)) {
            d["amplitude_g"] = json!(level);
        }
        d["vertical"] = self
            .vertical
            .as_ref()
            .map_or(Value::Null, |v| v.details(self.factor(level), self.gravity));
        d
    }

    /// The factor of the horizontal motion at `level` \[g\] against the motion as built.
    fn factor(&self, level: f64) -> f64 {
        level / self.base_g
    }

    /// The ground at `level` \[g\] (its PGA, or its amplitude), with the vertical motion
    /// beside it.
    pub fn at(&self, level: f64) -> Result<Ground, rocking::ModelError> {
        let h = at(&self.shape, level, self.gravity)?;
        let v = self
            .vertical
            .as_ref()
            .map(|v| v.motion(self.factor(level), self.gravity))
            .transpose()?;
        Ok(vertical::pair(h, v))
    }

    /// This motion with the vertical motion `v` beside it: its end, its time scales and its
    /// title cover both. A vertical record that scales with a horizontal motion of
    /// amplitude 0 is refused (its factor at a level is not defined).
    fn with_vertical(mut self, v: Option<Vertical>) -> Result<Motion> {
        let Some(v) = v else { return Ok(self) };
        if self.base_g == 0.0 && v.scales_with_horizontal() {
            return Err(bad(
                "--vertical: the vertical record scales with the horizontal motion's amplitude, which is 0: \
                 give a horizontal amplitude > 0 or --vertical-scale F",
            ));
        }
        self.end_s = self.end_s.max(v.end_s());
        self.scales = self.scales.with_vertical(v.scales());
        self.what = format!("{}, with a {}", self.what, v.title());
        self.vertical = Some(v);
        Ok(self)
    }
}

/// The excitation the options chose; free rocking refused with the reason.
pub fn excitation(a: &CompareArgs) -> Result<Excitation> {
    let m = &a.motion;
    if m.free.is_some() || m.free_rad.is_some() {
        let opt = if m.free.is_some() { "--free" } else { "--free-rad" };
        return Err(bad(format!(
            "{opt}: free rocking has no comparison: the rocking pier is released from a rotation about a foot, \
             which its fixed-base twin cannot make (released instead from the same deck displacement, its peaks \
             would be those of the release); run `rocking simulate {opt} ...` for the free rocking, or compare \
             under --harmonic, --pulse, --record or --synthetic"
        )));
    }
    [
        (m.record.is_some(), Excitation::Record),
        (m.synthetic.is_some(), Excitation::Synthetic),
        (m.harmonic.is_some(), Excitation::Harmonic),
        (m.pulse.is_some(), Excitation::Pulse),
    ]
    .into_iter()
    .find_map(|(given, e)| given.then_some(e))
    .ok_or_else(|| bad("give --record FILE, --synthetic SEED, --harmonic or --pulse"))
}

/// The levels \[g\]: `--pga LIST`, or for a harmonic or a pulse without it, its amplitude.
fn levels(a: &CompareArgs, e: Excitation, amplitude: Option<f64>) -> Result<Vec<f64>> {
    if let Some(list) = &a.pga {
        if let Some(amp) = amplitude {
            eprintln!(
                "note: each --pga level replaces the amplitude {amp} g of {}",
                e.option()
            );
        }
        return Ok(list.0.clone());
    }
    match amplitude {
        Some(amp) if amp > 0.0 => Ok(vec![amp]),
        Some(amp) => Err(bad(format!(
            "{} with amplitude {amp} g: the amplitude is the level compared; expected > 0 [g], or give --pga LIST",
            e.option()
        ))),
        None => Err(bad(format!(
            "{}: give the PGA levels to compare at, --pga LIST [g] (e.g. --pga 0.2,0.34,0.5)",
            e.option()
        ))),
    }
}

fn pulse_name(shape: PulseShape) -> &'static str {
    match shape {
        PulseShape::Sine => "one-sine",
        PulseShape::Cosine => "one-cosine",
        PulseShape::Ricker => "Ricker",
    }
}

fn harmonic(a: &CompareArgs, h: &HarmonicSpec, tail: f64, g: f64) -> Result<Motion> {
    Ok(Motion {
        shape: Shape::Harmonic(*h),
        levels: levels(a, Excitation::Harmonic, Some(h.amp_g))?,
        what: format!(
            "harmonic motion at {} Hz for {} s (phase {} rad; amplitude = PGA)",
            h.freq_hz, h.duration_s, h.phase_rad
        ),
        details: json!({"type": "harmonic", "frequency_hz": h.freq_hz, "duration_s": h.duration_s,
            "phase_rad": h.phase_rad, "tail_s": tail}),
        scales: ExcitationScales::periodic(1.0 / h.freq_hz),
        end_s: h.duration_s,
        vertical: None,
        base_g: h.amp_g,
        gravity: g,
    })
}

fn pulse(a: &CompareArgs, p: &PulseSpec, tail: f64, g: f64) -> Result<Motion> {
    let name = pulse_name(p.shape);
    let end_s = at(&Shape::Pulse(*p), 1.0, 1.0)?.end_time();
    Ok(Motion {
        shape: Shape::Pulse(*p),
        levels: levels(a, Excitation::Pulse, Some(p.amp_g))?,
        what: format!("{name} pulse of period {} s (amplitude = PGA)", p.period_s),
        details: json!({"type": "pulse", "shape": name, "period_s": p.period_s, "tail_s": tail}),
        scales: ExcitationScales::periodic(p.period_s),
        end_s,
        vertical: None,
        base_g: p.amp_g,
        gravity: g,
    })
}

/// A record or synthetic motion, read or generated once (each level rescales it).
fn sampled(a: &CompareArgs, e: Excitation, g: f64, tail: f64) -> Result<Motion> {
    let levels = levels(a, e, None)?;
    let (rec, what, mut details) = match (&a.motion.record, &a.motion.synthetic) {
        (Some(path), _) => {
            let (gr, rec, d) = motion::record(path, &a.record, g)?;
            let what = format!("{} ({}, {})", path.display(), gr.format.name(), gr.units.name());
            (rec, what, d)
        }
        (None, Some(spec)) => {
            let rec = motion::synthetic(spec, from_g(spec.pga_g, g))?;
            let what = format!("synthetic motion, seed {}", spec.seed);
            let d = json!({"type": "synthetic", "seed": spec.seed, "duration_s": spec.duration_s});
            (rec, what, d)
        }
        (None, None) => return Err(bad("give --record FILE or --synthetic SEED")),
    };
    let played = motion::play(rec, &a.record, None, None)?;
    details["time_scale"] = json!(a.record.time_scale.unwrap_or(1.0));
    details["end_s"] = json!(played.end_time());
    details["tail_s"] = json!(tail);
    Ok(Motion {
        scales: ExcitationScales::sampled(played.dt()),
        end_s: played.end_time(),
        base_g: rocking::units::to_g(played.pga(), g),
        shape: Shape::Sampled(played),
        levels,
        what,
        details,
        vertical: None,
        gravity: g,
    })
}

/// The motion `e` that the options chose, in a model of gravity `g` \[m/s²\], followed by
/// `tail` \[s\] at rest, with its vertical motion.
pub fn build(a: &CompareArgs, e: Excitation, g: f64, tail: f64) -> Result<Motion> {
    let v = Vertical::of(&a.vertical, a.record.time_scale, g)?;
    let m = match (&a.motion.harmonic, &a.motion.pulse) {
        (Some(h), _) => harmonic(a, h, tail, g),
        (None, Some(p)) => pulse(a, p, tail, g),
        (None, None) => sampled(a, e, g, tail),
    }?;
    m.with_vertical(v)
}

/// The motion at `level` \[g\] (its PGA, or its amplitude) in a model of gravity `g`
/// \[m/s²\].
pub fn at(shape: &Shape, level: f64, g: f64) -> Result<Box<dyn GroundMotion + Sync>, rocking::ModelError> {
    use rocking::excitation::{Harmonic, Pulse};
    Ok(match shape {
        Shape::Sampled(r) => Box::new(r.clone().scaled_to_pga(from_g(level, g))?),
        Shape::Harmonic(h) => Box::new(Harmonic::new(from_g(level, g), h.freq_hz, h.duration_s, h.phase_rad)?),
        Shape::Pulse(p) => Box::new(Pulse::new(p.shape, from_g(level, g), p.period_s)?),
    })
}

/// Refuses the options that do not apply to the motion.
pub fn check_options(a: &CompareArgs, e: Excitation) -> Result<()> {
    applies::check(e, &applies::record_options(&a.record))?;
    vertical::check(&a.vertical)?;
    if let Some(spec) = a.motion.synthetic.filter(|s| s.pga_given) {
        return Err(bad(format!(
            "--synthetic {},{}: the PGA of a comparison is each --pga level; give --synthetic SEED[,,DURATION_S]",
            spec.seed, spec.pga_g
        )));
    }
    Ok(())
}
