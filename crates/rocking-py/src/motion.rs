//! Ground motions as Python objects: harmonic, pulse, synthetic, recorded. A motion keeps
//! its parameters in g and builds the library's motion at run time with the model's g
//! (as the command line does), with its time scale and target PGA applied.

use crate::errors::{bad, bad_in, os};
use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use rocking::analysis::timestep::ExcitationScales;
use rocking::analysis::Initial;
use rocking::excitation::synthetic::Synthetic as SyntheticMotion;
use rocking::excitation::{
    GroundMotion, Harmonic as HarmonicMotion, Pulse as PulseMotion, PulseShape, Record as RecordMotion,
};
use rocking::units::{from_g, to_g};
use rocking_io::records::{read_record, ReadOptions, Units};
use serde_json::{json, Value};
use std::fs::File;
use std::io::BufReader;
use std::path::PathBuf;

/// Free vibration after a motion by default \[s\] (the command line's `--tail`).
pub const DEFAULT_TAIL: f64 = 5.0;

/// What a motion is, before the model's g is known.
#[derive(Debug, Clone)]
pub enum Kind {
    /// Amplitude \[g\], frequency \[Hz\], duration \[s\], phase \[rad\].
    Harmonic {
        amp_g: f64,
        freq_hz: f64,
        duration_s: f64,
        phase: f64,
    },
    /// Shape, amplitude \[g\], period \[s\].
    Pulse {
        shape: PulseShape,
        amp_g: f64,
        period_s: f64,
    },
    /// Seed, PGA \[g\], duration \[s\].
    Synthetic { seed: u64, pga_g: f64, duration_s: f64 },
    /// Samples in `units` at `dt` \[s\]; a file to read again with the model's g.
    Samples {
        dt: f64,
        values: Vec<f64>,
        units: Units,
        file: Option<(PathBuf, ReadOptions)>,
    },
}

/// A ground motion: what it is, then a time scale and a target PGA \[g\].
#[pyclass(module = "rocking", name = "Motion", subclass, frozen)]
#[derive(Debug, Clone)]
pub struct Motion {
    pub kind: Kind,
    pub time_scale: Option<f64>,
    pub pga_g: Option<f64>,
}

/// A motion given by a formula, as the library plays it.
#[derive(Debug, Clone, Copy)]
pub enum Formula {
    Harmonic(HarmonicMotion),
    Pulse(PulseMotion),
}

impl Formula {
    /// The motion, boxed.
    pub fn ground(self) -> Box<dyn GroundMotion + Sync + Send> {
        match self {
            Formula::Harmonic(m) => Box::new(m),
            Formula::Pulse(m) => Box::new(m),
        }
    }
}

/// The library's motion for a model of gravity `g`, and how a run of it starts and ends.
pub struct Built {
    pub ground: Box<dyn GroundMotion + Sync + Send>,
    pub initial: Initial,
    pub default_duration: f64,
    pub scales: ExcitationScales,
    pub details: Value,
}

/// `v` if finite and ≥ 0, else the error naming `name` and its value in `unit`.
fn non_negative(name: &str, v: f64, unit: &str) -> PyResult<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(bad(format!("{name} {v}: expected a finite number >= 0 [{unit}]")))
    }
}

fn positive(name: &str, v: f64, unit: &str) -> PyResult<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(bad(format!("{name} {v}: expected a finite number > 0 [{unit}]")))
    }
}

/// The library's pulse shape of that name (`sine`, `cosine`, `ricker`).
fn shape(name: &str) -> PyResult<PulseShape> {
    name.parse()
        .map_err(|e: rocking::model::UnknownName| bad(e.to_string()))
}

impl Motion {
    fn of(kind: Kind) -> Self {
        Motion {
            kind,
            time_scale: None,
            pga_g: None,
        }
    }

