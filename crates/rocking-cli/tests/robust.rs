//! Runs that are bounded and outputs that are clean (history options, partial files,
//! re-runs), each through the binary; the defects found when the program was tried as a
//! new user would are in defects.rs.

mod common;

use common::{fixture, json, out_dir, refused, rocking_ok, stderr};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The files with extension `.partial` under `dir`, at any depth.
fn partials(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "partial") {
                out.push(p);
            }
        }
    }
    out
}

// ---------------------------------------------------------------- bounded runs

/// `--duration 1e9`, `--tail 1e9` and `--dt 1e-9` each ran until killed; each is now
/// refused before the run starts, with the estimate (1e9 s / 0.0025 s = 4e11 steps; the
/// step is given, so that the estimate does not depend on the automatic choice).
#[test]
fn runaway_runs_are_refused_at_once_with_the_estimate() {
    let cases: [(&[&str], &str); 4] = [
        (
            &["--harmonic", "0.2,3,10", "--duration", "1e9", "--dt", "0.0025"],
            "4.000e11 time steps",
        ),
        (
            &["--record", "TWO", "--units", "g", "--tail", "1e9", "--dt", "0.0025"],
            "4.000e11 time steps",
        ),
        // (10 s + 5 s tail) / 1e-9 s = 1.5e10 steps.
        (&["--harmonic", "0.2,3,10", "--dt", "1e-9"], "1.500e10 time steps"),
        (&["--free", "0.3", "--dt", "1e-9"], "6.000e10 time steps"),
    ];
    let two = fixture("two_column.csv");
    for (extra, estimate) in cases {
        let mut args = vec!["simulate", "--preset", "paper-model"];
        args.extend(extra.iter().map(|a| if *a == "TWO" { two.as_str() } else { a }));
        let start = Instant::now();
        let e = refused(&args);
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "{args:?} took {:?}",
            start.elapsed()
        );
        assert!(
            e.contains(estimate) && e.contains("--max-steps") && e.contains("--force"),
            "{args:?}: {e}"
        );
    }
    // A synthetic motion of 1e9 s is refused before it is generated.
    let start = Instant::now();
    let e = refused(&[
        "simulate",
        "--preset",
        "paper-model",
        "--synthetic",
        "1,,1e9",
        "--dt",
        "0.0025",
    ]);
    assert!(
        e.contains("4.000e11 time steps") && start.elapsed() < Duration::from_secs(20),
        "{e}"
    );
    // compare: 3 levels × 2 runs of (20 s + 1e9 s).
    let e = refused(&[
        "compare",
        "--preset",
        "paper-model",
        "--synthetic",
        "1",
        "--pga",
        "0.1,0.2,0.3",
        "--tail",
        "1e9",
    ]);
    assert!(e.contains("(6 runs)"), "{e}");
}

/// `--max-steps` sets the limit (here below a small run's 400 steps: 1 s / 0.0025 s);
/// `--force` lifts it.
#[test]
fn max_steps_sets_the_limit_and_force_lifts_it() {
    let base = [
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.05,3,1",
        "--duration",
        "1",
        "--dt",
        "0.0025",
    ];
    let mut a = base.to_vec();
    a.extend(["--max-steps", "399"]);
    let e = refused(&a);
    assert!(e.contains("400 time steps") && e.contains("limit of 399"), "{e}");
    let mut a = base.to_vec();
    a.extend(["--max-steps", "400"]);
    rocking_ok(&a);
    let mut a = base.to_vec();
    a.extend(["--max-steps", "1", "--force"]);
    rocking_ok(&a);
}

/// A history over 2 GB is refused: 1e7 steps of 13 columns (about 220 bytes a row).
#[test]
fn a_history_over_two_gigabytes_is_refused() {
    let dir = out_dir("robust-huge");
    let d = dir.to_str().unwrap();
    let e = refused(&[
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.2,3,25000",
        "--duration",
        "25000",
        "--out",
        d,
    ]);
    assert!(e.contains("GB of history") && e.contains("--history-every"), "{e}");
    assert!(!dir.exists(), "a refused run creates no folder");
}

// ---------------------------------------------------------------- history options

/// `--history-every 10`: grid rows 0, 10, 20, … of the 401 (1 s / 0.0025 s + 1), the rows
/// at every event, and the last; `--history-columns` chooses and orders the columns.
#[test]
fn history_every_nth_row_and_chosen_columns() {
    let full = out_dir("robust-every-full");
    let thin = out_dir("robust-every-10");
    let common = [
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        "0.2,3,1",
        "--duration",
        "1",
        "--kind",
        "rigid",
    ];
    let mut a = common.to_vec();
    a.extend(["--out", full.to_str().unwrap()]);
    rocking_ok(&a);
    let mut a = common.to_vec();
    a.extend([
        "--out",
        thin.to_str().unwrap(),
        "--history-every",
        "10",
        "--history-columns",
        "t_s,phase,theta_rad",
    ]);
    rocking_ok(&a);
    let (h_full, rows_full) = common::csv(&full.join("history.csv"));
    let (h, rows) = common::csv(&thin.join("history.csv"));
    assert_eq!(h, vec!["t_s", "phase", "theta_rad"]);
    let events = common::csv(&full.join("events.csv")).1.len();
    assert!(events > 0, "the rigid pier uplifts at 0.2 g > a_up = 0.1009 g");
    // Every event adds a row before and after it to the full history.
    let grid = rows_full.len() - 2 * events;
    assert_eq!(grid, 401);
    assert_eq!(
        rows.len(),
        41 + 2 * events,
        "grid rows 0, 10, …, 400 and the event rows"
    );
    // The rows kept are the full history's rows, with the same digits.
    let it = h_full.iter().position(|c| c == "theta_rad").unwrap();
    for r in &rows {
        assert!(rows_full.iter().any(|f| f[0] == r[0] && f[it] == r[2]), "{r:?}");
    }
    let s = json(&thin.join("summary.json"));
    assert_eq!(s["history"]["every"], 10);
}

