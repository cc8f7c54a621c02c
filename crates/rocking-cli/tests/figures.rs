//! `rocking plot`, `rocking report` and `rocking demo` as a user runs them: what the figures
//! and the report hold, and the messages and exit status on bad input.

mod common;

use common::*;
use std::fs;
use std::path::Path;

/// A compare folder at two levels, with its figures.
fn compare_folder(name: &str) -> std::path::PathBuf {
    let dir = out_dir(name);
    let d = dir.to_str().unwrap();
    rocking_ok(&[
        "compare",
        "--preset",
        "paper-model",
        "--synthetic",
        "1,,4",
        "--time-scale",
        "0.125",
        "--pga",
        "0.2,0.5",
        "--out",
        d,
    ]);
    dir
}

fn index(dir: &Path) -> Vec<serde_json::Value> {
    json(&dir.join("figures/index.json")).as_array().unwrap().clone()
}

#[test]
fn compare_plot_draws_the_table_a_twin_per_level_and_every_history() {
    let dir = compare_folder("plot-compare");
    rocking_ok(&["plot", dir.to_str().unwrap()]);
    let figs = index(&dir);
    // What the folder must hold: one Table II figure, a twin figure per PGA level (2 here), a history per
    // run (2 levels × 2 piers).
    let count = |f: &dyn Fn(&serde_json::Value) -> bool| figs.iter().filter(|x| f(x)).count();
    assert_eq!(count(&|x| x["paper_figure"] == "Table II"), 1);
    assert_eq!(count(&|x| x["file"].as_str().unwrap().ends_with("-twin.svg")), 2);
    assert_eq!(count(&|x| x["file"].as_str().unwrap().ends_with("history.svg")), 4);
    for f in &figs {
        let text = fs::read_to_string(dir.join("figures").join(f["file"].as_str().unwrap())).unwrap();
        assert!(text.contains("<svg") && text.trim_end().ends_with("</svg>"), "{f}");
        assert!(
            f["title"].is_string() && f["quantities"].as_array().is_some_and(|q| !q.is_empty()),
            "{f}"
        );
    }
    // Each pair of bars carries its reduction, as table.json has it (and with its sign), to
    // the percent.
    let table = json(&dir.join("table.json"));
    let svg = fs::read_to_string(dir.join("figures/table.svg")).unwrap();
    for level in table.as_array().unwrap() {
        let r = level["reduction_percent"]["deck_accel"].as_f64().unwrap();
        let text = format!("\n{r:.0} %\n");
        assert!(svg.contains(&text), "{text} missing from the Table II figure");
    }
}

#[test]
fn plot_on_a_folder_without_outputs_is_bad_input_naming_it() {
    let dir = out_dir("plot-empty");
    fs::create_dir_all(&dir).unwrap();
    for cmd in ["plot", "report"] {
        let o = rocking(&[cmd, dir.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{cmd}: {}", stderr(&o));
        let e = stderr(&o);
        assert!(e.contains("plot-empty") && e.contains("no run outputs"), "{e}");
    }
}

#[test]
fn a_truncated_history_names_the_file_and_the_other_figures_are_drawn() {
    let dir = compare_folder("plot-truncated");
    let bad = dir.join("0.5/rocking/history.csv");
    let text = fs::read_to_string(&bad).unwrap();
    // Cut in the middle of a line, as an interrupted copy would.
    fs::write(&bad, &text[..text.len() / 2 + 7]).unwrap();
    let o = rocking(&["plot", dir.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("0.5/rocking/history.csv"), "{e}");
    assert!(
        e.contains("0.5-rocking-history.svg") && e.contains("0.5-twin.svg"),
        "{e}"
    );
    // The others are drawn and listed: the table, the 0.2 g level, three histories.
    let files: Vec<String> = index(&dir)
        .iter()
        .map(|f| f["file"].as_str().unwrap().to_string())
        .collect();
    for f in [
        "table.svg",
        "0.2-twin.svg",
        "0.2-rocking-history.svg",
        "0.5-conventional-history.svg",
    ] {
        assert!(files.contains(&f.to_string()), "{f} not drawn: {files:?}");
        assert!(dir.join("figures").join(f).is_file());
    }
    assert!(!files
        .iter()
        .any(|f| f.starts_with("0.5-rocking") || f == "0.5-twin.svg"));
}

#[test]
fn a_history_cut_at_a_line_end_is_caught_by_the_summary() {
    let dir = out_dir("plot-cut-rows");
    let d = dir.to_str().unwrap();
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.2,3,2",
        "--out",
        d,
    ]);
    let path = dir.join("history.csv");
    let text = fs::read_to_string(&path).unwrap();
    let keep: Vec<&str> = text.lines().take(200).collect();
    fs::write(&path, keep.join("\n") + "\n").unwrap();
    let o = rocking(&["plot", d]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains("history.csv") && e.contains("truncated"), "{e}");
}

#[test]
fn a_summary_of_another_version_is_refused() {
    let dir = out_dir("plot-version");
    let d = dir.to_str().unwrap();
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--free",
        "0.3",
        "--duration",
        "1",
        "--out",
        d,
    ]);
    let path = dir.join("summary.json");
    let mut v = json(&path);
    v["format_version"] = serde_json::json!(99);
    fs::write(&path, v.to_string()).unwrap();
    for cmd in ["plot", "report"] {
        let o = rocking(&[cmd, d]);
        assert_eq!(o.status.code(), Some(2), "{cmd}");
        let e = stderr(&o);
        assert!(e.contains("summary.json") && e.contains("format_version 99"), "{e}");
    }
    v.as_object_mut().unwrap().remove("format_version");
    fs::write(&path, v.to_string()).unwrap();
    let e = stderr(&rocking(&["plot", d]));
    assert!(e.contains("summary.json") && e.contains("another version"), "{e}");
}

