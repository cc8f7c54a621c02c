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
//! Within a step σθ is used in place of |θ|, so the equations carry on smoothly past θ = 0
//! while an impact is being located.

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
    /// 1/g \[s²/m\] (Housner law).
    pub inv_g: f64,
}

impl Rotation {
    /// θ̈ \[rad/s²\] on side `sigma` (±1) at rotation `theta` \[rad\], for ground acceleration `ag`
    /// \[m/s²\]. `sc` is (sin q, cos q) with q = σθ, needed by the nonlinear law only.
    #[inline]
    pub fn accel(&self, sigma: f64, theta: f64, ag: f64, sc: (f64, f64)) -> f64 {
        self.accel_by(self.law, sigma, theta, ag, sc)
    }

    /// [`Rotation::accel`] by the law `law` (the structure's own): with `law` a constant, the
    /// loop compiled for it tests no law and computes only that law's terms.
    #[inline(always)]
    pub(crate) fn accel_by(&self, law: Law, sigma: f64, theta: f64, ag: f64, sc: (f64, f64)) -> f64 {
        match law {
            Law::Nonlinear => {
                let (s, c) = sc;
                -(sigma * (self.gravity_cos_coeff * c - self.gravity_sin_coeff * s)
                    + ag * (self.ground_cos_coeff * c + self.ground_sin_coeff * s))
            }
            Law::Linear => -(sigma * self.gravity_cos_coeff + ag * self.ground_cos_coeff),
            Law::Housner => -self.p2 * (sigma * (self.alpha - sigma * theta) + ag * self.inv_g),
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

    /// v̈ \[m/s²\] on side `sigma` for ground acceleration `ag` \[m/s²\], given (sin φ, cos φ).
    #[inline]
    pub fn accel(&self, sigma: f64, v: f64, vd: f64, ag: f64, phi: (f64, f64)) -> f64 {
        let (sp, cp) = phi;
        -(self.cv * vd + self.k * v + self.wv * cp - sigma * self.wv_over_g * ag * sp) * self.inv_mv
    }
}
