//! How a run ended, as `summary.json` names it: a run cut short by `--duration` before the
//! excitation's end is `duration_reached`, a run to its default duration (the excitation
//! and its tail) is `end_of_excitation`.

mod common;

use common::{json, out_dir, rocking_ok};

/// The outcome written to `summary.json` by `simulate --preset paper-model` with `extra`,
/// the simulated time \[s\] and the printed `outcome:` line.
fn outcome(name: &str, extra: &[&str]) -> (String, f64, String) {
    let dir = out_dir(name);
    let mut args = vec!["simulate", "--preset", "paper-model", "--harmonic", "0.05,2,1"];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["--out", dir.to_str().unwrap()]);
    let out = rocking_ok(&args);
    let s = json(&dir.join("summary.json"));
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let o = s["outcome"].as_str().unwrap().to_string();
    let line = stdout
        .lines()
        .find(|l| l.starts_with("outcome: "))
        .unwrap_or("")
        .to_string();
    (o, s["simulated_time_s"].as_f64().unwrap(), line)
}

#[test]
fn duration_shorter_than_the_harmonic_is_duration_reached() {
    // The harmonic lasts 1 s; the run is stopped at 0.5 s, while the ground still shakes.
    let (o, t, line) = outcome("duration-reached", &["--duration", "0.5"]);
    assert_eq!(o, "duration_reached");
    assert!(
        line.contains("duration reached before the end of the excitation"),
        "{line}"
    );
    assert!((t - 0.5).abs() < 1e-9, "simulated {t} s");
}

#[test]
fn default_duration_is_end_of_excitation() {
    // 0.05 g lies below the uplift acceleration of the paper's model (b/h g = 0.1 g), so the
    // pier stands and vibrates to the end of the excitation's tail.
    let (o, t, line) = outcome("end-of-excitation", &[]);
    assert_eq!(o, "end_of_excitation");
    assert!(line.contains("end of excitation"), "{line}");
    assert!(t > 1.0, "simulated {t} s, past the excitation's end at 1 s");
}
