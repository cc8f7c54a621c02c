//! Envelopes e(t) ≥ 0 with peak 1 that multiply the stationary noise: Saragoni & Hart (1974)
//! in the parametrisation of Boore (2003), and the trapezoid of Jennings, Housner & Tsai (1968).

use super::portable_math::{exp, ln};
use crate::error::{positive, ModelError};

/// A deterministic envelope e(t) ≥ 0 with peak value 1, multiplying the stationary noise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Envelope {
    /// Saragoni & Hart (1974) in the parametrisation of Boore (2003):
    /// e(t) = (t/t_p)^b · exp(b (1 − t/t_p)) for t ≥ 0, t_p = ε·t_η, with
    /// b = ln η / (1 − 1/ε − ln ε) so that the peak e(t_p) = 1 and e(t_η) = η.
    /// Default (Boore 2003): ε = 0.2, η = 0.05, t_η = the duration.
    SaragoniHart {
        /// Time of the peak as a fraction of t_η, ε \[-\], 0 < ε < 1.
        epsilon: f64,
        /// Envelope value at t_η, η \[-\], 0 < η < 1.
        eta: f64,
        /// The time at which the envelope has decayed to η, t_η \[s\], finite, > 0.
        t_eta: f64,
    },
    /// The trapezoidal envelope of Jennings, Housner & Tsai (1968): e(t) = (t/t₁)² for
    /// 0 ≤ t < t₁, 1 for t₁ ≤ t ≤ t₂, exp(−α (t − t₂)) for t > t₂.
    /// Default ([`Envelope::jennings`]), chosen here, not taken from their tables: build-up
    /// to 0.15 T, strong phase to 0.5 T, and α = 2 ln 20 / T so that e(T) = 0.05, as for
    /// the Saragoni-Hart default (T the duration).
    Jennings {
        /// End of the quadratic build-up t₁ \[s\], finite, > 0.
        t1: f64,
        /// End of the strong phase t₂ \[s\], finite, ≥ t₁.
        t2: f64,
        /// Decay rate α \[1/s\], finite, > 0.
        alpha: f64,
    },
}

impl Envelope {
    /// The default Saragoni-Hart envelope for a motion of `duration` T \[s\] (finite, > 0;
    /// checked by [`Envelope::validate`]): ε = 0.2,
    /// η = 0.05 (Boore 2003), t_η = T, so that the peak is at 0.2 T and e(T) = 0.05.
    pub fn saragoni_hart(duration: f64) -> Self {
        Envelope::SaragoniHart {
            epsilon: 0.2,
            eta: 0.05,
            t_eta: duration,
        }
    }

    /// The default Jennings envelope for a motion of `duration` T \[s\] (finite, > 0; checked
    /// by [`Envelope::validate`]): t₁ = 0.15 T,
    /// t₂ = 0.5 T, α = 2 ln 20 / T \[1/s\], so that e(T) = 0.05.
    pub fn jennings(duration: f64) -> Self {
        Envelope::Jennings {
            t1: 0.15 * duration,
            t2: 0.5 * duration,
            alpha: 2.0 * ln(20.0) / duration,
        }
    }

    /// Checks every parameter against the ranges documented on the variants.
    pub fn validate(&self) -> Result<(), ModelError> {
        match *self {
            Envelope::SaragoniHart { epsilon, eta, t_eta } => {
                open_unit("epsilon", epsilon)?;
                open_unit("eta", eta)?;
                positive("t_eta", t_eta, "a finite number > 0 [s]")?;
            }
            Envelope::Jennings { t1, t2, alpha } => {
                positive("t1", t1, "a finite number > 0 [s]")?;
                if !(t2.is_finite() && t2 >= t1) {
                    return Err(ModelError::out_of_range("t2", t2, "a finite number >= t1 [s]"));
                }
                positive("alpha", alpha, "a finite number > 0 [1/s]")?;
            }
        }
        Ok(())
    }

    /// The envelope e(t) \[-\] at time `t` \[s\]: 0 for t ≤ 0, peak value 1. Meaningful for
    /// validated parameters ([`Envelope::validate`]).
    pub fn value(&self, t: f64) -> f64 {
        if t <= 0.0 {
            return 0.0;
        }
        match *self {
            Envelope::SaragoniHart { epsilon, eta, t_eta } => {
                let b = ln(eta) / (1.0 - 1.0 / epsilon - ln(epsilon));
                let r = t / (epsilon * t_eta);
                // r^b e^{b(1−r)} = exp(b (ln r + 1 − r)); the exponent is ≤ 0.
                exp(b * (ln(r) + 1.0 - r))
            }
            Envelope::Jennings { t1, t2, alpha } => {
                if t < t1 {
                    (t / t1) * (t / t1)
                } else if t <= t2 {
                    1.0
                } else {
                    exp(-alpha * (t - t2))
                }
            }
        }
    }
}

fn open_unit(parameter: &'static str, value: f64) -> Result<(), ModelError> {
    if value.is_finite() && value > 0.0 && value < 1.0 {
        Ok(())
    } else {
        Err(ModelError::out_of_range(parameter, value, "a number 0 < x < 1 [-]"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn envelopes_peak_at_one_and_start_at_zero() {
        let t = 20.0;
        let sh = Envelope::saragoni_hart(t);
        assert_eq!(sh.value(0.0), 0.0);
        assert!((sh.value(0.2 * t) - 1.0).abs() < 1e-15);
        assert!((sh.value(t) - 0.05).abs() < 1e-14);
        assert!(sh.value(0.19 * t) < 1.0 && sh.value(0.21 * t) < 1.0);
        let j = Envelope::jennings(t);
        assert_eq!(j.value(0.0), 0.0);
        assert!((j.value(0.075 * t) - 0.25).abs() < 1e-15);
        assert_eq!(j.value(0.3 * t), 1.0);
        assert!((j.value(t) - 0.05).abs() < 1e-14);
    }
}
