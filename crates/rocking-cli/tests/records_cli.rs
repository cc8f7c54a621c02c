//! Recorded and synthetic motions through the binary: record-info, simulate --record,
//! compare on a synthetic motion (the paper's Table II layout).

mod common;

use common::*;
use std::path::Path;

fn fixture(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../rocking-io/tests/fixtures/records")
        .join(name)
        .display()
        .to_string()
}

/// `compare` end to end on a synthetic motion. The fixed-base pier is linear, so its peak
/// deck acceleration scales with the PGA exactly (to round-off, 1e-9); each reduction is
/// 100·(1 − rocking/conventional) of the two runs' own summaries.
#[test]
fn compare_on_a_synthetic_motion() {
    let dir = out_dir("compare");
    let o = rocking_ok(&[
        "compare",
        "--preset",
        "paper-model",
        "--synthetic",
        "7,,6",
        "--pga",
        "0.1,0.2,0.4",
        "--kind",
        "rigid",
        "--tail",
        "1",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("PGA = 0.2 g") && stdout.contains("Reduct. (%)"),
        "{stdout}"
    );
    let table = json(&dir.join("table.json"));
    let levels = table.as_array().unwrap();
    assert_eq!(levels.len(), 3);
    let acc = |i: usize| levels[i]["conventional"]["deck_accel_g"].as_f64().unwrap();
    for (i, pga) in [(0, 0.1), (1, 0.2), (2, 0.4)] {
        assert_eq!(levels[i]["pga_g"].as_f64().unwrap(), pga);
        assert!(
            rel(acc(i) / pga, acc(0) / 0.1) < 1e-9,
            "level {i}: {} vs {}",
            acc(i) / pga,
            acc(0) / 0.1
        );
        // The runs' own files.
        let c = json(&dir.join(format!("{pga}/conventional/summary.json")));
        let r = json(&dir.join(format!("{pga}/rocking/summary.json")));
        for (key, red) in [("deck_accel_g", "deck_accel"), ("om_over_om_cr", "om_over_om_cr")] {
            let (cv, rv) = (c["peaks"][key].as_f64().unwrap(), r["peaks"][key].as_f64().unwrap());
            let expect = 100.0 * (1.0 - rv / cv);
            let got = levels[i]["reduction_percent"][red].as_f64();
            // An overturned pier has no reduction (its peaks are those of the collapse).
            if r["outcome"] == "overturned" {
                assert_eq!(got, None, "{pga} g overturned: {key}");
                continue;
            }
            let got = got.unwrap();
            assert!((got - expect).abs() < 1e-12, "{key}: {got} vs {expect}");
        }
        assert_eq!(levels[i]["rocking"]["outcome"], r["outcome"]);
        assert!(dir.join(format!("{pga}/rocking/history.csv")).exists());
        // The rigid rocking pier carries at most OM_cr: it rocks at a constant moment, and at
        // rest |ẍg| ≤ a_up. Uplift is located to 1e-13 s, where ẍg overshoots a_up by about
        // jerk·1e-13 s, well below 1e-9 of a_up.
        assert!(levels[i]["rocking"]["om_over_om_cr"].as_f64().unwrap() <= 1.0 + 1e-9);
    }
    let csv = std::fs::read_to_string(dir.join("table.csv")).unwrap();
    assert!(
        csv.starts_with("quantity,conventional_0.1g,rocking_0.1g,reduction_0.1g_percent,"),
        "{csv}"
    );
}

#[test]
fn record_info_of_a_fixture() {
    // The fixture at2_nga_west2.AT2.txt holds a hand-written record; its PGA is checked against
    // the largest |value| in its text, found here independently.
    let path = fixture("at2_nga_west2.AT2.txt");
    let text = std::fs::read_to_string(&path).unwrap();
    let peak = text
        .lines()
        .skip(4)
        .flat_map(|l| l.split_whitespace())
        .filter_map(|v| v.trim_end_matches(',').parse::<f64>().ok())
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    let o = rocking_ok(&["record-info", &path, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for key in [
        "npts",
        "dt_s",
        "duration_s",
        "pga_g",
        "pga_time_s",
        "pgv_m_s",
        "pgd_m",
        "arias_m_s",
        "d5_95_s",
        "format",
        "units",
    ] {
        assert!(!v[key].is_null(), "{key}");
    }
    assert_eq!(v["format"], "peer-at2");
    assert_eq!(v["units"], "g");
    assert!(rel(v["pga_g"].as_f64().unwrap(), peak) < 1e-12);
}

#[test]
fn simulate_with_a_record_scaled_and_time_scaled() {
    let dir = out_dir("record");
    let path = fixture("at2_nga_west2.AT2.txt");
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "fixed",
        "--record",
        &path,
        "--pga",
        "0.3",
        "--time-scale",
        "0.5",
        "--tail",
        "0.5",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let s = json(&dir.join("summary.json"));
    let ex = &s["excitation"];
    assert_eq!(ex["type"], "record");
    assert!(rel(ex["pga_g"].as_f64().unwrap(), 0.3) < 1e-12);
    // Played dt = 0.5 · record dt; the run is the record's length plus the tail.
    let dt = ex["dt_s"].as_f64().unwrap();
    assert!(rel(ex["played_dt_s"].as_f64().unwrap(), 0.5 * dt) < 1e-15);
    let end = ex["end_s"].as_f64().unwrap();
    assert!(rel(end, 0.5 * dt * (ex["npts"].as_f64().unwrap() - 1.0)) < 1e-12);
    assert!(s["simulated_time_s"].as_f64().unwrap() >= end + 0.5 - 0.0025);
    // The history's ground column peaks at the target (the record's samples fall on or
    // between grid points, so the grid peak is at most the PGA).
    let text = std::fs::read_to_string(dir.join("history.csv")).unwrap();
    let peak = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse::<f64>().unwrap().abs())
        .fold(0.0, f64::max);
    assert!(peak <= 0.3 + 1e-12 && peak > 0.25, "{peak}");
}

#[test]
fn a_bad_record_exits_with_2_and_names_the_line() {
    let path = fixture("bad_at2_not_a_number.AT2.txt");
    let o = rocking(&["record-info", &path]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    let first = e.lines().next().unwrap();
    assert!(first.starts_with(&format!("error: {path}:")), "{first}");
    let o = rocking(&[
        "simulate",
        "--preset",
        "paper-model",
        "--record",
        &fixture("bad_two_column_no_units.txt"),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--units"), "{}", stderr(&o));
    let o = rocking(&[
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.1,1,1",
        "--pga",
        "0.3",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        stderr(&o).trim(),
        "error: --pga does not apply to --harmonic: it applies to --record, --synthetic"
    );
}

/// Needs ROCKING_RECORDS_DIR (run with `--include-ignored`): the paper's El Centro (the 0.02 s Peknold series) played 8×
/// faster. Its PGA is 0.31882 g at t = 2.02 s (data README), so at --time-scale 0.125 the
/// peak is at 0.2525 s.
#[test]
#[ignore = "needs ROCKING_RECORDS_DIR"]
fn el_centro_through_the_binary() {
    let dir = std::env::var("ROCKING_RECORDS_DIR")
        .expect("ROCKING_RECORDS_DIR names the folder of the recorded ground motions");
    let file = Path::new(&dir).join("elCentro.AT2").display().to_string();
    let o = rocking_ok(&["record-info", &file, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!((v["pga_g"].as_f64().unwrap() - 0.31882).abs() < 1e-4);
    assert!((v["pga_time_s"].as_f64().unwrap() - 2.02).abs() < 1e-9);
    assert_eq!(v["npts"], 1559);
    let out = out_dir("elcentro");
    rocking_ok(&[
        "compare",
        "--preset",
        "paper-model",
        "--record",
        &file,
        "--time-scale",
        "0.125",
        "--pga",
        "0.2,0.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    let t = json(&out.join("table.json"));
    // The conventional pier is linear: its deck acceleration grows in proportion to the PGA.
    let c = |i: usize| t[i]["conventional"]["deck_accel_g"].as_f64().unwrap();
    assert!(rel(c(1) / c(0), 2.5) < 1e-9);
    // The rocking pier's levels off: it grows by far less than 2.5 (the paper's result).
    let r = |i: usize| t[i]["rocking"]["deck_accel_g"].as_f64().unwrap();
    assert!(r(1) / r(0) < 1.5, "{} {}", r(0), r(1));
}
