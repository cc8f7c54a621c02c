//! Single pulses, the idealised near-fault motions of the rocking literature
//! (Zhang & Makris 2001; Vassiliou & Makris 2011).
//!
//! * one-sine: `A sin(2πt/T)` for 0 ≤ t ≤ T;
//! * one-cosine: `A cos(2πt/T)` for 0 ≤ t ≤ T;
//! * Ricker: `A (1 − 2π²(t−t0)²/T²) exp(−π²(t−t0)²/T²)` for 0 ≤ t ≤ 2t0, with t0 = 2T, so
//!   that it starts and ends at rest to 1e-15 A (T = 1/f_p, f_p its peak frequency).

use super::GroundMotion;
use crate::error::{non_negative, positive, ModelError};
use crate::model::{by_name, UnknownName};
use std::f64::consts::PI;
use std::str::FromStr;

/// The shape of a pulse.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PulseShape {
    /// One full sine cycle.
    Sine,
    /// One full cosine cycle.
    Cosine,
    /// The symmetric Ricker wavelet ("Mexican hat").
    Ricker,
}

impl PulseShape {
    /// Every shape, in the documented order.
    pub const ALL: [PulseShape; 3] = [PulseShape::Sine, PulseShape::Cosine, PulseShape::Ricker];

    /// The name used in sweep files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            PulseShape::Sine => "sine",
            PulseShape::Cosine => "cosine",
            PulseShape::Ricker => "ricker",
        }
    }
}

impl FromStr for PulseShape {
    type Err = UnknownName;
    /// `sine`, `cosine` or `ricker`; an error names the option `pulse shape`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        by_name("pulse shape", &PulseShape::ALL, PulseShape::name, s)
    }
}

/// A pulse-type ground acceleration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pulse {
    /// Shape.
    pub shape: PulseShape,
    /// Amplitude A \[m/s²\], finite, ≥ 0 (the peak ground acceleration).
    pub amplitude: f64,
    /// Period T \[s\], finite, > 0.
    pub period: f64,
}

impl Pulse {
    /// A validated pulse: `amplitude` \[m/s²\], `period` \[s\].
    pub fn new(shape: PulseShape, amplitude: f64, period: f64) -> Result<Self, ModelError> {
        non_negative("amplitude", amplitude, "a finite number >= 0 [m/s^2]")?;
        positive("period", period, "a finite number > 0 [s]")?;
        Ok(Pulse {
            shape,
            amplitude,
            period,
        })
    }
}

impl GroundMotion for Pulse {
    #[inline]
    fn accel(&self, t: f64) -> f64 {
        if t < 0.0 || t > self.end_time() {
            return 0.0;
        }
        let w = 2.0 * PI / self.period;
        match self.shape {
            PulseShape::Sine => self.amplitude * (w * t).sin(),
            PulseShape::Cosine => self.amplitude * (w * t).cos(),
            PulseShape::Ricker => {
                let x = PI * (t - 2.0 * self.period) / self.period;
                self.amplitude * (1.0 - 2.0 * x * x) * (-x * x).exp()
            }
        }
    }
    fn end_time(&self) -> f64 {
        match self.shape {
            PulseShape::Sine | PulseShape::Cosine => self.period,
            PulseShape::Ricker => 4.0 * self.period,
        }
    }
    /// The end of a one-sine (a jump of the slope) or one-cosine pulse (a jump from A to 0);
    /// the Ricker pulse is smooth to 1e-15 A.
    fn next_discontinuity(&self, t: f64) -> f64 {
        match self.shape {
            PulseShape::Sine | PulseShape::Cosine => super::stop_after(t, self.period),
            PulseShape::Ricker => f64::INFINITY,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ricker_peaks_at_its_centre_and_starts_at_rest() {
        let p = Pulse::new(PulseShape::Ricker, 2.0, 0.5).unwrap();
        assert_eq!(p.accel(1.0), 2.0);
        assert!(p.accel(0.0).abs() < 1e-14);
        assert!(p.accel(2.0).abs() < 1e-14);
        // The Ricker wavelet's zero crossings are at t0 ± T/(π√2).
        let z = 1.0 + 0.5 / (PI * 2f64.sqrt());
        assert!(p.accel(z).abs() < 1e-14);
    }

    #[test]
    fn every_shape_parses_back_from_its_name() {
        for s in PulseShape::ALL {
            assert_eq!(s.name().parse::<PulseShape>(), Ok(s));
        }
        // The message the command line shows for `--pulse bogus,...`.
        let e = "bogus".parse::<PulseShape>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "unknown pulse shape `bogus`: expected sine, cosine or ricker"
        );
    }

    #[test]
    fn sine_pulse_is_one_cycle() {
        let p = Pulse::new(PulseShape::Sine, 1.0, 0.4).unwrap();
        assert!((p.accel(0.1) - 1.0).abs() < 1e-15);
        assert_eq!(p.accel(0.41), 0.0);
    }
}
