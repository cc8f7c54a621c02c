//! What the figures draw: the panels a history with some columns allows (and the names of
//! those left out), lines at sub-pixel precision, the ground panel of a twin figure over
//! the longer run, the parameters in the spectra's titles, the fragility's intensity
//! measure.

mod common;

use common::{csv, json, out_dir, rocking, rocking_ok, stderr};
use std::path::Path;

/// `simulate --preset paper-model --harmonic 0.2,3,2` into `name` with `extra`.
fn harmonic_run(name: &str, extra: &[&str]) -> std::path::PathBuf {
    let dir = out_dir(name);
    let mut args = vec!["simulate", "--preset", "paper-model", "--harmonic", "0.2,3,2", "--out"];
    let d = dir.display().to_string();
    args.push(&d);
    args.extend_from_slice(extra);
    rocking_ok(&args);
    dir
}

fn svg(dir: &Path, file: &str) -> String {
    std::fs::read_to_string(dir.join("figures").join(file)).unwrap()
}

/// The `points` of every polyline of the SVG in `stroke`, as (x, y) pairs.
fn polylines(svg: &str, stroke: &str) -> Vec<Vec<(f64, f64)>> {
    svg.split("<polyline")
        .skip(1)
        .filter(|p| p.contains(&format!("stroke=\"{stroke}\"")))
        .filter_map(|p| {
            let pts = p.split("points=\"").nth(1)?.split('"').next()?;
            Some(
                pts.split_whitespace()
                    .filter_map(|xy| {
                        let (x, y) = xy.split_once(',')?;
                        Some((x.parse().ok()?, y.parse().ok()?))
                    })
                    .collect(),
            )
        })
        .collect()
}

/// The blue of the rocking pier, the first series.
const BLUE: &str = "#1F77B4";

