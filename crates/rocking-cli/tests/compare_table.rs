//! `rocking compare` as a user runs it: the table's reductions against the two runs' own
//! summaries, a level where the rocking pier overturned (no reduction anywhere), the
//! signs of the reductions in `table.svg`, and the comparison under every motion.

mod common;

use common::*;
use serde_json::Value;
use std::fs;
use std::path::Path;

/// The reductions of table.json, with the keys of the peaks in summary.json they compare.
const REDUCED: [(&str, &str); 4] = [
    ("deck_accel", "deck_accel_g"),
    ("v_over_v_cr", "v_over_v_cr"),
    ("om_over_om_cr", "om_over_om_cr"),
    ("p_over_p_cr", "p_over_p_cr"),
];

/// A comparison under the real-time synthetic motion seed 1 (10 s) at three levels: at
/// 0.02 g the rocking pier's deck acceleration is the larger (a negative reduction), at
/// 0.15 g it rocks and stands, at 0.3 g it overturns (seen on the printed table and in
/// the rocking run's summary.json, which the test checks rather than assumes).
fn mixed(name: &str) -> (std::path::PathBuf, String) {
    let dir = out_dir(name);
    let o = rocking_ok(&[
        "compare",
        "--preset",
        "paper-model",
        "--synthetic",
        "1,,10",
        "--pga",
        "0.02,0.15,0.3",
        "--out",
        dir.to_str().unwrap(),
    ]);
    (dir, stdout(&o))
}

fn summary(dir: &Path, pga: &str, twin: &str) -> Value {
    json(&dir.join(pga).join(twin).join("summary.json"))
}

/// The numbers of a printed line's cells (split at `|`), after the label.
fn printed_cells(out: &str, label: &str) -> Vec<String> {
    let line = out
        .lines()
        .find(|l| l.starts_with(label))
        .unwrap_or_else(|| panic!("no {label} line in\n{out}"));
    line.split('|').skip(1).map(|c| c.trim().to_string()).collect()
}

#[test]
fn reductions_follow_the_runs_summaries_and_an_overturned_level_has_none() {
    let (dir, out) = mixed("compare-overturned");
    let table = json(&dir.join("table.json"));
    let levels = table.as_array().unwrap();
    let names = ["0.02", "0.15", "0.3"];
    assert_eq!(levels.len(), 3);
    let mut overturned = 0;
    for (l, pga) in levels.iter().zip(names) {
        let (c, r) = (summary(&dir, pga, "conventional"), summary(&dir, pga, "rocking"));
        let red = &l["reduction_percent"];
        if r["outcome"] == "overturned" {
            overturned += 1;
            for (k, _) in REDUCED {
                assert!(red[k].is_null(), "{pga} g overturned, yet a {k} reduction: {red}");
            }
            assert_eq!(l["rocking"]["overturn_time_s"], r["overturn_time_s"]);
            continue;
        }
        for (k, peak) in REDUCED {
            // 100·(1 − rocking/conventional) from the two summaries; both files print the
            // same floats shortest-round-trip, so only the division's rounding differs
            // (1e-12 % is some 1e4 ulps of a reduction of order 100 %).
            let (cv, rv) = (c["peaks"][peak].as_f64().unwrap(), r["peaks"][peak].as_f64().unwrap());
            let expected = 100.0 * (1.0 - rv / cv);
            let got = red[k].as_f64().unwrap_or_else(|| panic!("{pga} g: no {k} reduction"));
            assert!((got - expected).abs() < 1e-12, "{pga} g {k}: {got} against {expected}");
        }
    }
    assert_eq!(overturned, 1, "the 0.3 g level overturns, the others stand: {table}");
    let deck = levels[0]["reduction_percent"]["deck_accel"].as_f64().unwrap();
    assert!(
        deck < 0.0,
        "at 0.02 g the rocking deck acceleration is the larger: {deck}"
    );

    // The printed table: the overturned level's RPS column names the overturn, its
    // reduction is `—` on every line; the standing levels keep their numbers.
    let t = levels[2]["rocking"]["overturn_time_s"].as_f64().unwrap();
    let text = format!("overturned at {t:.3} s");
    for label in [
        "deck acceleration (g)",
        "v_p/v_cr",
        "OM/OM_cr",
        "θ/θcr",
        "(N_max−N0)/P_cr",
    ] {
        let cells = printed_cells(&out, label);
        let last: Vec<&str> = cells[2].split_whitespace().collect();
        assert!(cells[2].contains(&text), "{label}: {cells:?}");
        assert_eq!(*last.last().unwrap(), "—", "{label}: {cells:?}");
        assert!(!cells[1].contains("overturned"), "{label}: {cells:?}");
    }
    let deck_line = printed_cells(&out, "deck acceleration (g)");
    let standing: Vec<&str> = deck_line[1].split_whitespace().collect();
    let r = levels[1]["reduction_percent"]["deck_accel"].as_f64().unwrap();
    assert_eq!(standing[2], format!("{r:.1}"), "{deck_line:?}");

    // table.csv: the overturned level's rocking and reduction cells are empty, its last
    // line holds the overturn time; the standing levels keep theirs.
    let (header, rows) = csv(&dir.join("table.csv"));
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (rk, red) = (col("rocking_0.3g"), col("reduction_0.3g_percent"));
    for row in &rows[..rows.len() - 1] {
        assert!(row[rk].is_empty() && row[red].is_empty(), "{row:?}");
    }
    let last = rows.last().unwrap();
    assert_eq!(last[0], "RPS overturn time (s)");
    assert_eq!(last[rk].parse::<f64>().unwrap(), t);
    assert!(last[col("rocking_0.15g")].is_empty(), "{last:?}");
    let deck_row = rows.iter().find(|r| r[0] == "deck acceleration (g)").unwrap();
    assert_eq!(deck_row[col("reduction_0.15g_percent")].parse::<f64>().unwrap(), r);
}

