//! The A-frame pier of Chen, Liao, Lee & Wang (2006): two inclined columns from the feet
//! at (±b, 0) to the apex (deck) at (0, h). Every derived constant of docs/model.md#constants.
//!
//! Notation: `R = √(h²+b²)`, `θcr = atan(b/h)`, `s = sin θcr = b/R`, `c = cos θcr = h/R`,
//! W the deck weight lumped at the apex, P the weight of **one** column (spread evenly
//! along it), `k = EA/R` the axial stiffness of one column.

use crate::error::{non_negative, positive, ModelError, Parameter};
use crate::units::DEFAULT_GRAVITY;

/// A-frame pier geometry, weights and column stiffness. SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct AFrame {
    /// Height h of the apex (deck) above the feet \[m\], finite, > 0.
    pub height: f64,
    /// Half-width b: horizontal distance from the axis to each foot, the rocking
    /// centre \[m\], finite, > 0.
    pub half_width: f64,
    /// Deck weight W, lumped at the apex \[N\], finite, > 0.
    pub deck_weight: f64,
    /// Weight P of one column \[N\], finite, >= 0.
    pub column_weight: f64,
    /// Axial stiffness k = EA/R of one column \[N/m\], finite, > 0, and stiff enough that the
    /// static shortening u_s = (W + P)/(2kc) is at most a tenth of R
    /// (docs/model.md#static-checks); `None` for a rigid frame (only the `rigid` analysis
    /// kind applies).
    pub column_stiffness: Option<f64>,
    /// Axial capacity P_cr of one column \[N\], finite, > N0 (the static column force),
    /// optional. It gives the P/P_cr and tension rows of Table II.
    pub column_capacity: Option<f64>,
    /// Gravitational acceleration g \[m/s²\], finite, > 0; default 9.81.
    pub gravity: f64,
}

impl AFrame {
    /// A rigid frame with g = 9.81 m/s², validated.
    pub fn new(height: f64, half_width: f64, deck_weight: f64, column_weight: f64) -> Result<Self, ModelError> {
        let f = AFrame {
            height,
            half_width,
            deck_weight,
            column_weight,
            column_stiffness: None,
            column_capacity: None,
            gravity: DEFAULT_GRAVITY,
        };
        f.validate()?;
        Ok(f)
    }

    /// The same frame with column stiffness `k = EA/R` \[N/m\], validated.
    pub fn with_stiffness(mut self, k: f64) -> Result<Self, ModelError> {
        self.column_stiffness = Some(k);
        self.validate()?;
        Ok(self)
    }

    /// The same frame with the column stiffness computed from E \[Pa\] and A \[m²\] as
    /// `k = EA/R`, validated.
    pub fn with_modulus_and_area(self, youngs_modulus: f64, area: f64) -> Result<Self, ModelError> {
        positive(
            Parameter::structure("youngs_modulus"),
            youngs_modulus,
            "a finite number > 0 [Pa]",
        )?;
        positive(Parameter::structure("column_area"), area, "a finite number > 0 [m^2]")?;
        let k = youngs_modulus * area / self.r();
        self.with_stiffness(k)
    }

    /// Checks every field against its documented range, then the columns under the static
    /// load (docs/model.md#static-checks: a shortening u_s above a tenth of R, a capacity at
    /// or below N0, are refused).
    pub fn validate(&self) -> Result<(), ModelError> {
        positive(Parameter::structure("height"), self.height, "a finite number > 0 [m]")?;
        positive(
            Parameter::structure("half_width"),
            self.half_width,
            "a finite number > 0 [m]",
        )?;
        positive(
            Parameter::structure("deck_weight"),
            self.deck_weight,
            "a finite number > 0 [N]",
        )?;
        non_negative(
            Parameter::structure("column_weight"),
            self.column_weight,
            "a finite number >= 0 [N]",
        )?;
        // Gravity is given with the analysis (`[analysis]` of a model file).
        positive(
            Parameter::analysis("gravity"),
            self.gravity,
            "a finite number > 0 [m/s^2]",
        )?;
        if let Some(k) = self.column_stiffness {
            positive(Parameter::structure("column_stiffness"), k, "a finite number > 0 [N/m]")?;
        }
        if let Some(p) = self.column_capacity {
            positive(Parameter::structure("column_capacity"), p, "a finite number > 0 [N]")?;
        }
        // Each field in its range: what the static load does to the columns.
        super::static_load::check(self)
    }