#[test]
fn simulate_plot_and_report_are_self_contained() {
    let dir = out_dir("report-simulate");
    let d = dir.to_str().unwrap();
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.2,3,3",
        "--out",
        d,
        "--plot",
    ]);
    assert!(dir.join("figures/history.svg").is_file());
    rocking_ok(&["report", d]);
    let html = fs::read_to_string(dir.join("index.html")).unwrap();
    for id in ["anim-play", "anim-scrub", "anim-speed", "anim-time", "anim-canvas"] {
        assert!(html.contains(&format!("id=\"{id}\"")), "{id}");
    }
    // Nothing fetched: no external script, style sheet, image or font (the SVG namespace
    // is a name, not a request).
    let fetchable = html.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
    for needle in ["<script src", "<link", "<img", "@import", "url(", "http://", "https://"] {
        assert!(!fetchable.contains(needle), "{needle} in the report");
    }
    assert!(html.contains(env!("CARGO_PKG_VERSION")) && html.contains("--harmonic 0.2,3,3"));
    // The animation's clock: 100 frames per simulated second from t = 0 to the end.
    let start = html.find("id=\"anim-data\">").unwrap() + "id=\"anim-data\">".len();
    let end = start + html[start..].find("</script>").unwrap();
    let data: serde_json::Value = serde_json::from_str(&html[start..end]).unwrap();
    let t_end = json(&dir.join("summary.json"))["simulated_time_s"].as_f64().unwrap();
    let frames = data["frames"].as_u64().unwrap();
    assert_eq!(frames, (t_end * 100.0).floor() as u64 + 1);
    assert_eq!(data["piers"][0]["theta"].as_array().unwrap().len() as u64, frames);
}

