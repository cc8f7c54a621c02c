//! Overturning as the rocking literature defines it (`overturn_angle = "fall"`, the
//! default): published boundaries, an independent integrator, the flexible pier past α,
//! and the order of the integration across the excitation's jump.

use rocking::prelude::*;
use rocking::samples;
use std::f64::consts::{FRAC_PI_2, PI};
// The relative error |a − b|/|b|: the one helper of the test suites.
use rocking::analysis::convergence::relative_change as rel;

const G: f64 = 9.81;
const ALPHA: f64 = 0.25;
const P: f64 = 2.14;
/// The block's restitution (Zhang & Makris 2001 use 0.9 in Figs. 7–8).
const GAMMA: f64 = 0.9;

/// Zhang & Makris (2001)'s block: α = 0.25, p = 2.14 rad/s (R = 3g/(4p²)), γ = 0.9.
fn zm_block(law: Law, criterion: OverturnAngle, dt: f64) -> System {
    let r = 3.0 * G / (4.0 * P * P);
    let block = Block::new(1.0, r * ALPHA.sin(), r * ALPHA.cos()).unwrap();
    let a = Analysis {
        kind: Kind::Rigid,
        law,
        restitution: Restitution::Value(GAMMA),
        overturn_angle: criterion,
        dt,
        ..Analysis::default()
    };
    System::new(&Structure::Block(block), &a).unwrap()
}

/// A pulse of `shape`, ωp/p = `ratio`, amplitude `a` in units of αg.
fn pulse(shape: PulseShape, ratio: f64, a: f64) -> Pulse {
    Pulse::new(shape, a * ALPHA * G, 2.0 * PI / (ratio * P)).unwrap()
}

/// Whether the block overturns under the pulse (20 s of rest after it: a block that has
/// not overturned by then has come to rest or is rocking down).
fn overturns(sys: &System, ground: &dyn GroundMotion) -> bool {
    let s = simulate(sys, ground, Initial::AtRest, ground.end_time() + 20.0, &mut NoHistory).unwrap();
    matches!(s.outcome, Outcome::Overturned { .. })
}

/// The boundary in [lo, hi] where `f` changes value, by bisection to `tol` relative.
fn boundary(mut lo: f64, mut hi: f64, tol: f64, f: impl Fn(f64) -> bool) -> f64 {
    let at_lo = f(lo);
    assert_ne!(at_lo, f(hi), "no boundary in [{lo}, {hi}]");
    while hi - lo > tol * hi {
        let m = 0.5 * (lo + hi);
        if f(m) == at_lo {
            lo = m;
        } else {
            hi = m;
        }
    }
    0.5 * (lo + hi)
}

/// Zhang & Makris (2001), J. Eng. Mech. 127(5), Figs. 7–8: Housner's law, one-sine pulse
/// ωp/p = 5. The block first overturns at 3.0186 αg (an independent computation,
/// not the paper's), keeps overturning up to 6.318 αg, is safe from 6.33 to 7.17 αg and
/// overturns again from 7.1681 αg (their Eq. 47). Bisection to 1e-5, agreement to 1e-3.
#[test]
fn zhang_makris_one_sine_boundaries_with_fall() {
    let sys = zm_block(Law::Housner, OverturnAngle::Fall, 1e-3);
    let f = |a: f64| overturns(&sys, &pulse(PulseShape::Sine, 5.0, a));
    let first = boundary(2.9, 3.1, 1e-5, f);
    let safe_from = boundary(6.2, 6.33, 1e-5, f);
    let again = boundary(7.1, 7.3, 1e-5, f);
    eprintln!("Zhang-Makris with fall: {first:.5} {safe_from:.5} {again:.5}");
    assert!(rel(first, 3.0186) < 1e-3, "first boundary {first}");
    assert!(rel(safe_from, 6.318) < 1e-3, "end of the overturning band {safe_from}");
    assert!(rel(again, 7.1681) < 1e-3, "second boundary {again}");
    // Overturned just above the first boundary, safe inside the safe region.
    assert!(f(3.05) && f(6.3) && !f(6.5) && !f(7.1) && f(7.3));
}

/// With the conservative `alpha` criterion the safe region vanishes: the same scan
/// overturns throughout 3.019 to 7.6 αg (Zhang & Makris's safe region is reached only by
/// integrating past α).
#[test]
fn with_alpha_the_scan_overturns_throughout() {
    let sys = zm_block(Law::Housner, OverturnAngle::Alpha, 1e-3);
    let mut a = 3.019;
    while a <= 7.6 {
        assert!(
            overturns(&sys, &pulse(PulseShape::Sine, 5.0, a)),
            "alpha criterion, {a} αg"
        );
        a += 0.01;
    }
}

