//! Rocking phase: rigid rotation θ about one foot (corrected Eq. 4a, the paper's Eq. 5, or
//! Housner's first-order law) and the axial DOF v of the supporting leg (corrected Eq. 4b).
//!
//! With q = σθ = |θ|, `M R_cm` the static moment of the mass about the pivot and α the
//! slenderness of the centre of mass:
//!
//! * nonlinear: `θ̈ = −(M R_cm/I_o)[σ g sin(α−q) + ẍg cos(α−q)]`
//! * linear (Eq. 5): `I_o θ̈ = −σ(W+2P)b − (W+P)h ẍg/g` (the nonlinear law at q = 0)
//! * Housner: `θ̈ = −p²[σ(α−q) + ẍg/g]`, `p² = M g R_cm/I_o`
//! * axial: `mv v̈ + Cv v̇ + k v + Wv cos φ − σ Wv (ẍg/g) sin φ = 0`, φ = θcr − q
//!   (nonlinear) or θcr (linear).
//!
//! A vertical ground acceleration a_v scales every gravity term by λ = 1 + a_v/g
//! (docs/model.md#vertical-rocking): g becomes g' = g + a_v.
//!
//! Within a step σθ is used in place of |θ|, so the equations carry on smoothly past θ = 0
//! while an impact is being located.

use super::GroundAccel;
use crate::model::Law;

/// Constants of the rigid rotation, written so that the linear law is the nonlinear one
/// at q = 0 to the last bit (docs/model.md#rocking).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotation {
    /// The law.
    pub law: Law,
    /// A_g = M g b/I_o \[1/s²\]: the coefficient of σ cos q in the gravity term of
    /// `θ̈ = −σ(A_g cos q − B_g sin q) − ẍg (A_x cos q + B_x sin q)`
    /// (docs/model.md#rocking-nonlinear); also a, the constant-moment angular acceleration
    /// of the linear law (docs/model.md#rocking-linear).
    pub gravity_cos_coeff: f64,
    /// B_g = M g y_c/I_o \[1/s²\]: the coefficient of −σ sin q in the gravity term
    /// (docs/model.md#rocking-nonlinear).
    pub gravity_sin_coeff: f64,
    /// A_x = M y_c/I_o \[1/m\]: the coefficient of ẍg cos q in the ground term
    /// (docs/model.md#rocking-nonlinear); the whole ground term of the linear law.
    pub ground_cos_coeff: f64,
    /// B_x = M b/I_o \[1/m\]: the coefficient of ẍg sin q in the ground term
    /// (docs/model.md#rocking-nonlinear).
    pub ground_sin_coeff: f64,
    /// α \[rad\].
    pub alpha: f64,
    /// p² = M g R_cm/I_o \[1/s²\] (Housner law).
    pub p2: f64,
    /// 1/g \[s²/m\] (Housner law; λ = 1 + a_v/g of every law).
    pub inv_g: f64,
}

impl Rotation {
    /// θ̈ \[rad/s²\] on side `sigma` (±1) at rotation `theta` \[rad\], for ground acceleration `ag`
    /// \[m/s²\]. `sc` is (sin q, cos q) with q = σθ, needed by the nonlinear law only.
    #[inline]
    pub fn accel<A: GroundAccel>(&self, sigma: f64, theta: f64, ag: A, sc: (f64, f64)) -> f64 {
        self.accel_by(self.law, sigma, theta, ag, sc)
    }

    /// [`Rotation::accel`] by the law `law` (the structure's own): with `law` a constant, the
    /// loop compiled for it tests no law and computes only that law's terms.
    #[inline(always)]
    pub(crate) fn accel_by<A: GroundAccel>(&self, law: Law, sigma: f64, theta: f64, ag: A, sc: (f64, f64)) -> f64 {
        // σλ: λ = g'/g is the constant 1 without a vertical motion, multiplied away.
        let sl = sigma * ag.lambda(self.inv_g);
        let ah = ag.h();
        match law {
            Law::Nonlinear => {
                let (s, c) = sc;
                -(sl * (self.gravity_cos_coeff * c - self.gravity_sin_coeff * s)
                    + ah * (self.ground_cos_coeff * c + self.ground_sin_coeff * s))
            }
            Law::Linear => -(sl * self.gravity_cos_coeff + ah * self.ground_cos_coeff),
            Law::Housner => -self.p2 * (sl * (self.alpha - sigma * theta) + ah * self.inv_g),
        }
    }

