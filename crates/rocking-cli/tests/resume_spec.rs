//! `rocking sweep --resume` compares the spec as parsed: a spec whose only change is a
//! comment (or its layout) completes the stopped sweep, a changed value is refused.

mod common;

use common::*;
use std::fs;
use std::path::Path;

const SPEC: &str = "[model]\npreset = \"paper-model\"\nkinds = [\"rigid\"]\n\n[[motion]]\npulse = \"sine\"\n\
    amplitude = { from = 0.1, to = 0.4, count = 4 }\nperiod = 0.5\n";

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A finished sweep of `SPEC` in `dir/o`, turned back into one stopped after two cases:
/// its results.csv (the header and four rows) is cut to the header and two rows.
fn stopped(dir: &Path) -> (std::path::PathBuf, std::path::PathBuf, String) {
    fs::create_dir_all(dir).unwrap();
    let sp = dir.join("spec.toml");
    fs::write(&sp, SPEC).unwrap();
    let out = dir.join("o");
    rocking_ok(&["sweep", s(&sp), "--out", s(&out)]);
    let full = fs::read_to_string(out.join("results.csv")).unwrap();
    let kept: String = full.split_inclusive('\n').take(3).collect();
    fs::remove_file(out.join("results.csv")).unwrap();
    fs::write(out.join("results.csv.partial"), kept).unwrap();
    (sp, out, full)
}

#[test]
fn a_comment_only_change_resumes() {
    let (sp, out, full) = stopped(&out_dir("resume-comment"));
    let commented = format!(
        "# pulses on the rigid frame\n{}",
        SPEC.replace("period = 0.5", "period = 0.5   # [s]\n")
    );
    fs::write(&sp, commented).unwrap();
    let o = rocking_ok(&["sweep", s(&sp), "--out", s(&out), "--resume"]);
    assert!(
        stderr(&o).contains("resuming: 2 of 4 cases already done"),
        "{}",
        stderr(&o)
    );
    // The same cases, so the same file as the sweep that ran through.
    assert_eq!(fs::read_to_string(out.join("results.csv")).unwrap(), full);
}

#[test]
fn a_changed_value_is_refused() {
    let (sp, out, _) = stopped(&out_dir("resume-value"));
    // A comment added above, so that the line is the new file's.
    let changed = format!("# longer\n{}", SPEC.replace("period = 0.5", "period = 0.6"));
    fs::write(&sp, changed).unwrap();
    let e = refused(&["sweep", s(&sp), "--out", s(&out), "--resume"]);
    assert!(
        e.contains("another sweep: the spec changed at line 9: `period = 0.5` is now `period = 0.6`"),
        "{e}"
    );
}
