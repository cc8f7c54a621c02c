//! The ground's acceleration at one instant as the equations take it: the horizontal
//! component alone (`f64`), or the horizontal and the vertical ones ([`Hv`]).
//!
//! The vertical component a_v (positive upward) enters every phase through the effective
//! gravity g' = g + a_v = λg, λ = 1 + a_v/g (docs/model.md#vertical). Without a vertical
//! component λ is the constant 1, which the compiler multiplies away: a run without one
//! computes nothing of it, and its results are the same bits as before it existed.

/// A ground acceleration at one instant \[m/s²\].
pub trait GroundAccel: Copy + std::fmt::Debug + PartialEq {
    /// Whether the vertical component is carried (a constant of the type).
    const VERTICAL: bool;
    /// The horizontal component ẍg \[m/s²\], positive towards +x.
    fn h(self) -> f64;
    /// The vertical component a_v \[m/s²\], positive upward; 0 without one.
    fn v(self) -> f64;
    /// λ = g'/g = 1 + a_v/g \[-\], given 1/g \[s²/m\]: exactly 1 without a vertical component.
    fn lambda(self, inv_g: f64) -> f64;
}

impl GroundAccel for f64 {
    const VERTICAL: bool = false;
    #[inline(always)]
    fn h(self) -> f64 {
        self
    }
    #[inline(always)]
    fn v(self) -> f64 {
        0.0
    }
    #[inline(always)]
    fn lambda(self, _inv_g: f64) -> f64 {
        1.0
    }
}

/// The horizontal and vertical ground accelerations at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Hv {
    /// ẍg \[m/s²\], positive towards +x.
    pub h: f64,
    /// a_v \[m/s²\], positive upward.
    pub v: f64,
}

impl GroundAccel for Hv {
    const VERTICAL: bool = true;
    #[inline(always)]
    fn h(self) -> f64 {
        self.h
    }
    #[inline(always)]
    fn v(self) -> f64 {
        self.v
    }
    #[inline(always)]
    fn lambda(self, inv_g: f64) -> f64 {
        1.0 + self.v * inv_g
    }
}