    /// Mechanical energy per unit I_o [1/s²]: ½θ̇² + V(q), V the potential of the law's
    /// restoring moment (zero at θ = 0). Without ground motion and impacts it is a constant
    /// of the motion.
    pub fn energy(&self, theta: f64, theta_dot: f64) -> f64 {
        let q = theta.abs();
        let v = match self.law {
            Law::Nonlinear => self.gravity_sin_coeff * (q.cos() - 1.0) + self.gravity_cos_coeff * q.sin(),
            Law::Linear => self.gravity_cos_coeff * q,
            Law::Housner => self.p2 * (self.alpha * q - 0.5 * q * q),
        };
        0.5 * theta_dot * theta_dot + v
    }
}

/// Constants of the axial DOF of the supporting leg (flexible A-frame only;
/// docs/model.md#axial).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axial {
    /// mv = (W + 4P/3)/g \[kg\].
    pub mv: f64,
    /// Cv = 2ζv mv ωv \[N·s/m\].
    pub cv: f64,
    /// k = EA/R \[N/m\].
    pub k: f64,
    /// Wv = W + 3P/2 \[N\].
    pub wv: f64,
    /// s = sin θcr = b/R \[-\], θcr the columns' inclination (docs/model.md#conventions).
    pub sin_theta_cr: f64,
    /// c = cos θcr = h/R \[-\] (docs/model.md#conventions).
    pub cos_theta_cr: f64,
    /// Whether φ follows θ (nonlinear law) or stays θcr (linear law).
    pub nonlinear: bool,
    /// 1/mv \[1/kg\].
    pub inv_mv: f64,
    /// Wv/g \[kg\].
    pub wv_over_g: f64,
    /// 1/g \[s²/m\]: λ = 1 + a_v/g.
    pub inv_g: f64,
}

impl Axial {
    /// (sin φ, cos φ) with φ = θcr − q, given (sin q, cos q).
    #[inline]
    pub fn phi(&self, sc: (f64, f64)) -> (f64, f64) {
        if self.nonlinear {
            let (sq, cq) = sc;
            (
                self.sin_theta_cr * cq - self.cos_theta_cr * sq,
                self.cos_theta_cr * cq + self.sin_theta_cr * sq,
            )
        } else {
            (self.sin_theta_cr, self.cos_theta_cr)
        }
    }

    /// v̈ \[m/s²\] on side `sigma` for ground acceleration `ag` \[m/s²\], given (sin φ, cos φ):
    /// the weight term is λWv cos φ under a vertical motion (docs/model.md#vertical-rocking).
    #[inline]
    pub fn accel<A: GroundAccel>(&self, sigma: f64, v: f64, vd: f64, ag: A, phi: (f64, f64)) -> f64 {
        let (sp, cp) = phi;
        let wv = self.wv * ag.lambda(self.inv_g);
        -(self.cv * vd + self.k * v + wv * cp - sigma * self.wv_over_g * ag.h() * sp) * self.inv_mv
    }
}

#[cfg(test)]
mod tests {
    use crate::analysis::convergence::relative_change as rel;
    use crate::dynamics::test_frames::{system, MODEL, MODEL_WIDE};
    use crate::prelude::*;
    use crate::samples;
    use std::f64::consts::PI;

