//! Physical bounds of a run: a state that leaves them stops the run with
//! [`SimError::OutOfBounds`] instead of producing a result.
//!
//! Three bounds, checked at every grid step on the state already computed (a few
//! comparisons, no trigonometry):
//!
//! * **energy**, as a speed. Driven by the ground from rest, a linear oscillator's energy
//!   obeys d√E/dt ≤ |ẍg|·√(m/2), so its speed is at most S0 + ∫|ẍg|dt. The rigid rotation
//!   obeys the same with ½θ̇² ≤ E + c, c = max(0, −V) over the admitted angles and the
//!   ground's lever |∂θ̈/∂ẍg| ≤ β: R|θ̇| ≤ R√(2(E0 + c)) + Rβ∫|ẍg|dt. A vertical motion
//!   changes the energy at the rate θ̇·(a_v/g)·V′(q), with |V′|/g ≤ β_v, the gravity term's
//!   lever (docs/model.md#vertical-impact), so ∫(|ẍg| + |a_v|)dt takes the place of ∫|ẍg|dt.
//!   Impacts and uplifts do not add energy. The bound used is ten times S(t) = S0 + κ∫|a|dt,
//!   with κ = 2·max(1, Rβ, Rβ_v, Ls/Ms): an energy a hundred times above what the input can
//!   supply.
//! * **rotation**: σθ beyond the angle at which an event must have ended the phase
//!   (θ_ov, or π/2 for the `fall` criterion) by more than 1e-6 of it.
//! * **column forces**: a foot-end deformation beyond 1000 N0/k, a force of about
//!   1000 N0.

use crate::dynamics::{Phase, State, System};
use crate::error::SimError;
use crate::model::{Kind, Law};

/// Speed margin over S(t) \[-\] (energy margin 100).
const SPEED_MARGIN: f64 = 10.0;
/// Column force limit in units of the static force N0 \[-\].
const FORCE_MARGIN: f64 = 1000.0;
/// Relative tolerance on the rotation bound \[-\].
const ANGLE_TOLERANCE: f64 = 1e-6;

/// The compiled bounds of one system and initial state.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Bounds {
    /// σθ above this is out of bounds \[rad\].
    theta_max: f64,
    /// S0 \[m/s\].
    speed0: f64,
    /// κ \[-\].
    kappa: f64,
    /// R, the reference point's distance from a foot \[m\].
    r: f64,
    /// 1000 N0/k \[m\] (infinite for a rigid frame).
    disp_max: f64,
    /// sin θcr, cos θcr of the columns \[-\].
    s: f64,
    c: f64,
}

impl Bounds {
    /// The bounds of `sys` started from `initial`, with `theta_limit` \[rad\] the angle at
    /// which an event ends every rocking phase.
    pub fn new(sys: &System, initial: &State, theta_limit: f64) -> Self {
        let rot = &sys.rotation;
        let r = sys.ref_point_distance;
        let beta = match rot.law {
            Law::Nonlinear => rot.ground_cos_coeff.hypot(rot.ground_sin_coeff),
            Law::Linear => rot.ground_cos_coeff,
            Law::Housner => rot.p2 * rot.inv_g,
        };
        // The gravity term's lever on a_v: |∂θ̈/∂a_v| = |V′(q)|/g.
        let beta_v = match rot.law {
            Law::Nonlinear => rot.gravity_cos_coeff.hypot(rot.gravity_sin_coeff) * rot.inv_g,
            Law::Linear => rot.gravity_cos_coeff * rot.inv_g,
            Law::Housner => rot.p2 * rot.alpha * rot.inv_g,
        };
        let c = (-sys.rocking_energy(theta_limit, 0.0)).max(0.0);
        let e0 = if initial.phase.is_rocking() {
            sys.rocking_energy(initial.q[0], initial.qd[0])
        } else {
            0.0
        };
        let ls_over_ms = sys.sticking.map(|s| s.ls * s.inv_ms).unwrap_or(1.0);
        let (disp_max, s, cc) = match &sys.flex {
            Some(f) if sys.analysis().kind != Kind::Rigid => {
                (FORCE_MARGIN * f.n0 / f.k, f.sin_theta_cr, f.cos_theta_cr)
            }
            _ => (f64::INFINITY, 0.0, 0.0),
        };
        Bounds {
            theta_max: theta_limit * (1.0 + ANGLE_TOLERANCE),
            speed0: r * (2.0 * (e0 + c)).max(0.0).sqrt() + 1e-6,
            kappa: 2.0 * (r * beta).max(r * beta_v).max(ls_over_ms).max(1.0),
            r,
            disp_max,
            s,
            c: cc,
        }
    }

