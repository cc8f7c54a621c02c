//! A vertical ground motion as a user gives it: `--vertical FILE` and
//! `--vertical-harmonic` beside a horizontal motion, alone, with free rocking and in a
//! comparison; the column `ground_accel_v_g` of history.csv, summary.json's
//! `excitation.vertical`, and the refusals of bad input.

mod common;

use common::*;
use serde_json::Value;
use std::f64::consts::TAU;
use std::path::Path;

/// The horizontal fixture: 7 samples at 0.01 s in g, its peak |a| 0.125 g at t = 0.02 s
/// (at2_nga_west2.AT2.txt).
const HORIZONTAL: &str = "at2_nga_west2.AT2.txt";
/// The vertical fixture: 11 samples at 0.02 s in g (two_column_vertical.csv), as written there.
const VERTICAL: &str = "two_column_vertical.csv";
const VERTICAL_G: [f64; 11] = [0.0, 0.02, -0.04, 0.06, -0.08, 0.05, -0.03, 0.01, -0.005, 0.002, 0.0];
/// The fixtures' PGAs [g]: the largest |value| of each file.
const PGA_H: f64 = 0.125;
const PGA_V: f64 = 0.08;
/// The g of the presets [m/s²] (rocking-io presets: gravity = 9.81).
const G: f64 = 9.81;

/// A run's history.csv: its header and rows.
struct History {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl History {
    fn read(dir: &Path) -> History {
        let (header, rows) = csv(&dir.join("history.csv"));
        History { header, rows }
    }

    fn col(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|c| c == name)
            .unwrap_or_else(|| panic!("no {name}"))
    }

    /// The values of a numeric column.
    fn values(&self, name: &str) -> Vec<f64> {
        let c = self.col(name);
        self.rows.iter().map(|r| r[c].parse().unwrap()).collect()
    }

    /// The values of `name` by the time of their row, as written (an event's two rows are
    /// at one time, with the same ground).
    fn by_time(&self, name: &str) -> std::collections::HashMap<String, f64> {
        let (t, c) = (self.col("t_s"), self.col(name));
        self.rows
            .iter()
            .map(|r| (r[t].clone(), r[c].parse().unwrap()))
            .collect()
    }

