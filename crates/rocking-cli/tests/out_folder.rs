//! Output folders as a user meets them: one run writes into a folder at a time, a re-run
//! that is interrupted or fails leaves the earlier run as it was, and an `--out` that names
//! a file is refused, each through the binary.

mod common;

use common::{out_dir, rocking, rocking_ok, stderr};
use std::fs::{self, File, OpenOptions};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// How long a wait for a child lasts before the test fails (a debug build on a loaded
/// machine starts a run in well under a second).
const PATIENCE: Duration = Duration::from_secs(60);

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A harmonic run of `paper-model` for `seconds`, into `dir`.
fn simulate_args(amp: &str, seconds: &str, dir: &Path) -> Vec<String> {
    let harmonic = format!("{amp},3,{seconds}");
    [
        "simulate",
        "--preset",
        "paper-model",
        "--harmonic",
        &harmonic,
        "--duration",
        seconds,
    ]
    .into_iter()
    .chain(["--force", "--out", s(dir)])
    .map(String::from)
    .collect()
}

/// A child `rocking`, killed (SIGKILL) when dropped, so that a failed assertion leaves no
/// run behind.
struct Running(Child);

impl Running {
    fn start(args: &[String]) -> Running {
        let child = Command::new(env!("CARGO_BIN_EXE_rocking"))
            .args(args)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("the binary starts");
        Running(child)
    }

    /// Waits until `file` exists (the run is writing), at most [`PATIENCE`].
    fn wait_for(&mut self, file: &Path) {
        let start = Instant::now();
        while !file.exists() {
            if let Ok(Some(status)) = self.0.try_wait() {
                panic!("the run ended ({status}) before writing {}", file.display());
            }
            assert!(start.elapsed() < PATIENCE, "the run never wrote {}", file.display());
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    fn signal(&self, name: &str) {
        let k = Command::new("kill")
            .args([&format!("-{name}"), &self.0.id().to_string()])
            .status()
            .unwrap();
        assert!(k.success());
    }

    /// The exit status and stderr, waiting at most [`PATIENCE`].
    fn end(&mut self) -> (ExitStatus, String) {
        let start = Instant::now();
        let status = loop {
            if let Some(status) = self.0.try_wait().unwrap() {
                break status;
            }
            assert!(start.elapsed() < PATIENCE, "the run did not end");
            std::thread::sleep(Duration::from_millis(20));
        };
        let mut err = String::new();
        self.0.stderr.take().unwrap().read_to_string(&mut err).unwrap();
        (status, err)
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Every file under `dir` (but the lock file) with its bytes, sorted by path.
fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in fs::read_dir(&d).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if e.file_name() != ".rocking.lock" {
                out.push((p.clone(), fs::read(&p).unwrap()));
            }
        }
    }
    out.sort();
    out
}

fn names(snap: &[(PathBuf, Vec<u8>)]) -> Vec<&Path> {
    snap.iter().map(|(p, _)| p.as_path()).collect()
}

// ---------------------------------------------------------------- one writer at a time

/// Two runs into one folder at once: the second is refused at once (exit 2, naming the
/// folder and the first run's pid) and touches none of the first run's files; once the
/// first is killed with SIGKILL, no stale lock refuses the next run.
#[test]
fn a_second_run_into_a_folder_is_refused_and_kill_9_leaves_no_lock() {
    let dir = out_dir("out-folder-two-runs");
    let mut first = Running::start(&simulate_args("0.2", "20000", &dir));
    let partial = dir.join("history.csv.partial");
    first.wait_for(&partial);
    let o = rocking(
        &simulate_args("0.25", "3", &dir)
            .iter()
            .map(String::as_str)
            .collect::<Vec<_>>(),
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    let expected = format!(
        "{} is being written by another run (pid {})",
        dir.display(),
        first.0.id()
    );
    assert!(e.contains(&expected), "{e}");
    assert!(!e.contains("unfinished"), "the second run removed nothing: {e}");
    assert!(partial.exists() && dir.join("events.csv.partial").exists());
    assert!(!dir.join("summary.json").exists(), "the second run wrote nothing");
    assert!(first.0.try_wait().unwrap().is_none(), "the first run goes on");
    first.0.kill().unwrap();
    first.0.wait().unwrap();
    let o = rocking_ok(
        &simulate_args("0.25", "1", &dir)
            .iter()
            .map(String::as_str)
            .collect::<Vec<_>>(),
    );
    assert!(
        stderr(&o).contains("removed 2 unfinished file(s) (*.partial)"),
        "the killed run's partial files are stale now: {}",
        stderr(&o)
    );
    let summary: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["excitation"]["amplitude_g"], 0.25);
}

/// The lock held as another run holds it (here by the test), with its pid in the file:
/// every command that writes a folder is refused with exit 2 and that pid, and writes
/// nothing there.
#[test]
fn every_command_that_writes_a_folder_takes_its_lock() {
    let root = out_dir("out-folder-locked");
    let sweep = finished_sweep(&root);
    let dir = root.join("locked");
    fs::create_dir_all(&dir).unwrap();
    let mut lock = OpenOptions::new()
        .write(true)
        .create(true)
        .truncate(true)
        .open(dir.join(".rocking.lock"))
        .unwrap();
    lock.try_lock().expect("no one else holds it");
    write!(lock, "{}", std::process::id()).unwrap();
    let d = s(&dir);
    let spec = root.join("tiny.toml");
    for args in folder_commands(d, s(&sweep), s(&spec)) {
        let o = rocking(&args);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        let expected = format!("{d} is being written by another run (pid {})", std::process::id());
        assert!(e.contains(&expected), "{args:?}: {e}");
        assert!(!e.contains("panicked"), "{args:?}: {e}");
        assert_eq!(
            names(&snapshot(&dir)),
            Vec::<&Path>::new(),
            "{args:?} wrote into the folder"
        );
    }
    drop(lock);
}

/// A finished sweep of two cases in `root/sweep` (its spec `root/tiny.toml`), for merge
/// and fragility.
fn finished_sweep(root: &Path) -> PathBuf {
    fs::create_dir_all(root).unwrap();
    let spec = root.join("tiny.toml");
    fs::write(
        &spec,
        "[model]\npreset = \"paper-model\"\nkinds = [\"rigid\"]\n\n[[motion]]\npulse = \"sine\"\namplitude = [0.1, 0.2]\nperiod = 0.5\n",
    )
    .unwrap();
    let out = root.join("sweep");
    rocking_ok(&["sweep", s(&spec), "--out", s(&out)]);
    out
}

/// Each command that writes into the folder `d`, with arguments that are valid up to the
/// folder (`sweep` a finished sweep's folder, `spec` a sweep's spec).
fn folder_commands<'a>(d: &'a str, sweep: &'a str, spec: &'a str) -> Vec<Vec<&'a str>> {
    vec![
        vec!["simulate", "--preset", "paper-model", "--free", "0.3", "--out", d],
        vec![
            "compare",
            "--preset",
            "paper-model",
            "--synthetic",
            "1,,1",
            "--time-scale",
            "0.125",
            "--kind",
            "rigid",
            "--pga",
            "0.1",
            "--out",
            d,
        ],
        vec!["demo", "--out", d],
        vec!["sweep", spec, "--out", d],
        vec!["merge", sweep, "--out", d],
        vec![
            "spectrum",
            "rocking",
            "--pulse",
            "sine,0.5,1",
            "--alpha",
            "0.2",
            "--p",
            "1:2:2",
            "--out",
            d,
        ],
        vec![
            "spectrum",
            "overturning",
            "--pulse",
            "sine",
            "--alpha",
            "0.2",
            "--p",
            "2",
            "--ratio",
            "0.5:1:2",
            "--amplitude",
            "0.9:1.9:3",
            "--out",
            d,
        ],
        vec![
            "fragility",
            sweep,
            "--im",
            "amplitude_g",
            "--edp",
            "theta_over_theta_cr",
            "--limits",
            "0.5",
            "--out",
            d,
        ],
        vec!["plot", d],
        vec!["report", d],
    ]
}

