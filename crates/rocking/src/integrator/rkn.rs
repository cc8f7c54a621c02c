//! Classical 4th-order Runge-Kutta-Nyström step (Kreyszig form) for second-order systems
//! `q̈ = f(t, q, q̇)` of fixed size N (docs/model.md#numerics):
//!
//! ```text
//! k1 = f(t,       q,                    q̇)
//! k2 = f(t + h/2, q + h q̇/2 + h² k1/8,  q̇ + h k1/2)
//! k3 = f(t + h/2, q + h q̇/2 + h² k1/8,  q̇ + h k2/2)
//! k4 = f(t + h,   q + h q̇ + h² k3/2,    q̇ + h k3)
//! q⁺ = q + h q̇ + h² (k1 + k2 + k3)/6
//! q̇⁺ = q̇ + h (k1 + 2k2 + 2k3 + k4)/6
//! ```
//!
//! It is exact for constant acceleration, 4th order in h, and stable for the undamped
//! oscillator up to ωh ≈ 2.6. It allocates nothing.

/// The end of one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step<const N: usize> {
    /// Positions q at t + h.
    pub q: [f64; N],
    /// Velocities q̇ at t + h.
    pub qd: [f64; N],
}

/// One RKN4 step of size `h` from `(t, q, qd)`, given `k1 = f(t, q, qd)` (which the caller
/// usually has from the end of the previous step). Calls `f` three times.
#[inline]
pub fn rkn4_step<const N: usize, F>(t: f64, h: f64, q: &[f64; N], qd: &[f64; N], k1: &[f64; N], f: &mut F) -> Step<N>
where
    F: FnMut(f64, &[f64; N], &[f64; N]) -> [f64; N],
{
    let mut qm = [0.0; N];
    let mut v = [0.0; N];
    for i in 0..N {
        qm[i] = q[i] + 0.5 * h * qd[i] + h * h * k1[i] / 8.0;
        v[i] = qd[i] + 0.5 * h * k1[i];
    }
    let k2 = f(t + 0.5 * h, &qm, &v);
    for i in 0..N {
        v[i] = qd[i] + 0.5 * h * k2[i];
    }
    let k3 = f(t + 0.5 * h, &qm, &v);
    let mut qe = [0.0; N];
    for i in 0..N {
        qe[i] = q[i] + h * qd[i] + 0.5 * h * h * k3[i];
        v[i] = qd[i] + h * k3[i];
    }
    let k4 = f(t + h, &qe, &v);
    let mut out = Step {
        q: [0.0; N],
        qd: [0.0; N],
    };
    let (h6, hh6) = (h / 6.0, h * h / 6.0);
    for i in 0..N {
        out.q[i] = q[i] + h * qd[i] + hh6 * (k1[i] + k2[i] + k3[i]);
        out.qd[i] = qd[i] + h6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    out
}

/// One RKN4 step of size `h` with the time dependence resolved by the caller: `mid(q, q̇)`
/// is f at t + h/2 and `end(q, q̇)` is f at t + h; `again(q, q̇, k2)` is f at t + h/2 for
/// k3, at the position of k2 (whose value k2 it is given, so that the components of f that
/// do not depend on q̇ can be reused). When `velocity_free` (f does not depend on q̇) k3
/// equals k2 and is not evaluated: the result is the same to the bit as that of
/// [`rkn4_step`], with two evaluations of f instead of three.
#[inline(always)]
pub fn rkn4_step_stages<const N: usize, M, A, E>(
    h: f64,
    (q, qd, k1): (&[f64; N], &[f64; N], &[f64; N]),
    (mid, again): (M, A),
    end: E,
    velocity_free: bool,
) -> Step<N>
where
    M: FnOnce(&[f64; N], &[f64; N]) -> [f64; N],
    A: FnOnce(&[f64; N], &[f64; N], &[f64; N]) -> [f64; N],
    E: FnOnce(&[f64; N], &[f64; N]) -> [f64; N],
{
    let mut qm = [0.0; N];
    let mut v = [0.0; N];
    for i in 0..N {
        qm[i] = q[i] + 0.5 * h * qd[i] + h * h * k1[i] / 8.0;
        v[i] = qd[i] + 0.5 * h * k1[i];
    }
    let k2 = mid(&qm, &v);
    let k3 = if velocity_free {
        k2
    } else {
        for i in 0..N {
            v[i] = qd[i] + 0.5 * h * k2[i];
        }
        again(&qm, &v, &k2)
    };
    let mut qe = [0.0; N];
    for i in 0..N {
        qe[i] = q[i] + h * qd[i] + 0.5 * h * h * k3[i];
        v[i] = qd[i] + h * k3[i];
    }
    let k4 = end(&qe, &v);
    let mut out = Step {
        q: [0.0; N],
        qd: [0.0; N],
    };
    let (h6, hh6) = (h / 6.0, h * h / 6.0);
    for i in 0..N {
        out.q[i] = q[i] + h * qd[i] + hh6 * (k1[i] + k2[i] + k3[i]);
        out.qd[i] = qd[i] + h6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn oscillator(omega: f64) -> impl FnMut(f64, &[f64; 1], &[f64; 1]) -> [f64; 1] {
        move |_t, q, _qd| [-omega * omega * q[0]]
    }

    #[test]
    fn exact_for_constant_acceleration() {
        // q̈ = a: q(h) = q0 + v0 h + a h²/2 exactly (docs/model.md#numerics).
        let mut f = |_t: f64, _q: &[f64; 1], _v: &[f64; 1]| [-0.75];
        let s = rkn4_step(0.0, 0.5, &[1.0], &[2.0], &[-0.75], &mut f);
        assert!((s.q[0] - (1.0 + 2.0 * 0.5 - 0.75 * 0.25 / 2.0)).abs() < 1e-15);
        assert!((s.qd[0] - (2.0 - 0.75 * 0.5)).abs() < 1e-15);
    }

    fn error_at_one_second(steps: usize) -> f64 {
        // q̈ = −ω²q, q(0) = 1, q̇(0) = 0: q(t) = cos ωt.
        let omega = 5.0;
        let h = 1.0 / steps as f64;
        let mut f = oscillator(omega);
        let (mut q, mut v) = ([1.0], [0.0]);
        for n in 0..steps {
            let k1 = f(n as f64 * h, &q, &v);
            let s = rkn4_step(n as f64 * h, h, &q, &v, &k1, &mut f);
            q = s.q;
            v = s.qd;
        }
        (q[0] - omega.cos()).abs()
    }

    #[test]
    fn fourth_order_convergence() {
        // Halving h divides the global error by 2⁴ = 16 for a 4th-order method; ±2 allowed.
        let e1 = error_at_one_second(100);
        let e2 = error_at_one_second(200);
        let ratio = e1 / e2;
        assert!((ratio - 16.0).abs() < 2.0, "ratio {ratio}");
    }

    #[test]
    fn stages_form_is_the_same_step_and_skips_k3_exactly() {
        // A velocity-free f (a pendulum): the two forms agree to the bit, k3 skipped or not.
        let f = |_t: f64, q: &[f64; 1], _v: &[f64; 1]| [-3.0 * q[0].sin()];
        let (q, v) = ([0.7], [-0.2]);
        let k1 = f(0.0, &q, &v);
        let a = rkn4_step(0.0, 0.01, &q, &v, &k1, &mut { f });
        for skip in [false, true] {
            let mid = (
                |q: &[f64; 1], v: &[f64; 1]| f(0.005, q, v),
                |q: &[f64; 1], v: &[f64; 1], _: &[f64; 1]| f(0.005, q, v),
            );
            let b = rkn4_step_stages(0.01, (&q, &v, &k1), mid, |q, v| f(0.01, q, v), skip);
            assert_eq!(a, b);
        }
    }
}