#[test]
fn the_readme_history_columns_give_the_theta_panel_and_name_the_rest() {
    let dir = harmonic_run(
        "panels-readme-columns",
        &["--history-every", "10", "--history-columns", "t_s,phase,theta_rad"],
    );
    let d = dir.display().to_string();
    let o = rocking(&["plot", &d]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("history.svg") && e.contains("theta_dot_rad_s") && e.contains("ground_accel_g"),
        "{e}"
    );
    let s = svg(&dir, "history.svg");
    assert!(s.contains("θ/θcr [-]"), "the θ panel is drawn");
    assert!(!s.contains("deck accel. [g]"), "no panel without its column");
    for col in [
        "theta_dot_rad_s",
        "deck_accel_g",
        "deck_disp_m",
        "v_m",
        "overturning_moment_n_m",
        "ground_accel_g",
    ] {
        assert!(s.contains(col), "the figure names the left-out column {col}");
    }
    assert!(!polylines(&s, BLUE).is_empty(), "θ/θcr is drawn");
    let o = rocking(&["report", &d]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(
        html.contains("<svg") && html.contains("θ/θcr [-]"),
        "the report shows the figure"
    );
    assert!(
        html.contains("Left out") && html.contains("theta_dot_rad_s"),
        "and names what is left out"
    );
}

#[test]
fn history_columns_without_the_time_keep_t_s_first() {
    let dir = harmonic_run("panels-no-time", &["--history-columns", "theta_rad,deck_accel_g"]);
    let (header, rows) = csv(&dir.join("history.csv"));
    assert_eq!(header, ["t_s", "theta_rad", "deck_accel_g"]);
    assert!(rows.len() > 100);
    assert_eq!(json(&dir.join("summary.json"))["history"]["columns"][0], "t_s");
    rocking_ok(&["plot", &dir.display().to_string()]);
    let s = svg(&dir, "history.svg");
    assert!(s.contains("θ/θcr [-]") && s.contains("deck accel. [g]"), "both panels");
    assert!(
        s.contains("the shading of the rocking phases (phase)"),
        "no phase, no shading: said"
    );
}

#[test]
fn a_history_header_with_an_unknown_column_is_bad_input_naming_it() {
    let dir = harmonic_run("panels-bad-header", &["--history-columns", "t_s,theta_rad"]);
    let h = dir.join("history.csv");
    let text = std::fs::read_to_string(&h)
        .unwrap()
        .replacen("t_s,theta_rad", "t_s,angle", 1);
    std::fs::write(&h, text).unwrap();
    let o = rocking(&["plot", &dir.display().to_string()]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("history.csv, line 1") && e.contains("`angle` is not one"),
        "{e}"
    );
    assert!(!e.contains("panicked"), "{e}");
}

#[test]
fn data_lines_are_drawn_at_sub_pixel_precision() {
    let dir = harmonic_run("panels-sub-pixel", &["--plot"]);
    let s = svg(&dir, "history.svg");
    let pts: Vec<(f64, f64)> = polylines(&s, BLUE).into_iter().flatten().collect();
    assert!(pts.len() > 1000, "{} points", pts.len());
    // Whole pixels everywhere would be the staircase of a zoomed figure.
    let fractional = pts.iter().filter(|(x, y)| x.fract() != 0.0 || y.fract() != 0.0).count();
    assert!(
        fractional > pts.len() / 2,
        "{fractional} of {} points off the pixel grid",
        pts.len()
    );
}

#[test]
fn the_ground_panel_of_a_twin_figure_runs_to_the_end_of_the_longer_run() {
    // At 1 g the rocking pier passes α within about 1 s; its fixed-base twin runs the
    // motion's 6 s and the 5 s tail.
    let dir = out_dir("panels-twin-ground");
    let d = dir.display().to_string();
    rocking_ok(&[
        "compare",
        "--preset",
        "paper-model",
        "--synthetic",
        "1,,6",
        "--pga",
        "1",
        "--overturn-angle",
        "alpha",
        "--out",
        &d,
        "--plot",
    ]);
    let rk = json(&dir.join("1/rocking/summary.json"));
    let cv = json(&dir.join("1/conventional/summary.json"));
    let (t_rk, t_cv) = (
        rk["simulated_time_s"].as_f64().unwrap(),
        cv["simulated_time_s"].as_f64().unwrap(),
    );
    assert_eq!(rk["outcome"], "overturned");
    assert!(t_rk < 0.5 * t_cv, "the rocking run {t_rk} s, the conventional {t_cv} s");
    let s = svg(&dir, "1-twin.svg");
    // Every line of the figure, panel by panel from the top: the ground is the lowest.
    // (The data lines: the legend's marks and the zero lines have two points.)
    let lines: Vec<Vec<(f64, f64)>> = ["#1F77B4", "#E66101"]
        .iter()
        .flat_map(|c| polylines(&s, c))
        .filter(|l| l.len() > 100)
        .collect();
    let right = lines.iter().flatten().map(|p| p.0).fold(f64::MIN, f64::max);
    let left = lines.iter().flatten().map(|p| p.0).fold(f64::MAX, f64::min);
    let mean_y = |l: &Vec<(f64, f64)>| l.iter().map(|p| p.1).sum::<f64>() / l.len() as f64;
    let ground = lines.iter().max_by(|a, b| mean_y(a).total_cmp(&mean_y(b))).unwrap();
    let end = ground.iter().map(|p| p.0).fold(f64::MIN, f64::max);
    // Within a pixel of the right edge of the plotting area, where the longer run ends.
    assert!(
        right - end < 1.0,
        "the ground ends at x = {end}, the axis at {right} (starts at {left})"
    );
}

/// The text of the SVG's `<text>` elements, joined by newlines.
fn texts(svg: &str) -> String {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| Some(t.split_once('>')?.1.split("</text>").next()?.trim().to_string()))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_rocking_spectrum_title_states_the_pulse_and_alpha() {
    let dir = out_dir("panels-rocking-spectrum");
    let d = dir.display().to_string();
    rocking_ok(&[
        "spectrum",
        "rocking",
        "--pulse",
        "sine,0.3,0.5",
        "--alpha",
        "0.2",
        "--p",
        "1:3:3",
        "--out",
        &d,
    ]);
    let t = texts(&svg(&dir, "rocking-spectrum.svg"));
    assert!(
        t.contains("one-sine pulse 0.3 g, T = 0.5 s") && t.contains("α = 0.2 rad"),
        "{t}"
    );
    // p is the x-axis.
    assert!(t.contains("frequency parameter p [rad/s]"), "{t}");
}

#[test]
fn the_overturning_spectrum_title_states_the_pulse_alpha_and_p() {
    let dir = out_dir("panels-overturning-spectrum");
    let d = dir.display().to_string();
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
        "2:3:2",
        "--amplitude",
        "1:3:5",
        "--out",
        &d,
    ]);
    let t = texts(&svg(&dir, "overturning-spectrum.svg"));
    assert!(
        t.contains("one-cosine pulse") && t.contains("α = 0.2 rad") && t.contains("p = 2 rad/s"),
        "{t}"
    );
}

#[test]
fn the_fragility_axis_names_the_intensity_measure_and_its_unit() {
    let dir = out_dir("panels-fragility");
    std::fs::create_dir_all(&dir).unwrap();
    let rows = "case,kind,pga_g,outcome,theta_over_theta_cr,message\n\
        0,rigid,0.2,at_rest,0.3,\n1,rigid,0.2,at_rest,0.1,\n2,rigid,0.8,at_rest,0.3,\n3,rigid,0.8,at_rest,0.1,\n";
    std::fs::write(dir.join("results.csv"), rows).unwrap();
    let d = dir.display().to_string();
    rocking_ok(&[
        "fragility",
        &d,
        "--im",
        "pga_g",
        "--edp",
        "theta_over_theta_cr",
        "--limits",
        "0.25",
    ]);
    let t = texts(&svg(&dir, "fragility.svg"));
    assert!(t.lines().any(|l| l == "PGA [g]"), "{t}");
    assert!(!t.contains("intensity measure IM"), "{t}");
}
