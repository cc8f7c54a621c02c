//! `rocking spectrum --law`: the published overturning boundaries of the Housner block
//! reproduced from the command line, in the one unit of the spectra (a_up, the block's
//! uplift acceleration under its law).

mod common;

use common::*;

/// The README's command: Zhang & Makris's block under a one-sine pulse, ωp/p = 5.
fn zhang_makris(law: &str, dir: &str) -> Vec<(f64, String)> {
    rocking_ok(&[
        "spectrum",
        "overturning",
        "--pulse",
        "sine",
        "--alpha",
        "0.25",
        "--p",
        "2.14",
        "--restitution",
        "0.9",
        "--law",
        law,
        "--ratio",
        "5:5:1",
        "--amplitude",
        "2.9:7.3:45",
        "--tol",
        "1e-6",
        "--out",
        dir,
    ]);
    let (h, rows) = csv(&std::path::Path::new(dir).join("overturning-spectrum.csv"));
    assert_eq!(h.join(","), "omega_p_over_p,boundary,amplitude_over_a_up,direction");
    rows.iter().map(|r| (r[2].parse().unwrap(), r[3].clone())).collect()
}

/// Zhang & Makris (2001), "Rocking response of free-standing blocks under cycloidal
/// pulses", J. Eng. Mech. 127(5), Figs. 7–8: the block of α = 0.25, p = 2.14 rad/s, γ = 0.9
/// under a one-sine pulse of ωp/p = 5, Housner's linearised equations, amplitudes in units
/// of g·α: it first overturns at 3.0186, overturns up to 6.318, is safe above it and
/// overturns again from 7.1681 (their Eq. 47). Tolerance: half a unit of the last
/// published digit, plus 5e-5 for the time step (T/512 = 1.15 ms here; the library's test
/// at 1 ms, crates/rocking/tests/overturning.rs, finds each boundary within 1.1e-5 of
/// this one), plus the bisection's 1e-6.
#[test]
fn housner_law_reproduces_the_published_boundaries() {
    let dir = out_dir("spectrum-law-housner");
    let b = zhang_makris("housner", dir.to_str().unwrap());
    let published = [
        (3.0186, 5e-5, "overturns"),
        (6.318, 5e-4, "safe"),
        (7.1681, 5e-5, "overturns"),
    ];
    assert_eq!(b.len(), 3, "{b:?}");
    for ((a, dir), (want, half_digit, above)) in b.iter().zip(published) {
        let tol = half_digit + 5e-5 + 1e-6;
        assert!((a - want).abs() <= tol, "{a} vs {want} ± {tol}");
        assert_eq!(dir, above);
    }
}

/// The default law is unchanged, the exact rotation, whose unit is a_up = g·tanα:
/// 9.81 × tan 0.25 = 9.81 × 0.2553419 = 2.504904 m/s² (Housner's, g·α = 2.4525 m/s²).
#[test]
fn the_unit_is_the_uplift_acceleration_of_the_law() {
    for (law, line) in [
        (None, "a_up = g·tanα = 2.504904 m/s²"),
        (Some("housner"), "a_up = g·α = 2.452500 m/s²"),
    ] {
        let mut args = vec![
            "spectrum",
            "overturning",
            "--pulse",
            "sine",
            "--alpha",
            "0.25",
            "--p",
            "2.14",
            "--ratio",
            "5:5:1",
            "--amplitude",
            "2.9:3.1:2",
        ];
        args.extend(law.iter().flat_map(|l| ["--law", *l]));
        let out = stdout(&rocking_ok(&args));
        assert!(out.contains(line), "{law:?}: {out}");
        assert!(out.contains(&format!("(law {})", law.unwrap_or("nonlinear"))), "{out}");
    }
}

/// `spectrum rocking --law`: a block lifts when the ground's acceleration passes a_up
/// (Housner 1963), g·α under Housner's law and g·tanα under the exact one. A one-sine
/// pulse of 0.252 g lies between them at α = 0.25 (tan 0.25 = 0.2553): it rocks the
/// Housner block and leaves the exact one at rest, whatever p.
#[test]
fn the_rocking_spectrum_takes_the_law() {
    let peaks = |law: &str| -> Vec<String> {
        let dir = out_dir(&format!("spectrum-law-rocking-{law}"));
        rocking_ok(&[
            "spectrum",
            "rocking",
            "--pulse",
            "sine,0.252,0.5",
            "--alpha",
            "0.25",
            "--p",
            "1:3:3",
            "--law",
            law,
            "--out",
            dir.to_str().unwrap(),
        ]);
        csv(&dir.join("rocking-spectrum.csv"))
            .1
            .into_iter()
            .map(|r| r[2].clone())
            .collect()
    };
    assert!(peaks("nonlinear").iter().all(|t| t == "0"));
    assert!(peaks("housner").iter().all(|t| t.parse::<f64>().unwrap() > 0.0));
    // Housner's law is a block's: the A-frame preset refuses it, naming it.
    let e = refused(&[
        "spectrum",
        "rocking",
        "--preset",
        "paper-model",
        "--pulse",
        "sine,0.3,0.5",
        "--p",
        "1:2:2",
        "--law",
        "housner",
    ]);
    assert!(e.contains("housner") && e.contains("block"), "{e}");
}

#[test]
fn an_unknown_law_is_refused() {
    let args = [
        "spectrum",
        "rocking",
        "--pulse",
        "sine,0.3,0.5",
        "--alpha",
        "0.2",
        "--p",
        "1:2:2",
        "--law",
        "cubic",
    ];
    assert!(refused(&args).contains("'cubic' for '--law"));
    assert!(stderr(&rocking(&args)).contains("nonlinear, linear, housner"));
}