// ---------------------------------------------------------------- replacing an earlier run

/// A re-run stopped by Ctrl-C (SIGINT) leaves the earlier run byte for byte as it was,
/// and none of its own partial files.
#[test]
fn an_interrupted_rerun_leaves_the_earlier_run_as_it_was() {
    let dir = out_dir("out-folder-interrupted");
    rocking_ok(
        &simulate_args("0.2", "1", &dir)
            .iter()
            .map(String::as_str)
            .collect::<Vec<_>>(),
    );
    let before = snapshot(&dir);
    assert_eq!(before.len(), 3, "{:?}", names(&before));
    let mut rerun = Running::start(&simulate_args("0.25", "20000", &dir));
    rerun.wait_for(&dir.join("history.csv.partial"));
    std::thread::sleep(Duration::from_millis(200));
    rerun.signal("INT");
    let (status, err) = rerun.end();
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(err.contains("removed 2 unfinished file(s)"), "{err}");
    assert!(
        snapshot(&dir) == before,
        "the earlier run changed: {:?}",
        names(&snapshot(&dir))
    );
}

/// A simulate re-run into the folder of a comparison: stopped by SIGTERM, it leaves the
/// comparison (table, level folders) as it was; run to the end, it replaces it, and the
/// comparison's files it does not write (table, levels) go only then.
#[test]
fn a_rerun_replaces_another_commands_files_only_once_complete() {
    let dir = out_dir("out-folder-compare");
    let d = s(&dir);
    rocking_ok(&[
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
        "--pga",
        "0.1,0.2",
        "--out",
        d,
    ]);
    fs::write(dir.join("notes.txt"), "mine").unwrap();
    let before = snapshot(&dir);
    assert_eq!(before.len(), 2 + 2 * 2 * 3 + 1, "{:?}", names(&before));
    let mut rerun = Running::start(&simulate_args("0.2", "20000", &dir));
    rerun.wait_for(&dir.join("history.csv.partial"));
    rerun.signal("TERM");
    let (status, err) = rerun.end();
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(
        snapshot(&dir) == before,
        "the earlier run changed: {:?}",
        names(&snapshot(&dir))
    );
    let o = rocking_ok(
        &simulate_args("0.2", "1", &dir)
            .iter()
            .map(String::as_str)
            .collect::<Vec<_>>(),
    );
    assert!(
        stderr(&o).contains("holds 14 file(s) of an earlier run"),
        "{}",
        stderr(&o)
    );
    let after = snapshot(&dir);
    let expected: Vec<PathBuf> = ["events.csv", "history.csv", "notes.txt", "summary.json"]
        .iter()
        .map(|n| dir.join(n))
        .collect();
    assert_eq!(names(&after), expected.iter().map(PathBuf::as_path).collect::<Vec<_>>());
    assert!(
        !dir.join("0.1").exists() && !dir.join("0.2").exists(),
        "the level folders went"
    );
}

