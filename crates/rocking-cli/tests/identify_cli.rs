//! `rocking identify`, `calibrate` and `scale` through the binary.

mod common;

use common::*;
use std::fs;

/// The calibrated model (6.39 Hz, 1.96 %, the paper's identified values), run fixed-base
/// under a synthetic motion, identifies as such from its history.csv: Eq. 2 inverted by
/// `calibrate`, then the exact ARX(2,3) relation of the sampled response (1e-4, 1e-3).
#[test]
fn a_model_calibrated_to_the_papers_values_identifies_as_such() {
    let dir = out_dir("identify_calibrated");
    fs::create_dir_all(&dir).unwrap();
    let model = dir.join("cal.toml");
    let m = model.to_str().unwrap();
    rocking_ok(&[
        "calibrate",
        "--preset",
        "paper-model",
        "--frequency",
        "6.39",
        "--damping",
        "0.0196",
        "--out",
        m,
    ]);
    let text = fs::read_to_string(&model).unwrap();
    assert!(text.contains("column_stiffness 1.12e8 ->"), "{text}");
    let info = rocking_ok(&["info", m, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&info.stdout).unwrap();
    assert!(rel(v["f1_hz"].as_f64().unwrap(), 6.39) < 1e-12);
    let run = dir.join("run");
    rocking_ok(&[
        "simulate",
        m,
        "--kind",
        "fixed",
        "--synthetic",
        "1,0.1,10",
        "--dt",
        "5e-4",
        "--out",
        run.to_str().unwrap(),
    ]);
    let cols = format!("{}:t_s,ground_accel_g,deck_accel_g", run.join("history.csv").display());
    let o = rocking_ok(&["identify", "arx", "--columns", &cols, "--order", "2,3", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let (f, z) = (
        v["modes"][0]["frequency_hz"].as_f64().unwrap(),
        v["modes"][0]["damping_ratio"].as_f64().unwrap(),
    );
    assert!(rel(f, 6.39) < 1e-4 && rel(z, 0.0196) < 1e-3, "{f} {z}");
    for key in ["residual_rms", "variance_explained", "condition_number"] {
        assert!(v["fit"][key].is_number(), "{key}");
    }
    // Bad calibrations: nothing asked, a negative frequency, a restitution above 1.
    for args in [
        vec![],
        vec!["--frequency", "-1"],
        vec!["--restitution", "1.5"],
        vec!["--damping", "1"],
    ] {
        let mut full = vec!["calibrate", "--preset", "paper-model"];
        full.extend(args.iter().copied());
        let o = rocking(&full);
        assert_eq!(o.status.code(), Some(2), "{full:?}: {}", stderr(&o));
    }
    // Sliding windows: a CSV, every window near 6.39 Hz once the motion has started.
    let w = dir.join("windows.csv");
    rocking_ok(&[
        "identify",
        "arx",
        "--columns",
        &cols,
        "--order",
        "2,3",
        "--window",
        "4",
        "--window-out",
        w.to_str().unwrap(),
    ]);
    let (header, rows) = csv(&w);
    assert_eq!(
        header.join(","),
        "t_start_s,t_end_s,t_mid_s,mode,frequency_hz,damping_ratio,note"
    );
    // The windows inside the 10 s motion (the same exact relation holds in each).
    let inside: Vec<&Vec<String>> = rows.iter().filter(|r| r[1].parse::<f64>().unwrap() < 10.0).collect();
    assert!(inside.len() >= 4);
    for r in inside {
        let (f, z): (f64, f64) = (r[4].parse().unwrap(), r[5].parse().unwrap());
        assert!(rel(f, 6.39) < 1e-4 && rel(z, 0.0196) < 1e-3, "{r:?}");
    }
}

#[test]
fn bad_signals_exit_2_naming_the_file() {
    let dir = out_dir("identify_bad");
    fs::create_dir_all(&dir).unwrap();
    let write = |name: &str, text: String| {
        let p = dir.join(name);
        fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let rec = |n: usize, dt: f64, f: &dyn Fn(usize) -> f64| {
        let mut s = String::from("# units: g\n");
        for k in 0..n {
            s.push_str(&format!("{} {}\n", k as f64 * dt, f(k)));
        }
        s
    };
    let a = write("a.txt", rec(400, 0.01, &|k| (k as f64 * 0.3).sin()));
    let b = write("b.txt", rec(300, 0.01, &|k| (k as f64 * 0.3).cos()));
    let c = write("c.txt", rec(400, 0.005, &|k| (k as f64 * 0.3).cos()));
    let flat = write("flat.txt", rec(400, 0.01, &|_| 0.5));
    let short = write("short.txt", rec(20, 0.01, &|k| (k as f64).sin()));
    let short2 = write("short2.txt", rec(20, 0.01, &|k| (k as f64).cos()));
    let cases: [(Vec<&str>, &str); 5] = [
        (vec!["--input", &a, "--output", &b], "b.txt has 300"),
        (vec!["--input", &a, "--output", &c], "dt = 0.005"),
        (vec!["--input", &a, "--output", &flat], "constant"),
        (
            vec!["--input", &short, "--output", &short2, "--order", "4,5"],
            "too few",
        ),
        (vec!["--input", &a, "--output", &a, "--order", "x"], "--order"),
    ];
    for (args, needle) in cases {
        let mut full = vec!["identify", "arx", "--units", "g"];
        full.extend(args.iter().copied());
        let o = rocking(&full);
        assert_eq!(o.status.code(), Some(2), "{full:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{full:?}: {}", stderr(&o));
    }
    // With --resample the different lengths go through, and the output says so.
    let o = rocking_ok(&[
        "identify",
        "arx",
        "--units",
        "g",
        "--input",
        &a,
        "--output",
        &b,
        "--resample",
        "--order",
        "1,1",
    ]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("resampled"));
    // A free-rocking record without impacts.
    let mut s = String::from("t_s,theta_dot_rad_s\n");
    for k in 0..300 {
        s.push_str(&format!("{},{}\n", k as f64 * 0.01, 0.1 + 0.001 * k as f64));
    }
    let none = write("none.csv", s);
    let o = rocking(&["identify", "restitution", "--input", &none]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("none.csv") && stderr(&o).contains("impact"),
        "{}",
        stderr(&o)
    );
}

/// Free rocking from `rocking simulate`, its θ̇ at 1 kHz: the mean ratio is the γ used.
#[test]
fn restitution_from_simulated_free_rocking() {
    let dir = out_dir("identify_free");
    let run = dir.join("run");
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model-wide",
        "--kind",
        "rigid",
        "--free",
        "0.32",
        "--dt",
        "2.5e-4",
        "--out",
        run.to_str().unwrap(),
    ]);
    let (header, rows) = csv(&run.join("history.csv"));
    let (it, iv) = (
        header.iter().position(|h| h == "t_s").unwrap(),
        header.iter().position(|h| h == "theta_dot_rad_s").unwrap(),
    );
    let mut s = String::from("t_s,theta_dot_rad_s\n");
    for r in rows {
        let t: f64 = r[it].parse().unwrap();
        let k = (t / 1e-3).round();
        if (t - k * 1e-3).abs() < 1e-9 && !s.ends_with(&format!("\n{},", r[it])) {
            s.push_str(&format!("{},{}\n", r[it], r[iv]));
        }
    }
    let sampled = dir.join("free_1khz.csv");
    fs::write(&sampled, s).unwrap();
    let o = rocking_ok(&[
        "identify",
        "restitution",
        "--input",
        sampled.to_str().unwrap(),
        "--preset",
        "paper-model-wide",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let (mean, gamma) = (v["mean_ratio"].as_f64().unwrap(), v["model_gamma"].as_f64().unwrap());
    // γ = 1 − 2Mb²/I_o = 0.949469 for b = 0.32 m (README, Restitution); 1e-4 (the accuracy required of it).
    assert!((gamma - 0.949469).abs() < 1e-6);
    assert!((mean - gamma).abs() < 1e-4, "{mean} {gamma}");
}

/// Table I (docs/model.md#values): force 1/375, stiffness 0.133, area 4e-4, time 1/√50.
#[test]
fn scale_the_prototype_to_the_papers_model() {
    let dir = out_dir("scale");
    fs::create_dir_all(&dir).unwrap();
    let out = dir.join("model.toml");
    let o = rocking_ok(&[
        "scale",
        "--preset",
        "paper-prototype",
        "--length-scale",
        "1/50",
        "--model-material",
        "203e9,7850",
        "--prototype-material",
        "30.44e9,2400",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let f = &v["factors"];
    assert!(rel(f["force"].as_f64().unwrap(), 1.0 / 375.0) < 1e-3);
    assert!(rel(f["stiffness"].as_f64().unwrap(), 0.1333) < 1e-3);
    assert!(rel(f["time"].as_f64().unwrap(), 1.0 / 50f64.sqrt()) < 1e-14);
    assert_eq!(v["distortions"][0]["quantity"], "column weight P [N]");
    // Table I: W/P = 104.5 in the model (171.2 N columns; 104.1 with ρgAR = 171.7 N),
    // 1.02 in the prototype.
    let wp = &v["distortions"][1];
    assert!(rel(wp["prototype"].as_f64().unwrap(), 6.7e6 / 6.56e6) < 1e-12);
    assert!(rel(wp["model"].as_f64().unwrap(), 104.5) < 5e-3);
    // The model file runs.
    rocking_ok(&["info", out.to_str().unwrap()]);
    let o = rocking(&["scale", "--preset", "paper-prototype", "--length-scale", "-2"]);
    assert_eq!(o.status.code(), Some(2));
}

/// `rocking identify arx` on a rocking run's history.csv, as the README shows it: the rows
/// that history.csv adds at each event's time (between grid rows, and again after the
/// event) are dropped, and the rest is the uniform grid of the run's step.
#[test]
fn arx_reads_a_history_with_event_rows() {
    let dir = out_dir("identify-history-events");
    let run = dir.join("run");
    let run_s = run.to_str().unwrap();
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--pulse",
        "sine,0.3,0.5",
        "--duration",
        "3",
        "--out",
        run_s,
    ]);
    let events = std::fs::read_to_string(run.join("events.csv")).unwrap();
    assert!(events.lines().count() > 2, "the run must rock: {events}");
    let columns = format!("{}:t_s,ground_accel_g,deck_accel_g", run.join("history.csv").display());
    let o = rocking_ok(&["identify", "arx", "--columns", &columns, "--order", "2,3", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let dt = json(&run.join("summary.json"))["dt_s"].as_f64().unwrap();
    assert!(rel(v["dt_s"].as_f64().unwrap(), dt) < 1e-9, "{v}");
}