/// The nonlinear block (exact θ̈ = −p²[σ sin(α − σθ) + (ẍg/g) cos(α − σθ)]) under a
/// one-sine pulse ωp/p = 3, computed independently: classical RK4 on (θ, θ̇) with a step
/// ending at the pulse's end, uplift at the exact time A sin(ωp t) = g tan α, impacts located
/// by bisection of a re-integrated part-step, overturned when |θ| reaches π/2 (the fall is
/// integrated, no energy test). The first overturning amplitudes agree to 1e-4.
#[test]
fn nonlinear_first_boundary_matches_an_independent_integrator() {
    let sys = zm_block(Law::Nonlinear, OverturnAngle::Fall, 1e-3);
    let lib = boundary(1.0, 10.0, 1e-7, |a| overturns(&sys, &pulse(PulseShape::Sine, 3.0, a)));
    let own = boundary(1.0, 10.0, 1e-7, |a| independent_overturns(3.0, a));
    eprintln!("nonlinear, ωp/p = 3: library {lib:.7}, independent {own:.7}");
    assert!(rel(lib, own) < 1e-4, "{lib} vs {own}");
}

/// The independent computation of `nonlinear_first_boundary_matches_an_independent_integrator`.
fn independent_overturns(ratio: f64, a: f64) -> bool {
    let (wp, amp) = (ratio * P, a * ALPHA * G);
    let tp = 2.0 * PI / wp;
    let ag = |t: f64| if t <= tp { amp * (wp * t).sin() } else { 0.0 };
    let rhs = |t: f64, th: f64, sigma: f64| -> f64 {
        let x = ALPHA - sigma * th;
        -P * P * (sigma * x.sin() + ag(t) / G * x.cos())
    };
    // One RK4 step of h from (t, θ, θ̇) on side σ.
    let rk4 = |t: f64, y: (f64, f64), h: f64, sigma: f64| -> (f64, f64) {
        let f = |t: f64, y: (f64, f64)| (y.1, rhs(t, y.0, sigma));
        let k1 = f(t, y);
        let k2 = f(t + h / 2.0, (y.0 + h / 2.0 * k1.0, y.1 + h / 2.0 * k1.1));
        let k3 = f(t + h / 2.0, (y.0 + h / 2.0 * k2.0, y.1 + h / 2.0 * k2.1));
        let k4 = f(t + h, (y.0 + h * k3.0, y.1 + h * k3.1));
        (
            y.0 + h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0),
            y.1 + h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1),
        )
    };
    let up = G * ALPHA.tan();
    if amp <= up {
        return false;
    }
    // Uplift: ẍg > 0 pushes the block onto its left corner (θ < 0).
    let (mut t, mut y, mut sigma) = ((up / amp).asin() / wp, (0.0, 0.0), -1.0);
    let h = tp / 2000.0;
    let end = tp + 20.0;
    while t < end {
        // Steps of h, one of them ending at the pulse's end (a kink of ẍg).
        let hh = if t < tp - 1e-12 && t + h > tp { tp - t } else { h };
        let next = rk4(t, y, hh, sigma);
        if sigma * next.0 >= FRAC_PI_2 {
            return true;
        }
        if sigma * next.0 < 0.0 {
            // Impact inside the step: bisection on the part-step length.
            let (mut lo, mut hi) = (0.0, hh);
            while hi - lo > 1e-13 {
                let m = 0.5 * (lo + hi);
                if sigma * rk4(t, y, m, sigma).0 < 0.0 {
                    hi = m;
                } else {
                    lo = m;
                }
            }
            let at = rk4(t, y, hi, sigma);
            t += hi;
            y = (0.0, GAMMA * at.1);
            sigma = -sigma;
            if y.1.abs() < 1e-9 {
                return false;
            }
            continue;
        }
        t += hh;
        y = next;
    }
    false
}

/// The excitation's jumps are step boundaries: the one-cosine pulse jumps from A to 0 at
/// its end, off the grid here (T/dt not an integer). The overturning threshold of the
/// Housner block under it (ωp/p = 2) converges at fourth order in dt: the ratio of
/// successive differences as dt halves is 2⁴ = 16 (to 15 %); a loop that steps across
/// the jump is first order there and its error at the finest dt is 1e4 times larger.
#[test]
fn one_cosine_threshold_converges_at_fourth_order() {
    struct Hidden(Pulse);
    impl GroundMotion for Hidden {
        fn accel(&self, t: f64) -> f64 {
            self.0.accel(t)
        }
        fn end_time(&self) -> f64 {
            self.0.end_time()
        }
    }
    let tp = pulse(PulseShape::Cosine, 2.0, 1.0).period;
    let threshold = |n: f64, hide: bool| {
        let sys = zm_block(Law::Housner, OverturnAngle::Fall, tp / n);
        boundary(1.0, 20.0, 1e-14, |a| {
            let p = pulse(PulseShape::Cosine, 2.0, a);
            if hide {
                overturns(&sys, &Hidden(p))
            } else {
                overturns(&sys, &p)
            }
        })
    };
    let ns = [41.48, 82.96, 165.92, 331.84];
    let a: Vec<f64> = ns.iter().map(|&n| threshold(n, false)).collect();
    let ratio = (a[1] - a[2]) / (a[2] - a[3]);
    eprintln!("one-cosine thresholds {a:?}: ratio {ratio:.2}");
    assert!((ratio - 16.0).abs() < 0.15 * 16.0, "ratio {ratio}");
    let err = (a[2] - a[3]).abs();
    let hidden = (threshold(ns[2], true) - threshold(ns[3], true)).abs();
    assert!(hidden > 1e4 * err, "across the jump: {hidden} vs {err}");
}