    /// Column length R = √(h² + b²) \[m\].
    pub fn r(&self) -> f64 {
        self.height.hypot(self.half_width)
    }
    /// θcr = atan(b/h) \[rad\], the column inclination; the paper's normalising angle.
    pub fn theta_cr(&self) -> f64 {
        self.half_width.atan2(self.height)
    }
    /// s = sin θcr = b/R \[-\].
    pub fn sin_cr(&self) -> f64 {
        self.half_width / self.r()
    }
    /// c = cos θcr = h/R \[-\].
    pub fn cos_cr(&self) -> f64 {
        self.height / self.r()
    }
    /// Sticking (Ritz) mass Ms = (W + 2P/3)/g \[kg\] (Eq. 2).
    pub fn sticking_mass(&self) -> f64 {
        (self.deck_weight + 2.0 * self.column_weight / 3.0) / self.gravity
    }
    /// Earthquake load mass Ls = (W + P)/g \[kg\] (Eq. 2, right-hand side).
    pub fn load_mass(&self) -> f64 {
        (self.deck_weight + self.column_weight) / self.gravity
    }
    /// Total mass M = (W + 2P)/g \[kg\].
    pub fn total_mass(&self) -> f64 {
        (self.deck_weight + 2.0 * self.column_weight) / self.gravity
    }
    /// Rotational inertia about a foot, I_o = [(W + 2P/3)R² + 2Pb²]/g \[kg·m²\] (corrected).
    pub fn i_o(&self) -> f64 {
        let r = self.r();
        ((self.deck_weight + 2.0 * self.column_weight / 3.0) * r * r
            + 2.0 * self.column_weight * self.half_width * self.half_width)
            / self.gravity
    }
    /// Height of the centre of mass y_c = (W + P)h/(W + 2P) \[m\].
    pub fn y_c(&self) -> f64 {
        (self.deck_weight + self.column_weight) * self.height / (self.deck_weight + 2.0 * self.column_weight)
    }
    /// Distance from a foot to the centre of mass, R_cm = √(b² + y_c²) \[m\].
    pub fn r_cm(&self) -> f64 {
        self.half_width.hypot(self.y_c())
    }
    /// Slenderness of the centre of mass, α = atan(b/y_c) \[rad\]: the static overturning angle.
    pub fn alpha(&self) -> f64 {
        self.half_width.atan2(self.y_c())
    }
    /// Critical overturning moment OM_cr = (W + 2P)b \[N·m\].
    pub fn om_cr(&self) -> f64 {
        (self.deck_weight + 2.0 * self.column_weight) * self.half_width
    }
    /// Quasi-static uplift acceleration a_up = g(W + 2P)b/((W + P)h) = g tan α \[m/s²\].
    pub fn a_up(&self) -> f64 {
        self.gravity * self.om_cr() / ((self.deck_weight + self.column_weight) * self.height)
    }
    /// Rocking frequency parameter p = √(M g R_cm/I_o) \[rad/s\] (Housner's p of the frame).
    pub fn p(&self) -> f64 {
        (self.total_mass() * self.gravity * self.r_cm() / self.i_o()).sqrt()
    }
    /// Static column force at the foot end, N0 = (W + 2P)/(2c) \[N\].
    pub fn n0(&self) -> f64 {
        (self.deck_weight + 2.0 * self.column_weight) / (2.0 * self.cos_cr())
    }
    /// Axial mass of the rocking phase mv = (W + 4P/3)/g \[kg\] (Eq. 4b).
    pub fn axial_mass(&self) -> f64 {
        (self.deck_weight + 4.0 * self.column_weight / 3.0) / self.gravity
    }
    /// Axial load weight of the rocking phase Wv = W + 3P/2 \[N\] (corrected Eq. 4b).
    pub fn axial_weight(&self) -> f64 {
        self.deck_weight + 1.5 * self.column_weight
    }
    /// Horizontal sticking stiffness K1 = 2k s² \[N/m\]; `None` for a rigid frame.
    pub fn k1(&self) -> Option<f64> {
        let s = self.sin_cr();
        self.column_stiffness.map(|k| 2.0 * k * s * s)
    }
    /// Vertical sticking stiffness K2 = 2k c² \[N/m\]; `None` for a rigid frame.
    pub fn k2(&self) -> Option<f64> {
        let c = self.cos_cr();
        self.column_stiffness.map(|k| 2.0 * k * c * c)
    }
    /// Horizontal sticking circular frequency ω1 = √(K1/Ms) \[rad/s\].
    pub fn omega1(&self) -> Option<f64> {
        self.k1().map(|k1| (k1 / self.sticking_mass()).sqrt())
    }
    /// Vertical sticking circular frequency ω2 = √(K2/Ms) \[rad/s\].
    pub fn omega2(&self) -> Option<f64> {
        self.k2().map(|k2| (k2 / self.sticking_mass()).sqrt())
    }
    /// Axial circular frequency of the rocking phase ωv = √(k/mv) \[rad/s\].
    pub fn omega_v(&self) -> Option<f64> {
        self.column_stiffness.map(|k| (k / self.axial_mass()).sqrt())
    }
    /// Uplift deformation u_c = (W + 2P)/(2kc) = N0/k \[m\] (Eq. 3).
    pub fn u_c(&self) -> Option<f64> {
        self.column_stiffness.map(|k| self.n0() / k)
    }
    /// Apex (Ritz) static shortening u_s = (W + P)/(2kc) \[m\].
    pub fn u_s(&self) -> Option<f64> {
        let c = self.cos_cr();
        self.column_stiffness
            .map(|k| (self.deck_weight + self.column_weight) / (2.0 * k * c))
    }
    /// Elongation of a column that has just landed, hanging from the apex with zero foot
    /// force: v_land = Pc/(2k) \[m\].
    pub fn v_land(&self) -> Option<f64> {
        let c = self.cos_cr();
        self.column_stiffness.map(|k| self.column_weight * c / (2.0 * k))
    }
}

