//! One syntax for every range option of the command line, FROM:TO:COUNT (`restitution
//! --aspect`, `spectrum --p`, `--ratio`, `--amplitude`), said in every `--help`; the
//! FROM:TO:STEP that `--aspect` and `--amplitude` took before never gives another grid
//! silently.

mod common;

use common::*;

/// Each subcommand's help names FROM:TO:COUNT for its range options and never STEP.
#[test]
fn every_help_says_from_to_count() {
    for (cmd, options) in [
        (&["restitution"][..], &["--aspect"][..]),
        (&["spectrum", "rocking"], &["--p"]),
        (&["spectrum", "overturning"], &["--ratio", "--amplitude"]),
    ] {
        let mut args = cmd.to_vec();
        args.push("--help");
        let help = stdout(&rocking_ok(&args));
        assert!(!help.contains("STEP"), "{cmd:?}: {help}");
        for opt in options {
            assert!(
                help.contains(&format!("{opt} <FROM:TO:COUNT>")),
                "{cmd:?} {opt}: {help}"
            );
        }
    }
}

/// `--aspect 2:12:21` is h/b = 2, 2.5, ..., 12: 21 values, step (12 − 2)/20 = 0.5.
#[test]
fn a_count_gives_its_evenly_spaced_values() {
    let path = out_dir("range-aspect").with_extension("csv");
    rocking_ok(&[
        "restitution",
        "--aspect",
        "2:12:21",
        "--weight-ratio",
        "10",
        "--out",
        path.to_str().unwrap(),
    ]);
    let (_, rows) = csv(&path);
    let hb: Vec<f64> = rows.iter().map(|r| r[0].parse().unwrap()).collect();
    let want: Vec<f64> = (0..21).map(|k| 2.0 + 0.5 * k as f64).collect();
    assert_eq!(hb, want);
}

/// A step in the old form is refused with the count that gives its values.
#[test]
fn an_old_step_is_refused_with_its_count() {
    let e = refused(&["restitution", "--aspect", "2:12:0.5", "--weight-ratio", "10"]);
    assert_eq!(
        e,
        "error: --aspect `2:12:0.5`: FROM:TO:COUNT expects a whole number of points >= 2 (1 when FROM = TO); for a step of 0.5 write 2:12:21"
    );
    let e = refused(&[
        "spectrum",
        "overturning",
        "--pulse",
        "sine",
        "--alpha",
        "0.2",
        "--p",
        "2",
        "--ratio",
        "1:2:2",
        "--amplitude",
        "0.1:1:0.1",
    ]);
    assert!(
        e.starts_with("error: --amplitude `0.1:1:0.1`: FROM:TO:COUNT expects"),
        "{e}"
    );
    assert!(e.ends_with("for a step of 0.1 write 0.1:1:10"), "{e}");
    // The ratio's third number was always a count: a fraction is refused as well.
    let e = refused(&[
        "spectrum",
        "rocking",
        "--pulse",
        "sine,0.3,0.5",
        "--alpha",
        "0.2",
        "--p",
        "1:5:0.5",
    ]);
    assert!(
        e.starts_with("error: --p `1:5:0.5`: FROM:TO:COUNT expects a whole number"),
        "{e}"
    );
}

/// A whole third number that was also a step dividing TO − FROM: a count, with a note.
#[test]
fn an_ambiguous_count_is_noted() {
    let path = out_dir("range-ambiguous").with_extension("csv");
    let o = rocking_ok(&[
        "restitution",
        "--aspect",
        "2:12:2",
        "--weight-ratio",
        "10",
        "--out",
        path.to_str().unwrap(),
    ]);
    assert!(
        stderr(&o)
            .contains("note: --aspect 2:12:2 is 2 values from 2 to 12 (FROM:TO:COUNT); for a step of 2 write 2:12:6"),
        "{}",
        stderr(&o)
    );
    assert_eq!(csv(&path).1.len(), 2);
    // No note where no step reading exists (10/21 is not whole).
    let o = rocking_ok(&["restitution", "--aspect", "2:12:21", "--weight-ratio", "10"]);
    assert!(!stderr(&o).contains("note"), "{}", stderr(&o));
}
