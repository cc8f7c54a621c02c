//! Rocking and overturning spectra of the rigid block against numbers found without the
//! library's loop: the quasi-static uplift limit, a separate integrator written here, and
//! the size effect.

use rocking::analysis::spectrum::{
    minimum, overturning_boundaries, rocking_spectrum, BlockOptions, Direction, PulseCase,
};
use rocking::excitation::{Pulse, PulseShape};
use rocking::model::OverturnAngle;

const G: f64 = 9.81;

fn grid(from: f64, to: f64, step: f64) -> Vec<f64> {
    let n = ((to - from) / step).round() as usize;
    (0..=n).map(|i| from + step * i as f64).collect()
}

fn options(criterion: OverturnAngle) -> BlockOptions {
    BlockOptions {
        overturn_angle: criterion,
        ..BlockOptions::default()
    }
}

/// The overturning criterion these tests use.
const CRITERION: OverturnAngle = OverturnAngle::Fall;

/// For long pulses (ωp/p → 0) the pulse is quasi-static: the block uplifts when the
/// ground acceleration reaches g·tanα (its static uplift value, Housner 1963) and, with
/// the acceleration held above it for many 1/p, it falls. So the minimum overturning
/// amplitude in units of g·tanα must approach 1 from above as ωp/p → 0.
#[test]
fn long_pulses_overturn_at_the_quasi_static_uplift_value() {
    let o = options(CRITERION);
    let mut previous = f64::INFINITY;
    for ratio in [0.4, 0.2, 0.1, 0.05] {
        let case = PulseCase {
            shape: PulseShape::Sine,
            alpha: 0.2,
            p: 2.0,
            ratio,
        };
        let b = overturning_boundaries(&case, &grid(0.9, 3.0, 0.05), 1e-4, &o).unwrap();
        let m = minimum(&b).expect("an overturning amplitude on the grid");
        eprintln!("ωp/p = {ratio}: minimum {m:.4} g·tanα");
        // Never below the uplift value: under it the block does not even lift.
        assert!(m > 1.0, "ωp/p = {ratio}: minimum {m} below g·tanα");
        // Decreasing towards it.
        assert!(m < previous, "ωp/p = {ratio}: {m} after {previous}");
        previous = m;
    }
    // At ωp/p = 0.05 the pulse is 126 times 1/p long: within 2 % of g·tanα.
    assert!(previous - 1.0 < 0.02, "ωp/p = 0.05: minimum {previous}");
}

/// The rigid block integrated here with the classical RK4 on (θ, θ̇), the exact law
/// θ̈ = −p²[σ sin(α − σθ) + (ẍg/g) cos(α − σθ)], σ the side, impacts found by bisecting the
/// step and θ̇ ← γθ̇ (γ = 1 − (3/2) sin²α), uplift from rest when |ẍg| > g·tanα.
///
/// With `fall`, the block is overturned when it lies on its side (σθ = π/2), or, the
/// ground at rest, when its energy e = θ̇²/(2p²) + cos(α − σθ) (potential at most 1, at
/// σθ = α) lets it go over: past α moving out, or past α moving in without e > 1 to come
/// back over the top, or short of α moving out with e ≥ 1. Without `fall`, it is
/// overturned when σθ reaches α. Either way it is safe when, the ground at rest, e < 1
/// short of α: it can never reach α again (impacts only take energy away).
fn overturns_rk4(alpha: f64, p: f64, pulse: &Pulse, steps_per_period: f64, fall: bool) -> bool {
    let gamma = 1.0 - 1.5 * alpha.sin().powi(2);
    let a_up = G * alpha.tan();
    let h = pulse.period / steps_per_period;
    let accel = |t: f64| rocking::excitation::GroundMotion::accel(pulse, t);
    let end = rocking::excitation::GroundMotion::end_time(pulse);
    // No step straddles the end of the pulse (below), and a step from its end on sees the
    // ground at rest: the one-cosine pulse jumps from A to 0 there.
    let f = |t: f64, after: bool, sigma: f64, th: f64, w: f64| {
        let x = alpha - sigma * th;
        let ag = if after { 0.0 } else { accel(t) };
        (w, -p * p * (sigma * x.sin() + ag / G * x.cos()))
    };
    let rk4 = |t: f64, sigma: f64, th: f64, w: f64, h: f64| {
        let after = t >= end;
        let (a1, b1) = f(t, after, sigma, th, w);
        let (a2, b2) = f(t + h / 2.0, after, sigma, th + h / 2.0 * a1, w + h / 2.0 * b1);
        let (a3, b3) = f(t + h / 2.0, after, sigma, th + h / 2.0 * a2, w + h / 2.0 * b2);
        let (a4, b4) = f(t + h, after, sigma, th + h * a3, w + h * b3);
        (
            th + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4),
            w + h / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4),
        )
    };
    let (mut t, mut th, mut w, mut sigma, mut resting) = (0.0, 0.0, 0.0, 1.0, true);
    while t < end + 60.0 / p {
        if resting {
            let a = accel(t + h);
            if a.abs() > a_up {
                // Uplift at the crossing of the threshold, found by bisection.
                let (mut lo, mut hi) = (t, t + h);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if accel(mid).abs() > a_up {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                (t, resting, sigma, th, w) = (hi, false, -a.signum(), 0.0, 0.0);
                continue;
            }
            t += h;
            if t > end {
                return false;
            }
            continue;
        }
        let h = if t < end && t + h > end { end - t } else { h };
        let (th1, w1) = rk4(t, sigma, th, w, h);
        if sigma * th1 < 0.0 {
            // Impact inside the step: bisect the step's fraction.
            let (mut lo, mut hi) = (0.0, h);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if sigma * rk4(t, sigma, th, w, mid).0 < 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            let (_, wi) = rk4(t, sigma, th, w, hi);
            (t, th, w, sigma) = (t + hi, 0.0, gamma * wi, -sigma);
            if w.abs() < 1e-9 {
                resting = true;
            }
            continue;
        }
        (t, th, w) = (if t < end && t + h >= end { end } else { t + h }, th1, w1);
        let (q, qdot) = (sigma * th, sigma * w);
        let e = w * w / (2.0 * p * p) + (alpha - q).cos();
        if (!fall && q >= alpha) || q >= std::f64::consts::FRAC_PI_2 {
            return true;
        }
        if t >= end {
            if q < alpha && e < 1.0 {
                return false;
            }
            if fall && ((q >= alpha && (qdot >= 0.0 || e <= 1.0)) || (q < alpha && qdot > 0.0 && e >= 1.0)) {
                return true;
            }
        }
    }
    panic!("undecided after {t} s");
}