/// The ways to give an A-frame its column stiffness: `column_stiffness`, or
/// `youngs_modulus` and `column_area` (k = EA/R).
pub(crate) const STIFFNESS_GIVEN_BY: &[&[Parameter]] = &[
    &[Parameter::structure("column_stiffness")],
    &[
        Parameter::structure("youngs_modulus"),
        Parameter::structure("column_area"),
    ],
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Table I scaled model (docs/model.md#values).
    fn model() -> AFrame {
        AFrame::new(2.0, 0.2, 1.789e4, 171.2)
            .unwrap()
            .with_stiffness(1.12e8)
            .unwrap()
    }

    #[test]
    fn uplift_acceleration_is_g_tan_alpha() {
        // tan α = a_up/g (docs/model.md#constants): the moment of the weights about the pivot equals
        // that of the inertia forces at uplift. (Table I's values are checked once, in
        // rocking-io's tests/output.rs.)
        let f = model();
        let rel = crate::analysis::convergence::relative_change;
        assert!(rel(f.alpha().tan(), f.a_up() / f.gravity) < 1e-14);
    }

    #[test]
    fn rejects_out_of_range_values_with_the_parameter_name() {
        let e = AFrame::new(-2.0, 0.2, 1.0, 0.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "parameter `height` = -2 is out of range: expected a finite number > 0 [m]"
        );
        assert!(AFrame::new(2.0, 0.2, 1.0, -1.0).is_err());
        assert!(AFrame::new(2.0, f64::NAN, 1.0, 0.0).is_err());
    }
}
