//! The support's reactions through the program's files (docs/model.md#reactions,
//! docs/model.md#lift-off).

mod common;

use common::*;
use std::f64::consts::{PI, TAU};

/// A block at rest moves with the ground: H = M a_h and V = M(g + a_v), so every row's
/// friction demand is |a_h/g|/(1 + a_v/g) of its own ground columns, and V = M g (1 + a_v/g)
/// with M = 1000 kg, g = 9.81 m/s² (the block preset).
#[test]
fn a_block_at_rest_asks_the_grounds_own_friction() {
    let dir = out_dir("reactions-rest");
    let d = dir.to_str().unwrap();
    rocking_ok(&[
        "simulate",
        "--preset",
        "block",
        "--harmonic",
        "0.1,1.3,2",
        "--vertical-harmonic",
        "0.3,4.1,2,0.4",
        "--out",
        d,
    ]);
    let (h, rows) = csv(&dir.join("history.csv"));
    let col = |name: &str| h.iter().position(|c| c == name).unwrap();
    let num = |r: &Vec<String>, name: &str| r[col(name)].parse::<f64>().unwrap();
    assert!(rows.len() > 200, "{} rows", rows.len());
    for r in &rows {
        assert_eq!(r[col("phase")], "rest", "0.1 g stays below g' tan α ≥ 0.7 × 0.2 g");
        let (ah, av) = (num(r, "ground_accel_g"), num(r, "ground_accel_v_g"));
        let want = ah.abs() / (1.0 + av);
        assert!(
            (num(r, "friction_demand") - want).abs() <= 1e-14 * want.max(1e-300),
            "{r:?}"
        );
        assert!(rel(num(r, "reaction_v_n"), 1000.0 * 9.81 * (1.0 + av)) < 1e-12, "{r:?}");
        assert_eq!(r[col("foot_friction_demand")], r[col("friction_demand")], "one contact");
    }
    let s = json(&dir.join("summary.json"));
    let peak = rows.iter().map(|r| num(r, "friction_demand")).fold(0.0, f64::max);
    assert_eq!(s["peaks"]["friction_demand"].as_f64(), Some(peak));
    assert!(s["lift_off_first_s"].is_null());
}

/// Under a_v = −1.2 g sin ωt (phase π) the block's weight vanishes where sin ωt = 1/1.2: the
/// first row after t = asin(1/1.2)/ω is the lift-off, warned of once.
#[test]
fn lift_off_is_reported_once() {
    let dir = out_dir("reactions-lift-off");
    let d = dir.to_str().unwrap();
    let phase = format!("1.2,2,1,{PI}");
    let o = rocking_ok(&[
        "simulate",
        "--preset",
        "block",
        "--vertical-harmonic",
        &phase,
        "--dt",
        "0.001",
        "--out",
        d,
    ]);
    let s = json(&dir.join("summary.json"));
    let t = s["lift_off_first_s"].as_f64().expect("a lift-off");
    let expected = (1.0 / 1.2_f64).asin() / (TAU * 2.0);
    assert!(t >= expected && t < expected + 1e-3, "{t} against {expected}");
    assert_eq!(
        stderr(&o).matches("would have had to pull").count(),
        1,
        "{}",
        stderr(&o)
    );
    // And the rows say so: V < 0 there, and no friction demand.
    let (h, rows) = csv(&dir.join("history.csv"));
    let col = |name: &str| h.iter().position(|c| c == name).unwrap();
    let row = rows
        .iter()
        .find(|r| r[col("t_s")].parse::<f64>().unwrap() == t)
        .unwrap();
    assert!(row[col("reaction_v_n")].parse::<f64>().unwrap() < 0.0);
    assert_eq!(row[col("friction_demand")], "");
}