/// A re-run that fails (a pulse of 1e307 g makes the fixed-base pier's state non-finite in
/// its first step) leaves the earlier run as it was and removes its own partial files.
#[test]
fn a_failed_rerun_leaves_the_earlier_run_as_it_was() {
    let dir = out_dir("out-folder-failed");
    let d = s(&dir);
    rocking_ok(&["simulate", "--preset", "paper-model", "--free", "0.3", "--out", d]);
    let before = snapshot(&dir);
    let o = rocking(&[
        "simulate",
        "--preset",
        "paper-model",
        "--kind",
        "fixed",
        "--pulse",
        "sine,1e307,0.5",
        "--out",
        d,
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("non-finite"), "{}", stderr(&o));
    assert!(
        snapshot(&dir) == before,
        "the earlier run changed: {:?}",
        names(&snapshot(&dir))
    );
    // A comparison whose second level fails, into the same folder: no level folder of it
    // is left.
    let o = rocking(&[
        "compare",
        "--preset",
        "paper-model",
        "--synthetic",
        "1,,1",
        "--time-scale",
        "0.125",
        "--kind",
        "rigid",
        "--pga",
        "0.1,1e200",
        "--out",
        d,
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        snapshot(&dir) == before,
        "the earlier run changed: {:?}",
        names(&snapshot(&dir))
    );
    let dirs: Vec<_> = fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .filter(|e| e.path().is_dir())
        .collect();
    assert!(dirs.is_empty(), "{dirs:?}");
}

// ---------------------------------------------------------------- --out a file

/// `--out` naming a file (or a path under one) is refused by every command that writes a
/// folder, with exit 2 and the path, and the file is left as it was.
#[test]
fn out_naming_a_file_is_refused() {
    let root = out_dir("out-folder-file");
    let sweep = finished_sweep(&root);
    let file = root.join("notes.txt");
    fs::write(&file, "mine").unwrap();
    let f = s(&file);
    let spec = root.join("tiny.toml");
    for args in folder_commands(f, s(&sweep), s(&spec)) {
        let o = rocking(&args);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        assert!(e.contains(&format!("{f}: is a file, not a folder")), "{args:?}: {e}");
        assert_eq!(fs::read_to_string(&file).unwrap(), "mine");
    }
    #[cfg(unix)]
    {
        let link = root.join("link");
        std::os::unix::fs::symlink(root.join("missing"), &link).unwrap();
        let o = rocking(&[
            "simulate",
            "--preset",
            "paper-model",
            "--free",
            "0.3",
            "--out",
            s(&link),
        ]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains("which does not exist"), "{}", stderr(&o));
    }
    let under = file.join("run");
    let o = rocking(&[
        "simulate",
        "--preset",
        "paper-model",
        "--free",
        "0.3",
        "--out",
        s(&under),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains(&format!("--out {}: {f} is a file, not a folder", under.display())),
        "{}",
        stderr(&o)
    );
}

/// The lock file's content is the writer's pid, and it stays after the run (harmless,
/// and documented).
#[test]
fn the_lock_file_names_the_writer() {
    let dir = out_dir("out-folder-lockfile");
    let mut run = Running::start(&simulate_args("0.2", "20000", &dir));
    run.wait_for(&dir.join("history.csv.partial"));
    let mut text = String::new();
    File::open(dir.join(".rocking.lock"))
        .unwrap()
        .read_to_string(&mut text)
        .unwrap();
    assert_eq!(text, run.0.id().to_string());
}