    /// Checks `st` at time `t` \[s\], after `impulse` = ∫|ẍg|dt \[m/s\] of ground motion: that
    /// it is finite, and within the bounds.
    #[inline(always)]
    pub fn check(&self, sys: &System, t: f64, st: &State, impulse: f64) -> Result<(), SimError> {
        let (q, qd) = (&st.q, &st.qd);
        // 0·x is ±0 for a finite x and NaN for ±∞ or NaN: one comparison for all four.
        if 0.0 * q[0] + 0.0 * q[1] + 0.0 * qd[0] + 0.0 * qd[1] != 0.0 {
            return Err(SimError::NonFinite {
                t,
                phase: st.phase.name(),
            });
        }
        let speed_max = SPEED_MARGIN * (self.speed0 + self.kappa * impulse);
        match st.phase {
            Phase::Rock(side) => {
                if side.sigma() * q[0] > self.theta_max {
                    return Err(self.error(
                        sys,
                        t,
                        st.phase,
                        "|theta| beyond the overturning angle without the event",
                    ));
                }
                if self.r * qd[0].abs() > speed_max {
                    return Err(self.error(sys, t, st.phase, "energy far above the work the ground can supply"));
                }
                if q[1].abs() > self.disp_max {
                    return Err(self.error(sys, t, st.phase, "column force beyond 1000 N0"));
                }
            }
            Phase::Stick => {
                if qd[0].abs().max(qd[1].abs()) > speed_max {
                    return Err(self.error(sys, t, st.phase, "energy far above the work the ground can supply"));
                }
                if q[0].abs() * self.s + q[1].abs() * self.c > self.disp_max {
                    return Err(self.error(sys, t, st.phase, "column force beyond 1000 N0"));
                }
            }
            Phase::Rest | Phase::Overturned => {}
        }
        Ok(())
    }

    /// The error for `bound`, with the likely cause: the phase's fastest mode against dt.
    #[cold]
    fn error(&self, sys: &System, t: f64, phase: Phase, bound: &str) -> SimError {
        let dt = sys.analysis().dt;
        let (mode, omega) = match (phase, &sys.axial, &sys.flex) {
            (Phase::Rock(_), Some(a), _) => ("axial", (a.k / a.mv).sqrt()),
            (Phase::Rock(_), None, _) => ("rocking", sys.rotation.p2.sqrt()),
            (_, _, Some(f)) => ("sticking", f.omega1.max(f.omega2)),
            _ => ("rocking", sys.rotation.p2.sqrt()),
        };
        let wdt = omega * dt;
        let cause = if wdt > 1.0 {
            format!("dt = {dt} s too large for the {mode} mode (omega*dt = {wdt:.2})")
        } else {
            format!("a model outside its range, or a missed event (omega*dt = {wdt:.2} for the {mode} mode)")
        };
        SimError::OutOfBounds {
            t,
            phase: phase.name(),
            bound: bound.to_string(),
            cause,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::Side;
    use crate::model::{Analysis, Structure};
    use crate::samples;

    fn sys(kind: Kind) -> System {
        let a = Analysis {
            kind,
            ..Analysis::default()
        };
        System::new(&Structure::AFrame(samples::paper_model()), &a).unwrap()
    }

    fn rock(q: [f64; 2], qd: [f64; 2]) -> State {
        State {
            phase: Phase::Rock(Side::Plus),
            q,
            qd,
        }
    }

    fn bound_of(r: Result<(), SimError>) -> String {
        match r {
            Err(SimError::OutOfBounds { bound, .. }) => bound,
            other => panic!("expected OutOfBounds, got {other:?}"),
        }
    }

    /// Each bound on a crafted state: θ past θ_ov, a speed above ten times what the ground
    /// can supply, a column force above 1000 N0; and a state just inside all three passes.
    #[test]
    fn each_bound_fires_on_a_crafted_state() {
        let s = sys(Kind::Flexible);
        let at_rest = State {
            phase: Phase::Stick,
            q: [0.0; 2],
            qd: [0.0; 2],
        };
        let b = Bounds::new(&s, &at_rest, s.overturn_angle());
        let th = s.overturn_angle();
        assert!(b.check(&s, 1.0, &rock([th, 0.0], [0.0, 0.0]), 0.0).is_ok());
        assert!(bound_of(b.check(&s, 1.0, &rock([th * 1.01, 0.0], [0.0; 2]), 0.0)).contains("overturning angle"));
        // Speed: R|θ̇| against 10 S(t); with ∫|ẍg|dt = 1 m/s the bound is 10(S0 + κ).
        let limit = SPEED_MARGIN * (b.speed0 + b.kappa) / s.ref_point_distance;
        assert!(b.check(&s, 1.0, &rock([0.0; 2], [0.99 * limit, 0.0]), 1.0).is_ok());
        assert!(bound_of(b.check(&s, 1.0, &rock([0.0; 2], [1.01 * limit, 0.0]), 1.0)).contains("energy"));
        // Column force: k|v| against 1000 N0.
        let f = s.flex.unwrap();
        let v = FORCE_MARGIN * f.n0 / f.k;
        assert!(b.check(&s, 1.0, &rock([0.0, 0.99 * v], [0.0; 2]), 0.0).is_ok());
        assert!(bound_of(b.check(&s, 1.0, &rock([0.0, 1.01 * v], [0.0; 2]), 0.0)).contains("column force"));
        let stick = State {
            phase: Phase::Stick,
            q: [1.01 * v / f.sin_theta_cr, 0.0],
            qd: [0.0; 2],
        };
        assert!(bound_of(b.check(&s, 1.0, &stick, 0.0)).contains("column force"));
    }
}
