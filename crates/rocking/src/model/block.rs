//! The Housner rectangular rigid block (Housner 1963): mass m, half-width b, half-height h,
//! rocking about its bottom corners at (±b, 0).

use crate::error::{positive, ModelError, Parameter};
use crate::units::DEFAULT_GRAVITY;

/// Rectangular rigid block. SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    /// Mass m \[kg\], finite, > 0.
    pub mass: f64,
    /// Half-width b \[m\], finite, > 0.
    pub half_width: f64,
    /// Half-height h \[m\], finite, > 0 (the centre of mass is at height h).
    pub half_height: f64,
    /// Gravitational acceleration g \[m/s²\], finite, > 0; default 9.81.
    pub gravity: f64,
}

impl Block {
    /// A block with g = 9.81 m/s², validated.
    pub fn new(mass: f64, half_width: f64, half_height: f64) -> Result<Self, ModelError> {
        let b = Block {
            mass,
            half_width,
            half_height,
            gravity: DEFAULT_GRAVITY,
        };
        b.validate()?;
        Ok(b)
    }

    /// Checks every field against its documented range.
    pub fn validate(&self) -> Result<(), ModelError> {
        positive(Parameter::structure("mass"), self.mass, "a finite number > 0 [kg]")?;
        positive(
            Parameter::structure("half_width"),
            self.half_width,
            "a finite number > 0 [m]",
        )?;
        positive(
            Parameter::structure("half_height"),
            self.half_height,
            "a finite number > 0 [m]",
        )?;
        // Gravity is given with the analysis (`[analysis]` of a model file).
        positive(
            Parameter::analysis("gravity"),
            self.gravity,
            "a finite number > 0 [m/s^2]",
        )?;
        Ok(())
    }

    /// Half-diagonal R = √(b² + h²) \[m\], corner to centre of mass.
    pub fn r(&self) -> f64 {
        self.half_width.hypot(self.half_height)
    }
    /// Slenderness α = atan(b/h) \[rad\].
    pub fn alpha(&self) -> f64 {
        self.half_width.atan2(self.half_height)
    }
    /// Rotational inertia about a corner, I_o = (4/3) m R² \[kg·m²\].
    pub fn i_o(&self) -> f64 {
        4.0 / 3.0 * self.mass * self.r() * self.r()
    }
    /// Frequency parameter p = √(m g R/I_o) = √(3g/(4R)) \[rad/s\].
    pub fn p(&self) -> f64 {
        (self.mass * self.gravity * self.r() / self.i_o()).sqrt()
    }
    /// Uplift acceleration of the exact law from rest, a_up = g tan α = g b/h \[m/s²\].
    pub fn a_up(&self) -> f64 {
        self.gravity * self.half_width / self.half_height
    }
    /// Critical overturning moment m g b \[N·m\].
    pub fn om_cr(&self) -> f64 {
        self.mass * self.gravity * self.half_width
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn housner_constants() {
        // docs/model.md#cf-housner-block: BLOCK α = 0.197395559849881, p = 2.68600489973417, to 1e-13.
        let b = Block::new(1000.0, 0.2, 1.0).unwrap();
        assert!((b.alpha() - 0.197395559849881).abs() < 1e-13);
        assert!((b.p() - 2.68600489973417).abs() / 2.686 < 1e-13);
        // p² = 3g/(4R) (Housner 1963).
        assert!((b.p().powi(2) - 3.0 * 9.81 / (4.0 * b.r())).abs() < 1e-12);
    }
}
