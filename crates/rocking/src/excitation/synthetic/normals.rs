//! Standard normal numbers by Marsaglia's polar form of the Box-Muller transform
//! (Marsaglia & Bray 1964), from the uniform stream of [`super::stream`].

use super::portable_math::ln;
use super::stream::Uniforms;

/// N(0, 1) numbers: pairs (v₁, v₂) of uniforms on [−1, 1) are rejected unless
/// 0 < s = v₁² + v₂² < 1, else they give z = v₁·√(−2 ln s / s) and then z = v₂·√(−2 ln s / s),
/// in that order.
pub(super) struct Normals {
    uniforms: Uniforms,
    spare: Option<f64>,
}

impl Normals {
    /// The normals of the stream of `seed`.
    pub(super) fn new(seed: u64) -> Self {
        Normals {
            uniforms: Uniforms::new(seed),
            spare: None,
        }
    }

    /// The next N(0, 1) number.
    pub(super) fn next(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        loop {
            let v1 = self.uniforms.next();
            let v2 = self.uniforms.next();
            let s = v1 * v1 + v2 * v2;
            if s > 0.0 && s < 1.0 {
                let f = (-2.0 * ln(s) / s).sqrt();
                self.spare = Some(v2 * f);
                return v1 * f;
            }
        }
    }
}
