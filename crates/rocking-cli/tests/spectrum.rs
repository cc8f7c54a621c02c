//! `rocking spectrum` as a user runs it: the files, and the quasi-static limit through
//! the binary.

mod common;

use common::*;

#[test]
fn overturning_spectrum_files_and_the_long_pulse_limit() {
    let dir = out_dir("spectrum-overturning");
    let d = dir.to_str().unwrap();
    rocking_ok(&[
        "spectrum",
        "overturning",
        "--pulse",
        "sine",
        "--alpha",
        "0.2",
        "--p",
        "2",
        "--ratio",
        "0.05:0.05:1",
        "--amplitude",
        "0.9:2:23",
        "--out",
        d,
    ]);
    let (h, rows) = csv(&dir.join("overturning-spectrum.csv"));
    assert_eq!(h.join(","), "omega_p_over_p,boundary,amplitude_over_a_up,direction");
    assert_eq!(rows[0][..2], ["0.05", "1"]);
    assert_eq!(rows[0][3], "overturns");
    // A pulse 126 times 1/p long overturns the block just above its static uplift
    // acceleration g·tanα: the minimum, in units of g·tanα, within 2 % above 1.
    let (h, m) = csv(&dir.join("overturning-minimum.csv"));
    assert_eq!(h.join(","), "omega_p_over_p,minimum_amplitude_over_a_up");
    let min: f64 = m[0][1].parse().unwrap();
    assert!(min > 1.0 && min < 1.02, "{min}");
    assert_eq!(rows[0][2].parse::<f64>().unwrap(), min);
}

#[test]
fn rocking_spectrum_below_uplift_is_zero() {
    let dir = out_dir("spectrum-rocking");
    // tan 0.2 = 0.2027: a 0.2 g pulse does not lift the block, whatever its size.
    rocking_ok(&[
        "spectrum",
        "rocking",
        "--pulse",
        "sine,0.2,0.5",
        "--alpha",
        "0.2",
        "--p",
        "1:4:4",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let (h, rows) = csv(&dir.join("rocking-spectrum.csv"));
    assert_eq!(h.join(","), "p_rad_s,size_r_m,theta_max_over_alpha,overturned");
    assert_eq!(rows.len(), 4);
    for r in rows {
        let p: f64 = r[0].parse().unwrap();
        // R = 3g/(4p²) (Housner 1963).
        assert!(rel(r[1].parse().unwrap(), 0.75 * 9.81 / (p * p)) < 1e-12);
        assert_eq!(r[2], "0");
        assert_eq!(r[3], "false");
    }
}

#[test]
fn bad_spectrum_options_exit_2() {
    for args in [
        &[
            "spectrum",
            "rocking",
            "--pulse",
            "sine,0.2,0.5",
            "--alpha",
            "2",
            "--p",
            "1:4:4",
        ][..],
        &[
            "spectrum",
            "rocking",
            "--pulse",
            "sine,0.2,0.5",
            "--alpha",
            "0.2",
            "--p",
            "4:1:4",
        ],
        &[
            "spectrum",
            "overturning",
            "--pulse",
            "sine",
            "--alpha",
            "0.2",
            "--p",
            "2",
            "--ratio",
            "1:2:2",
            "--amplitude",
            "1:2:0",
        ],
        &[
            "spectrum",
            "overturning",
            "--pulse",
            "sine",
            "--alpha",
            "0.2",
            "--p=-2",
            "--ratio",
            "1:2:2",
            "--amplitude",
            "1:2:3",
        ],
    ] {
        let o = rocking(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).starts_with("error: --"), "{args:?}: {}", stderr(&o));
    }
}
