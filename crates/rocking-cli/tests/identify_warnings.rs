//! `rocking identify restitution` and `identify arx` say when the data cannot support
//! their numbers (warnings on stderr and in the JSON), and are right when it can.

mod common;

use common::*;
use serde_json::Value;
use std::fs;
use std::path::{Path, PathBuf};

/// Free rocking of the rigid b = 0.32 m frame from 0.32 θcr sampled at 100 Hz (the
/// README's free-rocking run at --dt 0.01): the run's folder.
fn free_run(name: &str) -> PathBuf {
    let dir = out_dir(name);
    let d = dir.to_str().unwrap();
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model-wide",
        "--free",
        "0.32",
        "--kind",
        "rigid",
        "--dt",
        "0.01",
        "--out",
        d,
    ]);
    dir
}

/// γ = 1 − 2Mb²/I_o from the model's constants (`info --json`; b = 0.32 m, the half-width
/// of `paper-model-wide`).
fn gamma_of_constants() -> f64 {
    let o = rocking_ok(&["info", "--preset", "paper-model-wide", "--json"]);
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let (m, io) = (v["total_mass_kg"].as_f64().unwrap(), v["i_o_kg_m2"].as_f64().unwrap());
    1.0 - 2.0 * m * 0.32 * 0.32 / io
}

/// `identify restitution --json` on the columns `t_s,COLUMN` of `file`: the JSON and stderr.
fn restitution(file: &Path, column: &str) -> (Value, String) {
    let cols = format!("t_s,{column}");
    let o = rocking_ok(&[
        "identify",
        "restitution",
        "--input",
        file.to_str().unwrap(),
        "--columns",
        &cols,
        "--json",
    ]);
    (serde_json::from_slice(&o.stdout).unwrap(), stderr(&o))
}

fn codes(v: &Value) -> Vec<String> {
    v["warnings"]
        .as_array()
        .expect("a list of warnings")
        .iter()
        .map(|w| w["code"].as_str().unwrap().to_string())
        .collect()
}

/// The grid rows of a history.csv kept one in `every` (the event rows dropped): the record
/// at a lower sampling rate.
fn subsampled(history: &Path, every: usize, out: &Path) {
    let text = fs::read_to_string(history).unwrap();
    let mut lines = text.lines();
    let mut kept = vec![lines.next().unwrap().to_string()];
    let mut last = None;
    for l in lines {
        let t: f64 = l.split(',').next().unwrap().parse().unwrap();
        let k = (t / 0.01).round();
        if (t / 0.01 - k).abs() < 1e-6 && last != Some(k) && (k as usize).is_multiple_of(every) {
            kept.push(l.to_string());
            last = Some(k);
        }
    }
    fs::write(out, kept.join("\n") + "\n").unwrap();
}

/// From θ and from θ̇ at 100 Hz, the mean ratio is γ (the impact map's: every impact of the
/// run's events.csv has θ̇⁺/θ̇⁻ = γ to 1e-9) within 3e-4, from at least 40 impacts, and
/// nothing is warned of. θ at 100 Hz gave 0.9276 ± 0.063 from 34 impacts, two of them
/// above 1, when its impacts were fitted from a quarter of each side.
#[test]
fn free_rocking_at_100_hz_gives_gamma_from_theta_and_theta_dot() {
    let dir = free_run("warnings_free");
    let gamma = gamma_of_constants();
    let (_, events) = csv(&dir.join("events.csv"));
    for e in events.iter().filter(|e| e[1] == "impact") {
        let (b, a): (f64, f64) = (e[2].parse().unwrap(), e[3].parse().unwrap());
        if b.abs() > 1e-6 {
            assert!((a / b - gamma).abs() < 1e-9, "{e:?}");
        }
    }
    for column in ["theta_rad", "theta_dot_rad_s"] {
        let (v, err) = restitution(&dir.join("history.csv"), column);
        let mean = v["mean_ratio"].as_f64().unwrap();
        let n = v["impacts"].as_array().unwrap().len();
        assert!((mean - gamma).abs() < 3e-4, "{column}: {mean} against γ = {gamma}");
        assert!(n >= 40, "{column}: {n} impacts");
        assert!(codes(&v).is_empty(), "{column}: {err}");
        assert!(!err.contains("warning"), "{column}: {err}");
    }
}

/// At 25 Hz the late half-cycles hold fewer than 6 samples: their impacts are not taken,
/// and the warning says so and names a rate that would take them (above 25 Hz). The
/// impacts taken still give γ within 1e-3.
#[test]
fn too_few_samples_per_half_cycle_is_warned_of() {
    let dir = free_run("warnings_25hz");
    let gamma = gamma_of_constants();
    let slow = dir.join("25hz.csv");
    subsampled(&dir.join("history.csv"), 4, &slow);
    for column in ["theta_rad", "theta_dot_rad_s"] {
        let (v, err) = restitution(&slow, column);
        assert!(codes(&v).contains(&"too_few_samples".to_string()), "{column}: {v}");
        assert!(
            err.contains("warning:") && err.contains("fewer than 6 samples"),
            "{err}"
        );
        let rate: f64 = err
            .split("sample at ")
            .nth(1)
            .and_then(|s| s.split(' ').next())
            .and_then(|s| s.parse().ok())
            .expect("a rate named");
        assert!(rate > 25.0, "{err}");
        let mean = v["mean_ratio"].as_f64().unwrap();
        assert!((mean - gamma).abs() < 1e-3, "{column}: {mean}");
    }
}