/// The lowest amplitude at which `overturns` flips to true, bisected to `tol` from a scan.
fn first_boundary(grid: &[f64], tol: f64, overturns: impl Fn(f64) -> bool) -> f64 {
    let i = grid.iter().position(|&a| overturns(a)).expect("overturns on the grid");
    let (mut lo, mut hi) = (grid[i - 1], grid[i]);
    while hi - lo > tol {
        let mid = 0.5 * (lo + hi);
        if overturns(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The first boundary of the sine pulse at ωp/p = 3 against the separate integrator above
/// (a different method, a 4× finer step, its own scan and bisection).
#[test]
fn the_first_boundary_agrees_with_a_separate_integrator() {
    let (alpha, p, ratio): (f64, f64, f64) = (0.2, 2.0, 3.0);
    let case = PulseCase {
        shape: PulseShape::Sine,
        alpha,
        p,
        ratio,
    };
    let b = overturning_boundaries(&case, &grid(1.0, 8.0, 0.25), 1e-4, &options(CRITERION)).unwrap();
    let lib = minimum(&b).expect("a first overturning boundary");
    let own = first_boundary(&grid(1.0, 8.0, 0.25), 1e-5, |a| {
        let pulse = Pulse::new(PulseShape::Sine, a * G * alpha.tan(), case.period()).unwrap();
        overturns_rk4(alpha, p, &pulse, 2000.0, CRITERION == OverturnAngle::Fall)
    });
    eprintln!("ωp/p = {ratio}: first boundary {lib:.5} (library), {own:.5} (RK4 here); all: {b:?}");
    // The bisection's tolerance (1e-4) and the two integrators' errors.
    assert!((lib - own).abs() < 3e-4, "{lib} against {own}");
}

/// Non-monotonic overturning: under the one-cosine pulse at ωp/p = 3 (α = 0.2, p = 2)
/// the block overturns above a first amplitude, is safe again in an island above it, and
/// overturns again higher up (the two modes of Zhang & Makris 2001, after an impact and
/// without one). Every flip is reported, the directions alternate, and each one is where the
/// separate integrator above puts it.
#[test]
fn every_flip_is_reported_and_each_is_where_a_separate_integrator_puts_it() {
    let (alpha, p): (f64, f64) = (0.2, 2.0);
    let case = PulseCase {
        shape: PulseShape::Cosine,
        alpha,
        p,
        ratio: 3.0,
    };
    let b = overturning_boundaries(&case, &grid(1.0, 12.0, 0.1), 1e-4, &options(CRITERION)).unwrap();
    eprintln!("{b:?}");
    assert_eq!(b.len(), 3, "expected a safe island above the first boundary: {b:?}");
    assert_eq!(b[0].direction, Direction::Overturns);
    for w in b.windows(2) {
        assert_ne!(w[0].direction, w[1].direction);
        assert!(w[0].amplitude < w[1].amplitude);
    }
    for x in &b {
        let overturns = |a: f64| {
            let pulse = Pulse::new(PulseShape::Cosine, a * G * alpha.tan(), case.period()).unwrap();
            overturns_rk4(alpha, p, &pulse, 2000.0, CRITERION == OverturnAngle::Fall)
        };
        let (mut lo, mut hi) = (x.amplitude - 0.05, x.amplitude + 0.05);
        let above = overturns(hi);
        assert_ne!(overturns(lo), above, "no flip near {x:?}");
        assert_eq!(above, x.direction == Direction::Overturns, "{x:?}");
        while hi - lo > 1e-5 {
            let mid = 0.5 * (lo + hi);
            if overturns(mid) == above {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let own = 0.5 * (lo + hi);
        assert!((x.amplitude - own).abs() < 3e-4, "{x:?} against {own}");
    }
}

/// Housner's size effect: under the same pulse, a larger block of the same slenderness
/// (smaller p) needs a larger amplitude to overturn.
#[test]
fn a_larger_block_needs_a_larger_pulse() {
    let period = 1.0; // s
    let mut last = 0.0;
    for p in [3.0, 2.0, 1.5] {
        let case = PulseCase {
            shape: PulseShape::Sine,
            alpha: 0.2,
            p,
            ratio: std::f64::consts::TAU / (period * p),
        };
        let b = overturning_boundaries(&case, &grid(1.0, 20.0, 0.25), 1e-4, &options(CRITERION)).unwrap();
        let m = minimum(&b).unwrap();
        eprintln!("p = {p} rad/s (R = {:.3} m): minimum {m:.4} g·tanα", 0.75 * G / (p * p));
        assert!(m > last, "p = {p}: {m} after {last}");
        last = m;
    }
}

/// The rocking spectrum: below g·tanα the block does not lift (θ = 0 whatever p); a pulse
/// above the first overturning boundary of its (α, p) overturns it there.
#[test]
fn the_rocking_spectrum_marks_overturning() {
    let (alpha, p): (f64, f64) = (0.2, 2.0);
    let period = std::f64::consts::TAU / (3.0 * p);
    let o = options(CRITERION);
    let weak = Pulse::new(PulseShape::Sine, 0.99 * G * alpha.tan(), period).unwrap();
    let ps = [1.0, 2.0, 4.0];
    for pt in rocking_spectrum(alpha, &ps, &weak, period, &o).unwrap() {
        assert_eq!(pt.theta_max_over_alpha, 0.0);
        assert!(!pt.overturned);
        assert!((pt.size_r_m - 0.75 * G / (pt.p * pt.p)).abs() < 1e-12);
    }
    let case = PulseCase {
        shape: PulseShape::Sine,
        alpha,
        p,
        ratio: 3.0,
    };
    let first = minimum(&overturning_boundaries(&case, &grid(1.0, 8.0, 0.25), 1e-4, &o).unwrap()).unwrap();
    let below = Pulse::new(PulseShape::Sine, (first - 0.01) * G * alpha.tan(), period).unwrap();
    let above = Pulse::new(PulseShape::Sine, (first + 0.01) * G * alpha.tan(), period).unwrap();
    let b = rocking_spectrum(alpha, &[p], &below, period, &o).unwrap()[0];
    let a = rocking_spectrum(alpha, &[p], &above, period, &o).unwrap()[0];
    assert!(
        !b.overturned && b.theta_max_over_alpha > 0.0 && b.theta_max_over_alpha < 1.0,
        "{b:?}"
    );
    assert!(a.overturned, "{a:?}");
}

/// The spectrum of a model scaled in size is the spectrum of its (α, p): the sample block
/// (b = 0.2 m, h = 1 m, 1000 kg) scaled to each p behaves as the block of that (α, p),
/// whose mass does not enter the equations.
#[test]
fn a_scaled_model_has_the_spectrum_of_its_alpha_and_p() {
    use rocking::analysis::spectrum::rocking_spectrum_scaled;
    use rocking::model::{Analysis, Structure};
    let st = Structure::Block(rocking::samples::block());
    let o = options(CRITERION);
    let analysis = Analysis {
        overturn_angle: CRITERION,
        ..Analysis::default()
    };
    let pulse = Pulse::new(PulseShape::Sine, 0.3 * G, 0.5).unwrap();
    let ps = [1.0, 2.0, 3.0, 5.0];
    let a = rocking_spectrum_scaled(&st, &analysis, &ps, &pulse, 0.5).unwrap();
    let b = rocking_spectrum(st.alpha(), &ps, &pulse, 0.5, &o).unwrap();
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.overturned, y.overturned, "{x:?} {y:?}");
        assert!(
            (x.theta_max_over_alpha - y.theta_max_over_alpha).abs() < 1e-9,
            "{x:?} {y:?}"
        );
        assert!((x.size_r_m - y.size_r_m).abs() < 1e-12 * y.size_r_m, "{x:?} {y:?}");
    }
}
