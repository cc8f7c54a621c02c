//! A bound on the two deck peaks of a rigid rocking row, so that a run whose observer keeps
//! no rows can skip the rows that provably raise neither (docs/model.md#outputs).
//!
//! A rigid structure rocking on side σ has, with R the distance from the foot to the
//! reference point and φ = φ0 − σθ its angle, the deck acceleration ẍg + R(θ̈ cos φ +
//! σθ̇² sin φ) and the deck displacement u1 = σ(b − R sin φ). A sine or a cosine changes by
//! no more than its angle, so from an anchor φa = φ0 − xa where they were evaluated, with
//! Δ = |σθ − xa|:
//!
//! - |deck acceleration| ≤ |ẍg + R(θ̈ cos φa + σθ̇² sin φa)| + R(|θ̈| + θ̇²)Δ,
//! - |u1| ≤ |b − R sin φa| + RΔ.
//!
//! Each side adds [`ROUNDING`] times its terms' magnitudes for the rounding of the row and of
//! the anchor (each within a few 1e-16 of them), so a row the bound calls below a peak is
//! below it in floating point too, and skipping it leaves the peaks the same to the bit.

use super::{State, System};

/// The margin for rounding, relative to the magnitudes of the terms bounded.
const ROUNDING: f64 = 1e-12;

/// The anchor of the bound: where the rows were last built.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RigidRockingBound {
    /// σθ at the anchor, xa \[rad\]; NaN before the first, which bounds nothing.
    xa: f64,
    /// R cos φa \[m\].
    r_cos: f64,
    /// R sin φa \[m\].
    r_sin: f64,
    /// R \[m\].
    r: f64,
    /// The largest Δ \[rad\] for which the displacement's bound stays below its peak then.
    delta_disp: f64,
    /// R_cm cos φca, R_cm sin φca \[m\] of the centre of mass at the anchor, φca = α − xa.
    cm_cos: f64,
    cm_sin: f64,
    /// R_cm \[m\].
    cm_r: f64,
}

impl Default for RigidRockingBound {
    fn default() -> Self {
        RigidRockingBound {
            xa: f64::NAN,
            r_cos: 0.0,
            r_sin: 0.0,
            r: 0.0,
            delta_disp: 0.0,
            cm_cos: 0.0,
            cm_sin: 0.0,
            cm_r: 0.0,
        }
    }
}

impl RigidRockingBound {
    /// The anchor at σθ = `x` \[rad\] (sin and cos by libm), for the peak deck displacement
    /// `peak_disp` \[m\] reached so far.
    /// With `reactions`, the centre of mass's anchor for [`RigidRockingBound::reaction_below`]
    /// too (NaN otherwise: it is not asked).
    pub(crate) fn at(sys: &System, x: f64, peak_disp: f64, reactions: bool) -> Self {
        let sc = libm::sincos(x);
        let (sp, cp) = sys.ref_point_phi(sc);
        let (r, b) = (sys.ref_point_distance, sys.half_width);
        let disp_at_anchor = (b - r * sp).abs() + ROUNDING * (b + r);
        let (cm_cos, cm_sin, cm_r) = if reactions {
            let (sa, ca) = sys.reaction.cm_angle_sin_cos;
            let cm_r = sys.reaction.cm_distance;
            (cm_r * (ca * sc.1 + sa * sc.0), cm_r * (sa * sc.1 - ca * sc.0), cm_r)
        } else {
            (f64::NAN, f64::NAN, f64::NAN)
        };
        RigidRockingBound {
            xa: x,
            r_cos: r * cp,
            r_sin: r * sp,
            r,
            delta_disp: (peak_disp - disp_at_anchor) / r,
            cm_cos,
            cm_sin,
            cm_r,
        }
    }