/// Under a harmonic ground motion the record is forced: `ground_moves` is warned of from θ
/// and from θ̇ (the ground column of history.csv is not zero), and `ratio_above_one` is
/// warned of exactly when an impact's ratio exceeds 1.
#[test]
fn a_forced_record_is_warned_of() {
    let dir = out_dir("warnings_forced");
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model-wide",
        "--harmonic",
        "0.3,2,10",
        "--kind",
        "rigid",
        "--dt",
        "0.01",
        "--out",
        dir.to_str().unwrap(),
    ]);
    for column in ["theta_rad", "theta_dot_rad_s"] {
        let (v, err) = restitution(&dir.join("history.csv"), column);
        let c = codes(&v);
        assert!(c.contains(&"ground_moves".to_string()), "{column}: {v}");
        assert!(err.contains("the ground moves"), "{err}");
        let above = v["impacts"]
            .as_array()
            .unwrap()
            .iter()
            .any(|i| i["ratio"].as_f64().unwrap() > 1.0);
        assert_eq!(c.contains(&"ratio_above_one".to_string()), above, "{column}: {v}");
    }
    // A ground column named but absent is bad input, naming the file and the column.
    let h = dir.join("history.csv");
    let e = refused(&[
        "identify",
        "restitution",
        "--input",
        h.to_str().unwrap(),
        "--ground",
        "table_g",
    ]);
    assert!(e.contains("history.csv") && e.contains("table_g"), "{e}");
    // θ̇ of this run has impacts above 1 (energy from the ground).
    let (v, _) = restitution(&dir.join("history.csv"), "theta_dot_rad_s");
    assert!(codes(&v).contains(&"ratio_above_one".to_string()), "{v}");
}

/// `identify arx --json` on the history.csv of `dir`, orders up to 8: the JSON and stderr.
fn arx(dir: &Path) -> (Value, String) {
    let cols = format!("{}:t_s,ground_accel_g,deck_accel_g", dir.join("history.csv").display());
    let o = rocking_ok(&["identify", "arx", "--columns", &cols, "--max-order", "8", "--json"]);
    (serde_json::from_slice(&o.stdout).unwrap(), stderr(&o))
}

/// A run that rocked: ARX is warned of as not linear (the share of rocking rows of the
/// history's phase column named) and, its order at the search's top (na = 8 of 8; with
/// the default 20, na = 20), as at the limit. The fixed-base twin under the same motion gets
/// neither warning, and its first mode is `info`'s f1 within 1e-4 (the tolerance of
/// identify_cli.rs).
#[test]
fn arx_warns_of_rocking_and_of_an_order_at_the_limit() {
    let rock = out_dir("warnings_arx_rock");
    let fixed = out_dir("warnings_arx_fixed");
    for (dir, kind) in [(&rock, "flexible"), (&fixed, "fixed")] {
        rocking_ok(&[
            "simulate",
            "--preset",
            "paper-model",
            "--kind",
            kind,
            "--harmonic",
            "0.3,3,10",
            "--out",
            dir.to_str().unwrap(),
        ]);
    }
    let (h, rows) = csv(&rock.join("history.csv"));
    let phase = h.iter().position(|c| c == "phase").unwrap();
    let rocking_rows = rows.iter().filter(|r| r[phase].starts_with("rock")).count();
    assert!(rocking_rows > rows.len() / 2, "the run rocks");
    let (v, err) = arx(&rock);
    let c = codes(&v);
    assert!(c.contains(&"not_linear".to_string()), "{v}");
    assert!(err.contains("the system is not linear"), "{err}");
    assert_eq!(v["order"]["na"].as_u64(), Some(8), "{v}");
    assert!(c.contains(&"order_at_limit".to_string()), "{v}");
    assert!(err.contains("--max-order"), "{err}");

    let (v, err) = arx(&fixed);
    assert!(codes(&v).is_empty(), "{v}");
    assert!(!err.contains("warning"), "{err}");
    let o = rocking_ok(&["info", "--preset", "paper-model", "--json"]);
    let f1 = serde_json::from_slice::<Value>(&o.stdout).unwrap()["f1_hz"]
        .as_f64()
        .unwrap();
    let f = v["modes"][0]["frequency_hz"].as_f64().unwrap();
    assert!(rel(f, f1) < 1e-4, "{f} against {f1}");
}
