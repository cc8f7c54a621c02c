//! The model's own consistency through the binary, on a pier a user wrote from
//! `rocking preset paper-model` (h = 8 m, b = 1 m, W = 2e6 N, P = 1e5 N, k = 5e9 N/m,
//! damping 5/2/2 %): a restitution rule that gives γ ≤ 0 (docs/model.md#restitution-nonpositive),
//! the damped column forces against the overturning moment (docs/model.md#outputs), and the
//! checks of the static load (docs/model.md#static-checks).

mod common;

use common::*;
use std::path::PathBuf;

/// The user's pier as a model file edited from the preset, with `height` and
/// `column_stiffness` as given and one more line `extra` in `[structure]` (or none).
fn pier_file(name: &str, height: f64, stiffness: &str, extra: &str) -> PathBuf {
    let preset = stdout(&rocking_ok(&["preset", "paper-model"]));
    let mut text = String::new();
    for line in preset.lines() {
        let key = line.split('=').next().unwrap_or("").trim();
        let new = match key {
            "height" => format!("height = {height}"),
            "half_width" => "half_width = 1.0".into(),
            "deck_weight" => "deck_weight = 2e6".into(),
            "column_weight" => "column_weight = 1e5".into(),
            "column_stiffness" if stiffness.is_empty() => continue,
            "column_stiffness" => format!("column_stiffness = {stiffness}"),
            "column_capacity" if extra.is_empty() => continue,
            "column_capacity" => extra.to_string(),
            // The preset's steel is not this pier's material.
            "material" => continue,
            _ => line.to_string(),
        };
        text.push_str(&new);
        text.push('\n');
        if key == "gravity" {
            text.push_str("damping = { sticking_horizontal = 0.05, sticking_vertical = 0.02, rocking_axial = 0.02 }\n");
        }
    }
    let path = out_dir(name).with_extension("toml");
    std::fs::write(&path, text).unwrap();
    path
}

/// The 1-based line of `path` that starts with `key`.
fn line_of(path: &PathBuf, key: &str) -> usize {
    let text = std::fs::read_to_string(path).unwrap();
    1 + text
        .lines()
        .position(|l| l.starts_with(key))
        .expect("the key is in the file")
}

/// γ of the squat pier h = b = 1 m, W/P = 20 by the corrected Eq. 9 with r = h/b = 1
/// (docs/model.md#restitution): [(W/P)(r² − 1) + (2/3)(r² − 2)] / [(W/P)(r² + 1) + (1/3)(2r² + 8)]
/// = (−2/3)/(40 + 10/3) = −1/65.
const SQUAT_GAMMA: f64 = -1.0 / 65.0;

