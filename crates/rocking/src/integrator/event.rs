//! Location of an event inside a step: a root of a scalar event function g(τ) on the step
//! fraction τ ∈ [0, 1], given that g(0) ≤ 0 < g(1).
//!
//! Newton-Raphson on g (the paper's method) where the caller can give dg/dτ, kept inside
//! the bracket; regula falsi (Illinois) where it cannot; bisection whenever a step leaves the
//! bracket or fails to halve it. It always converges: the bracket [lo, hi] with
//! g(lo) ≤ 0 < g(hi) is kept and shrinks to the tolerance.
//!
//! With both end slopes known, the first candidate is the root of the cubic Hermite
//! interpolant of g through (0, g0, g0') and (1, g1, g1'), whose error is O(h⁴) in the step:
//! one Newton step from it lands within rounding of the root. A Newton step whose correction
//! is already small (|Δτ| ≤ √(tol/10), so that its own error is below tol/100) is aimed
//! tol/100 past the root, so that the next evaluation ends the search on the side where the
//! event has happened. The answer is a point with g(τ) > 0 whose root lies within `tol`
//! before it: the bracket's upper end `hi` once the bracket is narrower than `tol`, or
//! earlier a point where g > 0 and the Newton correction g/g' is in [0, tol/50]. A smooth
//! event is so located to within a few hundredths of `tol`, in two evaluations.

/// A located root.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Located<T> {
    /// Step fraction τ at which g > 0 first \[-\], in (0, 1].
    pub tau: f64,
    /// What the caller's function computed at `tau` (typically the state there).
    pub value: T,
    /// Number of evaluations of the function.
    pub evaluations: usize,
}

/// The root in (0, 1) of the cubic Hermite interpolant of g with g(0) = `g0` ≤ 0 < g(1) =
/// `g1` and slopes `m0`, `m1` \[1/τ\]: Halley's iteration on the cubic from the secant
/// point, kept in the bracket, until a correction is at most 1e-8 (Halley's error is cubic
/// in the last correction, so the root is then within 1e-24 times the cubic's curvature
/// constant), at most 4 times. It has one division a step, as Newton has, for the cube of
/// the error instead of its square: on the rocking runs, whose secant point is close, it
/// stops after two steps where Newton took its 4, and the divisions' latency in a row was
/// most of the location's start. Falls back to the secant point where the cubic
/// is not monotone enough.
fn hermite_root(g0: f64, m0: f64, g1: f64, m1: f64) -> f64 {
    let secant = g0 / (g0 - g1);
    if !(m0.is_finite() && m1.is_finite()) {
        return secant;
    }
    // H(τ) = g0 + m0 τ + c2 τ² + c3 τ³ with H(1) = g1, H'(1) = m1.
    let c2 = 3.0 * (g1 - g0) - 2.0 * m0 - m1;
    let c3 = 2.0 * (g0 - g1) + m0 + m1;
    let mut x = secant;
    for _ in 0..4 {
        let hx = g0 + x * (m0 + x * (c2 + x * c3));
        let dx = m0 + x * (2.0 * c2 + 3.0 * x * c3);
        let ddx = 2.0 * c2 + 6.0 * x * c3;
        let step = 2.0 * hx * dx / (2.0 * dx * dx - hx * ddx);
        let next = x - step;
        if !(next > 0.0 && next < 1.0) {
            return secant;
        }
        x = next;
        if step.abs() <= 1e-8 {
            break;
        }
    }
    x
}

