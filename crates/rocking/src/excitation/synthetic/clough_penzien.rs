//! The Clough-Penzien filter (Clough & Penzien 1975): its parameters, the soils of
//! Der Kiureghian & Neuenhofer (1992), its two-sided spectrum and the decay rates of its
//! poles (see the parent module for the PSD convention).

use crate::error::{positive, ModelError};

/// The Clough-Penzien filter: a Kanai-Tajimi ground filter (ω_g, ζ_g) followed by a
/// second-order high-pass filter (ω_f, ζ_f).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CloughPenzien {
    /// Ground (Kanai-Tajimi) circular frequency ω_g \[rad/s\], finite, > 0.
    pub omega_g: f64,
    /// Ground damping ratio ζ_g \[-\], 0.01 ≤ ζ_g ≤ 10.
    pub zeta_g: f64,
    /// High-pass corner circular frequency ω_f \[rad/s\], finite, > 0.
    pub omega_f: f64,
    /// High-pass damping ratio ζ_f \[-\], 0.01 ≤ ζ_f ≤ 10.
    pub zeta_f: f64,
}

impl CloughPenzien {
    /// Firm soil of Der Kiureghian & Neuenhofer (1992): ωg = 15 rad/s, ζg = 0.6,
    /// ωf = 1.5 rad/s, ζf = 0.6.
    pub const FIRM_SOIL: CloughPenzien = CloughPenzien {
        omega_g: 15.0,
        zeta_g: 0.6,
        omega_f: 1.5,
        zeta_f: 0.6,
    };
    /// Medium soil of Der Kiureghian & Neuenhofer (1992): ωg = 10 rad/s, ζg = 0.4,
    /// ωf = 1.0 rad/s, ζf = 0.6.
    pub const MEDIUM_SOIL: CloughPenzien = CloughPenzien {
        omega_g: 10.0,
        zeta_g: 0.4,
        omega_f: 1.0,
        zeta_f: 0.6,
    };
    /// Soft soil of Der Kiureghian & Neuenhofer (1992): ωg = 5 rad/s, ζg = 0.2,
    /// ωf = 0.5 rad/s, ζf = 0.6.
    pub const SOFT_SOIL: CloughPenzien = CloughPenzien {
        omega_g: 5.0,
        zeta_g: 0.2,
        omega_f: 0.5,
        zeta_f: 0.6,
    };

    /// The two-sided power spectral density S(ω) [m²/s³, i.e. (m/s²)² per rad/s] at circular
    /// frequency `omega` \[rad/s\] (any finite value; S is even in ω) for white-noise intensity
    /// `s0` \[m²/s³\] (≥ 0), with ∫_{−∞}^{∞} S dω the variance of the acceleration [m²/s⁴].
    pub fn psd(&self, omega: f64, s0: f64) -> f64 {
        let w2 = omega * omega;
        let (g2, f2) = (self.omega_g * self.omega_g, self.omega_f * self.omega_f);
        let dg = 4.0 * self.zeta_g * self.zeta_g * g2 * w2;
        let df = 4.0 * self.zeta_f * self.zeta_f * f2 * w2;
        let kanai_tajimi = (g2 * g2 + dg) / ((g2 - w2) * (g2 - w2) + dg);
        let high_pass = w2 * w2 / ((f2 - w2) * (f2 - w2) + df);
        s0 * kanai_tajimi * high_pass
    }

    /// Checks every parameter: ω_g, ω_f finite and > 0 \[rad/s\]; ζ_g, ζ_f in [0.01, 10].
    pub fn validate(&self) -> Result<(), ModelError> {
        positive("omega_g", self.omega_g, "a finite number > 0 [rad/s]")?;
        damping("zeta_g", self.zeta_g)?;
        positive("omega_f", self.omega_f, "a finite number > 0 [rad/s]")?;
        damping("zeta_f", self.zeta_f)?;
        Ok(())
    }

    /// The slowest decay rate \[1/s\] of the four filter poles.
    pub(super) fn slowest_decay_rate(&self) -> f64 {
        decay_rate(self.omega_g, self.zeta_g).min(decay_rate(self.omega_f, self.zeta_f))
    }
}

impl Default for CloughPenzien {
    /// [`CloughPenzien::FIRM_SOIL`].
    fn default() -> Self {
        CloughPenzien::FIRM_SOIL
    }
}

fn damping(parameter: &'static str, zeta: f64) -> Result<(), ModelError> {
    if zeta.is_finite() && (0.01..=10.0).contains(&zeta) {
        Ok(())
    } else {
        Err(ModelError::out_of_range(
            parameter,
            zeta,
            "a damping ratio 0.01 <= zeta <= 10 [-]",
        ))
    }
}

/// The decay rate \[1/s\] of the slower pole of s² + 2ζωs + ω².
pub(super) fn decay_rate(omega: f64, zeta: f64) -> f64 {
    if zeta < 1.0 {
        zeta * omega
    } else {
        // ω(ζ − √(ζ²−1)) written without cancellation.
        omega / (zeta + (zeta * zeta - 1.0).sqrt())
    }
}
