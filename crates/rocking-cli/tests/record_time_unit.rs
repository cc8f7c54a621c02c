//! The unit of a two-column record's time column as the binary reads it: `time (ms)` in
//! the header is honoured by record-info and simulate, a unit not understood is refused,
//! and a coarse sample interval is warned of.

mod common;

use common::*;
use std::fs;

/// two_column_ms.csv holds 9 rows 5 ms apart (t = 0, 5, …, 40 ms): dt = 0.005 s and
/// duration (9 − 1)·0.005 = 0.04 s, from the file's own rows.
#[test]
fn record_info_reads_a_time_column_in_milliseconds() {
    let f = fixture("two_column_ms.csv");
    let o = rocking_ok(&["record-info", &f, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["npts"], 9);
    let dt = v["dt_s"].as_f64().unwrap();
    let duration = v["duration_s"].as_f64().unwrap();
    assert!((dt - 0.005).abs() <= 1e-15, "dt {dt}");
    assert!((duration - 0.04).abs() <= 1e-12, "duration {duration}");
    assert!(!stderr(&o).contains("coarse"), "{}", stderr(&o));
}

/// simulate plays the 0.04 s of the file, not 40 s: with no tail the run ends at 0.04 s.
#[test]
fn simulate_plays_a_millisecond_record_for_its_own_length() {
    let dir = out_dir("time-unit-simulate");
    let f = fixture("two_column_ms.csv");
    let o = rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "rigid",
        "--record",
        &f,
        "--tail",
        "0",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(!stderr(&o).contains("coarse"), "{}", stderr(&o));
    let s = json(&dir.join("summary.json"));
    let end = s["excitation_end_s"].as_f64().unwrap();
    let simulated = s["simulated_time_s"].as_f64().unwrap();
    assert!((end - 0.04).abs() <= 1e-12, "excitation end {end}");
    assert!((simulated - 0.04).abs() <= 1e-12, "simulated {simulated}");
}

#[test]
fn a_time_unit_not_understood_is_refused() {
    let f = fixture("bad_two_column_time_unit.csv");
    let e = refused(&["record-info", &f]);
    assert!(e.contains("bad_two_column_time_unit.csv:2:"), "{e}");
    assert!(e.contains("unit `min` is not understood"), "{e}");
    assert!(e.contains("expected s, sec,") && e.contains("ms, msec"), "{e}");
}

/// A header without a time unit means seconds; a 5 s step is read as such and warned of
/// by record-info and simulate.
#[test]
fn a_coarse_sample_interval_is_warned_of() {
    let dir = out_dir("time-unit-coarse");
    fs::create_dir_all(&dir).unwrap();
    let f = dir.join("coarse.csv");
    fs::write(&f, "time,acc (g)\n0,0.01\n5,0.02\n10,0.01\n").unwrap();
    let f = f.to_str().unwrap();
    let warning = "sample interval 5 s is coarse for a structure's response: is the time column in seconds?";
    let o = rocking_ok(&["record-info", f, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["dt_s"], 5.0);
    assert!(
        stderr(&o).contains(&format!("warning: {f}: {warning}")),
        "{}",
        stderr(&o)
    );
    let out = dir.join("run");
    let o = rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "rigid",
        "--record",
        f,
        "--tail",
        "0",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(stderr(&o).contains(warning), "{}", stderr(&o));
}
