//! How runs are worded: free rocking ends at rest or when its duration is reached (never
//! at the end of an excitation it does not have), the report says outcomes as the
//! terminal does, `--plot` says what it drew after the run's summary, and the demo names
//! every study's time step.

mod common;

use common::{json, out_dir, rocking_ok, stdout};
use std::path::{Path, PathBuf};

/// `simulate --preset paper-model` with `extra` into `name`: the folder and stdout.
fn simulate(name: &str, extra: &[&str]) -> (PathBuf, String) {
    let dir = out_dir(name);
    let d = dir.display().to_string();
    let mut args = vec!["simulate", "--preset", "paper-model"];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["--out", &d]);
    let out = stdout(&rocking_ok(&args));
    (dir, out)
}

fn outcome_line(out: &str) -> String {
    out.lines()
        .find(|l| l.starts_with("outcome: "))
        .unwrap_or("")
        .to_string()
}

fn report(dir: &Path) -> String {
    rocking_ok(&["report", &dir.display().to_string()]);
    std::fs::read_to_string(dir.join("index.html")).unwrap()
}

#[test]
fn free_rocking_cut_short_is_duration_reached_never_end_of_excitation() {
    // Released from 0.3 θcr, the pier rocks for seconds; 0.5 s is not enough to come to rest.
    let (dir, out) = simulate("wording-free-short", &["--free", "0.3", "--duration", "0.5"]);
    let line = outcome_line(&out);
    assert_eq!(line, "outcome: duration reached at 0.500000 s, before it came to rest");
    let s = json(&dir.join("summary.json"));
    assert_eq!(s["outcome"], "duration_reached");
    let html = report(&dir);
    assert!(html.contains("<td>duration reached at 0.500000 s, before it came to rest</td>"));
    assert!(!html.contains("end of excitation") && !html.contains("end_of_excitation"));
}

#[test]
fn free_rocking_that_comes_to_rest_is_at_rest_at_its_time() {
    let (dir, out) = simulate("wording-free-rest", &["--free", "0.32", "--kind", "rigid"]);
    let s = json(&dir.join("summary.json"));
    assert_eq!(s["outcome"], "at_rest");
    let t = s["rest_time_s"].as_f64().unwrap();
    let words = format!("at rest at {t:.6} s");
    assert_eq!(outcome_line(&out), format!("outcome: {words}"));
    assert!(report(&dir).contains(&format!("<td>{words}</td>")));
}

#[test]
fn the_report_words_an_excited_run_as_the_terminal_does() {
    let (dir, out) = simulate("wording-harmonic", &["--harmonic", "0.05,2,1"]);
    let line = outcome_line(&out);
    let words = line.strip_prefix("outcome: ").unwrap();
    assert!(words.starts_with("end of excitation"), "{line}");
    assert!(report(&dir).contains(&format!("<td>{words}</td>")));
}

#[test]
fn the_plot_line_comes_after_the_runs_summary() {
    let (dir, out) = simulate("wording-plot-order", &["--harmonic", "0.2,3,1", "--plot"]);
    let at = |s: &str| out.find(s).unwrap_or_else(|| panic!("no `{s}` in {out}"));
    assert!(at("drew 1 figure(s)") > at("outcome: "), "{out}");
    assert!(at("drew 1 figure(s)") > at("peak deck acceleration"), "{out}");
    assert!(at("drew 1 figure(s)") > at("wrote "), "{out}");
    assert!(
        out.trim_end()
            .ends_with(&format!("into {}", dir.join("figures").display())),
        "{out}"
    );
}