#[test]
fn plot_needs_out() {
    let o = rocking(&["simulate", "--preset", "paper-model", "--free", "0.3", "--plot"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

/// The `dt_s` of every summary.json under `dir`.
fn summaries_dt(dir: &Path) -> Vec<f64> {
    let mut out = Vec::new();
    for e in fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            out.extend(summaries_dt(&p));
        } else if p.file_name().is_some_and(|n| n == "summary.json") {
            out.push(json(&p)["dt_s"].as_f64().unwrap());
        }
    }
    out
}

#[test]
fn demo_draws_the_papers_figures_and_a_report() {
    let dir = out_dir("demo");
    let o = rocking_ok(&["demo", "--out", dir.to_str().unwrap()]);
    let out = String::from_utf8_lossy(&o.stdout);
    // One progress line per study, then the report's path.
    for k in 1..=6 {
        assert!(out.contains(&format!("[{k}/6]")), "{out}");
    }
    assert!(out.trim_end().ends_with("index.html"), "{out}");
    // Each study with runs names their time steps, as their summary.json files give them.
    for (k, sub) in [
        (2, "2-free-decay"),
        (3, "3-free-rocking"),
        (4, "4-harmonic"),
        (5, "5-overturning"),
        (6, "6-table2"),
    ] {
        let line = out.lines().find(|l| l.starts_with(&format!("[{k}/6]"))).unwrap();
        let (_, dts) = line.rsplit_once(", dt ").unwrap_or_else(|| panic!("no dt in {line}"));
        for dt in summaries_dt(&dir.join(sub)) {
            let shown = if dt < 1e-3 { format!("{dt:e}") } else { format!("{dt}") };
            assert!(dts.contains(&format!("{shown} s")), "{line} lacks dt {shown} s");
        }
    }
    assert!(
        !out.lines().next().unwrap().contains(", dt "),
        "the restitution study has no run"
    );
    let papers: Vec<String> = index(&dir)
        .iter()
        .filter_map(|f| f["paper_figure"].as_str().map(String::from))
        .collect();
    for p in [
        "Fig. 4",
        "Fig. 5",
        "Figs. 6, 14",
        "Fig. 15",
        "Fig. 7",
        "Fig. 8",
        "Fig. 9",
        "Table II",
    ] {
        assert!(papers.iter().any(|x| x == p), "{p} missing: {papers:?}");
    }
    assert!(dir.join("6-table2/synthetic/table.json").is_file());
    let html = fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(html.len() < 5_000_000, "{} bytes", html.len());
    // Both piers of the comparison are animated.
    assert!(html.contains("rocking pier, PGA 0.34 g") && html.contains("conventional, PGA 0.34 g"));
    demo_has_the_comparison_with_a_vertical_motion(&dir, &out, &html);
}

/// The demo's comparison again with a vertical component at 2/3 of each level's PGA, as
/// it says: both piers under it at every level, each level's line printed without and
/// with it, and the report's sentence naming it.
fn demo_has_the_comparison_with_a_vertical_motion(dir: &Path, out: &str, html: &str) {
    for level in [0.2, 0.34, 0.5] {
        for pier in ["conventional", "rocking"] {
            let s = json(&dir.join(format!("6-table2/synthetic-vertical/{level}/{pier}/summary.json")));
            let v = s["excitation"]["vertical"]["pga_g"].as_f64().unwrap();
            assert!((v - 2.0 / 3.0 * level).abs() < 1e-12, "{level} g {pier}: {v}");
        }
        for with in ["horizontal only", "with the vertical"] {
            let line = format!("PGA {level} g, {with}:");
            assert!(
                out.lines().any(|l| l.trim_start().starts_with(&line)),
                "{line} not in {out}"
            );
        }
    }
    assert!(html.contains("Both piers also under a vertical ground motion"));
}

/// The column-force rows of the report and of the Table II figure are the changes from the
/// static force N0 (`p_over_p_cr` = (N_max − N0)/P_cr, `tension_over_p_cr` =
/// (N0 − N_min)/P_cr in summary.json), labelled so, as the console table labels them: the
/// report's (N0−N_min)/P_cr row carries table.json's tension of each pier.
#[test]
fn force_rows_are_changes_from_the_static_force() {
    let dir = compare_folder("report-force-rows");
    let d = dir.to_str().unwrap();
    rocking_ok(&["report", d]);
    let html = fs::read_to_string(dir.join("index.html")).unwrap();
    let svg = fs::read_to_string(dir.join("figures/table.svg")).unwrap();
    assert!(svg.contains("(N_max−N0)/P_cr") && !svg.contains(">P/P_cr"));
    assert!(!html.contains(">P/P_cr<") && !html.contains(">Tension<"));
    let row = html
        .split("<tr><td>(N0−N_min)/P_cr</td>")
        .nth(1)
        .expect("a (N0−N_min)/P_cr row")
        .split("</tr>")
        .next()
        .unwrap()
        .to_string();
    assert!(html.contains("<tr><td>(N_max−N0)/P_cr</td>"));
    let table = json(&dir.join("table.json"));
    for level in table.as_array().unwrap() {
        for pier in ["conventional", "rocking"] {
            let t = level[pier]["tension_over_p_cr"].as_f64().unwrap();
            // As the report writes a number: 4 significant digits.
            let digits = (3 - t.abs().log10().floor() as i32).max(0) as usize;
            let shown = format!("<td>{t:.digits$}</td>");
            assert!(row.contains(&shown), "{shown} not in {row}");
        }
    }
}
