//! `rocking record-info --spectrum` through the binary: the JSON's `spectrum` object, the
//! periods and damping options and their errors, the files under --out, a closed pipe, and
//! a real record against a textbook's values.

mod common;

use common::{fixture, out_dir, refused, rocking, rocking_ok, stderr, stdout};
use serde_json::Value;
use std::f64::consts::PI;
use std::io::Read;
use std::process::{Command, Stdio};

fn spectrum_of(args: &[&str]) -> (Value, Value) {
    let v: Value = serde_json::from_slice(&rocking_ok(args).stdout).unwrap();
    let s = v["spectrum"].clone();
    (v, s)
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

/// The default spectrum of a fixture: 100 log-spaced periods from 0.01 s to 10 s at 5 %,
/// PSV = ω·Sd and PSA = ω²·Sd/g with g the JSON's own (to the rounding of one product and
/// one division, 1e-14), every value ≥ 0; and no `spectrum` without --spectrum.
#[test]
fn the_json_has_the_spectrum_and_its_identities_hold() {
    let f = fixture("at2_nga_west2.AT2.txt");
    let (v, s) = spectrum_of(&["record-info", &f, "--spectrum", "--json"]);
    let g = v["g_m_s2"].as_f64().unwrap();
    assert_eq!(s["damping"].as_f64(), Some(0.05));
    assert_eq!(s["period_spacing"].as_str(), Some("log"));
    let (t, psa, psv, sd) = (
        numbers(&s["periods_s"]),
        numbers(&s["psa_g"]),
        numbers(&s["psv_m_s"]),
        numbers(&s["sd_m"]),
    );
    assert_eq!(t.len(), 100);
    assert_eq!((t[0], t[99]), (0.01, 10.0));
    assert!((t[1] / t[0] - 1000f64.powf(1.0 / 99.0)).abs() < 1e-12);
    for i in 0..t.len() {
        let w = 2.0 * PI / t[i];
        assert!(sd[i] >= 0.0);
        assert!((psv[i] - w * sd[i]).abs() <= 1e-14 * psv[i].max(1e-300), "T {}", t[i]);
        assert!(
            (psa[i] - w * w * sd[i] / g).abs() <= 1e-14 * psa[i].max(1e-300),
            "T {}",
            t[i]
        );
    }
    let plain: Value = serde_json::from_slice(&rocking_ok(&["record-info", &f, "--json"]).stdout).unwrap();
    assert!(plain.get("spectrum").is_none());
}

/// --periods as FROM:TO:COUNT (log-spaced, both ends) and as a list; --damping 0.
#[test]
fn periods_are_a_log_range_or_a_list() {
    let f = fixture("two_column.csv");
    let (_, s) = spectrum_of(&["record-info", &f, "--spectrum", "--json", "--periods", "0.1:10:5"]);
    let t = numbers(&s["periods_s"]);
    let want = [0.1, 0.316_227_766_016_837_94, 1.0, 3.162_277_660_168_379_5, 10.0];
    for (a, b) in t.iter().zip(want) {
        assert!((a - b).abs() <= 1e-14 * b, "{a} against {b}");
    }
    let (_, s) = spectrum_of(&[
        "record-info",
        &f,
        "--spectrum",
        "--json",
        "--periods",
        "1,0.2, 0.5",
        "--damping",
        "0",
    ]);
    assert_eq!(numbers(&s["periods_s"]), vec![1.0, 0.2, 0.5]);
    assert_eq!(s["damping"].as_f64(), Some(0.0));
    assert_eq!(s["period_spacing"].as_str(), Some("list"));
}

/// Bad --damping, bad --periods and the spectrum's options without --spectrum: exit 2,
/// naming the option and what was expected, no panic.
#[test]
fn bad_spectrum_options_are_refused() {
    let f = fixture("two_column.csv");
    for z in ["1", "-0.1", "1.5", "nan"] {
        let e = refused(&["record-info", &f, "--spectrum", "--damping", z]);
        assert!(e.contains("--damping") && e.contains("[0, 1)"), "{z}: {e}");
    }
    for p in [
        "0,1",
        "-1",
        "0.1,inf",
        "1:0.1:5",
        "0:1:5",
        "0.1:1:2.5",
        "0.1:1",
        "a:b:c",
        "0.1:1:1",
        "",
    ] {
        let e = refused(&["record-info", &f, "--spectrum", "--periods", p]);
        assert!(e.contains("--periods") && e.contains("FROM:TO:COUNT"), "{p}: {e}");
    }
    for opt in [["--damping", "0.05"], ["--periods", "1,2"], ["--out", "x"]] {
        let o = rocking(&["record-info", &f, opt[0], opt[1]]);
        assert_eq!(o.status.code(), Some(2), "{opt:?}");
        assert!(stderr(&o).contains("--spectrum"), "{opt:?}: {}", stderr(&o));
    }
}

/// --out writes spectrum.csv (a row a period, the same numbers as the JSON) and the figure
/// figures/spectrum.svg listed in figures/index.json; stdout holds the JSON alone.
#[test]
fn out_writes_the_table_and_the_figure() {
    let f = fixture("at2_nga_west2.AT2.txt");
    let dir = out_dir("respspec-out");
    let d = dir.display().to_string();
    let (_, s) = spectrum_of(&[
        "record-info",
        &f,
        "--spectrum",
        "--json",
        "--periods",
        "0.05:5:40",
        "--out",
        &d,
    ]);
    let (header, rows) = common::csv(&dir.join("spectrum.csv"));
    assert_eq!(header, ["period_s", "psa_g", "psa_m_s2", "psv_m_s", "sd_m", "damping"]);
    assert_eq!(rows.len(), 40);
    let sd = numbers(&s["sd_m"]);
    // The same number written twice: equal to the ulp that serde_json's reading (not
    // correctly rounded by default) may lose.
    for (row, want) in rows.iter().zip(&sd) {
        let got = row[4].parse::<f64>().unwrap();
        assert!((got - want).abs() <= 4.0 * f64::EPSILON * want, "{got} against {want}");
    }
    let svg = std::fs::read_to_string(dir.join("figures/spectrum.svg")).unwrap();
    assert!(svg.contains("<svg") && svg.contains("PSA [g]") && svg.contains("Sd [m]"));
    let index = std::fs::read_to_string(dir.join("figures/index.json")).unwrap();
    assert!(index.contains("\"spectrum.svg\""));
    // The figure is drawn again from the folder by `rocking plot`.
    rocking_ok(&["plot", &d]);
}

/// The text table, and a closed stdout (`| head`): status 0 or SIGPIPE, never a panic.
#[test]
fn the_table_prints_and_a_closed_pipe_ends_quietly() {
    use std::os::unix::process::ExitStatusExt;
    let f = fixture("two_column.csv");
    let text = stdout(&rocking_ok(&["record-info", &f, "--spectrum", "--periods", "0.2,1"]));
    assert!(
        text.contains("T (s)") && text.contains("PSA (g)") && text.contains("Sd (m)"),
        "{text}"
    );
    let mut child = Command::new(env!("CARGO_BIN_EXE_rocking"))
        .args(["record-info", &f, "--spectrum", "--periods", "0.01:10:20000"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let status = child.wait().unwrap();
    let mut err = String::new();
    child.stderr.take().unwrap().read_to_string(&mut err).unwrap();
    assert!(
        status.code() == Some(0) || status.signal() == Some(13),
        "{status:?} {err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}

/// Needs ROCKING_RECORDS_DIR (run with `--include-ignored`): El Centro 1940 N-S, the 0.02 s
/// series of the textbooks (`elCentro.AT2`), ζ = 2 %, against Chopra, *Dynamics of
/// Structures*, §6.4, Fig. 6.4.1: peak deformations D = 2.67, 5.97 and 7.47 in. at
/// Tn = 0.5, 1 and 2 s. Tolerance 1.5 %: the figure's three digits (±0.2 %), and the
/// peak located between samples here where the textbook reads it at the samples
/// (higher by up to (ωΔt)²/8 ≈ 0.8 % at 0.5 s).
#[test]
#[ignore = "needs ROCKING_RECORDS_DIR"]
fn el_centro_matches_the_textbook_deformation_spectrum() {
    let dir = std::env::var("ROCKING_RECORDS_DIR")
        .expect("ROCKING_RECORDS_DIR names the folder of the recorded ground motions");
    let f = format!("{dir}/elCentro.AT2");
    let (_, s) = spectrum_of(&[
        "record-info",
        &f,
        "--spectrum",
        "--json",
        "--periods",
        "0.5,1,2",
        "--damping",
        "0.02",
    ]);
    let sd = numbers(&s["sd_m"]);
    for (got, inches) in sd.iter().zip([2.67, 5.97, 7.47]) {
        let want = inches * 0.0254;
        assert!((got - want).abs() <= 0.015 * want, "Sd {got} m against {want} m");
    }
}
