//! The `rocking` binary, run as a user runs it: numbers in the files it writes, against
//! closed forms, and its messages and exit status on bad input.

mod common;

use common::*;
use std::path::Path;

#[test]
fn info_json_prints_every_derived_constant() {
    // The values are checked against Table I once, in rocking-io's tests/output.rs
    // (`table_i_constants_of_the_scaled_model`); here, that the program prints all of
    // them (to 1e-15: serde_json's default parser may miss the last bit).
    let o = rocking_ok(&["info", "--preset", "paper-model", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let m = rocking_io::presets::preset("paper-model").unwrap();
    let want = rocking_io::output::constants_json(&m.structure);
    let want = want.as_object().unwrap();
    assert!(want.len() >= 20, "{} constants", want.len());
    for (key, x) in want {
        match (v[key].as_f64(), x.as_f64()) {
            (Some(a), Some(b)) => assert!(rel(a, b) <= 1e-15 || a == b, "{key} = {a}, expected {b}"),
            _ => assert_eq!(&v[key], x, "{key}"),
        }
    }
    assert_eq!(v.as_object().unwrap().len(), want.len());
}

/// docs/model.md#cf-linear-rocking through the files the program writes.
#[test]
fn simulate_free_rocking_writes_the_closed_form_impacts() {
    let dir = out_dir("free");
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model-wide",
        "--kind",
        "rigid",
        "--law",
        "linear",
        "--free",
        "0.32",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let (header, rows) = csv(&dir.join("events.csv"));
    assert_eq!(
        header.join(","),
        "t_s,event,theta_dot_before_rad_s,theta_dot_after_rad_s,outcome,impulse_h_n_s,impulse_v_n_s"
    );
    // docs/model.md#reactions: a rigid impact's impulses |J_h| = M y_c |θ̇⁻|(1 − γ) and
    // J_v = M b |θ̇⁻|(1 + γ), with paper-model-wide's W = 1.789e4 N, P = 171.2 N, h = 2 m,
    // b = 0.32 m, g = 9.81 m/s² (M = (W + 2P)/g, y_c = (W + P)h/(W + 2P)).
    let (w, p, h, b, g) = (1.789e4, 171.2, 2.0, 0.32, 9.81);
    let (m, y_c, gamma) = ((w + 2.0 * p) / g, (w + p) * h / (w + 2.0 * p), 0.949469050859521);
    for row in &rows {
        let before: f64 = row[2].parse().unwrap();
        if row[1] == "impact" {
            // The last impact ends at rest: θ̇⁺ = 0, as if γ were 0.
            let gamma = if row[4] == "rest" { 0.0 } else { gamma };
            let (jh, jv): (f64, f64) = (row[5].parse().unwrap(), row[6].parse().unwrap());
            assert!(rel(jh.abs(), m * y_c * before.abs() * (1.0 - gamma)) < 1e-9, "{row:?}");
            assert!(rel(jv, m * b * before.abs() * (1.0 + gamma)) < 1e-9, "{row:?}");
        } else {
            assert_eq!((row[5].as_str(), row[6].as_str()), ("", ""), "{row:?}");
        }
    }
    let table = [
        (0.362071201297421, -0.280440331723285, "rock-"),
        (1.04962200097628, 0.266269415584036, "rock+"),
        (1.70243020616507, -0.252814569287495, "rock-"),
    ];
    for (row, (t, v, outcome)) in rows.iter().zip(table) {
        assert_eq!(row[1], "impact");
        assert!(rel(row[0].parse().unwrap(), t) < 1e-11);
        assert!(rel(row[2].parse().unwrap(), v) < 1e-11);
        // θ̇⁺ = γθ̇⁻, γ = 0.949469050859521.
        assert!(rel(row[3].parse().unwrap(), 0.949469050859521 * v) < 1e-11);
        assert_eq!(row[4], outcome);
    }
    let s = json(&dir.join("summary.json"));
    assert_eq!(s["outcome"], "at_rest");
    assert!(s["overturn_time_s"].is_null());
    // Zeno limit t∞ = 13.968599702621 s, reached to the 1e-9 rad/s rest threshold (4e-9).
    assert!(rel(s["rest_time_s"].as_f64().unwrap(), 13.968599702621) < 1e-8);
    assert!(rel(s["peaks"]["theta_over_theta_cr"].as_f64().unwrap(), 0.32) < 1e-12);
    assert!(s["peaks"]["v_over_v_cr"].is_null(), "not defined for a rigid frame");
    // Two history rows (before, after) at each event, one per grid step otherwise.
    let (hh, hist) = csv(&dir.join("history.csv"));
    assert_eq!(
        hh.join(","),
        "t_s,ground_accel_g,ground_accel_v_g,phase,theta_rad,theta_dot_rad_s,u1_m,u2_m,v_m,deck_disp_m,deck_accel_g,axial_force_left_n,axial_force_right_n,overturning_moment_n_m,reaction_h_n,reaction_v_n,friction_demand,foot_friction_demand"
    );
    let steps = s["stats"]["steps"].as_u64().unwrap() as usize;
    let events = rows.len();
    assert_eq!(
        hist.len(),
        1 + steps + 2 * (events - 1),
        "grid rows + 2 per located event (the final rest has none)"
    );
}

#[test]
fn simulate_rigid_uplift_time() {
    // docs/model.md#cf-uplift: 0.2 g sin(4πt) lifts the right foot at t = 0.0421028575487967 s.
    let dir = out_dir("uplift");
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "rigid",
        "--harmonic",
        "0.2,2,0.2",
        "--duration",
        "0.1",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let (_, rows) = csv(&dir.join("events.csv"));
    assert_eq!(rows[0][1], "uplift-");
    assert!(rel(rows[0][0].parse().unwrap(), 0.0421028575487967) < 1e-11);
}

#[test]
fn simulate_fixed_base_harmonic() {
    // docs/model.md#cf-fixed-base, undamped: the fixed-base pier under 0.05 g at 3 Hz from rest,
    // against the exact solution at every row (RKN4 at ω·dt = 1.7e-3: error ~1e-13 m).
    let dir = out_dir("fixed");
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "fixed",
        "--harmonic",
        "0.05,3,3",
        "--dt",
        "5e-5",
        "--duration",
        "2",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let (h, rows) = csv(&dir.join("history.csv"));
    let col = |name: &str| h.iter().position(|c| c == name).unwrap();
    let (it, iu) = (col("t_s"), col("u1_m"));
    // Undamped from rest: u = F/(ω²−Ω²)·(sin Ωt − (Ω/ω) sin ωt), F = −ΓA.
    let (w, big) = (34.7625571372228_f64, 6.0 * std::f64::consts::PI);
    let gamma = (1.789e4 + 171.2) / (1.789e4 + 2.0 * 171.2 / 3.0);
    let f = -gamma * 0.05 * 9.81;
    let mut worst: f64 = 0.0;
    for r in &rows {
        let t: f64 = r[it].parse().unwrap();
        let u: f64 = r[iu].parse().unwrap();
        let exact = f / (w * w - big * big) * ((big * t).sin() - big / w * (w * t).sin());
        worst = worst.max((u - exact).abs());
    }
    assert!(worst < 1e-9 * 1e-3, "worst {worst:e}");
    // Undamped fixed base: v_p/v_cr ≡ OM/OM_cr (docs/model.md#normalisation).
    let s = json(&dir.join("summary.json"));
    let (v, om) = (
        s["peaks"]["v_over_v_cr"].as_f64().unwrap(),
        s["peaks"]["om_over_om_cr"].as_f64().unwrap(),
    );
    assert!(rel(v, om) < 1e-12, "{v} vs {om}");
}

#[test]
fn restitution_table_matches_the_notes() {
    // docs/model.md#restitution: h/b = 6.25 and W/P = 1.789e4/171.2 give 0.949469 (momentum) and
    // 0.949944 (printed Eq. 9); h/b = 10, W/P = 6.7e6/6.56e6 gives 0.964968 and 0.976563.
    let path = out_dir("gamma").with_extension("csv");
    for (formula, a, b) in [("momentum", 0.949469, 0.964968), ("paper", 0.949944, 0.976563)] {
        let wp1 = (1.789e4_f64 / 171.2).to_string();
        let wp2 = (6.7e6_f64 / 6.56e6).to_string();
        let list = format!("{wp1},{wp2}");
        rocking_ok(&[
            "restitution",
            "--aspect",
            "6.25:10:2",
            "--weight-ratio",
            &list,
            "--formula",
            formula,
            "--out",
            path.to_str().unwrap(),
        ]);
        let (header, rows) = csv(&path);
        assert_eq!(header[0], "h_over_b");
        assert_eq!(rows.len(), 2);
        assert!((rows[0][1].parse::<f64>().unwrap() - a).abs() < 5e-7, "{formula}");
        assert!((rows[1][2].parse::<f64>().unwrap() - b).abs() < 5e-7, "{formula}");
    }
}

#[test]
fn overturning_is_an_outcome() {
    // A long one-sine pulse at 0.5 g overturns the rigid frame; with the conservative
    // criterion the run ends at |θ| = α with exit status 0.
    let dir = out_dir("overturn");
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "rigid",
        "--pulse",
        "sine,0.5,2.0",
        "--overturn-angle",
        "alpha",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let s = json(&dir.join("summary.json"));
    assert_eq!(s["outcome"], "overturned");
    let t = s["overturn_time_s"].as_f64().unwrap();
    let (h, hist) = csv(&dir.join("history.csv"));
    let col = |name: &str| h.iter().position(|c| c == name).unwrap();
    let last = hist.last().unwrap();
    assert_eq!(last[col("phase")], "overturned");
    assert!(rel(last[0].parse().unwrap(), t) < 1e-15);
    // α = atan(b/y_c), y_c = (W+P)h/(W+2P) (docs/model.md#overturning).
    let yc = (1.789e4 + 171.2) * 2.0 / (1.789e4 + 2.0 * 171.2);
    let alpha = (0.2_f64 / yc).atan();
    let theta: f64 = last[col("theta_rad")].parse().unwrap();
    assert!(rel(theta.abs(), alpha) < 1e-12, "{theta} vs {alpha}");
}

#[test]
fn preset_prints_a_model_file_that_reads_back() {
    let o = rocking(&["preset", "paper-prototype"]);
    assert!(o.status.success());
    let path = out_dir("proto").with_extension("toml");
    std::fs::write(&path, &o.stdout).unwrap();
    let o = rocking_ok(&["info", path.to_str().unwrap(), "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // docs/model.md#values: prototype f1 = 0.6110 Hz; γ = 0.964968 / 0.976563 (docs/model.md#restitution).
    assert!(rel(v["f1_hz"].as_f64().unwrap(), 0.6110) < 1e-4);
    assert!((v["restitution_momentum"].as_f64().unwrap() - 0.964968).abs() < 5e-7);
    assert!((v["restitution_paper"].as_f64().unwrap() - 0.976563).abs() < 5e-7);
}

#[test]
fn coarse_dt_is_warned_about() {
    // ω2·dt = 2π·55.3·0.0025 = 0.87 > 0.5 for the flexible paper model.
    let o = rocking(&[
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.05,3,0.1",
        "--dt",
        "0.0025",
    ]);
    assert!(o.status.success());
    let e = stderr(&o);
    assert!(e.contains("warning: dt = 0.0025 s is coarse"), "{e}");
    assert!(e.contains("ω·dt = 0.87"), "{e}");
    let o = rocking(&[
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.05,3,0.1",
        "--dt",
        "1e-4",
    ]);
    assert!(!stderr(&o).contains("warning"));
}

/// Bad input: exit status 2 and one line naming what is wrong.
#[test]
fn bad_input_exits_with_2_and_says_why() {
    let model = out_dir("bad").with_extension("toml");
    std::fs::write(
        &model,
        "[structure]\ntype = \"a-frame\"\nheight = -2.0\nhalf_width = 0.2\ndeck_weight = 1e4\ncolumn_weight = 100.0\n",
    )
    .unwrap();
    let m = model.to_str().unwrap().to_string();
    let cases: Vec<(Vec<&str>, String)> = vec![
        (
            vec!["info", "--preset", "paper-modle"],
            "error: unknown preset `paper-modle`: expected one of paper-model, paper-model-wide, paper-prototype, block".into(),
        ),
        (
            vec!["info", &m],
            format!("error: {m}:3: structure.height = -2.0 is out of range: expected a finite number > 0 [m]"),
        ),
        (
            vec!["simulate", "--preset", "paper-model", "--kind", "fixed", "--free", "0.3"],
            "error: free rocking needs kind = \"flexible\" or \"rigid\"; the fixed-base pier cannot rock".into(),
        ),
        (
            vec!["simulate", "--preset", "paper-model", "--free", "1.5", "--overturn-angle", "alpha"],
            // θcr = atan(0.1) = 0.0996687, α = atan(b/y_c) = 0.100607 (docs/model.md#values).
            "error: --free 1.5: θ0 = 0.149503 rad is not inside the overturning angle 0.100607 rad (alpha); expected 0 < |RATIO| < 1.0094".into(),
        ),
        (
            vec!["simulate", "--preset", "paper-model", "--harmonic", "0.2,-3,10"],
            "error: invalid value '0.2,-3,10' for '--harmonic <AMP_G,FREQ_HZ,DURATION_S[,PHASE_RAD]>': the frequency -3 Hz must be > 0 (expected AMP_G,FREQ_HZ,DURATION_S[,PHASE_RAD])".into(),
        ),
        (
            vec!["simulate", "--preset", "paper-model", "--law", "housner", "--free", "0.3"],
            "error: model paper-model: law = \"housner\" applies to a block only; use \"nonlinear\" or \"linear\" for the A-frame".into(),
        ),
        (
            vec!["simulate", "--preset", "paper-model", "--free", "0.3", "--restitution", "1.2"],
            "error: --restitution: parameter `restitution` = 1.2 is out of range: expected \"momentum\", \"paper\" or a number in (0, 1]".into(),
        ),
        (
            vec!["simulate", "--preset", "paper-model", "--free", "0.3", "--dt", "0"],
            "error: model paper-model: parameter `dt` = 0 is out of range: expected a finite number > 0 [s]".into(),
        ),
        (
            vec!["restitution", "--aspect", "2:1:0.5", "--mass-ratio", "10"],
            "error: --aspect `2:1:0.5`: expected FROM <= TO".into(),
        ),
        (vec!["info", "/nonexistent/pier.toml"], "error: /nonexistent/pier.toml: cannot open the model file: No such file or directory (os error 2)".into()),
    ];
    for (args, message) in cases {
        let o = rocking(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        let e = stderr(&o);
        let first = e.lines().find(|l| l.starts_with("error:")).unwrap_or("");
        assert_eq!(first, message, "{args:?}");
    }
    // Argument syntax errors come from the parser, also with status 2.
    let o = rocking(&["simulate", "--preset", "paper-model", "--harmonic", "0.2,3"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("expected 3 or 4 comma-separated numbers"),
        "{}",
        stderr(&o)
    );
}

/// Every bad model file of the reader's tests, through the binary: status 2 and one line
/// that starts with the file's name (the reader's tests check each message word for word).
#[test]
fn every_bad_model_file_exits_with_2() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../rocking-io/tests/fixtures/models");
    let mut checked = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        if name.starts_with("valid_") {
            let o = rocking(&["info", path.to_str().unwrap()]);
            assert!(o.status.success(), "{name}: {}", stderr(&o));
            continue;
        }
        for args in [vec!["info"], vec!["simulate", "--free", "0.3"]] {
            let mut a = args.clone();
            a.insert(1, path.to_str().unwrap());
            let o = rocking(&a);
            assert_eq!(o.status.code(), Some(2), "{name}: {}", stderr(&o));
            let e = stderr(&o);
            assert_eq!(e.lines().count(), 1, "{name}: one line: {e}");
            assert!(e.starts_with(&format!("error: {}", path.display())), "{name}: {e}");
        }
        checked += 1;
    }
    assert!(checked >= 25, "{checked}");
}

#[test]
fn the_fall_criterion_is_the_default_and_reports_alpha() {
    // The same pulse under the default `fall` criterion: the frame passes α, does not
    // come back, and is declared overturned at |θ| = π/2 or by the energy test once the
    // pulse is over (2 s); summary.json says when |θ| first passed α.
    let dir = out_dir("overturn-fall");
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "rigid",
        "--pulse",
        "sine,0.5,2.0",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let s = json(&dir.join("summary.json"));
    assert_eq!(s["overturn_angle"], "fall");
    assert_eq!(s["outcome"], "overturned");
    let t_alpha = s["alpha_passed_first_s"].as_f64().unwrap();
    let t_over = s["overturn_time_s"].as_f64().unwrap();
    assert!(t_alpha > 0.0 && t_alpha <= t_over, "{t_alpha} {t_over}");
    assert_eq!(s["alpha_came_back"], false);
    assert!(s["max_theta_over_alpha"].as_f64().unwrap() > 1.0);
    let (h, hist) = csv(&dir.join("history.csv"));
    let theta_col = h.iter().position(|c| c == "theta_rad").unwrap();
    let theta: f64 = hist.last().unwrap()[theta_col].parse().unwrap();
    let pi2 = std::f64::consts::FRAC_PI_2;
    assert!(
        rel(theta.abs(), pi2) < 1e-12 || t_over >= 2.0,
        "θ = {theta} at {t_over}"
    );
}
