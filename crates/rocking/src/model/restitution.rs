//! Coefficient of restitution γ = θ̇⁺/θ̇⁻ at an impact, for rigid-body rocking.

use crate::error::{ModelError, Parameter};

/// How the coefficient of restitution is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Restitution {
    /// Conservation of angular momentum about the new pivot: γ = 1 − 2Mb²/I_o (default;
    /// docs/model.md#restitution, Eq. 9 corrected). For a Housner block γ = 1 − 1.5 sin²α.
    /// It is ≤ 0 for squat structures (an A-frame with h ≲ b, a block with b/h ≥ √2): an
    /// impact then ends the rocking (docs/model.md#restitution-nonpositive).
    #[default]
    Momentum,
    /// The paper's Eq. (9) exactly as printed (A-frame only), to reproduce the paper; ≤ 0
    /// is treated as the momentum rule's ≤ 0 (docs/model.md#restitution-nonpositive).
    Paper,
    /// A given value \[-\], in (0, 1].
    Value(f64),
}

impl Restitution {
    /// A user value, checked to lie in (0, 1].
    pub fn value(gamma: f64) -> Result<Self, ModelError> {
        if gamma.is_finite() && gamma > 0.0 && gamma <= 1.0 {
            Ok(Restitution::Value(gamma))
        } else {
            Err(ModelError::out_of_range(
                Parameter::analysis("restitution"),
                gamma,
                "\"momentum\", \"paper\" or a number in (0, 1]",
            ))
        }
    }
}

/// What an impact does when the rule's γ is at or below 0, for a warning or a note
/// (docs/model.md#restitution-nonpositive).
pub const ENDS_ROCKING_NOTE: &str =
    "gamma <= 0: an impact ends the rocking (theta_dot after = 0: a flexible frame sticks at rest, a rigid one comes to rest)";

/// Whether a coefficient γ \[-\] from a rule (the momentum rule or the paper's Eq. 9) means
/// that an impact ends the rocking: γ ≤ 0, where angular momentum about the new pivot
/// cannot carry the rotation on about it (docs/model.md#restitution-nonpositive). A given
/// value is in (0, 1] and never does.
pub fn ends_rocking(gamma: f64) -> bool {
    gamma <= 0.0
}

/// γ = 1 − 2Mb²/I_o [-]: angular momentum about the new pivot is conserved for any
/// symmetric rigid body (docs/model.md#restitution). `m` \[kg\], `b` \[m\], `i_o` \[kg·m²\].
pub fn momentum(m: f64, b: f64, i_o: f64) -> f64 {
    1.0 - 2.0 * m * b * b / i_o
}

/// The paper's Eq. (9) as printed, with W the deck weight and P one column's weight \[N\],
/// h and b \[m\]:
/// `γ = [(W/P)((h/b)²−1) + (2/3)((h/b)²+1)] / [(W/P)((h/b)²+1) + (1/3)(2(h/b)²+8)]`,
/// multiplied through by P so that P = 0 is allowed.
pub fn paper_eq9(w: f64, p: f64, h: f64, b: f64) -> f64 {
    let r2 = (h / b) * (h / b);
    let num = w * (r2 - 1.0) + 2.0 / 3.0 * p * (r2 + 1.0);
    let den = w * (r2 + 1.0) + p / 3.0 * (2.0 * r2 + 8.0);
    num / den
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn momentum_rule_of_a_block_is_housners() {
        // Housner (1963): γ = 1 − 1.5 sin²α for a rectangular block.
        let (m, b, h) = (1000.0_f64, 0.2_f64, 1.0_f64);
        let r2 = b * b + h * h;
        let i_o = 4.0 / 3.0 * m * r2;
        let alpha = (b / h).atan();
        let g = momentum(m, b, i_o);
        assert!((g - (1.0 - 1.5 * alpha.sin().powi(2))).abs() < 1e-15);
        // docs/model.md#cf-housner-block: γ = 0.942307692307692.
        assert!((g - 0.942307692307692).abs() < 1e-15);
    }

    #[test]
    fn printed_eq9_of_the_prototype() {
        // docs/model.md#restitution: prototype printed Eq. 9 = 0.976563 (6 digits).
        let g = paper_eq9(6.7e6, 6.56e6, 100.0, 10.0);
        assert!((g - 0.976563).abs() < 5e-7);
    }

    #[test]
    fn momentum_rule_of_a_squat_frame_is_negative() {
        // The corrected Eq. 9 (docs/model.md#restitution) written out with r = h/b:
        // γ = [(W/P)(r² − 1) + (2/3)(r² − 2)] / [(W/P)(r² + 1) + (1/3)(2r² + 8)].
        // h = b (r = 1), W/P = 20: γ = (2/3)(−1) / (20·2 + 10/3) = −(2/3)/(130/3) = −1/65.
        let (w, p, h, b, g) = (2e6_f64, 1e5_f64, 1.0_f64, 1.0_f64, 9.81_f64);
        let m = (w + 2.0 * p) / g;
        let i_o = ((w + 2.0 * p / 3.0) * (h * h + b * b) + 2.0 * p * b * b) / g;
        let gamma = momentum(m, b, i_o);
        // Rounding of a few operations on O(1) numbers: 1e-15.
        assert!((gamma + 1.0 / 65.0).abs() < 1e-15, "γ = {gamma}");
        assert!(ends_rocking(gamma));
        // h = 0.5 m, b = 1 m (r = 1/2): [20(−3/4) + (2/3)(−7/4)] / [20(5/4) + (1/3)(8.5)]
        // = (−15 − 7/6)/(25 + 17/6) = (−97/6)/(167/6) = −97/167.
        let h = 0.5;
        let i_o = ((w + 2.0 * p / 3.0) * (h * h + b * b) + 2.0 * p * b * b) / g;
        assert!((momentum(m, b, i_o) + 97.0 / 167.0).abs() < 1e-15);
        // The slender paper model stays positive.
        assert!(!ends_rocking(0.979951));
    }

    #[test]
    fn momentum_rule_of_a_block_changes_sign_at_sin2_alpha_two_thirds() {
        // Housner: γ = 1 − 1.5 sin²α = 0 at b/h = √2 (sin²α = 2/3); h = b gives 1/4 > 0.
        let block = |b: f64, h: f64| {
            let m = 1000.0;
            momentum(m, b, 4.0 / 3.0 * m * (b * b + h * h))
        };
        assert!((block(1.0, 1.0) - 0.25).abs() < 1e-15);
        assert!(block(2f64.sqrt(), 1.0).abs() < 1e-15);
        assert!(ends_rocking(block(1.5, 1.0)));
        assert!(!ends_rocking(block(1.0, 1.0)));
    }

    #[test]
    fn user_values_are_range_checked() {
        assert!(Restitution::value(1.0).is_ok());
        assert!(Restitution::value(0.0).is_err());
        assert!(Restitution::value(1.5).is_err());
        assert!(Restitution::value(f64::NAN).is_err());
    }
}
