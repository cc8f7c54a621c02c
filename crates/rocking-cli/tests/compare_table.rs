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
    let line = out.lines().find(|l| l.starts_with(label)).unwrap_or_else(|| panic!("no {label} line in\n{out}"));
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
    assert!(deck < 0.0, "at 0.02 g the rocking deck acceleration is the larger: {deck}");

    // The printed table: the overturned level's RPS column names the overturn, its
    // reduction is `—` on every line; the standing levels keep their numbers.
    let t = levels[2]["rocking"]["overturn_time_s"].as_f64().unwrap();
    let text = format!("overturned at {t:.3} s");
    for label in ["deck acceleration (g)", "v_p/v_cr", "OM/OM_cr", "θ/θcr", "(N_max−N0)/P_cr"] {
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
        assert!((label - r).abs() <= 0.5, "the figure writes {label} % for a reduction of {r} %");
    }
    assert!(expected.iter().any(|r| *r < -0.5) && expected.iter().any(|r| *r > 0.5));
    // The overturned level: its text in each of the four panels instead of a bar.
    let t = table[2]["rocking"]["overturn_time_s"].as_f64().unwrap();
    let text = format!("overturned at {t:.2} s");
    assert_eq!(texts.iter().filter(|x| **x == text).count(), 4, "{texts:?}");
}