#[test]
fn squat_pier_lands_once_and_stays_down() {
    let model = pier_file("squat", 1.0, "5e9", "");
    let m = model.to_str().unwrap();
    for (kind, after) in [("rigid", "rest"), ("flexible", "stick")] {
        let dir = out_dir(&format!("squat-{kind}"));
        let o = rocking_ok(&[
            "simulate",
            m,
            "--kind",
            kind,
            "--free",
            "0.5",
            "--out",
            dir.to_str().unwrap(),
        ]);
        // One warning, naming γ.
        let w = warnings(&o);
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(
            w[0].contains("γ = -0.015385 <= 0") && w[0].contains("ends the rocking"),
            "{}",
            w[0]
        );
        let (_, rows) = csv(&dir.join("events.csv"));
        let impacts: Vec<_> = rows.iter().filter(|r| r[1] == "impact").collect();
        // Exactly one impact, θ̇⁺ = 0, into rest or sticking; no reversal after it.
        assert_eq!(impacts.len(), 1, "{kind}: {rows:?}");
        assert_eq!(impacts[0][3], "0.0", "{kind}");
        assert_eq!(impacts[0][4], after, "{kind}");
        assert!(
            rows.iter().all(|r| r[1] != "uplift+" && r[1] != "uplift-"),
            "{kind}: {rows:?}"
        );
        let s = json(&dir.join("summary.json"));
        assert_eq!(s["outcome"], "at_rest", "{kind}");
        assert_eq!(s["impact_ends_rocking"], true);
        assert!(s["restitution_note"].as_str().unwrap().contains("ends the rocking"));
        // The rule's value is reported: the closed form to the rounding of a few operations.
        assert!((s["restitution"].as_f64().unwrap() - SQUAT_GAMMA).abs() < 1e-15);
    }
    // The slender pier (h = 8 m): no note, no warning.
    let slender = pier_file("slender", 8.0, "5e9", "");
    let dir = out_dir("slender-run");
    let o = rocking_ok(&[
        "simulate",
        slender.to_str().unwrap(),
        "--free",
        "0.5",
        "--duration",
        "1",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        warnings(&o).iter().all(|w| !w.contains("restitution")),
        "{:?}",
        warnings(&o)
    );
    let s = json(&dir.join("summary.json"));
    assert_eq!(s["impact_ends_rocking"], false);
    assert!(s["restitution_note"].is_null());
}

#[test]
fn info_and_restitution_mark_a_nonpositive_gamma() {
    let model = pier_file("squat-info", 1.0, "5e9", "");
    let m = model.to_str().unwrap();
    let v: serde_json::Value = serde_json::from_slice(&rocking_ok(&["info", m, "--json"]).stdout).unwrap();
    assert!((v["restitution_momentum"].as_f64().unwrap() - SQUAT_GAMMA).abs() < 1e-15);
    let note = v["restitution_note"].as_str().expect("a note");
    assert!(note.starts_with("restitution_momentum = -0.0153846 <= 0"), "{note}");
    // The paper's Eq. 9 as printed stays positive here: (2/3)(2)/(130/3) = 2/65.
    assert!((v["restitution_paper"].as_f64().unwrap() - 2.0 / 65.0).abs() < 1e-15);
    assert!(!note.contains("restitution_paper"), "{note}");
    let table = stdout(&rocking_ok(&["info", m]));
    assert!(
        table.lines().any(|l| l.starts_with("note: restitution_momentum")),
        "{table}"
    );
    // A slender model has no note.
    let slender: serde_json::Value =
        serde_json::from_slice(&rocking_ok(&["info", "--preset", "paper-model", "--json"]).stdout).unwrap();
    assert!(slender.get("restitution_note").is_none());
    // `restitution`: h/b = 1 at W/P = 20 is −1/65, marked; h/b = 2 is positive.
    let csv_path = out_dir("gamma").with_extension("csv");
    let o = rocking_ok(&[
        "restitution",
        "--aspect",
        "1:2:2",
        "--weight-ratio",
        "20",
        "--out",
        csv_path.to_str().unwrap(),
    ]);
    let text = stdout(&o);
    assert!(text.contains("-0.015385*"), "{text}");
    assert!(text.lines().any(|l| l.starts_with("* gamma <= 0")), "{text}");
    let two = text.lines().find(|l| l.trim_start().starts_with("2.0000")).unwrap();
    assert!(!two.contains('*'), "{two}");
    // The CSV keeps the rule's values (the figure draws them).
    let (_, rows) = csv(&csv_path);
    assert!((rows[0][1].parse::<f64>().unwrap() - SQUAT_GAMMA).abs() < 1e-15);
}

/// On every sticking row of a damped flexible and a damped fixed run, OM = b(V_R − V_L)
/// with V_j = c N_j (docs/model.md#outputs): b c (N_R − N_L) = h(K1 u1 + C1 u̇1). The CSV
/// holds shortest round-trip digits, so the two sides agree to the rounding of forces of
/// the order of N0: 1e-13·b c (|N_L| + |N_R|).
#[test]
fn damped_column_forces_give_the_overturning_moment() {
    let model = pier_file("damped", 8.0, "5e9", "");
    let (b, c) = (1.0_f64, 8.0 / 65f64.sqrt());
    for kind in ["flexible", "fixed"] {
        let dir = out_dir(&format!("damped-{kind}"));
        let m = model.to_str().unwrap();
        rocking_ok(&[
            "simulate",
            m,
            "--kind",
            kind,
            "--harmonic",
            "0.3,2,3",
            "--out",
            dir.to_str().unwrap(),
        ]);
        let (header, rows) = csv(&dir.join("history.csv"));
        let col = |name: &str| header.iter().position(|h| h == name).unwrap();
        let (phase, nl, nr, om) = (
            col("phase"),
            col("axial_force_left_n"),
            col("axial_force_right_n"),
            col("overturning_moment_n_m"),
        );
        let mut n = 0;
        for r in rows.iter().filter(|r| r[phase] == "stick") {
            let (l, rt, m): (f64, f64, f64) = (r[nl].parse().unwrap(), r[nr].parse().unwrap(), r[om].parse().unwrap());
            let tol = 1e-13 * b * c * (l.abs() + rt.abs());
            assert!(
                (m - b * c * (rt - l)).abs() <= tol,
                "{kind} t = {}: OM = {m}, b c (N_R − N_L) = {}",
                r[0],
                b * c * (rt - l)
            );
            n += 1;
        }
        assert!(n > 100, "{kind}: {n} sticking rows");
    }
}

/// A damped compare: the rocking pier's OM never exceeds OM_cr (a foot lifts when its total
/// reaction reaches zero, and with u2 ≡ 0 the reactions sum to the weight:
/// |OM| = bc|N_R − N_L| ≤ bc(N_L + N_R) = OM_cr, docs/model.md#uplift), and the fixed-base
/// twin keeps v_p/v_cr = OM/OM_cr exactly with damping (docs/model.md#normalisation), to
/// 1e-12.
#[test]
fn damped_compare_caps_the_rocking_moment() {
    let model = pier_file("damped-compare", 8.0, "5e9", "");
    let dir = out_dir("damped-compare-run");
    let o = rocking_ok(&[
        "compare",
        model.to_str().unwrap(),
        "--synthetic",
        "7,,10",
        "--pga",
        "0.3",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let table = json(&dir.join("table.json"));
    let row = &table[0];
    let rps = row["rocking"]["om_over_om_cr"].as_f64().unwrap();
    assert!(rps <= 1.0 + 1e-12, "RPS OM/OM_cr = {rps}: {}", stdout(&o));
    // It does rock: the moment reaches the cap.
    assert!(rps > 1.0 - 1e-9, "{rps}");
    let conv = &row["conventional"];
    let (v, m) = (
        conv["v_over_v_cr"].as_f64().unwrap(),
        conv["om_over_om_cr"].as_f64().unwrap(),
    );
    assert!(rel(v, m) < 1e-12, "v_p/v_cr = {v}, OM/OM_cr = {m}");
}

#[test]
fn columns_that_shorten_by_more_than_a_tenth_are_refused_at_their_line() {
    // u_s/R = (W + P)/(2kh) = 2.1e6/(16·1e5) = 1.3125: 10.58 m of an 8.062 m column.
    let model = pier_file("soft", 8.0, "1e5", "");
    let m = model.to_str().unwrap();
    let line = line_of(&model, "column_stiffness");
    for args in [vec!["simulate", m, "--harmonic", "0.2,2,3"], vec!["info", m]] {
        let e = refused(&args);
        assert!(
            e.contains(&format!("{m}:{line}: structure.column_stiffness = 1e5 is impossible")),
            "{e}"
        );
        // 131.25 %, printed to one decimal.
        assert!(
            e.contains("shorten by 10.58 m") && e.contains("131.") && e.contains("R = 8.062 m"),
            "{e}"
        );
        assert!(e.contains("expected at most 10 %"), "{e}");
    }
    // Given as E and A (k = EA/R = 1e5 N/m): said at column_area's line.
    let ea = pier_file(
        "soft-ea",
        8.0,
        "",
        &format!("youngs_modulus = 1e5\ncolumn_area = {}", 65f64.sqrt()),
    );
    let m = ea.to_str().unwrap();
    let e = refused(&["info", m]);
    let line = line_of(&ea, "column_area");
    assert!(
        e.contains(&format!("{m}:{line}: structure.column_stiffness = EA/R")),
        "{e}"
    );
    assert!(e.contains("shorten by 10.58 m"), "{e}");
}

#[test]
fn columns_that_shorten_by_more_than_a_hundredth_are_warned_about() {
    // k = 1e7 N/m: u_s/R = 2.1e6/(16·1e7) = 1.3125 %.
    let model = pier_file("stiffish", 8.0, "1e7", "");
    let o = rocking_ok(&["info", model.to_str().unwrap()]);
    let w = warnings(&o);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("1.31 % of their length R = 8.062 m"), "{}", w[0]);
    // The user's k = 5e9 N/m: 0.0026 %, nothing to say.
    let o = rocking_ok(&["info", pier_file("stiff", 8.0, "5e9", "").to_str().unwrap()]);
    assert!(warnings(&o).is_empty(), "{:?}", warnings(&o));
}

#[test]
fn a_column_capacity_below_the_static_force_is_refused_at_its_line() {
    // N0 = (W + 2P)/(2c) = 2.2e6·√65/16 = 1.1086e6 N.
    let model = pier_file("weak", 8.0, "5e9", "column_capacity = 1e6");
    let m = model.to_str().unwrap();
    let e = refused(&["simulate", m, "--harmonic", "0.2,2,3"]);
    let line = line_of(&model, "column_capacity");
    assert!(
        e.contains(&format!("{m}:{line}: structure.column_capacity = 1e6 is impossible")),
        "{e}"
    );
    assert!(e.contains("N0 = (W + 2P)/(2c) = 1.109e6 N"), "{e}");
    // Above N0 it runs.
    let ok = pier_file("strong", 8.0, "5e9", "column_capacity = 1.2e6");
    rocking_ok(&["info", ok.to_str().unwrap()]);
}
