//! The values of a range print as the decimals written: `{ from = 0.1, to = 1.0, count =
//! 10 }` is 0.1, 0.2, ..., 1 in `sweep --list`, `results.csv` and `fragility.csv` (not
//! 0.30000000000000004), and each printed value reads back as the number the case ran.

mod common;

use common::*;
use std::fs;
use std::path::{Path, PathBuf};

fn spec(dir: &Path, vary: &str) -> PathBuf {
    fs::create_dir_all(dir).unwrap();
    let text = format!(
        "[model]\npreset = \"paper-model\"\nkinds = [\"rigid\"]\n{vary}\n[[motion]]\npulse = \"sine\"\n\
         amplitude = {{ from = 0.1, to = 1.0, count = 10 }}\nperiod = [0.5]\n"
    );
    let p = dir.join("spec.toml");
    fs::write(&p, text).unwrap();
    p
}

/// The k-th value of 0.1 to 1 in ten, as written: `0.k` (and `1` or `1.0` at the end).
fn tenth(k: usize) -> String {
    if k == 10 {
        "1".into()
    } else {
        format!("0.{k}")
    }
}

/// `field` is the decimal `want` written, and reads back as the f64 of that decimal.
fn as_written(field: &str, want: &str) {
    let same_text = field == want || field.strip_suffix(".0") == Some(want);
    assert!(same_text, "{field} printed for {want}");
    assert_eq!(field.parse::<f64>().unwrap(), want.parse::<f64>().unwrap());
}

#[test]
fn list_prints_the_decimals_written() {
    let dir = out_dir("grid-values-list");
    let sp = spec(&dir, "[vary]\nhalf_width = { from = 0.1, to = 1.0, count = 10 }\n");
    let o = rocking_ok(&["sweep", sp.to_str().unwrap(), "--list"]);
    let text = stdout(&o);
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| header.iter().position(|c| *c == n).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 100);
    // The amplitude varies slower than the half-width: case 10·i + j has amplitude i + 1
    // and half-width j + 1, in tenths.
    for (n, r) in rows.iter().enumerate() {
        as_written(r[col("amplitude_g")], &tenth(n / 10 + 1));
        as_written(r[col("half_width")], &tenth(n % 10 + 1));
    }
}

#[test]
fn results_and_fragility_print_the_decimals_written() {
    let dir = out_dir("grid-values-run");
    let sp = spec(&dir, "");
    let out = dir.join("o");
    rocking_ok(&["sweep", sp.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let (h, rows) = csv(&out.join("results.csv"));
    let col = |n: &str| h.iter().position(|c| c == n).unwrap();
    assert_eq!(rows.len(), 10);
    for (k, r) in rows.iter().enumerate() {
        as_written(&r[col("amplitude_g")], &tenth(k + 1));
    }
    rocking_ok(&[
        "fragility",
        out.to_str().unwrap(),
        "--im",
        "amplitude_g",
        "--edp",
        "theta_over_theta_cr",
        "--limits",
        "0.5",
    ]);
    let (h, rows) = csv(&out.join("fragility.csv"));
    assert_eq!(h[1], "im");
    for (k, r) in rows.iter().enumerate() {
        as_written(&r[1], &tenth(k + 1));
    }
}
