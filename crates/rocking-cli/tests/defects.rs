//! The defects found when the program was tried as a new user would (closed pipes,
//! duplicate levels, options that do not apply, values quoted as typed, ...), and every
//! option that does not apply to an excitation, each through the binary.

mod common;

use common::{fixture, json, out_dir, refused, rocking_ok, stderr, stdout};
use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};

// ---------------------------------------------------------------- defects 1–13

/// Defect 1: a closed stdout ends the program as it does other Unix tools (status 0 or
/// SIGPIPE), never a panic, for every command that writes to stdout.
#[test]
fn defect_01_a_closed_pipe_is_a_normal_end() {
    use std::os::unix::process::ExitStatusExt;
    let csmip = fixture("csmip_v2_1983.V2.txt");
    let cases: Vec<Vec<&str>> = vec![
        vec!["restitution", "--aspect", "2:900:89801", "--mass-ratio", "1,10"],
        vec!["record-info", &csmip, "--channel", "2"],
        vec!["info", "--preset", "paper-model"],
        vec!["preset", "paper-model"],
        vec!["simulate", "--preset", "paper-model", "--free", "0.3"],
        vec![
            "compare",
            "--preset",
            "paper-model",
            "--synthetic",
            "1,,2",
            "--pga",
            "0.2",
            "--kind",
            "rigid",
        ],
    ];
    for args in cases {
        let mut child = Command::new(env!("CARGO_BIN_EXE_rocking"))
            .args(&args)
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
            "{args:?}: {status:?} {err}"
        );
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

/// Defect 2: duplicate PGA levels, also 0.2 and 0.20 (the same number), are refused before
/// anything is written.
#[test]
fn defect_02_duplicate_pga_levels_are_refused() {
    let dir = out_dir("robust-dup");
    for list in ["0.2,0.2", "0.2,0.20", "0.1,0.2,2e-1"] {
        let e = refused(&[
            "compare",
            "--preset",
            "paper-model",
            "--synthetic",
            "1",
            "--pga",
            list,
            "--out",
            dir.to_str().unwrap(),
        ]);
        assert!(e.contains("given twice"), "{e}");
    }
    assert!(!dir.exists());
}

/// Defect 3: the hint names the option that exists, --dt-record.
#[test]
fn defect_03_the_hint_names_dt_record() {
    let e = refused(&["record-info", &fixture("values_one.txt"), "--units", "g"]);
    assert!(e.contains("give --dt-record SECONDS"), "{e}");
}

/// Defect 4: a values file of several columns needs --column; one whose rows differ in
/// length is refused; a time column that does not increase is reported as such.
#[test]
fn defect_04_columns_are_not_flattened() {
    let dir = out_dir("robust-columns-file");
    std::fs::create_dir_all(&dir).unwrap();
    let three = dir.join("three.txt");
    std::fs::write(&three, "0.00 0.01 5\n0.01 -0.20 6\n0.02 0.03 7\n").unwrap();
    let back = dir.join("back.txt");
    std::fs::write(&back, "0.02 0.1\n0.01 0.2\n0.00 0.3\n").unwrap();
    let ragged = dir.join("ragged.txt");
    std::fs::write(&ragged, "0.1\n0.2 0.3\n").unwrap();
    let (three, back, ragged) = (
        three.to_str().unwrap(),
        back.to_str().unwrap(),
        ragged.to_str().unwrap(),
    );
    let e = refused(&["record-info", three, "--units", "g", "--dt-record", "0.01"]);
    assert!(e.contains("give --column N (1 to 3)"), "{e}");
    let e = refused(&["record-info", back, "--units", "g", "--dt-record", "0.01"]);
    assert!(e.contains("give --column N (1 to 2)"), "{e}");
    let e = refused(&["record-info", ragged, "--units", "g", "--dt-record", "0.01"]);
    assert!(e.contains(":2:") && e.contains("same number of columns"), "{e}");
    let e = refused(&["record-info", back, "--units", "g"]);
    assert!(
        e.contains("does not increase") && !e.contains("does not state its time step"),
        "{e}"
    );
    // Column 2 of three.txt: the PGA is |−0.20| g, at t = 0.01 s.
    let o = rocking_ok(&[
        "record-info",
        three,
        "--units",
        "g",
        "--dt-record",
        "0.01",
        "--column",
        "2",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!((v["pga_g"].as_f64().unwrap() - 0.2).abs() < 1e-12, "{v}");
    assert_eq!(v["npts"], 3);
}

/// Defect 5: options that do not apply are refused, naming the option; --pga with a
/// synthetic's own PGA is a conflict; --scale 0 and --pga 0 are both refused.
#[test]
fn defect_05_options_that_do_not_apply_are_errors() {
    let e = refused(&["simulate", "--preset", "paper-model", "--free", "0.3", "--tail", "3"]);
    assert!(e.contains("--tail does not apply to --free"), "{e}");
    let e = refused(&[
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.1,3,1",
        "--channel",
        "2",
        "--units",
        "g",
    ]);
    assert!(e.contains("does not apply to --harmonic"), "{e}");
    let e = refused(&[
        "simulate",
        "--preset",
        "paper-model",
        "--synthetic",
        "42,0.3,20",
        "--pga",
        "0.5",
    ]);
    assert!(e.contains("--pga 0.5 conflicts with the PGA 0.3 g"), "{e}");
    let e = refused(&[
        "simulate",
        "--preset",
        "paper-model",
        "--synthetic",
        "42",
        "--scale",
        "0",
    ]);
    assert!(e.contains("--scale 0: expected a finite number > 0"), "{e}");
    let e = refused(&["simulate", "--preset", "paper-model", "--synthetic", "42", "--pga", "0"]);
    assert!(e.contains("--pga 0: expected a finite number > 0"), "{e}");
    for opt in ["--time-scale", "--tail"] {
        let e = refused(&["record-info", &fixture("two_column.csv"), "--units", "g", opt, "0.5"]);
        assert!(e.contains(&format!("{opt} does not apply to record-info")), "{e}");
    }
    let e = refused(&[
        "compare",
        "--preset",
        "paper-model",
        "--synthetic",
        "1,0.3",
        "--pga",
        "0.2",
    ]);
    assert!(e.contains("the PGA of a comparison is each --pga level"), "{e}");
}

/// Defect 6: a negative number is a value, so the range check answers.
#[test]
fn defect_06_negative_values_reach_the_range_check() {
    let e = refused(&["simulate", "--preset", "paper-model", "--free", "0.3", "--dt", "-0.001"]);
    assert!(e.contains("`dt` = -0.001 is out of range"), "{e}");
    let e = refused(&[
        "simulate",
        "--preset",
        "paper-model",
        "--synthetic",
        "1",
        "--pga",
        "-0.3",
    ]);
    assert!(e.contains("--pga -0.3"), "{e}");
    let e = refused(&[
        "compare",
        "--preset",
        "paper-model",
        "--synthetic",
        "1",
        "--pga",
        "-0.2,0.3",
    ]);
    assert!(e.contains("-0.2: a PGA level must be > 0"), "{e}");
    let e = refused(&[
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.1,3,1",
        "--tail",
        "-1",
    ]);
    assert!(e.contains("--tail -1"), "{e}");
}

/// Defect 7: errors quote the value as typed, in g, not converted to m/s².
#[test]
fn defect_07_errors_quote_the_value_as_typed() {
    let e = refused(&["simulate", "--preset", "paper-model", "--synthetic", "1", "--pga=-1"]);
    assert!(e.contains("--pga -1") && !e.contains("9.81"), "{e}");
    let e = refused(&["simulate", "--preset", "paper-model", "--harmonic=-0.2,3,10"]);
    assert!(e.contains("-0.2 g") && !e.contains("1.962"), "{e}");
    let e = refused(&["simulate", "--preset", "paper-model", "--pulse", "sine,-0.5,1"]);
    assert!(e.contains("-0.5 g") && !e.contains("4.905"), "{e}");
    let e = refused(&["simulate", "--preset", "paper-model", "--synthetic", "1,-0.3"]);
    assert!(e.contains("-0.3 g") && !e.contains("2.943"), "{e}");
}

/// Defect 8: the channel taken and its orientation are stated; a vertical one is a warning.
#[test]
fn defect_08_the_channel_taken_is_stated() {
    let f = fixture("csmip_v2_1983.V2.txt");
    let base = ["simulate", "--preset", "paper-model", "--record", &f, "--kind", "rigid"];
    let o = rocking_ok(&base);
    let e = stderr(&o);
    assert!(
        e.contains("channel 1 of 2, `CHAN 1: 90 DEG` (the first; choose another with --channel N)"),
        "{e}"
    );
    assert!(!e.contains("vertical"), "{e}");
    let mut a = base.to_vec();
    a.extend(["--channel", "2"]);
    let e = stderr(&rocking_ok(&a));
    assert!(e.contains("warning:") && e.contains("`CHAN 2: UP`) is vertical"), "{e}");
}

/// Defect 9: one g. two_column.csv is in g with a peak of 0.25 (its third row); record-info
/// and simulate's summary both report 0.25 g, and record-info says which g.
#[test]
fn defect_09_one_g_in_every_output() {
    let f = fixture("two_column.csv");
    let o = rocking_ok(&["record-info", &f, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!((v["pga_g"].as_f64().unwrap() - 0.25).abs() < 1e-12, "{v}");
    assert_eq!(v["g_m_s2"], 9.81);
    assert!(stdout(&rocking_ok(&["record-info", &f])).contains("g                 9.81 m/s²"));
    let dir = out_dir("robust-g");
    rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--record",
        &f,
        "--kind",
        "rigid",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let s = json(&dir.join("summary.json"));
    assert!(
        (s["excitation"]["pga_g"].as_f64().unwrap() - 0.25).abs() < 1e-12,
        "{}",
        s["excitation"]
    );
}

/// Defect 10: the column-force rows say they are changes from N0; a column force beyond
/// the capacity is a warning. With P_cr = 1e4 N and N0 = 9162 N (the paper-model's static
/// column force), any rise above 838 N exceeds it.
#[test]
fn defect_10_force_rows_are_labelled_and_capacity_is_checked() {
    let dir = out_dir("robust-capacity");
    std::fs::create_dir_all(&dir).unwrap();
    let text = stdout(&rocking_ok(&["preset", "paper-model"]));
    let model = dir.join("weak.toml");
    let weak = text.replace("column_capacity = 3.36e5", "column_capacity = 1e4");
    assert_ne!(weak, text);
    std::fs::write(&model, weak).unwrap();
    let o = rocking_ok(&[
        "compare",
        model.to_str().unwrap(),
        "--synthetic",
        "1,,4",
        "--time-scale",
        "0.125",
        "--pga",
        "0.2",
    ]);
    let out = stdout(&o);
    assert!(
        out.contains("(N_max−N0)/P_cr") && out.contains("(N0−N_min)/P_cr"),
        "{out}"
    );
    assert!(
        stderr(&o).contains("the conventional pier's largest column force"),
        "{}",
        stderr(&o)
    );
    let o = rocking_ok(&["simulate", "--preset", "paper-model", "--free", "0.3"]);
    assert!(stdout(&o).contains("(N_max − N0)/P_cr"), "{}", stdout(&o));
    assert!(!stderr(&o).contains("capacity"), "{}", stderr(&o));
}

/// Defect 12: no doubled slash, a small dt in exponent form, the outcome named as in the
/// JSON, no γ for a fixed-base pier.
#[test]
fn defect_12_cosmetics() {
    let dir = out_dir("robust-cosmetics");
    let with_slash = format!("{}/", dir.display());
    let o = rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--free",
        "0.3",
        "--dt",
        "2e-11",
        "--duration",
        "1e-9",
        "--out",
        &with_slash,
    ]);
    let out = stdout(&o);
    assert!(!out.contains("//"), "{out}");
    assert!(out.contains("dt 2e-11 s") && !out.contains("0.0000000000"), "{out}");
    // Free rocking cut short: its duration was reached (it has no excitation to end).
    assert!(out.contains("duration reached at"), "{out}");
    assert_eq!(json(&dir.join("summary.json"))["outcome"], "duration_reached");
    let o = rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "fixed",
        "--harmonic",
        "0.05,3,0.2",
    ]);
    assert!(!stdout(&o).contains('γ'), "{}", stdout(&o));
}

/// Defect 13: the workspace names no repository URL.
#[test]
fn defect_13_no_repository_url() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    for f in [
        "Cargo.toml",
        "crates/rocking/Cargo.toml",
        "crates/rocking-io/Cargo.toml",
        "crates/rocking-cli/Cargo.toml",
    ] {
        let text = std::fs::read_to_string(root.join(f)).unwrap();
        assert!(!text.contains("repository"), "{f}");
    }
}

