//! Helpers shared by the binary's tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the `rocking` binary.
pub fn rocking(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rocking"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// A fresh folder under the target's temporary folder.
pub fn out_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The `warning:` lines of a run.
pub fn warnings(o: &Output) -> Vec<String> {
    stderr(o)
        .lines()
        .filter(|l| l.starts_with("warning:"))
        .map(String::from)
        .collect()
}

pub fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Rows of a CSV file as (header, rows of strings).
pub fn csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines.map(|l| l.split(',').map(String::from).collect()).collect();
    (header, rows)
}

// The relative error |a − b|/|b| (0 when a = b): the one helper of the test suites.
#[allow(unused_imports)] // not every test binary that shares this module compares numbers
pub use rocking::analysis::convergence::relative_change as rel;

/// Runs the `rocking` binary and checks that it succeeded.
pub fn rocking_ok(args: &[&str]) -> Output {
    let o = rocking(args);
    assert!(o.status.success(), "rocking {}: {}", args.join(" "), stderr(&o));
    o
}

/// The path of the record fixture `name` (the reader's fixtures, rocking-io/tests/fixtures/records).
pub fn fixture(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../rocking-io/tests/fixtures/records")
        .join(name)
        .display()
        .to_string()
}

/// The standard output of a run, as text.
pub fn stdout(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The `error:` line of a failed run, which must have exit status 2.
pub fn refused(args: &[&str]) -> String {
    let o = rocking(args);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    let e = stderr(&o);
    assert!(!e.contains("panicked"), "{args:?}: {e}");
    e.lines().find(|l| l.starts_with("error:")).unwrap_or("").to_string()
}