    /// Builds the motion for a model of gravity `g` \[m/s²\].
    pub fn build(&self, g: f64) -> PyResult<Built> {
        match &self.kind {
            Kind::Harmonic { phase, .. } => {
                let (amp, freq, dur) = self.harmonic_played();
                let m = HarmonicMotion::new(from_g(amp, g), freq, dur, *phase).map_err(|e| bad_in("harmonic", e))?;
                Ok(Built {
                    ground: Box::new(m),
                    initial: Initial::AtRest,
                    default_duration: dur + DEFAULT_TAIL,
                    scales: ExcitationScales::periodic(1.0 / freq),
                    details: json!({"type": "harmonic", "amplitude_g": amp, "frequency_hz": freq,
                        "duration_s": dur, "phase_rad": phase, "tail_s": DEFAULT_TAIL}),
                })
            }
            Kind::Pulse { shape: s, .. } => {
                let (amp, period) = self.pulse_played();
                let m = PulseMotion::new(*s, from_g(amp, g), period).map_err(|e| bad_in("pulse", e))?;
                let name = match s {
                    PulseShape::Sine => "one-sine",
                    PulseShape::Cosine => "one-cosine",
                    PulseShape::Ricker => "Ricker",
                };
                let end = m.end_time();
                Ok(Built {
                    ground: Box::new(m),
                    initial: Initial::AtRest,
                    default_duration: end + DEFAULT_TAIL,
                    scales: ExcitationScales::periodic(period),
                    details: json!({"type": "pulse", "shape": name, "amplitude_g": amp, "period_s": period, "tail_s": DEFAULT_TAIL}),
                })
            }
            Kind::Synthetic { seed, .. } => {
                let played = self.played_record(g)?;
                let end = played.end_time();
                let details = json!({"type": "synthetic", "seed": seed, "pga_g": to_g(played.pga(), g), "end_s": end,
                    "tail_s": DEFAULT_TAIL, "time_scale": self.time_scale.unwrap_or(1.0)});
                Ok(sampled(played, details))
            }
            Kind::Samples { .. } => {
                let played = self.played_record(g)?;
                let details = json!({"type": "record", "time_scale": self.time_scale.unwrap_or(1.0),
                    "played_dt_s": played.dt(), "pga_g": to_g(played.pga(), g), "end_s": played.end_time(),
                    "tail_s": DEFAULT_TAIL});
                Ok(sampled(played, details))
            }
        }
    }

    /// A harmonic's amplitude \[g\], frequency \[Hz\] and duration \[s\] as played (its
    /// time scale and amplitude applied); NaN for another motion.
    fn harmonic_played(&self) -> (f64, f64, f64) {
        let Kind::Harmonic {
            amp_g,
            freq_hz,
            duration_s,
            ..
        } = &self.kind
        else {
            return (f64::NAN, f64::NAN, f64::NAN);
        };
        let f = self.time_scale.unwrap_or(1.0);
        (self.pga_g.unwrap_or(*amp_g), freq_hz / f, duration_s * f)
    }

    /// A pulse's amplitude \[g\] and period \[s\] as played; NaN for another motion.
    fn pulse_played(&self) -> (f64, f64) {
        let Kind::Pulse { amp_g, period_s, .. } = &self.kind else {
            return (f64::NAN, f64::NAN);
        };
        (self.pga_g.unwrap_or(*amp_g), period_s * self.time_scale.unwrap_or(1.0))
    }

    /// The library's harmonic or pulse for a model of gravity `g` \[m/s²\], to be played
    /// again as it is (a comparison's vertical motion at each level); `None` for a sampled
    /// motion.
    pub fn formula(&self, g: f64) -> PyResult<Option<Formula>> {
        Ok(match &self.kind {
            Kind::Harmonic { phase, .. } => {
                let (amp, freq, dur) = self.harmonic_played();
                let m = HarmonicMotion::new(from_g(amp, g), freq, dur, *phase).map_err(|e| bad_in("harmonic", e))?;
                Some(Formula::Harmonic(m))
            }
            Kind::Pulse { shape, .. } => {
                let (amp, period) = self.pulse_played();
                let m = PulseMotion::new(*shape, from_g(amp, g), period).map_err(|e| bad_in("pulse", e))?;
                Some(Formula::Pulse(m))
            }
            _ => None,
        })
    }

    /// A recorded or synthetic motion as played for a model of gravity `g` \[m/s²\]: time-scaled,
    /// and at its PGA when [`Motion::scaled`] gave one.
    pub fn played_record(&self, g: f64) -> PyResult<RecordMotion> {
        match &self.kind {
            Kind::Synthetic {
                seed,
                pga_g,
                duration_s,
            } => {
                let pga = self.pga_g.unwrap_or(*pga_g);
                let rec = SyntheticMotion::new(*seed, from_g(pga, g), *duration_s)
                    .and_then(|s| s.generate())
                    .map_err(|e| bad_in("synthetic", e))?;
                self.play(rec, None)
            }
            Kind::Samples { .. } => self.play(self.samples(g)?, self.pga_g.map(|p| from_g(p, g))),
            _ => Err(bad("a Record or a Synthetic motion was expected")),
        }
    }