/// The flexible pier past α (ARCHITECTURE.md, "Past α"): released at 0.9α and pushed by a
/// one-sine pulse (0.98 g, 0.5 s), it passes α and comes back. Past α it follows the same
/// equations as the rigid pier, whose θ it matches bit for bit (its θ equation does not
/// depend on v), no event fires at α, and it lands at θ = 0. summary.json's passage
/// agrees with the history: the first time lies between the last row below α and the
/// first above, the structure came back, and max |θ|/α is the history's.
#[test]
fn the_flexible_pier_passes_alpha_and_comes_back() {
    let frame = Structure::AFrame(samples::paper_model());
    let ground = Pulse::new(PulseShape::Sine, 0.98 * G, 0.5).unwrap();
    let run = |kind, criterion| {
        let a = Analysis {
            kind,
            overturn_angle: criterion,
            dt: 2.5e-4,
            ..Analysis::default()
        };
        let sys = System::new(&frame, &a).unwrap();
        let mut h = History::default();
        let s = simulate(
            &sys,
            &ground,
            Initial::Free {
                theta0: 0.9 * sys.alpha(),
            },
            3.0,
            &mut h,
        )
        .unwrap();
        (sys, s, h)
    };
    let (sys, s, h) = run(Kind::Flexible, OverturnAngle::Fall);
    let (_, sr, hr) = run(Kind::Rigid, OverturnAngle::Fall);
    let alpha = sys.alpha();
    assert_eq!(s.outcome, Outcome::EndOfExcitation);
    let beyond = h.samples.iter().position(|x| x.theta.abs() > alpha).expect("passes α");
    let t_first = s.alpha.first_time_s.unwrap();
    assert!(h.samples[beyond - 1].t <= t_first && t_first <= h.samples[beyond].t);
    let back = h.samples[beyond..]
        .iter()
        .position(|x| x.theta.abs() < alpha)
        .expect("comes back");
    assert!(s.alpha.came_back);
    let landing = h.events.iter().find(|e| e.t > t_first).unwrap();
    assert_eq!(
        landing.kind,
        EventKind::Impact,
        "the next event after α is a landing at θ = 0"
    );
    assert!(landing.t >= h.samples[beyond + back].t);
    let max_hist = h.samples.iter().map(|x| x.theta.abs()).fold(0.0, f64::max);
    let max_ext = h.extrema.iter().map(|x| x.1.abs()).fold(max_hist, f64::max);
    assert!(rel(s.alpha.max_theta_over_alpha, max_ext / alpha) < 1e-15);
    // The rigid pier: the same θ, row by row, up to the landing.
    for (x, y) in h.samples.iter().zip(&hr.samples).take_while(|(x, _)| x.t < landing.t) {
        assert_eq!((x.t, x.theta, x.theta_dot), (y.t, y.theta, y.theta_dot));
    }
    assert_eq!(s.alpha.first_time_s, sr.alpha.first_time_s);
    // The conservative criterion stops the same run when it reaches α.
    let (_, sa, _) = run(Kind::Flexible, OverturnAngle::Alpha);
    let Outcome::Overturned { t } = sa.outcome else {
        panic!("alpha criterion: {:?}", sa.outcome)
    };
    assert!((t - t_first).abs() < 1e-9, "{t} vs {t_first}");
    assert_eq!(sa.alpha.first_time_s, Some(t));
}

/// Released beyond α with the ground at rest, the pier falls: the energy test decides it at
/// the first grid time (the fall is not integrated), for the rigid and the flexible kind;
/// released just inside α it comes back.
#[test]
fn released_beyond_alpha_it_falls_at_once() {
    let frame = Structure::AFrame(samples::paper_model());
    for kind in [Kind::Rigid, Kind::Flexible] {
        let a = Analysis {
            kind,
            ..Analysis::default()
        };
        let sys = System::new(&frame, &a).unwrap();
        let s = simulate(
            &sys,
            &Quiet,
            Initial::Free {
                theta0: 1.001 * sys.alpha(),
            },
            5.0,
            &mut NoHistory,
        )
        .unwrap();
        assert_eq!(s.outcome, Outcome::Overturned { t: a.dt }, "{kind:?}");
        let s = simulate(
            &sys,
            &Quiet,
            Initial::Free {
                theta0: 0.999 * sys.alpha(),
            },
            5.0,
            &mut NoHistory,
        )
        .unwrap();
        assert!(s.outcome.overturn_time().is_none() && s.impacts > 0, "{kind:?}");
        assert!(s.alpha.first_time_s.is_none());
    }
}