    /// The value of `name` in the row at time `t` [s] (within 1e-12 s); it must exist.
    fn at(&self, t: f64, name: &str) -> f64 {
        let times = self.values("t_s");
        let i = times
            .iter()
            .position(|x| (x - t).abs() < 1e-12)
            .unwrap_or_else(|| panic!("no row at t = {t}"));
        self.values(name)[i]
    }
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// `rocking simulate` with `args` into `dir`; its history and summary.
fn simulate(dir: &Path, args: &[&str]) -> (History, Value) {
    let mut all = vec!["simulate"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--out", s(dir)]);
    rocking_ok(&all);
    (History::read(dir), json(&dir.join("summary.json")))
}

fn peak(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |m, x| m.max(x.abs()))
}

/// Every field of two histories is the same text, except the vertical column, which must
/// read as 0 in `with`; and the events are the same.
fn same_but_a_zero_vertical(without: &Path, with: &Path) {
    let (a, b) = (History::read(without), History::read(with));
    assert_eq!(a.header, b.header);
    assert_eq!(a.rows.len(), b.rows.len());
    let v = b.col("ground_accel_v_g");
    for (ra, rb) in a.rows.iter().zip(&b.rows) {
        for (c, (x, y)) in ra.iter().zip(rb).enumerate() {
            if c == v {
                assert_eq!(y.parse::<f64>().unwrap(), 0.0, "{rb:?}");
            } else {
                assert_eq!(x, y, "{}: {ra:?} against {rb:?}", a.header[c]);
            }
        }
    }
    let events = |d: &Path| std::fs::read_to_string(d.join("events.csv")).unwrap();
    assert_eq!(events(without), events(with));
}

/// A vertical harmonic of amplitude 0 on the rigid block: g' = g + 0 = g, so every
/// gravity term is scaled by λ = g'/g = 1 exactly and every value of the history is the
/// run's without it; the new column is 0. Under a horizontal harmonic (the vertical one of
/// the same frequency and duration, so that the step and the motion's end are the same)
/// and in free rocking.
#[test]
fn a_zero_vertical_harmonic_changes_nothing_on_a_block() {
    let dir = out_dir("vertical-zero");
    for (name, motion, vertical) in [
        ("harmonic", ["--harmonic", "0.4,2,3"], "0,2,3"),
        ("free", ["--free", "0.5"], "0,1,3"),
    ] {
        let (without, with) = (dir.join(format!("{name}-0")), dir.join(format!("{name}-v")));
        let base = ["--preset", "block", motion[0], motion[1]];
        simulate(&without, &base);
        let mut args = base.to_vec();
        args.extend_from_slice(&["--vertical-harmonic", vertical]);
        let (_, v) = simulate(&with, &args);
        same_but_a_zero_vertical(&without, &with);
        assert_eq!(v["excitation"]["vertical"]["amplitude_g"], 0.0);
    }
}

/// The vertical column is a_v/g = A·sin(2πft + φ) at every grid time while the harmonic
/// lasts (the closed form of --vertical-harmonic A,f,d,φ), and 0 after; beside a one-sine
/// pulse of 0.1 g and 0.5 s, sin(2πt/T)·0.1 g for t ≤ T.
#[test]
fn the_vertical_column_is_the_closed_form_harmonic() {
    let dir = out_dir("vertical-harmonic-column");
    let (a, f, d, phi) = (0.3, 2.5, 1.6, 0.7);
    let (h, _) = simulate(
        &dir,
        &[
            "--preset",
            "paper-model",
            "--pulse",
            "sine,0.1,0.5",
            "--vertical-harmonic",
            "0.3,2.5,1.6,0.7",
        ],
    );
    let (t, av, ah) = (
        h.values("t_s"),
        h.values("ground_accel_v_g"),
        h.values("ground_accel_g"),
    );
    let mut inside = 0;
    for ((t, av), ah) in t.iter().zip(&av).zip(&ah) {
        if *t < d {
            assert!((av - a * (TAU * f * t + phi).sin()).abs() < 1e-12, "t = {t}: {av}");
            inside += 1;
        } else if *t > d {
            assert_eq!(*av, 0.0, "t = {t}");
        }
        if *t < 0.5 {
            assert!((ah - 0.1 * (TAU * t / 0.5).sin()).abs() < 1e-12, "t = {t}: {ah}");
        }
    }
    assert!(inside > 100, "{inside} rows inside the harmonic");
    // The flexible pier vibrates on: the run lasts the later end, 1.6 s, plus the 5 s tail.
    assert!((t.last().unwrap() - (d + 5.0)).abs() < 1e-9, "{:?}", t.last());
}

/// A vertical record at 0.02 s beside a horizontal one at 0.01 s: both are interpolated
/// on the grid, which holds every sample of both, so that the vertical column is the
/// file's value at each of its sample times (to the rounding of g → m/s² → g), and the
/// horizontal column the other file's.
#[test]
fn a_vertical_record_of_another_sample_interval_plays_its_samples() {
    let dir = out_dir("vertical-record-samples");
    let (h, summary) = simulate(
        &dir,
        &[
            "--preset",
            "block",
            "--record",
            &fixture(HORIZONTAL),
            "--vertical",
            &fixture(VERTICAL),
        ],
    );
    for (k, v) in VERTICAL_G.iter().enumerate() {
        let t = 0.02 * k as f64;
        assert!((h.at(t, "ground_accel_v_g") - v).abs() < 1e-15, "t = {t}");
    }
    // at2_nga_west2.AT2.txt's third sample, 0.125 g at 0.02 s.
    assert!((h.at(0.02, "ground_accel_g") - 0.125).abs() < 1e-15);
    // The ground is at rest after the later end, the vertical record's 0.2 s; the block,
    // which never lifted off, is then at rest.
    let got = ["excitation_end_s", "simulated_time_s"].map(|k| summary[k].as_f64().unwrap());
    assert!(got.iter().all(|t| (t - 0.2).abs() < 1e-12), "{got:?}");
    let v = &summary["excitation"]["vertical"];
    assert_eq!((v["type"].as_str(), v["dt_s"].as_f64()), (Some("record"), Some(0.02)));
}

/// `--pga` scales both records by the same factor: the vertical column's peak over the
/// horizontal column's is the files' own PGA ratio, 0.08/0.125 = 0.64; `--vertical-scale
/// 0.5` plays the vertical file at exactly half its values, whatever the horizontal's
/// factor.
#[test]
fn pga_keeps_v_over_h_and_vertical_scale_is_exactly_its_factor() {
    let dir = out_dir("vertical-record-scale");
    let (hf, vf) = (fixture(HORIZONTAL), fixture(VERTICAL));
    let run = |name: &str, extra: &[&str]| {
        let mut args = vec!["--preset", "block", "--record", &hf, "--vertical", &vf, "--pga", "0.3"];
        args.extend_from_slice(extra);
        simulate(&dir.join(name), &args)
    };
    let (h, summary) = run("pga", &[]);
    let (ph, pv) = (peak(&h.values("ground_accel_g")), peak(&h.values("ground_accel_v_g")));
    assert!((ph - 0.3).abs() < 1e-12, "{ph}");
    assert!((pv / ph - PGA_V / PGA_H).abs() < 1e-12, "{pv} / {ph}");
    let v = &summary["excitation"]["vertical"];
    assert!((v["scale"].as_f64().unwrap() - 0.3 / PGA_H).abs() < 1e-12);
    assert!((v["pga_g"].as_f64().unwrap() - PGA_V * 0.3 / PGA_H).abs() < 1e-12);
    assert_eq!(v["scale_with_horizontal"], true);

    let (half, summary) = run("half", &["--vertical-scale", "0.5"]);
    let (one, _) = run("one", &["--vertical-scale", "1"]);
    for (k, v) in VERTICAL_G.iter().enumerate() {
        let t = 0.02 * k as f64;
        assert!((half.at(t, "ground_accel_v_g") - 0.5 * v).abs() < 1e-15, "t = {t}");
    }
    // Halving is exact in binary: at every time of both grids the value is half the
    // factor 1's, bit for bit.
    let (a, b) = (half.by_time("ground_accel_v_g"), one.by_time("ground_accel_v_g"));
    let common: Vec<&String> = a.keys().filter(|t| b.contains_key(*t)).collect();
    assert!(common.len() > 10, "{} common times", common.len());
    for t in common {
        assert_eq!(a[t].to_bits(), (0.5 * b[t]).to_bits(), "t = {t}");
    }
    let v = &summary["excitation"]["vertical"];
    assert_eq!(
        (v["scale"].as_f64(), &v["scale_with_horizontal"]),
        (Some(0.5), &Value::Bool(false))
    );
}

/// One COSMOS file gives both components: channel 1 (azimuth 360) as the horizontal
/// motion, channel 3 (`Vertical` in text line 9) as the vertical one, 10 samples each at
/// 10 ms (real-header value #62) in cm/s², as the file writes them; a vertical channel
/// given as --vertical is not warned of. A horizontal channel given as --vertical is, once.
#[test]
fn a_cosmos_file_gives_both_components() {
    let dir = out_dir("vertical-cosmos");
    let f = fixture("cosmos_v2_three_orientations.V2c.txt");
    let ch1 = [1.0, -2.0, 3.0, -4.0, 5.0, -6.0, 7.0, -8.0, 9.0, -10.0];
    let ch3 = [0.25, -0.5, 0.75, -1.0, 1.25, -1.5, 1.75, -2.0, 2.25, -2.5];
    let args = [
        "simulate",
        "--preset",
        "block",
        "--record",
        &f,
        "--channel",
        "1",
        "--vertical",
        &f,
        "--vertical-channel",
        "3",
        "--out",
        s(&dir),
    ];
    let o = rocking_ok(&args);
    let err = stderr(&o);
    assert!(!err.contains("warning"), "{err}");
    let h = History::read(&dir);
    for i in 0..10 {
        let t = 0.01 * i as f64;
        // cm/s² → g of the model: × 0.01 / 9.81.
        assert!((h.at(t, "ground_accel_g") - ch1[i] * 0.01 / G).abs() < 1e-15, "t = {t}");
        assert!(
            (h.at(t, "ground_accel_v_g") - ch3[i] * 0.01 / G).abs() < 1e-15,
            "t = {t}"
        );
    }
    let o = rocking_ok(&[
        "simulate",
        "--preset",
        "block",
        "--harmonic",
        "0.1,2,1",
        "--vertical",
        &f,
        "--vertical-channel",
        "1",
    ]);
    let warned = warnings(&o);
    assert_eq!(warned.len(), 1, "{warned:?}");
    assert!(
        warned[0].contains("channel 1") && warned[0].contains("is horizontal") && warned[0].contains("as the vertical"),
        "{warned:?}"
    );
}

/// summary.json's `excitation.vertical`: what the record is (file, channel, units, dt, its
/// duration (10 − 1)·0.01 s, the factor applied, its PGA 2.5 cm/s² in g) or what the
/// harmonic is; null, and present, without a vertical motion.
#[test]
fn the_summary_describes_the_vertical_motion() {
    let dir = out_dir("vertical-summary");
    let f = fixture("cosmos_v2_three_orientations.V2c.txt");
    let (_, s) = simulate(
        &dir.join("record"),
        &[
            "--preset",
            "block",
            "--free",
            "0.3",
            "--vertical",
            &f,
            "--vertical-channel",
            "3",
        ],
    );
    let v = &s["excitation"]["vertical"];
    assert_eq!(v["type"], "record");
    assert_eq!(v["file"], f.as_str());
    assert_eq!((v["channel"].as_u64(), v["channels"].as_u64()), (Some(3), Some(3)));
    assert_eq!(
        (v["format"].as_str(), v["units"].as_str()),
        (Some("cosmos-v2"), Some("cm/s2"))
    );
    assert_eq!(v["dt_s"].as_f64(), Some(0.01));
    assert!((v["duration_s"].as_f64().unwrap() - 0.09).abs() < 1e-12);
    assert_eq!(v["scale"].as_f64(), Some(1.0));
    assert!((v["pga_g"].as_f64().unwrap() - 2.5 * 0.01 / G).abs() < 1e-15);
    // Free rocking with a vertical motion: released from θ0, as without one.
    assert_eq!(s["excitation"]["type"], "free");

    let (_, s) = simulate(
        &dir.join("harmonic"),
        &["--preset", "block", "--vertical-harmonic", "0.25,3,2,-0.5"],
    );
    let v = &s["excitation"]["vertical"];
    assert_eq!(v["type"], "harmonic");
    let got = [
        &v["amplitude_g"],
        &v["frequency_hz"],
        &v["duration_s"],
        &v["phase_rad"],
        &v["pga_g"],
    ];
    assert_eq!(got.map(|x| x.as_f64().unwrap()), [0.25, 3.0, 2.0, -0.5, 0.25]);
    assert_eq!(s["excitation"]["type"], "none");

    let (_, s) = simulate(&dir.join("none"), &["--preset", "block", "--harmonic", "0.1,2,1"]);
    let e = s["excitation"].as_object().unwrap();
    assert_eq!(e.get("vertical"), Some(&Value::Null));
}

/// Bad input is refused with exit status 2 and a message that names the option or file
/// and says what was expected.
#[test]
fn bad_vertical_input_is_refused() {
    let block = ["simulate", "--preset", "block"];
    let refuse = |extra: &[&str], expect: &[&str]| {
        let mut args = block.to_vec();
        args.extend_from_slice(extra);
        let e = refused(&args);
        for x in expect {
            assert!(e.contains(x), "{extra:?}: `{x}` not in {e}");
        }
    };
    refuse(
        &["--harmonic", "0.1,2,1", "--vertical", "/nonexistent/v.csv"],
        &["/nonexistent/v.csv", "cannot open the vertical record (--vertical)"],
    );
    let what = "AMP_G,FREQ_HZ,DURATION_S[,PHASE_RAD]";
    refuse(
        &["--vertical-harmonic", "0.3,2"],
        &["--vertical-harmonic", "'0.3,2'", what, "got 2"],
    );
    refuse(
        &["--vertical-harmonic", "a,b,c"],
        &["--vertical-harmonic", "`a` is not a finite number", what],
    );
    refuse(
        &["--vertical-harmonic", "0.3,-2,5"],
        &["--vertical-harmonic", "the frequency -2 Hz must be > 0"],
    );
    refuse(
        &["--harmonic", "0.1,2,1", "--vertical-channel", "3"],
        &["--vertical-channel applies to a vertical record", "--vertical FILE"],
    );
    refuse(
        &["--vertical", &fixture(VERTICAL), "--vertical-harmonic", "0.1,2,1"],
        &["--vertical <FILE>", "cannot be used with", "--vertical-harmonic"],
    );
    refuse(
        &["--vertical-harmonic", "0.1,2,1", "--vertical-scale", "2"],
        &[
            "--vertical-scale applies to a vertical record",
            "not to --vertical-harmonic",
        ],
    );
    refuse(
        &["--vertical", &fixture(VERTICAL), "--vertical-scale", "0"],
        &["--vertical-scale 0", "expected a finite number > 0"],
    );
    refuse(
        &["--vertical", &fixture("bad_two_column_no_units.txt")],
        &["bad_two_column_no_units.txt", "--units"],
    );
    refuse(
        &["--vertical-harmonic", "0.1,2,1", "--pga", "0.3"],
        &["--pga does not apply to --vertical-harmonic alone"],
    );
    refuse(&[], &["no excitation given", "--vertical-harmonic"]);
}

/// Both piers of a comparison get the same vertical motion, scaled with the horizontal
/// record to each level: its PGA over the level is the files' ratio 0.64 at every level.
#[test]
fn a_comparison_gives_both_piers_the_vertical_motion_at_each_level() {
    let dir = out_dir("vertical-compare");
    rocking_ok(&[
        "compare",
        "--preset",
        "paper-model",
        "--record",
        &fixture(HORIZONTAL),
        "--vertical",
        &fixture(VERTICAL),
        "--pga",
        "0.2,0.4",
        "--out",
        s(&dir),
    ]);
    for level in [0.2, 0.4] {
        let runs = ["conventional", "rocking"].map(|t| dir.join(format!("{level}")).join(t));
        let [c, r] = runs.each_ref().map(|d| History::read(d));
        let (vc, vr) = (c.by_time("ground_accel_v_g"), r.by_time("ground_accel_v_g"));
        // Every grid time of the conventional run is one of the rocking run's (its rows at
        // events are more), with the same vertical ground.
        assert!(vc.iter().all(|(t, v)| vr.get(t) == Some(v)), "{level} g");
        let (ph, pv) = (peak(&c.values("ground_accel_g")), peak(&c.values("ground_accel_v_g")));
        assert!(
            (ph - level).abs() < 1e-12 && (pv / ph - PGA_V / PGA_H).abs() < 1e-12,
            "{level}: {pv}/{ph}"
        );
        let v = &json(&runs[1].join("summary.json"))["excitation"]["vertical"];
        assert!(
            (v["pga_g"].as_f64().unwrap() - PGA_V * level / PGA_H).abs() < 1e-12,
            "{level}"
        );
    }
}