    /// Corrected Eq. 4b without ground motion: mv v̈ + k v + Wv cos φ = 0, mv = (W + 4P/3)/g,
    /// Wv = W + 3P/2. Held at θ = 0 (φ = θcr) the supporting leg vibrates about its static
    /// shortening v_eq = −Wv cos θcr/k at ωv = √(k/mv), fv = 39.1927 Hz (docs/model.md).
    /// Integrated here with a classical RK4 of the test's own over one period from
    /// v = v_eq + δ: v(T/4) = v_eq, v(T/2) = v_eq − δ, v(T) = v_eq + δ.
    #[test]
    fn eq_4b_axial_dof_vibrates_about_its_static_shortening_at_fv() {
        let sys = system(Kind::Flexible, Law::Nonlinear, samples::paper_model());
        let f = MODEL;
        let (_, c) = f.s_c();
        let mv = (f.w + 4.0 * f.p / 3.0) / f.g;
        let wv = f.w + 1.5 * f.p;
        let v_eq = -wv * c / f.k;
        let omega_v = (f.k / mv).sqrt();
        assert!(rel(omega_v / (2.0 * PI), 39.1927) < 2e-6);
        let vdd = |v: f64, vd: f64| sys.accel(Phase::Rock(Side::Plus), 0.0, &[0.0, v], &[0.0, vd])[1];
        // Equilibrium, to rounding of the gravity term against the stiffness term.
        assert!(vdd(v_eq, 0.0).abs() < 1e-9 * omega_v * omega_v * v_eq.abs());
        let delta = 0.1 * v_eq.abs();
        let period = 2.0 * PI / omega_v;
        let steps = 4000;
        let dt = period / steps as f64;
        let (mut v, mut vd) = (v_eq + delta, 0.0);
        let mut at = Vec::new();
        for i in 1..=steps {
            let k1 = (vd, vdd(v, vd));
            let k2 = (vd + 0.5 * dt * k1.1, vdd(v + 0.5 * dt * k1.0, vd + 0.5 * dt * k1.1));
            let k3 = (vd + 0.5 * dt * k2.1, vdd(v + 0.5 * dt * k2.0, vd + 0.5 * dt * k2.1));
            let k4 = (vd + dt * k3.1, vdd(v + dt * k3.0, vd + dt * k3.1));
            v += dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            vd += dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
            if i % (steps / 4) == 0 {
                at.push(v);
            }
        }
        // RK4 at ωv·dt = 2π/4000: phase error ~ (ωv dt)⁴/120 per step, ~1e-9·δ over a period.
        let tol = 1e-8 * delta;
        assert!((at[0] - v_eq).abs() < tol, "v(T/4) − v_eq = {:e}", at[0] - v_eq);
        assert!((at[1] - (v_eq - delta)).abs() < tol, "v(T/2) = {:e}", at[1]);
        assert!((at[2] - v_eq).abs() < tol, "v(3T/4) − v_eq = {:e}", at[2] - v_eq);
        assert!((at[3] - (v_eq + delta)).abs() < tol, "v(T) = {:e}", at[3]);
    }

    /// The printed Eq. 4a for θ > 0 (σ = +1, where its b sin θ equals the corrected b sin|θ|):
    /// I_o θ̈ + [(W + P/2) R sin(θcr − θ) + P(b cos θ + (R/2) sin(θcr − θ))]
    ///       + [(W + P/2) R cos(θcr − θ) + P(b sin θ + (R/2) cos(θcr − θ))] ẍg/g = 0,
    /// with the corrected I_o. The library's compact form −M R_cm[g sin(α − θ) + ẍg cos(α − θ)]/I_o
    /// agrees with it to rounding over 0 < θ < α and ground accelerations of either sign.
    #[test]
    fn eq_4a_corrected_agrees_with_the_printed_form_for_positive_theta() {
        let f = MODEL_WIDE;
        let sys = system(Kind::Rigid, Law::Nonlinear, samples::paper_model_wide());
        let tcr = (f.b / f.h).atan();
        let printed = |theta: f64, ag: f64| {
            let r = f.r();
            let gravity =
                (f.w + f.p / 2.0) * r * (tcr - theta).sin() + f.p * (f.b * theta.cos() + r / 2.0 * (tcr - theta).sin());
            let ground =
                (f.w + f.p / 2.0) * r * (tcr - theta).cos() + f.p * (f.b * theta.sin() + r / 2.0 * (tcr - theta).cos());
            -(gravity + ground * ag / f.g) / f.i_o()
        };
        let alpha = samples::paper_model_wide().alpha();
        let mut worst: f64 = 0.0;
        for i in 1..20 {
            let theta = alpha * i as f64 / 20.0;
            for ag in [-3.0, -0.5, 0.0, 0.7, 2.5] {
                let lib = sys.accel(Phase::Rock(Side::Plus), ag, &[theta, 0.0], &[0.3, 0.0])[0];
                let want = printed(theta, ag);
                // Absolute, against the scale of the terms (they cancel near the
                // quasi-static balance).
                let scale = f.w * f.r() * (1.0 + ag.abs() / f.g) / f.i_o();
                worst = worst.max((lib - want).abs() / scale);
            }
        }
        assert!(worst < 1e-14, "worst difference {worst:e} of the terms' scale");
        // For θ < 0 the corrected law is the mirror image (about O', with the ground reversed);
        // the printed b sin θ would not be.
        let theta = 0.5 * alpha;
        let plus = sys.accel(Phase::Rock(Side::Plus), 0.7, &[theta, 0.0], &[0.0, 0.0])[0];
        let minus = sys.accel(Phase::Rock(Side::Minus), -0.7, &[-theta, 0.0], &[0.0, 0.0])[0];
        assert!(rel(minus, -plus) < 1e-15);
    }
}
