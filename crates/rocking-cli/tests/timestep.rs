//! The time step through the binary: the automatic one (printed and in summary.json),
//! refused unstable or undersampling ones (exit 2, naming `--dt` or the file's line), and
//! `--check-convergence`.

mod common;

use common::*;

/// f2 = 55.3263 Hz of `paper-model` (docs/model.md#values): the automatic step is the largest
/// 0.01 s / 2^k with ω2·dt ≤ 0.15, i.e. below 0.15/(2π·55.3263) = 4.31e-4 s: 3.125e-4 s.
const PAPER_MODEL_AUTO_DT: f64 = 3.125e-4;

#[test]
fn the_automatic_step_is_printed_and_written_into_the_summary() {
    let bound = 0.15 / (std::f64::consts::TAU * 55.3263);
    assert!((PAPER_MODEL_AUTO_DT..2.0 * PAPER_MODEL_AUTO_DT).contains(&bound));
    let dir = out_dir("auto-dt");
    let o = rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.1,3,0.5",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let e = stderr(&o);
    assert!(e.contains("dt = 3.125e-4 s (auto: f2 = 55.3 Hz)"), "{e}");
    let s = json(&dir.join("summary.json"));
    assert_eq!(s["dt_s"].as_f64(), Some(PAPER_MODEL_AUTO_DT));
    assert_eq!(s["time_step"]["source"], "auto");
    assert_eq!(s["time_step"]["reason"], "f2 = 55.3 Hz");
    // The grid: 0.5 s + 5 s of tail at 3.125e-4 s is 17,600 steps.
    assert_eq!(s["stats"]["steps"].as_u64(), Some(17_600));
}

#[test]
fn a_sampled_motion_keeps_its_samples_on_the_grid() {
    // The synthetic motion is sampled every 0.005 s; played 8× faster, every 6.25e-4 s. A
    // rigid pier has no elastic mode: 4 steps a sample, 1.5625e-4 s = 6.25e-4/4.
    let dir = out_dir("auto-dt-sampled");
    let o = rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "rigid",
        "--synthetic",
        "1,0.2,2",
        "--time-scale",
        "0.125",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        stderr(&o).contains("dt = 1.5625e-4 s (auto: 4 steps per sample of 6.25e-4 s)"),
        "{}",
        stderr(&o)
    );
    let s = json(&dir.join("summary.json"));
    assert_eq!(s["dt_s"].as_f64(), Some(1.5625e-4));
}

#[test]
fn an_explicit_step_is_honoured() {
    let dir = out_dir("explicit-dt");
    let o = rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.1,3,0.5",
        "--dt",
        "1e-3",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(stderr(&o).contains("dt = 0.001 s (--dt)"), "{}", stderr(&o));
    let s = json(&dir.join("summary.json"));
    assert_eq!(s["dt_s"].as_f64(), Some(1e-3));
    assert_eq!(s["time_step"]["source"], "--dt");
}