// ---------------------------------------------------------------- bad options, every one

/// Every excitation-specific option × every excitation it does not apply to: status 2 and
/// an error naming the option. (What applies where is the help's: the record options to
/// --record; --pga, --scale and --time-scale to records and synthetic motions; --tail to
/// every motion but free rocking.)
#[test]
fn every_option_that_does_not_apply_is_refused() {
    let two = fixture("two_column.csv");
    let excitations: [(&str, Vec<&str>); 6] = [
        ("free", vec!["--free", "0.3"]),
        ("free-rad", vec!["--free-rad", "0.01"]),
        ("harmonic", vec!["--harmonic", "0.1,3,0.5"]),
        ("pulse", vec!["--pulse", "sine,0.1,0.5"]),
        ("record", vec!["--record", &two, "--units", "g"]),
        ("synthetic", vec!["--synthetic", "1,,2"]),
    ];
    let options: [(&str, &str, &[&str]); 9] = [
        ("--pga", "0.3", &["record", "synthetic"]),
        ("--scale", "2", &["record", "synthetic"]),
        ("--time-scale", "0.5", &["record", "synthetic"]),
        ("--tail", "1", &["record", "synthetic", "harmonic", "pulse"]),
        ("--format", "values", &["record"]),
        ("--units", "g", &["record"]),
        ("--dt-record", "0.01", &["record"]),
        ("--channel", "1", &["record"]),
        ("--column", "1", &["record"]),
    ];
    let mut checked = 0;
    for (opt, value, applies) in options {
        for (name, args) in &excitations {
            if applies.contains(name) {
                continue;
            }
            let mut a = vec!["simulate", "--preset", "paper-model"];
            a.extend(args.iter().copied());
            a.extend([opt, value]);
            let e = refused(&a);
            assert!(e.contains(&format!("{opt} does not apply to --{name}")), "{a:?}: {e}");
            checked += 1;
        }
        if !applies.contains(&"synthetic") {
            let a = [
                "compare",
                "--preset",
                "paper-model",
                "--synthetic",
                "1,,2",
                "--pga",
                "0.2",
                opt,
                value,
            ];
            let e = refused(&a);
            assert!(
                e.contains(&format!("{opt} does not apply to --synthetic")),
                "{a:?}: {e}"
            );
            checked += 1;
        }
    }
    // 5 × (6 − 1) record options + 3 × 4 + 2 (--tail) in simulate; 5 in compare.
    assert_eq!(checked, 25 + 12 + 2 + 5);
}
