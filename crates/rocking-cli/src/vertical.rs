//! The vertical ground motion of a run (`--vertical FILE`, `--vertical-harmonic`), a_v
//! positive upward: read and checked once, then played at the horizontal record's scale
//! factor (so that V/H is kept) or at `--vertical-scale`, and paired with the horizontal
//! motion (`rocking::excitation::WithVertical`).
//!
//! A vertical record is time-scaled with the horizontal one (`--time-scale`); a harmonic
//! is played as given, at its own amplitude.

use crate::args::{HarmonicSpec, VerticalArgs};
use crate::error::bad;
use crate::motion::{self, Role};
use crate::show;
use anyhow::{Context, Result};
use rocking::analysis::timestep::ExcitationScales;
use rocking::excitation::{GroundMotion, Harmonic, Record, WithVertical};
use rocking::units::{from_g, to_g};
use rocking::ModelError;
use serde_json::{json, Value};

/// A ground motion of a run, as the commands pass it to the library.
pub type Ground = Box<dyn GroundMotion + Sync>;

/// A vertical motion as given, before the horizontal record's scale factor is known.
#[derive(Debug, Clone)]
pub enum Vertical {
    /// A vertical record as read and time-scaled, at its recorded amplitude.
    Record {
        /// The samples as played in time \[m/s²\], unscaled.
        played: Record,
        /// `--vertical-scale`, which replaces the horizontal record's factor \[-\].
        scale: Option<f64>,
        /// What the record is, for summary.json (without its scale and PGA).
        details: Value,
        /// What the record is, in one line.
        what: String,
    },
    /// A harmonic a_v = A·g·sin(2πft + φ), played as given.
    Harmonic(HarmonicSpec),
}

/// Refuses the options of a vertical record without `--vertical`, and `--vertical-scale`
/// out of range.
pub fn check(a: &VerticalArgs) -> Result<()> {
    if a.vertical.is_none() {
        if let Some(name) = a.record_options().first() {
            let with = if a.vertical_harmonic.is_some() {
                ", not to --vertical-harmonic, which is played at the amplitude given"
            } else {
                ": give --vertical FILE"
            };
            return Err(bad(format!(
                "{name} applies to a vertical record (--vertical FILE){with}"
            )));
        }
    }
    if let Some(f) = a.vertical_scale.filter(|f| !(f.is_finite() && *f > 0.0)) {
        return Err(bad(format!("--vertical-scale {f}: expected a finite number > 0")));
    }
    Ok(())
}

impl Vertical {
    /// The vertical motion of `a` (its options [`check`]ed), if one is given: a record
    /// read with values in g as multiples of `g` \[m/s²\] and played `time_scale` times
    /// faster in time.
    pub fn of(a: &VerticalArgs, time_scale: Option<f64>, g: f64) -> Result<Option<Vertical>> {
        if let Some(h) = a.vertical_harmonic {
            Harmonic::new(from_g(h.amp_g, g), h.freq_hz, h.duration_s, h.phase_rad).context("--vertical-harmonic")?;
            return Ok(Some(Vertical::Harmonic(h)));
        }
        let Some(path) = &a.vertical else { return Ok(None) };
        let gr = motion::read_as(path, &a.read_options(), g, Role::Vertical)?;
        let rec = gr.to_record().with_context(|| path.display().to_string())?;
        let played = match time_scale {
            Some(f) => rec.time_scaled(f).context("--time-scale")?,
            None => rec,
        };
        let mut details = motion::describe(&gr, path);
        details["time_scale"] = json!(time_scale.unwrap_or(1.0));
        details["played_dt_s"] = json!(played.dt());
        details["end_s"] = json!(played.end_time());
        details["duration_s"] = json!(played.end_time());
        let what = format!(
            "record {} ({}, {}): {} points at {} s",
            path.display(),
            gr.format.name(),
            gr.units.name(),
            gr.npts(),
            show::num(played.dt())
        );
        Ok(Some(Vertical::Record {
            played,
            scale: a.vertical_scale,
            details,
            what,
        }))
    }

    /// The factor a record is played at when the horizontal record's is `horizontal` \[-\]:
    /// `--vertical-scale` if given, else `horizontal`; 1 for a harmonic.
    pub fn factor(&self, horizontal: f64) -> f64 {
        match self {
            Vertical::Record { scale, .. } => scale.unwrap_or(horizontal),
            Vertical::Harmonic(_) => 1.0,
        }
    }

