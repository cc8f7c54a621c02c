//! The exact energy test of the `fall` criterion: with the ground at rest for good, the
//! free rotation conserves E = ½θ̇² + V(q) (q = |θ|) between impacts, and V has its only
//! maximum at q = α (nonlinear law: V = A_g sin q + B_g(cos q − 1), V′ = 0 at tan q = b/y_c;
//! Housner: V = p²(αq − q²/2)). So, without integrating the fall, a rocking state overturns
//! if and only if
//!
//! * q ≥ α and it moves outward (q̇ ≥ 0), or inward without the energy to pass back over
//!   the maximum (E ≤ V(α)); or
//! * q < α and it moves outward (q̇ > 0) with E ≥ V(α).
//!
//! Otherwise it comes back to θ = 0, where an impact only removes energy. The constant-
//! moment law (Eq. 5) has no maximum: V = a q grows without end, and a structure under it
//! always comes back once the ground is at rest.

use super::{Phase, State, System, TrigCache};
use crate::model::Law;

impl System {
    /// Whether the rocking state `st` overturns with the ground at rest from now on (the
    /// test above). `false` for any other phase and for the linear law.
    #[inline]
    pub(crate) fn falls_for_good(&self, st: &State, trig: &TrigCache) -> bool {
        let Phase::Rock(side) = st.phase else {
            return false;
        };
        let rot = &self.rotation;
        if rot.law == Law::Linear {
            return false;
        }
        let sigma = side.sigma();
        let (q, qdot) = (sigma * st.q[0], sigma * st.qd[0]);
        let beyond = q >= self.alpha;
        if !beyond && qdot <= 0.0 {
            return false;
        }
        if beyond && qdot >= 0.0 {
            return true;
        }
        let v = match rot.law {
            Law::Housner => rot.p2 * (rot.alpha * q - 0.5 * q * q),
            _ => {
                let (s, c) = trig.sin_cos(q);
                rot.gravity_cos_coeff * s + rot.gravity_sin_coeff * (c - 1.0)
            }
        };
        let e = 0.5 * qdot * qdot + v;
        let v_alpha = rot.energy(self.alpha, 0.0);
        if beyond {
            e <= v_alpha
        } else {
            e >= v_alpha
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::Side;
    use crate::model::{Analysis, Kind, Structure};
    use crate::samples;

    fn block(law: Law) -> System {
        let a = Analysis {
            kind: Kind::Rigid,
            law,
            ..Analysis::default()
        };
        System::new(&Structure::Block(samples::block()), &a).unwrap()
    }

    fn rock(theta: f64, theta_dot: f64) -> State {
        State {
            phase: Phase::Rock(Side::of(theta)),
            q: [theta, 0.0],
            qd: [theta_dot, 0.0],
        }
    }

    /// The speed at θ = 0 that just reaches α is √(2V(α)) (energy conservation): a hair
    /// above falls, a hair below comes back, on either side and for both laws with a
    /// maximum; beyond α the state falls unless it moves inward with more than V(α).
    #[test]
    fn the_energy_test_splits_at_the_potential_of_alpha() {
        for law in [Law::Nonlinear, Law::Housner] {
            let s = block(law);
            let t = TrigCache::default();
            let a = s.alpha();
            let w = (2.0 * s.rocking_energy(a, 0.0)).sqrt();
            for sigma in [1.0, -1.0] {
                let near0 = sigma * 1e-12;
                assert!(s.falls_for_good(&rock(near0, sigma * w * (1.0 + 1e-9)), &t), "{law:?}");
                assert!(!s.falls_for_good(&rock(near0, sigma * w * (1.0 - 1e-9)), &t), "{law:?}");
                assert!(
                    !s.falls_for_good(&rock(near0, -sigma * 10.0 * w), &t),
                    "inward never falls below α"
                );
                assert!(s.falls_for_good(&rock(sigma * a * 1.01, 0.0), &t), "at rest beyond α");
                assert!(
                    !s.falls_for_good(&rock(sigma * a * 1.01, -sigma * 2.0 * w), &t),
                    "inward, enough energy"
                );
            }
        }
        // The constant-moment law has no maximum: never by the energy test.
        let s = block(Law::Linear);
        assert!(!s.falls_for_good(&rock(0.5, 100.0), &TrigCache::default()));
    }
}