    /// Whether the row's friction demand |H|/V is provably below `peak` \[-\] with V > 0
    /// (no lift-off), under ẍg = `ah` and g \[m/s²\] (no vertical motion): per unit mass
    /// H/M = ẍg + R_cm(θ̈ cos φc + σθ̇² sin φc) and V/M = g + R_cm(σθ̈ sin φc − θ̇² cos φc)
    /// (docs/model.md#reactions), each within R_cm(|θ̈| + θ̇²)Δ of its value at the anchor's φc.
    #[inline(always)]
    pub(crate) fn reaction_below(
        &self,
        (sigma, ah, g): (f64, f64, f64),
        state: &State,
        acc: &[f64; 2],
        peak: f64,
    ) -> bool {
        let delta = (sigma * state.q[0] - self.xa).abs();
        let (thd, thdd) = (state.qd[0], acc[0]);
        let thd2 = thd * thd;
        let spread = self.cm_r * (thdd.abs() + thd2) * (delta + ROUNDING);
        let h = (ah + thdd * self.cm_cos + sigma * thd2 * self.cm_sin).abs() + spread + ROUNDING * ah.abs();
        let v = g + sigma * thdd * self.cm_sin - thd2 * self.cm_cos - spread - ROUNDING * g;
        v > 0.0 && h < peak * v
    }

    /// Whether the row of `state` rocking on side σ = `sigma` under ẍg = `ag` \[m/s²\], with
    /// θ̈ = `acc[0]`, has a deck acceleration below `peak_accel` \[m/s²\] and a deck
    /// displacement below the peak the anchor was made for.
    #[inline(always)]
    pub(crate) fn below(&self, (sigma, ag): (f64, f64), state: &State, acc: &[f64; 2], peak_accel: f64) -> bool {
        let delta = (sigma * state.q[0] - self.xa).abs();
        let (thd, thdd) = (state.qd[0], acc[0]);
        let thd2 = thd * thd;
        let w = thdd.abs() + thd2;
        let at_anchor = ag + thdd * self.r_cos + sigma * thd2 * self.r_sin;
        let accel = at_anchor.abs() + self.r * w * (delta + ROUNDING) + ROUNDING * ag.abs();
        accel < peak_accel && delta < self.delta_disp
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{Phase, Side};
    use crate::model::{Analysis, Kind, Law, Structure};

    /// Wherever the bound calls a row below both peaks, the row built in full is below
    /// them: over a grid of states around several anchors on both sides, with the peaks
    /// 1e-6 above the anchor's own row (the bound's closest calls), which it calls below.
    #[test]
    fn a_row_called_below_is_below() {
        let frame = crate::samples::paper_model();
        let analysis = Analysis {
            kind: Kind::Rigid,
            law: Law::Linear,
            ..Analysis::default()
        };
        let sys = System::new(&Structure::AFrame(frame), &analysis).unwrap();
        for (side, sigma) in [(Side::Plus, 1.0), (Side::Minus, -1.0)] {
            for xa in [1e-4, 3e-3, 0.01, 0.05] {
                let row = |theta: f64, thd: f64, thdd: f64, ag: f64| {
                    let st = State {
                        phase: Phase::Rock(side),
                        q: [theta, 0.0],
                        qd: [thd, 0.0],
                    };
                    let s = sys.rigid_rocking_sample(sigma, (0.0, ag), &st, &[thdd, 0.0], libm::sincos(sigma * theta));
                    (st, s)
                };
                let (_, at) = row(sigma * xa, 0.1, -2.0, 1.5);
                let (peak_accel, peak_disp) = (at.deck_accel.abs() * (1.0 + 1e-6), at.u1.abs() * (1.0 + 1e-6));
                let bound = RigidRockingBound::at(&sys, xa, peak_disp, true);
                for i in -40..=40 {
                    let theta = sigma * (xa + i as f64 * 2.5e-5).max(0.0);
                    for (thd, thdd, ag) in [(0.1, -2.0, 1.5), (-0.3, 1.0, -0.5), (0.0, -2.0, 1.5), (0.12, -2.1, 1.6)] {
                        let (st, s) = row(theta, thd, thdd, ag);
                        let below = bound.below((sigma, ag), &st, &[thdd, 0.0], peak_accel);
                        // The anchor's own row is 1e-6 below the peaks, far beyond the
                        // bound's margin (1e-12 of |ẍg| + R|θ̈| + Rθ̇², and of b + R, where
                        // u1 ≥ 1e-4 R here): it must be called below.
                        if i == 0 && (thd, thdd, ag) == (0.1, -2.0, 1.5) {
                            assert!(below, "{xa} {sigma}");
                        }
                        if below {
                            assert!(s.deck_accel.abs() < peak_accel, "{theta} {thd} {thdd} {ag}");
                            assert!(s.u1.abs() < peak_disp, "{theta} {thd} {thdd} {ag}");
                        }
                    }
                }
            }
        }
    }
}
