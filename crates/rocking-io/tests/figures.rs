//! The figures' and the report's own numerics: the decimation for drawing, the tick labels,
//! the ground displacement of the animation, and the readers of output folders.

use rocking_io::plot::style::{decimate, tick};
use rocking_io::report::animation::ground_displacement;
use rocking_io::results::{read_history, History};
use std::f64::consts::PI;

#[test]
fn decimation_keeps_every_extreme_and_the_time_order() {
    // A chirp with a spike: 20,000 points, more than the 5,000 drawn whole.
    let n = 20_000;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * 1e-3).collect();
    let mut y: Vec<f64> = t.iter().map(|t| (t * t * 3.0).sin() * (1.0 + t)).collect();
    y[12_345] = 40.0;
    let d = decimate(&t, &y);
    assert!(d.len() <= 2 * 700 + 2, "{} points", d.len());
    assert!(d.windows(2).all(|w| w[0].0 <= w[1].0));
    let max = d.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let min = d.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let (ymax, ymin) = (
        y.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        y.iter().copied().fold(f64::INFINITY, f64::min),
    );
    // Min/max decimation keeps the extremes exactly.
    assert_eq!((max, min), (ymax, ymin));
    assert!(d.iter().any(|p| p.0 == t[12_345] && p.1 == 40.0));
}

#[test]
fn tick_labels_are_round_and_never_negative_zero() {
    assert_eq!(tick(-1e-17, 1), "0");
    assert_eq!(tick(-0.0, 0), "0");
    assert_eq!(tick(0.25, 2), "0.25");
    assert_eq!(tick(-2.0, 0), "-2");
}

#[test]
fn ground_displacement_of_a_harmonic_is_minus_a_over_omega_squared_sine() {
    // a = A sin ωt: v = A/ω (1 − cos ωt). The moving average over the 2 s window (4 whole
    // periods at 2 Hz) takes off the mean A/ω exactly, leaving −A/ω cos ωt, whose
    // integral is −A/ω² sin ωt; the second average takes off the constant of integration.
    // Away from the ends (one window), only the trapezoidal rule errs: (ω dt)²/12 of the
    // amplitude at dt = 0.01 s, 1.3e-3; 1 % allowed.
    let (a_g, f, g) = (0.2, 2.0, 9.81);
    let w = 2.0 * PI * f;
    let dt = 1e-3;
    let n = (20.0 / dt) as usize + 1;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let h = History {
        ground_accel_g: t.iter().map(|t| a_g * (w * t).sin()).collect(),
        t: t.clone(),
        ..History::default()
    };
    let frames = 2001;
    let x = ground_displacement(&h, g, frames);
    assert_eq!(x.len(), frames);
    let amp = a_g * g / (w * w);
    let worst = (200..frames - 200)
        .map(|k| (x[k] + amp * (w * k as f64 / 100.0).sin()).abs())
        .fold(0.0, f64::max);
    assert!(worst < 0.01 * amp, "worst {worst} against the amplitude {amp} m");
}

#[test]
fn a_history_with_another_header_names_the_file_and_line_1() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("io-bad-header");
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("history.csv");
    std::fs::write(&p, "t,x\n0,1\n").unwrap();
    let e = read_history(&p).unwrap_err();
    assert_eq!(e.line, Some(1));
    assert!(
        e.to_string().contains("history.csv") && e.to_string().contains("expected `t_s,"),
        "{e}"
    );
}