    /// Whether a record that follows the horizontal record's factor (no `--vertical-scale`).
    pub fn scales_with_horizontal(&self) -> bool {
        matches!(self, Vertical::Record { scale: None, .. })
    }

    /// a_v \[m/s²\] against time when the horizontal record is played at `horizontal` times
    /// its recorded amplitude, in a model of gravity `g` \[m/s²\].
    pub fn motion(&self, horizontal: f64, g: f64) -> Result<Ground, ModelError> {
        Ok(match self {
            Vertical::Record { played, .. } => Box::new(played.clone().scaled(self.factor(horizontal))?),
            Vertical::Harmonic(h) => Box::new(Harmonic::new(from_g(h.amp_g, g), h.freq_hz, h.duration_s, h.phase_rad)?),
        })
    }

    /// Its peak |a_v| as played \[g\].
    fn pga_g(&self, horizontal: f64, g: f64) -> f64 {
        match self {
            Vertical::Record { played, .. } => to_g(played.pga(), g) * self.factor(horizontal).abs(),
            Vertical::Harmonic(h) => h.amp_g,
        }
    }

    /// What it is for summary.json's `excitation.vertical`, at the horizontal factor
    /// `horizontal`: `type` (record or harmonic), the record's file, format, units,
    /// channel, dt and duration with the `scale` applied and whether it is the horizontal
    /// record's (`scale_with_horizontal`), or the harmonic's amplitude, frequency, duration
    /// and phase; its `pga_g` as played \[g\].
    pub fn details(&self, horizontal: f64, g: f64) -> Value {
        let mut d = match self {
            Vertical::Record { details, scale, .. } => {
                let mut d = details.clone();
                d["scale"] = json!(self.factor(horizontal));
                d["scale_with_horizontal"] = json!(scale.is_none());
                d
            }
            Vertical::Harmonic(h) => json!({"type": "harmonic", "amplitude_g": h.amp_g, "frequency_hz": h.freq_hz,
                "duration_s": h.duration_s, "phase_rad": h.phase_rad, "end_s": h.duration_s}),
        };
        d["pga_g"] = json!(self.pga_g(horizontal, g));
        d
    }

    /// What it is, in one line, at the horizontal factor `horizontal`.
    pub fn description(&self, horizontal: f64, g: f64) -> String {
        match self {
            Vertical::Record { what, played, .. } => format!(
                "{what}, ×{} in amplitude, PGA {:.4} g, ends at {:.4} s",
                show::num(self.factor(horizontal)),
                self.pga_g(horizontal, g),
                played.end_time()
            ),
            Vertical::Harmonic(h) => format!(
                "harmonic {} g at {} Hz for {} s (phase {} rad)",
                h.amp_g, h.freq_hz, h.duration_s, h.phase_rad
            ),
        }
    }

    /// The time after which it is at rest \[s\].
    pub fn end_s(&self) -> f64 {
        match self {
            Vertical::Record { played, .. } => played.end_time(),
            Vertical::Harmonic(h) => h.duration_s,
        }
    }

    /// The time scales the time step must resolve.
    pub fn scales(&self) -> ExcitationScales {
        match self {
            Vertical::Record { played, .. } => ExcitationScales::sampled(played.dt()),
            Vertical::Harmonic(h) => ExcitationScales::periodic(1.0 / h.freq_hz),
        }
    }

    /// The one-line name of the vertical motion in a comparison's title.
    pub fn title(&self) -> String {
        match self {
            Vertical::Record { what, scale, .. } => match scale {
                Some(f) => format!("vertical {what} ×{}", show::num(*f)),
                None => format!("vertical {what}, scaled with the horizontal"),
            },
            Vertical::Harmonic(h) => format!(
                "vertical harmonic {} g at {} Hz for {} s",
                h.amp_g, h.freq_hz, h.duration_s
            ),
        }
    }
}

/// `horizontal` with `vertical` beside it, or alone when there is none (the same motion
/// as without the option, so its runs are unchanged).
pub fn pair(horizontal: Ground, vertical: Option<Ground>) -> Ground {
    match vertical {
        Some(v) => Box::new(WithVertical::new(horizontal, v)),
        None => horizontal,
    }
}
