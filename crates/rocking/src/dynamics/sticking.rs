//! Sticking phase, Eq. (2): `Ms ü1 + C1 u̇1 + K1 u1 = −Ls ẍg`, `Ms ü2 + C2 u̇2 + K2 u2 = 0`.
//! With uplift disabled the same equations are the fixed-base (conventional) pier.

/// Constants of Eq. (2) (docs/model.md#sticking, docs/model.md#constants).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sticking {
    /// Ms = (W + 2P/3)/g \[kg\].
    pub ms: f64,
    /// Ls = (W + P)/g \[kg\].
    pub ls: f64,
    /// K1 = 2k s² \[N/m\].
    pub k1: f64,
    /// K2 = 2k c² \[N/m\].
    pub k2: f64,
    /// C1 = 2ζ1 Ms ω1 \[N·s/m\].
    pub c1: f64,
    /// C2 = 2ζ2 Ms ω2 \[N·s/m\].
    pub c2: f64,
    /// 1/Ms \[1/kg\].
    pub inv_ms: f64,
}

impl Sticking {
    /// (ü1, ü2) \[m/s²\] for ground acceleration `ag` \[m/s²\].
    #[inline]
    pub fn accel(&self, ag: f64, q: &[f64; 2], qd: &[f64; 2]) -> [f64; 2] {
        [
            -(self.ls * ag + self.c1 * qd[0] + self.k1 * q[0]) * self.inv_ms,
            -(self.c2 * qd[1] + self.k2 * q[1]) * self.inv_ms,
        ]
    }
}