    /// A recorded or synthetic motion as played (time-scaled, not scaled to a PGA) for a
    /// model of gravity `g` \[m/s²\]: the base of a comparison.
    pub fn base_record(&self, g: f64) -> PyResult<RecordMotion> {
        match &self.kind {
            Kind::Synthetic {
                seed,
                pga_g,
                duration_s,
            } => {
                let rec = SyntheticMotion::new(*seed, from_g(*pga_g, g), *duration_s)
                    .and_then(|s| s.generate())
                    .map_err(|e| bad_in("synthetic", e))?;
                self.play(rec, None)
            }
            Kind::Samples { .. } => self.play(self.samples(g)?, None),
            _ => Err(bad(
                "compare takes a Record or a Synthetic motion (scaled to each PGA level)",
            )),
        }
    }

    /// The samples in m/s², values in g being multiples of `g`.
    fn samples(&self, g: f64) -> PyResult<RecordMotion> {
        let Kind::Samples {
            dt,
            values,
            units,
            file,
        } = &self.kind
        else {
            unreachable!("samples of a sampled motion only")
        };
        if let Some((path, opts)) = file {
            let opts = ReadOptions {
                gravity: Some(g),
                ..*opts
            };
            return read(path, &opts)?
                .to_record()
                .map_err(|e| bad_in(&path.display().to_string(), e));
        }
        let factor = if *units == Units::G { g } else { units.si_factor() };
        RecordMotion::new(*dt, values.iter().map(|x| x * factor).collect()).map_err(|e| bad_in("record", e))
    }

    /// The time scale, then the target PGA \[m/s²\].
    fn play(&self, rec: RecordMotion, pga: Option<f64>) -> PyResult<RecordMotion> {
        let mut r = rec;
        if let Some(f) = self.time_scale {
            r = r.time_scaled(f).map_err(|e| bad_in("time_scaled", e))?;
        }
        if let Some(p) = pga {
            r = r.scaled_to_pga(p).map_err(|e| bad_in("scaled", e))?;
        }
        Ok(r)
    }
}

fn sampled(played: RecordMotion, details: Value) -> Built {
    Built {
        scales: ExcitationScales::sampled(played.dt()),
        default_duration: played.end_time() + DEFAULT_TAIL,
        ground: Box::new(played),
        initial: Initial::AtRest,
        details,
    }
}

fn read(path: &PathBuf, opts: &ReadOptions) -> PyResult<rocking_io::records::GroundRecord> {
    let shown = path.display().to_string();
    let file = File::open(path).map_err(|e| os(format!("{shown}: cannot open the record: {e}")))?;
    read_record(BufReader::new(file), &shown, opts).map_err(bad)
}

#[pymethods]
impl Motion {
    /// A copy scaled to a peak ground acceleration `pga_g` \[g\] (finite, > 0).
    #[pyo3(signature = (*, pga_g))]
    fn scaled(&self, pga_g: f64) -> PyResult<Self> {
        positive("pga_g", pga_g, "g")?;
        Ok(Motion {
            pga_g: Some(pga_g),
            ..self.clone()
        })
    }

    /// A copy played `f` times slower (durations and periods × f; f finite, > 0).
    fn time_scaled(&self, f: f64) -> PyResult<Self> {
        positive("time_scaled", f, "-")?;
        Ok(Motion {
            time_scale: Some(self.time_scale.unwrap_or(1.0) * f),
            ..self.clone()
        })
    }