/// Finds τ in (0, 1] with g(τ) > 0 and g(τ − tol) ≤ 0 (to within `tol`), given that
/// g(0) ≤ 0 < g(1). `eval(τ)` returns `(g(τ), dg/dτ or NaN, payload)`. `at_one` is the
/// payload at τ = 1 and its g and dg/dτ; `g0` and `dg0` are g and dg/dτ at τ = 0. Returns
/// `None` if the bracket is not valid or the function returns non-finite values.
pub fn locate<T: Copy, F>(g0: f64, dg0: f64, at_one: (f64, f64, T), tol: f64, mut eval: F) -> Option<Located<T>>
where
    F: FnMut(f64) -> (f64, f64, T),
{
    let (g1, dg1, p1) = at_one;
    if !(g0 <= 0.0 && g1 > 0.0 && g0.is_finite()) {
        return None;
    }
    let (mut lo, mut glo) = (0.0_f64, g0);
    let (mut hi, mut ghi, mut phi) = (1.0_f64, g1, p1);
    let mut evaluations = 0;
    // Widths of the last two brackets, to force a bisection when they do not halve.
    let mut widths = [f64::INFINITY, f64::INFINITY];
    // Illinois: halve the weight of an end that stays put twice in a row.
    let (mut stuck_lo, mut stuck_hi) = (0u32, 0u32);
    // A Newton correction this small lands within rounding of the root (quadratic convergence).
    let small = (0.1 * tol).sqrt();
    let mut cand = hermite_root(g0, dg0, g1, dg1);
    while hi - lo > tol && evaluations < 200 {
        if !(cand > lo && cand < hi) {
            cand = 0.5 * (lo + hi);
            if !(cand > lo && cand < hi) {
                break; // No float is left between the ends.
            }
        }
        let width = hi - lo;
        let x = cand;
        let (g, dg, p) = eval(x);
        evaluations += 1;
        if !g.is_finite() {
            return None;
        }
        let newton = if dg.is_finite() && dg != 0.0 { g / dg } else { f64::NAN };
        if g > 0.0 {
            (hi, ghi, phi) = (x, g, p);
            stuck_lo += 1;
            stuck_hi = 0;
            // Past the root, and Newton puts it within tol/50 behind: done.
            if newton >= 0.0 && newton <= 0.02 * tol {
                break;
            }
        } else {
            (lo, glo) = (x, g);
            stuck_hi += 1;
            stuck_lo = 0;
        }
        widths = [width, widths[0]];
        cand = f64::NAN;
        if hi - lo <= 0.5 * widths[1] || widths[1].is_infinite() {
            cand = x - newton;
            if newton.abs() <= small {
                // Aim tol/100 past the root, on the side where g > 0 (g rises through it).
                cand += 0.01 * tol * dg.signum();
            }
            if !(cand > lo && cand < hi) {
                let wl = if stuck_lo >= 2 { 0.5 } else { 1.0 };
                let wh = if stuck_hi >= 2 { 0.5 } else { 1.0 };
                let (a, b) = (glo * wl, ghi * wh);
                cand = (lo * b - hi * a) / (b - a);
            }
        }
    }
    Some(Located {
        tau: hi,
        value: phi,
        evaluations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn newton_locates_a_smooth_root_to_the_tolerance() {
        // g(τ) = τ² − 0.3: root at √0.3.
        let f = |t: f64| (t * t - 0.3, 2.0 * t, ());
        let r = locate(-0.3, 0.0, (0.7, 2.0, ()), 1e-14, f).unwrap();
        assert!(r.tau >= 0.3_f64.sqrt());
        assert!(r.tau - 0.3_f64.sqrt() <= 1e-14);
        assert!(r.evaluations < 15, "{}", r.evaluations);
    }

    #[test]
    fn converges_without_a_derivative() {
        // A step function: only bracketing can find it. g > 0 for τ > 0.123.
        let f = |t: f64| (if t > 0.123 { 1.0 } else { -1.0 }, f64::NAN, ());
        let r = locate(-1.0, f64::NAN, (1.0, f64::NAN, ()), 1e-13, f).unwrap();
        assert!(r.tau > 0.123 && r.tau - 0.123 <= 1e-13);
    }

    #[test]
    fn survives_a_wrong_derivative() {
        // A derivative of the wrong sign sends Newton out of the bracket: bisection takes over.
        let f = |t: f64| (t - 0.6, -1.0, ());
        let r = locate(-0.6, -1.0, (0.4, -1.0, ()), 1e-14, f).unwrap();
        assert!(r.tau > 0.6 && r.tau - 0.6 <= 1e-14);
    }

    #[test]
    fn a_smooth_event_in_a_short_step_takes_two_evaluations() {
        // g(τ) = −cos(ω(t0 + τh)) with ωh = 0.05, the root at ω(t0 + τh) = π/2. The cubic
        // Hermite start is within (ωh)⁴/384 ≈ 2e-8 of it, one Newton step from there within
        // rounding, and that step is aimed tol/2 past the root: the second evaluation ends it.
        let (w, h, t0) = (2.0, 0.025, 0.77);
        let g = |tau: f64| (-(w * (t0 + tau * h)).cos(), w * h * (w * (t0 + tau * h)).sin(), ());
        let (g0, d0, _) = g(0.0);
        let (g1, d1, _) = g(1.0);
        let tol = 1e-13 / h;
        let r = locate(g0, d0, (g1, d1, ()), tol, g).unwrap();
        let root = (std::f64::consts::FRAC_PI_2 / w - t0) / h;
        assert!(r.tau > root && r.tau - root <= tol, "{} vs {root}", r.tau);
        assert_eq!(r.evaluations, 2);
    }

    #[test]
    fn the_hermite_start_is_exact_for_a_cubic() {
        // g(τ) = (τ − 0.25)(τ² + 1) = τ³ − τ²/4 + τ − 1/4, a cubic, so its Hermite
        // interpolant is g itself: g(0) = −1/4, g'(0) = 1, g(1) = 3/2, g'(1) = 3 − 1/2 + 1.
        let root = hermite_root(-0.25, 1.0, 1.5, 3.5);
        assert!((root - 0.25).abs() < 1e-15, "{root}");
    }

    #[test]
    fn rejects_an_invalid_bracket() {
        assert!(locate(0.1, 1.0, (1.0, 1.0, ()), 1e-12, |t| (t, 1.0, ())).is_none());
    }
}
