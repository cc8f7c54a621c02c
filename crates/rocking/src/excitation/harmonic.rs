//! Harmonic ground acceleration ẍg(t) = A sin(2πft + φ) for 0 ≤ t ≤ duration, 0 after.

use super::GroundMotion;
use crate::error::{non_negative, positive, ModelError};

/// Harmonic ground acceleration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    /// Amplitude A \[m/s²\], finite, ≥ 0.
    pub amplitude: f64,
    /// Frequency f \[Hz\], finite, > 0.
    pub frequency: f64,
    /// Duration \[s\], finite, ≥ 0.
    pub duration: f64,
    /// Phase φ \[rad\], finite; default 0.
    pub phase: f64,
    phase_cycles: f64,
}

impl Harmonic {
    /// A validated harmonic: `amplitude` \[m/s²\], `frequency` \[Hz\], `duration` \[s\], `phase` \[rad\].
    pub fn new(amplitude: f64, frequency: f64, duration: f64, phase: f64) -> Result<Self, ModelError> {
        non_negative("amplitude", amplitude, "a finite number >= 0 [m/s^2]")?;
        positive("frequency", frequency, "a finite number > 0 [Hz]")?;
        non_negative("duration", duration, "a finite number >= 0 [s]")?;
        if !phase.is_finite() {
            return Err(ModelError::out_of_range("phase", phase, "a finite number [rad]"));
        }
        Ok(Harmonic {
            amplitude,
            frequency,
            duration,
            phase,
            phase_cycles: phase / std::f64::consts::TAU,
        })
    }
}

impl GroundMotion for Harmonic {
    #[inline]
    fn accel(&self, t: f64) -> f64 {
        if (0.0..=self.duration).contains(&t) {
            // Whole cycles are removed exactly before the sine: c − round(c) is exact, so the
            // argument's error is that of f·t alone (ulp(f t)), no larger than in ω t.
            let c = self.frequency * t + self.phase_cycles;
            // Adding and subtracting 1.5·2⁵² rounds to the nearest integer (|c| < 2⁵¹).
            const ROUND: f64 = 6_755_399_441_055_744.0;
            let whole = if c.abs() < 2.0e15 {
                (c + ROUND) - ROUND
            } else {
                c.round()
            };
            self.amplitude * libm::sin(std::f64::consts::TAU * (c - whole))
        } else {
            0.0
        }
    }
    fn end_time(&self) -> f64 {
        self.duration
    }
    /// The cut-off at `duration` (a jump of ẍg, or of its slope where the sine is 0 there).
    fn next_discontinuity(&self, t: f64) -> f64 {
        super::stop_after(t, self.duration)
    }
}