#[test]
fn an_unstable_step_is_refused_naming_the_option() {
    // ω2·dt = 2π·55.33·1 = 347.6, far beyond the RKN4 limit 2.5865 (its root is checked in
    // the library): before, this run reported a deck acceleration of 8.3e9 g with exit 0.
    let o = rocking(&[
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.2,3,10",
        "--dt",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.starts_with("error: --dt 1: "), "{e}");
    assert!(e.contains("stability limit 2.5865"), "{e}");
    // 2.5865/ω2 = 7.44e-3 s.
    assert!(e.contains("below 0.007441 s"), "{e}");
    assert!(o.stdout.is_empty(), "no result is printed");
    // Just inside the limit the run goes on (with the coarse-step warning).
    let o = rocking(&[
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.2,3,0.1",
        "--dt",
        "7.4e-3",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("warning: dt = 0.0074 s is coarse"));
}

#[test]
fn an_undersampling_step_is_refused_for_a_rigid_pier() {
    // The rigid kind has no elastic mode (p·dt = 2.21 at 1 s is stable), but 1 s samples a
    // 3 Hz sine at 1/3 of a step a period: every sample of sin(6πn) is 0, and the pier
    // seemed never to move. Refused at dt ≥ T/2 = 1/6 s.
    for dt in ["1", "0.17"] {
        let o = rocking(&[
            "simulate",
            "--preset",
            "paper-model",
            "--kind",
            "rigid",
            "--harmonic",
            "0.2,3,10",
            "--dt",
            dt,
        ]);
        assert_eq!(o.status.code(), Some(2), "--dt {dt}");
        let e = stderr(&o);
        assert!(e.starts_with(&format!("error: --dt {dt}: ")), "{e}");
        assert!(e.contains("half the excitation's period 0.3333 s"), "{e}");
    }
    // A pulse the same way: a Ricker pulse of period 0.5 s refuses dt = 0.25 s.
    let o = rocking(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "rigid",
        "--pulse",
        "ricker,0.4,0.5",
        "--dt",
        "0.25",
    ]);
    assert_eq!(o.status.code(), Some(2));
    // And the rocking frequency p bounds the rigid kind: p = 2.2126 rad/s, 2.5865/p = 1.169 s.
    let o = rocking(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "rigid",
        "--free",
        "0.3",
        "--dt",
        "1.2",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("p = 2.213 rad/s"), "{}", stderr(&o));
}

#[test]
fn an_unstable_step_in_a_model_file_is_refused_naming_its_line() {
    let o = rocking_ok(&["preset", "paper-model"]);
    let text = String::from_utf8(o.stdout).unwrap();
    let text = text.replace("[analysis]\n", "[analysis]\ndt = 0.01\n");
    let line = text.lines().position(|l| l == "dt = 0.01").unwrap() + 1;
    let path = out_dir("unstable-dt").with_extension("toml");
    std::fs::write(&path, &text).unwrap();
    let p = path.to_str().unwrap();
    let o = rocking(&["simulate", p, "--harmonic", "0.2,3,1"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    // ω2·0.01 = 3.476 > 2.5865.
    assert!(
        e.starts_with(&format!("error: {p}:{line}: analysis.dt = 0.01: ω·dt = 3.476")),
        "{e}"
    );
    // The same file with the rigid kind (p·0.01 = 0.022, 33 steps a period) runs at its dt.
    let o = rocking_ok(&["simulate", p, "--kind", "rigid", "--harmonic", "0.2,3,1"]);
    assert!(stderr(&o).contains(&format!("dt = 0.01 s (analysis.dt at {p}:{line})")));
    // --dt overrides the file's.
    let o = rocking_ok(&["simulate", p, "--harmonic", "0.2,3,0.2", "--dt", "2e-4"]);
    assert!(stderr(&o).contains("dt = 2e-4 s (--dt)"), "{}", stderr(&o));
}

/// The value of `label` in the `--check-convergence` table: (at dt, at dt/2, change %).
fn row(out: &str, label: &str) -> (f64, f64, f64) {
    let line = out
        .lines()
        .find(|l| l.trim_start().starts_with(label))
        .unwrap_or_else(|| panic!("no row {label} in\n{out}"));
    let v: Vec<f64> = line[line.find(label).unwrap() + label.len()..]
        .split_whitespace()
        .filter_map(|w| w.parse().ok())
        .collect();
    (v[0], v[1], v[2])
}

#[test]
fn check_convergence_prints_both_runs_and_warns_above_one_percent() {
    // At dt = 0.005 s (ω2·dt = 1.74, stable but coarse) the flexible pier's column-force
    // peaks are the sampled 55 Hz ringing and move by more than 1 % when dt halves.
    let run = |dt: &str, dir: &str, check: bool| {
        let d = out_dir(dir);
        let mut args = vec![
            "simulate",
            "--preset",
            "paper-model",
            "--harmonic",
            "0.2,3,2",
            "--dt",
            dt,
            "--out",
            d.to_str().unwrap(),
        ];
        if check {
            args.push("--check-convergence");
        }
        let o = rocking_ok(&args);
        (o, json(&d.join("summary.json")))
    };
    let (o, coarse) = run("0.005", "conv-coarse", true);
    let (_, fine) = run("0.0025", "conv-fine", false);
    let out = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(out.contains("peaks at dt = 0.005 s and dt/2 = 0.0025 s"), "{out}");
    // Each row holds the peak of the run at dt and that of a separate run at dt/2.
    for (label, key) in [("v_p/v_cr", "v_over_v_cr"), ("deck acceleration (g)", "deck_accel_g")] {
        let (c, f, pct) = row(&out, label);
        let (jc, jf) = (
            coarse["peaks"][key].as_f64().unwrap(),
            fine["peaks"][key].as_f64().unwrap(),
        );
        assert!(
            (c - jc).abs() < 1e-6 && (f - jf).abs() < 1e-6,
            "{label}: {c} {f} vs {jc} {jf}"
        );
        assert!((pct - 100.0 * (jf - jc).abs() / jf).abs() < 1e-3, "{label}: {pct} %");
    }
    let e = stderr(&o);
    assert!(e.contains("when dt is halved (more than 1 %)"), "{e}");
    // At the automatic step nothing moves by 1 %: no warning.
    let o = rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.2,3,2",
        "--check-convergence",
    ]);
    // (The flexible pier's supporting column dips into tension after a landing here, which
    // is warned of as a lift-off; that is not about the step.)
    assert!(!stderr(&o).contains("when dt is halved"), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(row(&out, "(N0−N_min)/P_cr").2 < 1.0, "{out}");
}

#[test]
fn compare_checks_every_run() {
    let o = rocking_ok(&[
        "compare",
        "--preset",
        "paper-model",
        "--synthetic",
        "1,,2",
        "--time-scale",
        "0.125",
        "--pga",
        "0.2,0.5",
        "--check-convergence",
    ]);
    let out = String::from_utf8_lossy(&o.stdout).into_owned();
    for title in [
        "PGA = 0.2 g, conventional",
        "PGA = 0.2 g, rocking",
        "PGA = 0.5 g, conventional",
        "PGA = 0.5 g, rocking",
    ] {
        assert!(
            out.contains(&format!("convergence, {title}: peaks at dt = 1.5625e-4 s")),
            "{title}\n{out}"
        );
    }
    // Played 8× faster the synthetic motion is sampled every 6.25e-4 s: 4 steps a sample
    // (1.5625e-4 s) is finer than the 3.125e-4 s that f2 needs.
    assert!(
        stderr(&o).contains("dt = 1.5625e-4 s (auto: 4 steps per sample of 6.25e-4 s)"),
        "{}",
        stderr(&o)
    );
}