/// The texts of an SVG file's `<text>` elements, in their order.
fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

#[test]
fn the_figure_writes_each_reduction_with_the_tables_sign() {
    let (dir, _) = mixed("compare-figure-signs");
    rocking_ok(&["plot", dir.to_str().unwrap()]);
    let table = json(&dir.join("table.json"));
    let texts = svg_texts(&fs::read_to_string(dir.join("figures/table.svg")).unwrap());
    // The labels ending in ` %` are the reductions, a panel (deck accel., v_p/v_cr,
    // OM/OM_cr, (N_max−N0)/P_cr) after the other, a level after the other within a panel.
    let labels: Vec<f64> = texts
        .iter()
        .filter_map(|t| t.strip_suffix(" %")?.replace('−', "-").parse::<f64>().ok())
        .collect();
    let mut expected = Vec::new();
    for (k, _) in REDUCED {
        for l in table.as_array().unwrap() {
            if let Some(r) = l["reduction_percent"][k].as_f64() {
                expected.push(r);
            }
        }
    }
    assert_eq!(labels.len(), expected.len(), "{labels:?} against {expected:?}");
    for (label, r) in labels.iter().zip(&expected) {
        // Written to the percent: within 0.5 of the table's value, so of the same sign.
        assert!(
            (label - r).abs() <= 0.5,
            "the figure writes {label} % for a reduction of {r} %"
        );
    }
    assert!(expected.iter().any(|r| *r < -0.5) && expected.iter().any(|r| *r > 0.5));
    // The overturned level: its text in each of the four panels instead of a bar.
    let t = table[2]["rocking"]["overturn_time_s"].as_f64().unwrap();
    let text = format!("overturned at {t:.2} s");
    assert_eq!(texts.iter().filter(|x| **x == text).count(), 4, "{texts:?}");
}

/// The largest |deck_accel_g| of a history.csv between `from` and `to` seconds.
fn peak_deck_accel(history: &Path, from: f64, to: f64) -> f64 {
    let (header, rows) = csv(history);
    let (t, a) = (
        header.iter().position(|h| h == "t_s").unwrap(),
        header.iter().position(|h| h == "deck_accel_g").unwrap(),
    );
    rows.iter()
        .map(|r| (r[t].parse::<f64>().unwrap(), r[a].parse::<f64>().unwrap()))
        .filter(|(t, _)| (from..=to).contains(t))
        .fold(0.0, |m, (_, a)| f64::max(m, a.abs()))
}

