//! The figures of `rocking spectrum`, `rocking fragility` and `rocking identify arx
//! --window`: drawn into the output folder, SVG documents, listed in figures/index.json,
//! and showing the numbers of the tables they are drawn from.

mod common;

use common::*;
use std::fs;
use std::path::Path;

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The SVG text of `path`: a whole document.
fn svg(path: &Path) -> String {
    let text = fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        text.contains("<svg") && text.trim_end().ends_with("</svg>"),
        "{}",
        path.display()
    );
    text
}

/// The files listed in `dir/figures/index.json`.
fn listed(dir: &Path) -> Vec<String> {
    let v = json(&dir.join("figures/index.json"));
    v.as_array()
        .unwrap()
        .iter()
        .map(|f| f["file"].as_str().unwrap().to_string())
        .collect()
}

#[test]
fn spectra_draw_their_figures() {
    let dir = out_dir("curve-figures-spectra");
    let rs = dir.join("rs");
    rocking_ok(&[
        "spectrum",
        "rocking",
        "--pulse",
        "sine,0.3,0.5",
        "--alpha",
        "0.2",
        "--p",
        "1:5:9",
        "--out",
        s(&rs),
    ]);
    let text = svg(&rs.join("figures/rocking-spectrum.svg"));
    assert!(text.contains("frequency parameter p [rad/s]"));
    assert_eq!(listed(&rs), ["rocking-spectrum.svg"]);
    let os = dir.join("os");
    rocking_ok(&[
        "spectrum",
        "overturning",
        "--pulse",
        "cosine",
        "--alpha",
        "0.2",
        "--p",
        "2",
        "--ratio",
        "1:3:3",
        "--amplitude",
        "1:6:21",
        "--out",
        s(&os),
    ]);
    let text = svg(&os.join("figures/overturning-spectrum.svg"));
    assert!(text.contains("least amplitude that overturns"));
    assert_eq!(listed(&os), ["overturning-spectrum.svg"]);
    // `rocking plot` on the folder draws the same figure again.
    rocking_ok(&["plot", s(&os)]);
    assert_eq!(svg(&os.join("figures/overturning-spectrum.svg")), text);
}

/// A small IDA of pulses (no record files): the fragility figure's legend carries the
/// fitted median and β of fragility-fit.csv.
#[test]
fn fragility_draws_its_figure() {
    let dir = out_dir("curve-figures-fragility");
    fs::create_dir_all(&dir).unwrap();
    let spec = "[model]\npreset = \"paper-model\"\nkinds = [\"rigid\"]\n[vary]\nhalf_width = [0.18, 0.2, 0.22]\n\
        [[motion]]\npulse = \"sine\"\namplitude = { from = 0.05, to = 0.6, count = 12 }\nperiod = [0.4, 0.6]\ntail = 2\n";
    fs::write(dir.join("ida.toml"), spec).unwrap();
    let out = dir.join("ida");
    rocking_ok(&["sweep", s(&dir.join("ida.toml")), "--out", s(&out)]);
    rocking_ok(&[
        "fragility",
        s(&out),
        "--im",
        "pga_g",
        "--edp",
        "theta_over_theta_cr",
        "--limits",
        "0.5,overturned",
    ]);
    let text = svg(&out.join("figures/fragility.svg"));
    assert_eq!(listed(&out), ["fragility.svg"]);
    let (h, rows) = csv(&out.join("fragility-fit.csv"));
    let col = |n: &str| h.iter().position(|c| c == n).unwrap();
    for r in rows.iter().filter(|r| !r[col("median")].is_empty()) {
        let (m, b): (f64, f64) = (r[col("median")].parse().unwrap(), r[col("beta")].parse().unwrap());
        let label = format!("limit {}: θ = {m:.3}, β = {b:.3}", r[col("limit")]);
        assert!(text.contains(&label), "{label}");
    }
}

/// The fixed-base pier is linear: every window of its deck response gives f1 = 5.53 Hz
/// (Eq. 2 of the paper-model preset, as `rocking preset` prints it), drawn beside the CSV.
#[test]
fn identify_windows_draw_their_figure() {
    let dir = out_dir("curve-figures-identify");
    let run = dir.join("run");
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "fixed",
        "--pulse",
        "sine,0.2,0.5",
        "--duration",
        "4",
        "--out",
        s(&run),
    ]);
    let columns = format!("{}:t_s,ground_accel_g,deck_accel_g", run.join("history.csv").display());
    let csv_out = dir.join("windows.csv");
    rocking_ok(&[
        "identify",
        "arx",
        "--columns",
        &columns,
        "--order",
        "2,3",
        "--window",
        "1",
        "--window-out",
        s(&csv_out),
    ]);
    let text = svg(&dir.join("windows.svg"));
    assert!(text.contains("frequency [Hz]") && text.contains("damping ratio"));
    let (h, rows) = csv(&csv_out);
    let f = h.iter().position(|c| c == "frequency_hz").unwrap();
    let found: Vec<f64> = rows.iter().filter_map(|r| r[f].parse().ok()).collect();
    assert!(!found.is_empty());
    // f1 = 5.5326 Hz (`rocking preset paper-model` shows it): within 0.1 %.
    assert!(found.iter().all(|x| rel(*x, 5.5326) < 1e-3), "{found:?}");
}