#[test]
fn an_unknown_history_column_lists_the_valid_ones() {
    let dir = out_dir("robust-columns");
    let e = refused(&[
        "simulate",
        "--preset",
        "paper-model",
        "--free",
        "0.3",
        "--out",
        dir.to_str().unwrap(),
        "--history-columns",
        "t_s,theta",
    ]);
    assert!(
        e.contains("`theta`") && e.contains("theta_dot_rad_s") && e.contains("overturning_moment_n_m"),
        "{e}"
    );
    let e = refused(&[
        "simulate",
        "--preset",
        "paper-model",
        "--free",
        "0.3",
        "--out",
        dir.to_str().unwrap(),
        "--history-every",
        "0",
    ]);
    assert!(e.contains("--history-every 0"), "{e}");
    // Without --out there is no history to thin.
    let e = refused(&[
        "simulate",
        "--preset",
        "paper-model",
        "--free",
        "0.3",
        "--history-every",
        "5",
    ]);
    assert!(
        e.contains("--history-every applies to the history written with --out"),
        "{e}"
    );
}

// ---------------------------------------------------------------- partial files, re-runs

/// A run stopped by SIGTERM or SIGINT while writing leaves no `*.partial`.
#[test]
fn a_signal_leaves_no_partial_file() {
    for signal in ["TERM", "INT"] {
        let dir = out_dir(&format!("robust-signal-{signal}"));
        let mut child = Command::new(env!("CARGO_BIN_EXE_rocking"))
            .args([
                "simulate",
                "--preset",
                "paper-model",
                "--harmonic",
                "0.2,3,20000",
                "--duration",
                "20000",
            ])
            .args(["--force", "--out", dir.to_str().unwrap()])
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let start = Instant::now();
        while partials(&dir).len() < 2 {
            assert!(
                start.elapsed() < Duration::from_secs(30),
                "the run never started writing"
            );
            std::thread::sleep(Duration::from_millis(20));
        }
        std::thread::sleep(Duration::from_millis(200));
        let k = Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status()
            .unwrap();
        assert!(k.success());
        let status = child.wait().unwrap();
        let mut err = String::new();
        child.stderr.take().unwrap().read_to_string(&mut err).unwrap();
        assert_eq!(status.code(), Some(130), "SIG{signal}: {status:?} {err}");
        assert!(partials(&dir).is_empty(), "SIG{signal}: {:?}", partials(&dir));
        assert!(!dir.join("history.csv").exists(), "no history passed off as complete");
        assert!(err.contains("removed 2 unfinished file(s)"), "{err}");
        // 8e6 steps would show a progress bar on a terminal; stderr is a pipe here.
        assert!(!err.contains("% of"), "no progress bar into a pipe: {err}");
    }
}

/// Partial files left by `kill -9` are removed by the next run into the folder, which says
/// so; a file of the user's is left alone.
#[test]
fn stale_partial_files_are_removed_by_the_next_run() {
    let dir = out_dir("robust-stale");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("history.csv.partial"), "t_s\n0\n").unwrap();
    std::fs::write(dir.join("summary.json.partial"), "{").unwrap();
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    let o = rocking_ok(&[
        "simulate",
        "--preset",
        "paper-model",
        "--free",
        "0.3",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        stderr(&o).contains("removed 2 unfinished file(s) (*.partial)"),
        "{}",
        stderr(&o)
    );
    assert!(partials(&dir).is_empty());
    assert_eq!(std::fs::read_to_string(dir.join("notes.txt")).unwrap(), "mine");
    assert!(dir.join("history.csv").exists());
}

/// A comparison into the folder of an earlier one replaces it: no level folder of the
/// earlier run is left beside the new table; files of the user's stay.
#[test]
fn a_rerun_replaces_the_earlier_runs_files() {
    let dir = out_dir("robust-rerun");
    let d = dir.to_str().unwrap();
    let base = [
        "compare",
        "--preset",
        "paper-model",
        "--synthetic",
        "1,,2",
        "--time-scale",
        "0.125",
        "--kind",
        "rigid",
        "--tail",
        "0.5",
    ];
    let mut a = base.to_vec();
    a.extend(["--pga", "0.1,0.2", "--out", d]);
    rocking_ok(&a);
    assert!(dir.join("0.1/rocking/history.csv").exists());
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    std::fs::write(dir.join("0.2/plot.png"), "mine").unwrap();
    let mut a = base.to_vec();
    a.extend(["--pga", "0.3", "--out", d]);
    let o = rocking_ok(&a);
    assert!(
        stderr(&o).contains("of an earlier run: they are replaced once this run is complete"),
        "{}",
        stderr(&o)
    );
    assert!(!dir.join("0.1").exists(), "the earlier level folder is gone");
    assert!(!dir.join("0.2/rocking").exists() && !dir.join("0.2/conventional").exists());
    assert!(dir.join("0.2/plot.png").exists(), "a file of the user's stays");
    assert!(dir.join("notes.txt").exists());
    assert!(dir.join("0.3/rocking/summary.json").exists());
    let (h, _) = common::csv(&dir.join("table.csv"));
    assert_eq!(h[1..], ["conventional_0.3g", "rocking_0.3g", "reduction_0.3g_percent"]);
}
