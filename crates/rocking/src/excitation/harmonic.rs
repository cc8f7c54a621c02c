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

/// sin(2πr) for |r| ≤ 1/2 \[cycles\]: the quarter cycles are removed exactly (4r and k/4
/// are exact, and so is r − k/4 by Sterbenz's lemma), so libm works on |2πr′| ≤ π/4 and
/// needs no argument reduction of its own.
#[inline(always)]
fn sin_cycles(r: f64) -> f64 {
    // Round to nearest by adding and subtracting 1.5·2⁵² (|4r| ≤ 2).
    const ROUND: f64 = 6_755_399_441_055_744.0;
    let k = (4.0 * r + ROUND) - ROUND;
    let x = std::f64::consts::TAU * (r - 0.25 * k);
    match k as i64 {
        0 => libm::sin(x),
        1 => libm::cos(x),
        -1 => -libm::cos(x),
        _ => -libm::sin(x),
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
            self.amplitude * sin_cycles(c - whole)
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

#[cfg(test)]
mod cycle_tests {
    use super::sin_cycles;

    /// The quarter-cycle reduction agrees with libm's sin(2πr) to 2 ulps of 1 (the two
    /// differ only in where the argument is rounded).
    #[test]
    fn sin_cycles_matches_libm() {
        let mut worst: f64 = 0.0;
        for i in 0..=100_000 {
            let r = -0.5 + i as f64 / 100_000.0;
            worst = worst.max((sin_cycles(r) - libm::sin(std::f64::consts::TAU * r)).abs());
        }
        assert!(worst < 4.5e-16, "{worst:e}");
    }
}