    fn __repr__(&self) -> String {
        let what = match &self.kind {
            Kind::Harmonic {
                amp_g,
                freq_hz,
                duration_s,
                phase,
            } => {
                format!("Harmonic(amp_g={amp_g}, freq_hz={freq_hz}, duration_s={duration_s}, phase={phase})")
            }
            Kind::Pulse { shape, amp_g, period_s } => format!("Pulse({shape:?}, amp_g={amp_g}, period_s={period_s})"),
            Kind::Synthetic {
                seed,
                pga_g,
                duration_s,
            } => {
                format!("Synthetic({seed}, pga_g={pga_g}, duration_s={duration_s})")
            }
            Kind::Samples {
                dt,
                values,
                units,
                file,
            } => format!(
                "Record({} points at dt={dt} s in {}{})",
                values.len(),
                units.name(),
                file.as_ref()
                    .map(|f| format!(", from {}", f.0.display()))
                    .unwrap_or_default()
            ),
        };
        let mut mods = String::new();
        if let Some(f) = self.time_scale {
            mods.push_str(&format!(".time_scaled({f})"));
        }
        if let Some(p) = self.pga_g {
            mods.push_str(&format!(".scaled(pga_g={p})"));
        }
        what + &mods
    }
}

/// `Harmonic(amp_g, freq_hz, duration_s, phase=0.0)`: a·sin(2πft + φ) for `duration_s`.
#[pyfunction]
#[pyo3(signature = (amp_g, freq_hz, duration_s, phase=0.0))]
pub fn harmonic(amp_g: f64, freq_hz: f64, duration_s: f64, phase: f64) -> PyResult<Motion> {
    non_negative("amp_g", amp_g, "g")?;
    let m = Motion::of(Kind::Harmonic {
        amp_g,
        freq_hz,
        duration_s,
        phase,
    });
    m.build(9.81)?;
    Ok(m)
}

/// `Pulse(shape, amp_g, period_s)`: one sine, cosine or Ricker pulse.
#[pyfunction]
pub fn pulse(shape_name: &str, amp_g: f64, period_s: f64) -> PyResult<Motion> {
    let s = shape(shape_name)?;
    non_negative("amp_g", amp_g, "g")?;
    let m = Motion::of(Kind::Pulse {
        shape: s,
        amp_g,
        period_s,
    });
    m.build(9.81)?;
    Ok(m)
}

/// `Synthetic(seed, pga_g=0.3, duration_s=20.0)`: a Clough-Penzien motion.
#[pyfunction]
#[pyo3(signature = (seed, pga_g=0.3, duration_s=20.0))]
pub fn synthetic(seed: u64, pga_g: f64, duration_s: f64) -> PyResult<Motion> {
    // In g, as given: the library's message would quote the value in m/s².
    positive("pga_g", pga_g, "g")?;
    SyntheticMotion::new(seed, from_g(pga_g, 9.81), duration_s).map_err(|e| bad_in("synthetic", e))?;
    Ok(Motion::of(Kind::Synthetic {
        seed,
        pga_g,
        duration_s,
    }))
}

fn units_of(name: &str) -> PyResult<Units> {
    name.parse::<Units>().map_err(bad)
}

/// `Record(dt, accel, units="g")` from a 1-D array of floats.
#[pyfunction]
#[pyo3(signature = (dt, accel, units="g"))]
pub fn record(dt: f64, accel: PyReadonlyArrayDyn<'_, f64>, units: &str) -> PyResult<Motion> {
    let u = units_of(units)?;
    if accel.ndim() != 1 {
        return Err(bad(format!(
            "accel: expected a 1-D array of accelerations, got {} dimensions {:?}",
            accel.ndim(),
            accel.shape()
        )));
    }
    let values: Vec<f64> = accel.as_array().iter().copied().collect();
    RecordMotion::new(dt, values.clone()).map_err(|e| bad_in("record", e))?;
    Ok(Motion::of(Kind::Samples {
        dt,
        values,
        units: u,
        file: None,
    }))
}

/// `Record.read(path, format=None, units=None, channel=None)`: a record file.
#[pyfunction]
#[pyo3(signature = (path, format=None, units=None, channel=None))]
pub fn read_file(path: PathBuf, format: Option<&str>, units: Option<&str>, channel: Option<usize>) -> PyResult<Motion> {
    let opts = ReadOptions {
        format: format.map(|f| f.parse().map_err(bad)).transpose()?,
        units: units.map(units_of).transpose()?,
        channel,
        ..ReadOptions::default()
    };
    let gr = read(&path, &opts)?;
    gr.to_record().map_err(|e| bad_in(&path.display().to_string(), e))?;
    let values = gr.accel.iter().map(|x| x / gr.units.si_factor()).collect();
    Ok(Motion::of(Kind::Samples {
        dt: gr.dt,
        values,
        units: gr.units,
        file: Some((path, opts)),
    }))
}
