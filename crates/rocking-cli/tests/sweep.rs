//! `rocking sweep` and `rocking merge` as a user runs them: the case list, byte-identical
//! results whatever the threads and shards, a sweep killed with SIGKILL and resumed,
//! refusals, failed cases.

mod common;

use common::*;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A spec of pulse and harmonic motions (no record files) in `dir`; `cases` ≈ its size.
fn spec(dir: &Path, periods: usize, extra: &str) -> PathBuf {
    fs::create_dir_all(dir).unwrap();
    let text = format!(
        r#"# a test sweep
[model]
preset = "paper-model"
kinds = ["rigid", "fixed"]

[vary]
half_width = [0.16, 0.2]

[[motion]]
pulse = ["sine", "ricker"]
amplitude = {{ from = 0.1, to = 0.3, count = 3 }}
period = {{ from = 0.2, to = 1.0, count = {periods} }}
{extra}
[[motion]]
harmonic = {{ amplitude = [0.15], frequency = [3.0, 5.5], duration = 4 }}
"#
    );
    let p = dir.join("spec.toml");
    fs::write(&p, text).unwrap();
    p
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn list_prints_every_case_in_the_documented_order() {
    let dir = out_dir("sweep-list");
    let sp = spec(&dir, 4, "");
    let o = rocking_ok(&["sweep", s(&sp), "--list"]);
    let text = String::from_utf8(o.stdout.clone()).unwrap();
    let rows: Vec<&str> = text.lines().collect();
    // 2 shapes × 3 amplitudes × 4 periods × 2 half-widths × 2 kinds, + 2 frequencies × 2 × 2.
    let count = 2 * 3 * 4 * 2 * 2 + 2 * 2 * 2;
    assert_eq!(rows.len(), count + 1);
    assert!(stderr(&o).contains(&format!("{count} cases")), "{}", stderr(&o));
    assert_eq!(
        rows[0],
        "case,kind,half_width,motion,pga_g,scale,amplitude_g,period_s,frequency_hz,seed,vertical_motion,vertical_pga_g,dt_s"
    );
    // The kind varies fastest, then the half-width, then the period, the amplitude, the
    // shape; no vertical motion.
    assert_eq!(rows[1], "0,rigid,0.16,sine,0.1,,0.1,0.2,,,,,0.0025");
    assert_eq!(rows[2], "1,fixed,0.16,sine,0.1,,0.1,0.2,,,,,0.0025");
    assert_eq!(rows[3], "2,rigid,0.2,sine,0.1,,0.1,0.2,,,,,0.0025");
    // (0.2·2 + 1.0·1)/3 = 0.4666…: the second of four periods from 0.2 to 1.0.
    assert!(
        rows[5].starts_with("4,rigid,0.16,sine,0.1,,0.1,0.4666666666666"),
        "{}",
        rows[5]
    );
    assert!(rows[17].starts_with("16,rigid,0.16,sine,0.2,,0.2,0.2,"), "{}", rows[17]);
    assert!(rows[count].starts_with(&format!("{},fixed,0.2,harmonic,0.15,,0.15,,5.5,", count - 1)));
    // A shard lists every N-th case.
    let o = rocking_ok(&["sweep", s(&sp), "--list", "--shard", "1/3"]);
    let text = String::from_utf8(o.stdout.clone()).unwrap();
    let cases: Vec<usize> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(cases, (1..count).step_by(3).collect::<Vec<_>>());
}

#[test]
fn threads_and_shards_give_the_same_bytes() {
    let dir = out_dir("sweep-bytes");
    let sp = spec(&dir, 3, "");
    let run = |name: &str, extra: &[&str]| {
        let out = dir.join(name);
        let mut args = vec!["sweep", s(&sp), "--out", s(&out)];
        args.extend_from_slice(extra);
        rocking_ok(&args);
        out
    };
    let one = run("t1", &["--threads", "1"]);
    let two = run("t2", &["--threads", "2"]);
    let a = fs::read(one.join("results.csv")).unwrap();
    assert_eq!(
        a,
        fs::read(two.join("results.csv")).unwrap(),
        "--threads 1 and 2 differ"
    );
    assert_eq!(
        a,
        fs::read(run("again", &["--threads", "2"]).join("results.csv")).unwrap()
    );
    let shards: Vec<PathBuf> = (0..3)
        .map(|k| run(&format!("s{k}"), &["--shard", &format!("{k}/3")]))
        .collect();
    let merged = dir.join("merged");
    let mut args = vec!["merge"];
    args.extend(shards.iter().map(|p| s(p)));
    args.extend(["--out", s(&merged)]);
    rocking_ok(&args);
    assert_eq!(
        a,
        fs::read(merged.join("results.csv")).unwrap(),
        "the merge differs from the unsharded sweep"
    );
    assert_eq!(
        fs::read(one.join("sweep.json")).unwrap(),
        fs::read(merged.join("sweep.json")).unwrap()
    );
    // Rows in case order, one per case, and the sweep.json count.
    let (_, rows) = csv(&one.join("results.csv"));
    let m = json(&one.join("sweep.json"));
    assert_eq!(m["cases"].as_u64().unwrap() as usize, rows.len());
    assert!(rows.iter().enumerate().all(|(i, r)| r[0] == i.to_string()));
    // A missing shard, a shard given twice.
    let o = rocking(&["merge", s(&shards[0]), s(&shards[1]), "--out", s(&dir.join("m2"))]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("cases are missing"), "{}", stderr(&o));
    let o = rocking(&[
        "merge",
        s(&shards[0]),
        s(&shards[1]),
        s(&shards[2]),
        s(&shards[2]),
        "--out",
        s(&dir.join("m3")),
    ]);
    assert!(stderr(&o).contains("is in both"), "{}", stderr(&o));
}

/// The sweep's physics in the rows: a rigid frame under a pulse below its uplift
/// threshold does not lift; the fixed-base pier never rocks.
#[test]
fn rows_carry_the_summary() {
    let dir = out_dir("sweep-rows");
    let sp = spec(&dir, 2, "");
    let out = dir.join("o");
    rocking_ok(&["sweep", s(&sp), "--out", s(&out)]);
    let (h, rows) = csv(&out.join("results.csv"));
    let col = |name: &str| h.iter().position(|c| c == name).unwrap();
    for r in &rows {
        let kind = &r[col("kind")];
        let theta: f64 = r[col("theta_over_theta_cr")].parse().unwrap();
        if kind == "fixed" {
            assert_eq!(theta, 0.0);
            assert!(!r[col("v_over_v_cr")].is_empty());
        } else {
            // A rigid frame has no column forces: empty, as in summary.json's null.
            assert!(r[col("v_over_v_cr")].is_empty());
        }
        // b = 0.2 m: a_up = 0.101 g (docs/model.md#values); 0.1 g never lifts it.
        if kind == "rigid" && &r[col("half_width")] == "0.2" && &r[col("amplitude_g")] == "0.1" {
            assert_eq!(&r[col("uplifts")], "0", "{r:?}");
        }
        // The automatic step of a pulse of period T is at most T/80
        // (rocking::analysis::timestep).
        let dt: f64 = r[col("dt_s")].parse().unwrap();
        if let Ok(t) = r[col("period_s")].parse::<f64>() {
            assert!(dt <= t / 80.0 * (1.0 + 1e-12), "{r:?}");
        }
    }
}

/// Kills the sweep with SIGKILL while it runs, tears its last line, resumes: the same
/// bytes as a sweep that ran through.
#[test]
fn a_sweep_killed_with_sigkill_resumes_exactly() {
    let dir = out_dir("sweep-kill");
    let sp = spec(&dir, 40, "");
    let full = dir.join("full");
    rocking_ok(&["sweep", s(&sp), "--out", s(&full), "--threads", "2"]);
    let expect = fs::read(full.join("results.csv")).unwrap();
    let total = expect.iter().filter(|&&b| b == b'\n').count() - 1;

    let out = dir.join("killed");
    let mut child = Command::new(env!("CARGO_BIN_EXE_rocking"))
        .args(["sweep", s(&sp), "--out", s(&out), "--threads", "2"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let partial = out.join("results.csv.partial");
    let t0 = Instant::now();
    let rows = |p: &Path| fs::read(p).map_or(0, |b| b.iter().filter(|&&c| c == b'\n').count().saturating_sub(1));
    while rows(&partial) < 20 {
        assert!(t0.elapsed() < Duration::from_secs(60), "the sweep wrote nothing");
        assert!(
            child.try_wait().unwrap().is_none(),
            "the sweep ended before it could be killed"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let done = rows(&partial);
    assert!(done >= 20 && done < total, "killed after {done} of {total} rows");
    assert!(
        !out.join("results.csv").exists(),
        "a killed sweep must not look complete"
    );
    // A torn last line, as a kill in the middle of a write leaves it.
    let mut bytes = fs::read(&partial).unwrap();
    let good = bytes.len();
    bytes.extend_from_slice(format!("{done},rigid,0.2,si").as_bytes());
    fs::write(&partial, &bytes).unwrap();

    let o = rocking_ok(&["sweep", s(&sp), "--out", s(&out), "--resume"]);
    assert!(
        stderr(&o).contains(&format!(
            "{done} of {total} cases already done, its torn last line redone"
        )),
        "{}",
        stderr(&o)
    );
    let got = fs::read(out.join("results.csv")).unwrap();
    assert_eq!(
        &got[..good],
        &bytes[..good],
        "the rows written before the kill were kept"
    );
    assert_eq!(got, expect, "the resumed sweep differs from one that ran through");
    assert!(!partial.exists());
}

#[test]
fn resume_refuses_another_spec_or_version() {
    let dir = out_dir("sweep-refuse");
    let sp = spec(&dir, 2, "");
    let out = dir.join("o");
    rocking_ok(&["sweep", s(&sp), "--out", s(&out)]);
    // Without --resume an existing sweep is not overwritten.
    let o = rocking(&["sweep", s(&sp), "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--resume"), "{}", stderr(&o));
    // Back to a stopped sweep, then the spec changes.
    fs::rename(out.join("results.csv"), out.join("results.csv.partial")).unwrap();
    let text = fs::read_to_string(&sp)
        .unwrap()
        .replace("half_width = [0.16, 0.2]", "half_width = [0.16, 0.21]");
    fs::write(&sp, text).unwrap();
    let o = rocking(&["sweep", s(&sp), "--out", s(&out), "--resume"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o)
            .contains("the spec changed at line 7: `half_width = [0.16, 0.2]` is now `half_width = [0.16, 0.21]`"),
        "{}",
        stderr(&o)
    );
    // Another program version.
    let sp = spec(&dir, 2, "");
    let json_path = out.join("sweep.json");
    let m = fs::read_to_string(&json_path)
        .unwrap()
        .replace("\"version\": \"", "\"version\": \"0.0.0-old");
    fs::write(&json_path, m).unwrap();
    let o = rocking(&["sweep", s(&sp), "--out", s(&out), "--resume"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("it was run by rocking \"0.0.0-old"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_failed_case_is_a_row_and_exit_status_1() {
    let dir = out_dir("sweep-fail");
    // 1e307 g overflows the fixed-base pier's state in its first step.
    let sp = spec(
        &dir,
        2,
        "\n[[motion]]\npulse = \"sine\"\namplitude = [0.2, 1e307]\nperiod = 0.5\n",
    );
    let out = dir.join("o");
    let o = rocking(&["sweep", s(&sp), "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let (h, rows) = csv(&out.join("results.csv"));
    let col = |name: &str| h.iter().position(|c| c == name).unwrap();
    let failed: Vec<&Vec<String>> = rows.iter().filter(|r| r[col("outcome")] == "error").collect();
    // Of the 1e307 g cases (2 half-widths × 2 kinds) the fixed ones fail; the rigid frame
    // overturns at once, an outcome.
    assert_eq!(failed.len(), 2, "{failed:?}");
    assert!(failed
        .iter()
        .all(|r| r[col("kind")] == "fixed" && r[col("message")].contains("non-finite")));
    assert!(
        stderr(&o).contains(&format!("2 of {} cases failed", rows.len())),
        "{}",
        stderr(&o)
    );
}

#[test]
fn bad_specs_name_the_line() {
    let dir = out_dir("sweep-bad");
    for (from, to, expect) in [
        ("count = 3 }", "count = 0 }", "spec.toml:11: motion.amplitude.count = 0"),
        (
            "half_width = [0.16, 0.2]",
            "half_width = [0.16, -0.2]",
            "spec.toml:7: [vary]: ",
        ),
        (
            "half_width = [0.16, 0.2]",
            "width = [0.2]",
            "spec.toml:7: [vary] width: not a numeric key",
        ),
        ("preset = \"paper-model\"", "preset = \"paper\"", "unknown preset"),
        (
            "duration = 4 }",
            "duration = 1e9 }",
            "spec.toml:14: [[motion]]: its longest case lasts 1000000005 s",
        ),
        // The guard at the step the cases take: the fixed-base pier under 5.5 Hz runs at
        // 1/(5.5·80) → 0.01/2^3 = 1.25e-3 s, 1.6e8 steps for 2e5 s (2e7 s at the
        // library's default 0.0025 s would pass).
        (
            "duration = 4 }",
            "duration = 2e5 }",
            "steps at dt = 0.00125 s: more than 1e8",
        ),
        // A given step is checked as `rocking simulate` checks it: 0.2 s is half the
        // 0.2 s pulse's period and more than the RKN4 limit 2.59/ω of the fixed pier.
        (
            "half_width = [0.16, 0.2]",
            "half_width = [0.16, 0.2]\ndt = [0.001, 0.2]",
            "spec.toml:8: [vary] dt = 0.2: ",
        ),
    ] {
        let sp = spec(&dir, 2, "");
        fs::write(&sp, fs::read_to_string(&sp).unwrap().replace(from, to)).unwrap();
        let o = rocking(&["sweep", s(&sp), "--list"]);
        assert_eq!(o.status.code(), Some(2), "{to}: {}", stderr(&o));
        assert!(stderr(&o).contains(expect), "{to}: {}", stderr(&o));
    }
}

/// A `[vary]` grid of 65 × 64 = 4,160 model variants, more than the sweep keeps compiled
/// (each case compiles its own again): rows match `rocking simulate` of the same model.
#[test]
fn a_large_vary_grid_matches_single_runs() {
    let dir = out_dir("sweep-many-variants");
    fs::create_dir_all(&dir).unwrap();
    let spec = "[model]\npreset = \"paper-model\"\nkinds = [\"rigid\"]\n[vary]\n\
        half_width = { from = 0.1, to = 0.3, count = 65 }\nheight = { from = 1.5, to = 2.5, count = 64 }\n\
        [[motion]]\npulse = \"sine\"\namplitude = 0.3\nperiod = 0.2\ntail = 1\n";
    let sp = dir.join("spec.toml");
    fs::write(&sp, spec).unwrap();
    let out = dir.join("o");
    rocking_ok(&["sweep", s(&sp), "--out", s(&out)]);
    let (h, rows) = csv(&out.join("results.csv"));
    assert_eq!(rows.len(), 65 * 64);
    let col = |name: &str| h.iter().position(|c| c == name).unwrap();
    for n in [0, 2079, 4159] {
        let r = &rows[n];
        let model = presets_with(&r[col("half_width")], &r[col("height")]);
        let m = dir.join(format!("m{n}.toml"));
        fs::write(&m, model).unwrap();
        let run = dir.join(format!("run{n}"));
        rocking_ok(&[
            "simulate",
            s(&m),
            "--kind",
            "rigid",
            "--pulse",
            "sine,0.3,0.2",
            "--duration",
            "1.2",
            "--out",
            s(&run),
        ]);
        let v = json(&run.join("summary.json"));
        assert_eq!(r[col("impacts")], v["impacts"].to_string(), "case {n}");
        // The number as written (serde_json's reader may round the last digit).
        let text = fs::read_to_string(run.join("summary.json")).unwrap();
        let written = text
            .split("\"deck_accel_g\": ")
            .nth(1)
            .unwrap()
            .split([',', '\n'])
            .next()
            .unwrap();
        assert_eq!(r[col("deck_accel_g")], written, "case {n}");
    }
}

/// The paper-model preset with b and h replaced.
fn presets_with(b: &str, h: &str) -> String {
    let o = rocking_ok(&["preset", "paper-model"]);
    String::from_utf8(o.stdout)
        .unwrap()
        .lines()
        .map(|l| {
            if l.starts_with("half_width") {
                format!("half_width = {b}")
            } else if l.starts_with("height") {
                format!("height = {h}")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// A sweep case runs at the step `rocking simulate` takes for the same model and motion
/// (no dt in the preset: the automatic one), so its `dt_s` and every peak are the very
/// numbers of the single run: bit for bit, read from both files' text. A harmonic (its
/// period sets the step) and a synthetic motion (its 0.005 s samples do) on the flexible
/// pier (its 55 Hz mode sets the step of both, below the library's default 0.0025 s).
#[test]
fn a_case_runs_at_the_automatic_step_of_simulate() {
    let dir = out_dir("sweep-auto-dt");
    fs::create_dir_all(&dir).unwrap();
    let spec = "[model]\npreset = \"paper-model\"\nkinds = [\"flexible\", \"rigid\"]\n\
        [[motion]]\nharmonic = { amplitude = [0.25], frequency = [3.0], duration = 3 }\ntail = 1\n\
        [[motion]]\nsynthetic = { seeds = [7], pga = [0.3], duration = 4 }\ntail = 1\n";
    let sp = dir.join("spec.toml");
    fs::write(&sp, spec).unwrap();
    let out = dir.join("o");
    rocking_ok(&["sweep", s(&sp), "--out", s(&out)]);
    let (h, rows) = csv(&out.join("results.csv"));
    let col = |name: &str| h.iter().position(|c| c == name).unwrap();
    let runs: [(&str, &str, &str, &str); 4] = [
        ("flexible", "--harmonic", "0.25,3,3", "4"),
        ("rigid", "--harmonic", "0.25,3,3", "4"),
        ("flexible", "--synthetic", "7,0.3,4", "5"),
        ("rigid", "--synthetic", "7,0.3,4", "5"),
    ];
    let mut steps = Vec::new();
    for (r, (kind, flag, motion, duration)) in rows.iter().zip(runs) {
        assert_eq!(r[col("kind")], kind);
        let run = dir.join(format!("{kind}{flag}"));
        rocking_ok(&[
            "simulate",
            "--preset",
            "paper-model",
            "--kind",
            kind,
            flag,
            motion,
            "--duration",
            duration,
            "--out",
            s(&run),
        ]);
        let text = fs::read_to_string(run.join("summary.json")).unwrap();
        let sweep_dt: f64 = r[col("dt_s")].parse().unwrap();
        assert_eq!(sweep_dt.to_bits(), written(&text, "dt_s").to_bits(), "{kind} {flag}");
        for peak in ["theta_rad", "deck_accel_g", "deck_disp_m", "v_over_v_cr", "p_over_p_cr"] {
            let (a, b) = (&r[col(peak)], text.split("\"peaks\"").nth(1).unwrap());
            match a.parse::<f64>() {
                Ok(x) => assert_eq!(x.to_bits(), written(b, peak).to_bits(), "{kind} {flag} {peak}"),
                // A rigid pier has no column forces: null in summary.json.
                Err(_) => assert!(b.contains(&format!("\"{peak}\": null")), "{kind} {flag} {peak}"),
            }
        }
        assert_eq!(
            r[col("impacts")],
            json(&run.join("summary.json"))["impacts"].to_string()
        );
        steps.push(sweep_dt);
    }
    // The flexible pier's 55.3 Hz mode: ω·dt ≤ 0.15 gives 0.01/2^5 = 3.125e-4 s
    // (rocking::analysis::timestep); the rigid pier under 3 Hz: T/80 = 4.2e-3 → 2.5e-3 s,
    // under the 0.005 s samples: Δ/4 = 1.25e-3 s.
    assert_eq!(steps, [3.125e-4, 2.5e-3, 3.125e-4, 1.25e-3]);
}

/// The number written for `"key": ` in `text` (the first one), parsed exactly.
fn written(text: &str, key: &str) -> f64 {
    let pat = format!("\"{key}\": ");
    let v = text.split(pat.as_str()).nth(1).unwrap_or_else(|| panic!("no {key}"));
    v.split([',', '\n', '}']).next().unwrap().trim().parse().unwrap()
}

/// A step given by `[vary] dt` or the model file is the one the cases take (`dt_s`).
#[test]
fn a_given_dt_is_the_step_taken() {
    let dir = out_dir("sweep-given-dt");
    let sp = spec(&dir, 2, "");
    let text = fs::read_to_string(&sp).unwrap();
    fs::write(
        &sp,
        text.replace("half_width = [0.16, 0.2]", "half_width = [0.2]\ndt = [0.001, 0.0005]"),
    )
    .unwrap();
    let o = rocking_ok(&["sweep", s(&sp), "--list"]);
    let list = String::from_utf8(o.stdout).unwrap();
    let mut lines = list.lines();
    let dt = lines.next().unwrap().split(',').position(|c| c == "dt_s").unwrap();
    let steps: Vec<&str> = lines.map(|l| l.split(',').nth(dt).unwrap()).collect();
    assert!(!steps.is_empty());
    assert!(steps.iter().all(|d| *d == "0.001" || *d == "0.0005"), "{steps:?}");
    assert!(steps.contains(&"0.0005"));
}