#[test]
fn a_harmonic_is_compared_at_its_amplitude_and_the_twin_reaches_the_closed_form() {
    let dir = out_dir("compare-harmonic");
    fs::create_dir_all(&dir).unwrap();
    // paper-model with 5 % damping in sticking, so that the start's free vibration dies
    // out (e^(−ζω1·10 s) = 3e-8 of it remains at 10 s).
    let preset = stdout(&rocking_ok(&["preset", "paper-model"]));
    let model = preset.replacen(
        "gravity = 9.81",
        "damping = { sticking_horizontal = 0.05 }\ngravity = 9.81",
        1,
    );
    let file = dir.join("damped.toml");
    fs::write(&file, model).unwrap();
    let out = dir.join("cmp");
    let o = rocking_ok(&[
        "compare",
        file.to_str().unwrap(),
        "--harmonic",
        "0.05,3,12",
        "--out",
        out.to_str().unwrap(),
    ]);
    let text = stdout(&o);
    assert!(
        text.contains("harmonic motion at 3 Hz") && text.contains("PGA = 0.05 g"),
        "{text}"
    );
    let table = json(&out.join("table.json"));
    assert_eq!(table.as_array().unwrap().len(), 1, "one level, the amplitude: {table}");
    assert_eq!(table[0]["pga_g"], 0.05);
    let s = summary(&out, "0.05", "conventional");
    assert_eq!(s["excitation"]["amplitude_g"], 0.05);
    assert_eq!(s["excitation"]["frequency_hz"], 3.0);

    // docs/model.md#cf-fixed-base: ü1 + 2ζω ü1 + ω²u1 = F sin Ωt, F = −ΓA,
    // Γ = (W + P)/(W + 2P/3); steady part X sin Ωt + Y cos Ωt with X = F(ω² − Ω²)/D,
    // Y = −2FζωΩ/D, D = (ω² − Ω²)² + (2ζωΩ)². The deck's absolute acceleration
    // A sin Ωt + ü1 has the amplitude √((A − Ω²X)² + (Ω²Y)²).
    let (w_deck, p_col, zeta) = (1.789e4, 171.2, 0.05);
    let omega = 34.7625571372228; // ω1 of paper-model (docs/model.md#cf-fixed-base)
    let big = std::f64::consts::TAU * 3.0;
    let a = 0.05; // in g: the amplitude follows in g
    let f = -(w_deck + p_col) / (w_deck + 2.0 * p_col / 3.0) * a;
    let d = (omega * omega - big * big).powi(2) + (2.0 * zeta * omega * big).powi(2);
    let (x, y) = (f * (omega * omega - big * big) / d, -2.0 * f * zeta * omega * big / d);
    let steady = ((a - big * big * x).powi(2) + (big * big * y).powi(2)).sqrt();
    let got = peak_deck_accel(&out.join("0.05/conventional/history.csv"), 10.0, 12.0);
    // The samples' largest value falls short of the amplitude by at most (Ω·dt)²/8 = 4e-6
    // at dt = 3.125e-4 s; the remaining transient (3e-8) and RKN4's error (ω·dt ≈ 0.01:
    // about 1e-8) are smaller still.
    let dt = s["time_step"]["dt_s"].as_f64().unwrap();
    let tol = (big * dt).powi(2) / 8.0 + 1e-6;
    assert!(
        rel(got, steady) < tol,
        "steady peak {got} g against {steady} g (tolerance {tol})"
    );
}

#[test]
fn a_pulse_is_scaled_to_each_pga_level_in_place_of_its_amplitude() {
    let dir = out_dir("compare-pulse");
    let (d, dt) = (dir.to_str().unwrap(), "3.125e-4");
    let base = ["--preset", "paper-model", "--dt", dt, "--tail", "2"];
    let mut args = vec![
        "compare",
        "--pulse",
        "sine,0.3,0.5",
        "--pga",
        "0.05,0.1,0.4",
        "--out",
        d,
    ];
    args.extend(base);
    let o = rocking_ok(&args);
    assert!(
        stderr(&o).contains("replaces the amplitude 0.3 g of --pulse"),
        "{}",
        stderr(&o)
    );
    let peak = |pga: &str| {
        summary(&dir, pga, "conventional")["peaks"]["deck_accel_g"]
            .as_f64()
            .unwrap()
    };
    for (pga, level) in [("0.05", 0.05), ("0.1", 0.1), ("0.4", 0.4)] {
        let s = summary(&dir, pga, "rocking");
        assert_eq!(s["excitation"]["amplitude_g"], level, "{pga}");
        // The fixed-base pier is linear and starts at rest: its peak scales with the
        // amplitude, to round-off (docs/model.md#cf-identities: 1e-9).
        assert!(
            rel(peak(pga) / peak("0.05"), level / 0.05) < 1e-9,
            "{pga}: {}",
            peak(pga)
        );
    }
    // The rocking pier at 0.4 g is the pulse of amplitude 0.4 g that `simulate` runs: the
    // same peaks at the same step.
    let single = out_dir("compare-pulse-simulate");
    let mut args = vec!["simulate", "--pulse", "sine,0.4,0.5", "--out", single.to_str().unwrap()];
    args.extend(base);
    rocking_ok(&args);
    let one = json(&single.join("summary.json"));
    assert_eq!(one["peaks"], summary(&dir, "0.4", "rocking")["peaks"]);
    assert_eq!(one["outcome"], summary(&dir, "0.4", "rocking")["outcome"]);
}

#[test]
fn free_rocking_and_a_motion_without_levels_are_refused_with_the_reason() {
    fn with<'a>(extra: &[&'a str]) -> Vec<&'a str> {
        [&["compare", "--preset", "paper-model"][..], extra].concat()
    }
    for free in [["--free", "0.3"], ["--free-rad", "0.01"]] {
        let e = refused(&with(&free));
        assert!(
            e.contains("free rocking has no comparison") && e.contains("simulate"),
            "{e}"
        );
        assert!(e.contains(free[0]), "{e}");
    }
    let e = refused(&with(&["--synthetic", "1,,2"]));
    assert!(e.contains("--synthetic") && e.contains("--pga LIST"), "{e}");
    let e = refused(&with(&["--harmonic", "0,3,2"]));
    assert!(e.contains("--harmonic") && e.contains("amplitude 0 g"), "{e}");
    let e = refused(&with(&["--pulse", "ricker,0.2,0.5", "--time-scale", "0.5"]));
    assert!(e.contains("--time-scale does not apply to --pulse"), "{e}");
}
