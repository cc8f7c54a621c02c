//! `rocking demo`: the paper's study on the embedded presets and synthetic motions, with no
//! input files; its data, figures and the report `DIR/index.html`.
//!
//! Every run uses its preset's analysis with the automatic time step, as `simulate` and
//! `compare` choose it.
//! The studies, each in its own sub-folder:
//! 1. γ against h/b for W/P = 10, 40, 70, 100, momentum rule and Eq. 9 (Fig. 4);
//! 2. free rocking of frames with h/b = 4, 6, 8 from θ0 = 0.1θcr (Fig. 5);
//! 3. free rocking of `paper-model-wide` from θ0 = 0.32θcr and 0.40θcr, rigid and flexible
//!    (Figs. 6, 14, 15);
//! 4. a harmonic at the fixed-base natural frequency f1: the conventional pier against the
//!    rocking pier (Fig. 7), the rigid against the flexible model (Fig. 8);
//! 5. a frame with h/b = 5 under a harmonic of 2 s period, below and above the amplitude that
//!    overturns it (Fig. 9);
//! 6. the Table II comparison at 0.2, 0.34 and 0.5 g on a synthetic earthquake (seed 1,
//!    played 8× faster as for the shake-table model), again with a vertical component at
//!    2/3 of each level's PGA (`demo_vertical`: a synthetic motion of seed 2 and a ground
//!    filter of twice the frequency), and on `--record` too; the levels with and without
//!    the vertical component are printed side by side.

use super::demo_vertical;
use crate::args::{Cli, Command, DemoArgs, SYNTHETIC_DURATION_S, SYNTHETIC_PGA_G};
use crate::commands::simulate::{run_and_write, Excitation, Plan};
use crate::commands::{compare, plot, report};
use crate::error::bad;
use crate::outdir::{lock, write_atomically, Replacement};
use anyhow::{Context, Result};
use clap::Parser;
use rocking::analysis::timestep::ExcitationScales;
use rocking::analysis::{Initial, Outcome, Summary};
use rocking::dynamics::System;
use rocking::excitation::{Harmonic, Quiet};
use rocking::model::{AFrame, Kind, Structure};
use rocking::units::from_g;
use rocking_io::model_file::ModelFile;
use rocking_io::presets;
use serde_json::{json, Value};
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The PGA levels of the comparison [g].
const LEVELS: [f64; 3] = [0.2, 0.34, 0.5];
/// The time scale of the comparison's motions (the shake-table model's).
const TIME_SCALE: f64 = 0.125;

/// One run of a study: its sub-folder, its legend label, drawn dashed or not.
struct Member {
    dir: String,
    label: String,
    dashed: bool,
}

/// The model of a preset, with the kind and, for a frame, the half-width b = h/aspect.
fn model(preset: &str, kind: Kind, aspect: Option<f64>) -> Result<ModelFile> {
    let mut m = presets::preset(preset).ok_or_else(|| bad(format!("no preset {preset}")))?;
    m.analysis.kind = kind;
    if let (Some(hb), Structure::AFrame(f)) = (aspect, &mut m.structure) {
        f.half_width = f.height / hb;
    }
    Ok(m)
}

fn free(sys: &System, ratio: f64) -> Excitation {
    let theta0 = ratio * sys.theta_cr();
    Excitation {
        ground: Box::new(Quiet),
        initial: Initial::Free { theta0 },
        default_duration: 0.0,
        description: format!("free rocking from θ0 = {ratio}·θcr"),
        details: json!({"type": "free", "theta0_rad": theta0, "theta0_over_theta_cr": ratio}),
        scales: ExcitationScales::none(),
    }
}

fn harmonic(sys: &System, amp_g: f64, freq_hz: f64, duration_s: f64) -> Result<Excitation> {
    let m = Harmonic::new(from_g(amp_g, sys.gravity()), freq_hz, duration_s, 0.0).context("harmonic")?;
    Ok(Excitation {
        ground: Box::new(m),
        initial: Initial::AtRest,
        default_duration: 0.0,
        description: format!("harmonic {amp_g} g at {freq_hz} Hz for {duration_s} s"),
        details: json!({"type": "harmonic", "amplitude_g": amp_g, "frequency_hz": freq_hz,
            "duration_s": duration_s, "phase_rad": 0.0}),
        scales: ExcitationScales::periodic(1.0 / freq_hz),
    })
}

/// Runs `m` under `ex` for `duration` s and writes its files into `dir`.
fn run_to(m: &ModelFile, ex: &Excitation, duration: f64, dir: &Path) -> Result<Summary> {
    let sys = System::new(&m.structure, &m.analysis)?;
    let (sys, step) = crate::timestep::resolve(&sys, &ex.scales, None, m.dt.as_ref())?;
    let replacement = Replacement::begin(dir)?;
    let plan = Plan {
        out: Some(dir),
        step: &step,
        history: crate::history::HistoryArgs::default().plan()?,
        bar: None,
    };
    let summary = run_and_write(&sys, ex, duration, plan).with_context(|| format!("the run in {}", dir.display()))?;
    drop(replacement.finish()?);
    Ok(summary)
}

/// How a run ended, for a legend.
fn ending(s: &Summary) -> String {
    match s.outcome {
        Outcome::Overturned { t } => format!("overturns at {t:.2} s"),
        Outcome::AtRest { t } => format!("at rest at {t:.2} s"),
        Outcome::EndOfExcitation | Outcome::DurationReached => "stands".into(),
    }
}

/// Writes `dir/study.json` for the figure `file`.
fn study(dir: &Path, file: &str, title: &str, paper: &str, quantities: &[&str], members: &[Member]) -> Result<()> {
    let runs: Vec<Value> = members
        .iter()
        .map(|m| json!({"dir": m.dir, "label": m.label, "dashed": m.dashed}))
        .collect();
    let v = json!({"title": title, "file": file, "paper_figure": paper, "quantities": quantities, "runs": runs});
    let text = serde_json::to_string_pretty(&v)?;
    write_atomically(&dir.join("study.json"), |w| writeln!(w, "{text}"))
}

fn member(dir: &str, label: &str, dashed: bool) -> Member {
    Member {
        dir: dir.into(),
        label: label.into(),
        dashed,
    }
}

/// Study 1: γ against h/b (Fig. 4).
fn restitution(dir: &Path) -> Result<String> {
    fs::create_dir_all(dir)?;
    let ratios = [10.0, 40.0, 70.0, 100.0];
    for (file, paper) in [("restitution.csv", false), ("restitution-eq9.csv", true)] {
        let mut text = String::from("h_over_b");
        for r in ratios {
            text += &format!(",w_over_p_{r}");
        }
        text.push('\n');
        for i in 0..=105 {
            let hb = 1.5 + 0.1 * f64::from(i);
            text += &format!("{hb}");
            for wp in ratios {
                // γ depends on h/b and W/P only: b = 1 m, P = 1 N.
                let s = Structure::AFrame(AFrame::new(hb, 1.0, wp, 1.0)?);
                let g = if paper {
                    s.restitution_paper().unwrap_or(f64::NAN)
                } else {
                    s.restitution_momentum()
                };
                text += &format!(",{g}");
            }
            text.push('\n');
        }
        write_atomically(&dir.join(file), |w| w.write_all(text.as_bytes()))?;
    }
    Ok("restitution against h/b, W/P = 10, 40, 70, 100 (Fig. 4)".into())
}

/// Study 2: free rocking of h/b = 4, 6, 8 (Fig. 5).
fn free_decay(dir: &Path) -> Result<String> {
    let mut members = Vec::new();
    for hb in [4.0, 6.0, 8.0] {
        let m = model("paper-model", Kind::Flexible, Some(hb))?;
        let sys = System::new(&m.structure, &m.analysis)?;
        let sub = format!("hb{hb}");
        run_to(&m, &free(&sys, 0.1), 6.0, &dir.join(&sub))?;
        members.push(member(&sub, &format!("h/b = {hb}"), false));
    }
    study(
        dir,
        "fig5-free-rocking-aspect.svg",
        "Free rocking from θ0 = 0.1 θcr, h/b = 4, 6, 8 (flexible)",
        "Fig. 5",
        &["theta_over_theta_cr"],
        &members,
    )?;
    Ok("free rocking of h/b = 4, 6, 8 from 0.1 θcr (Fig. 5)".into())
}

/// Study 3: free rocking of paper-model-wide, rigid and flexible (Figs. 6, 14, 15).
fn free_rocking(dir: &Path) -> Result<String> {
    for ratio in [0.32, 0.40] {
        let d = dir.join(format!("{ratio}"));
        let mut members = Vec::new();
        for (kind, name) in [(Kind::Flexible, "flexible"), (Kind::Rigid, "rigid")] {
            let m = model("paper-model-wide", kind, None)?;
            let sys = System::new(&m.structure, &m.analysis)?;
            run_to(&m, &free(&sys, ratio), 15.0, &d.join(name))?;
            members.push(member(name, name, kind == Kind::Rigid));
        }
        let figs = if ratio == 0.32 { "Figs. 6, 14" } else { "Fig. 15" };
        study(
            &d,
            &format!("free-rocking-{ratio}.svg"),
            &format!("paper-model-wide released from θ0 = {ratio} θcr, rigid and flexible"),
            figs,
            &["theta_over_theta_cr", "theta_dot_rad_s", "v_mm"],
            &members,
        )?;
    }
    Ok("free rocking of paper-model-wide from 0.32 and 0.40 θcr, rigid and flexible (Figs. 6, 14, 15)".into())
}

/// Study 4: the harmonic at the fixed-base frequency (Figs. 7, 8).
fn resonance(dir: &Path) -> Result<String> {
    let (amp, dur, total) = (0.15, 5.0, 8.0);
    let fixed = model("paper-model", Kind::Fixed, None)?;
    let f1 = match &fixed.structure {
        Structure::AFrame(f) => f.omega1().map(|w| w / std::f64::consts::TAU),
        Structure::Block(_) => None,
    }
    .ok_or_else(|| bad("paper-model has no column stiffness"))?;
    let f1 = (f1 * 1e3).round() / 1e3;
    for (kind, name) in [
        (Kind::Fixed, "conventional"),
        (Kind::Flexible, "flexible"),
        (Kind::Rigid, "rigid"),
    ] {
        let m = model("paper-model", kind, None)?;
        let sys = System::new(&m.structure, &m.analysis)?;
        run_to(&m, &harmonic(&sys, amp, f1, dur)?, total, &dir.join(name))?;
    }
    let write = |sub: &str, title: String, paper: &str, members: &[Member]| -> Result<()> {
        let d = dir.join(sub);
        fs::create_dir_all(&d)?;
        let rel: Vec<Member> = members
            .iter()
            .map(|m| member(&format!("../{}", m.dir), &m.label, m.dashed))
            .collect();
        study(
            &d,
            &format!("{sub}.svg"),
            &title,
            paper,
            &["deck_disp_mm", "deck_accel_g"],
            &rel,
        )
    };
    write(
        "fig7-resonance",
        format!("{amp} g at the fixed-base frequency f1 = {f1} Hz: rocking against conventional pier"),
        "Fig. 7",
        &[
            member("flexible", "rocking pier", false),
            member("conventional", "conventional", false),
        ],
    )?;
    write(
        "fig8-models",
        format!("{amp} g at f1 = {f1} Hz: flexible against rigid model"),
        "Fig. 8",
        &[member("flexible", "flexible", false), member("rigid", "rigid", true)],
    )?;
    Ok(format!(
        "harmonic {amp} g at f1 = {f1} Hz: conventional, flexible and rigid piers (Figs. 7, 8)"
    ))
}

/// Study 5: overturning of h/b = 5 under a 2 s harmonic (Fig. 9).
fn overturning(dir: &Path) -> Result<String> {
    let mut members = Vec::new();
    for amp in [0.21, 0.195] {
        let m = model("paper-model", Kind::Flexible, Some(5.0))?;
        let sys = System::new(&m.structure, &m.analysis)?;
        let sub = format!("{amp}g");
        let s = run_to(&m, &harmonic(&sys, amp, 0.5, 15.0)?, 15.0, &dir.join(&sub))?;
        members.push(member(&sub, &format!("{amp} g, {}", ending(&s)), false));
    }
    study(
        dir,
        "fig9-overturning.svg",
        "h/b = 5 (flexible) under a harmonic of 2 s period for 15 s",
        "Fig. 9",
        &["theta_over_theta_cr", "ground_accel_g"],
        &members,
    )?;
    Ok(format!(
        "h/b = 5 under a 2 s harmonic: {}; {} (Fig. 9)",
        members[0].label, members[1].label
    ))
}

/// Study 6: the Table II comparison, through `compare` itself (without its printout), with
/// its arguments parsed as the command line would give them.
fn table2(dir: &Path, record: Option<&PathBuf>) -> Result<String> {
    let levels = LEVELS.map(|l| l.to_string()).join(",");
    let time_scale = TIME_SCALE.to_string();
    let run = |motion: &[&str], out: &Path| -> Result<()> {
        let out = out.display().to_string();
        let mut argv = vec!["rocking", "compare", "--preset", "paper-model"];
        argv.extend_from_slice(motion);
        argv.extend_from_slice(&["--time-scale", &time_scale, "--pga", &levels, "--out", &out]);
        match Cli::try_parse_from(argv)
            .map_err(|e| bad(format!("the demo's comparison: {e}")))?
            .command
        {
            Command::Compare(args) => compare::execute(&args, false),
            _ => Err(bad("the demo's comparison did not parse as compare")),
        }
    };
    run(&["--synthetic", "1"], &dir.join("synthetic"))?;
    let vertical = dir.join(format!("vertical-seed{}.csv", demo_vertical::SEED));
    let g = presets::preset("paper-model").map_or(rocking::units::DEFAULT_GRAVITY, |m| m.structure.gravity());
    demo_vertical::write_record(&vertical, SYNTHETIC_PGA_G, SYNTHETIC_DURATION_S, g)?;
    let shown = vertical.display().to_string();
    run(&["--synthetic", "1", "--vertical", &shown], &dir.join(VERTICAL_DIR))?;
    let mut what = format!(
        "Table II comparison at 0.2, 0.34, 0.5 g on a synthetic earthquake (seed 1, ×0.125 in time), alone and with {}",
        demo_vertical::what()
    );
    if let Some(r) = record {
        run(&["--record", &r.display().to_string()], &dir.join("record"))?;
        what += &format!(", and on {}", r.display());
    }
    Ok(what)
}

/// The folder of the comparison with the vertical component, in the study's.
const VERTICAL_DIR: &str = "synthetic-vertical";

/// The time steps of the runs under `dir`, as their `summary.json` files give them:
/// `, dt 2.5e-4 s`; with several, each with its kinds of model (`, dt 3.125e-4 s
/// (flexible) and 0.01 s (rigid)`); nothing without a run.
fn time_steps(dir: &Path) -> String {
    let mut steps: Vec<(f64, String)> = rocking_io::results::find_runs(dir)
        .map(|f| f.runs)
        .unwrap_or_default()
        .iter()
        .filter_map(|r| {
            let s = rocking_io::results::read_summary(&r.join("summary.json")).ok()?;
            Some((s["dt_s"].as_f64()?, s["kind"].as_str()?.to_string()))
        })
        .collect();
    steps.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    steps.dedup();
    let mut dts: Vec<(f64, Vec<String>)> = Vec::new();
    for (dt, kind) in steps {
        match dts.last_mut() {
            Some((d, kinds)) if *d == dt => kinds.push(kind),
            _ => dts.push((dt, vec![kind])),
        }
    }
    match dts.as_slice() {
        [] => String::new(),
        [(dt, _)] => format!(", dt {} s", crate::show::num(*dt)),
        _ => {
            let each: Vec<String> = dts
                .iter()
                .map(|(dt, kinds)| format!("{} s ({})", crate::show::num(*dt), kinds.join(", ")))
                .collect();
            format!(", dt {}", each.join(" and "))
        }
    }
}

/// A progress line on stdout; a closed pipe (`| head`) does not stop the demo, whose files
/// are still written complete.
fn say(line: &str) {
    let _ = writeln!(std::io::stdout(), "{line}");
}

/// Runs the six studies into their sub-folders of `--out`, then draws the figures and writes
/// the report, printing the time each step took.
pub fn run(a: &DemoArgs) -> Result<()> {
    let out = &a.out;
    // One lock on the whole folder; the runs in its sub-folders take none of their own.
    let _lock = lock(out, "--out")?;
    let start = Instant::now();
    type Step<'a> = Box<dyn Fn(&Path) -> Result<String> + 'a>;
    let studies: [(&str, Step); 6] = [
        ("1-restitution", Box::new(restitution)),
        ("2-free-decay", Box::new(free_decay)),
        ("3-free-rocking", Box::new(free_rocking)),
        ("4-harmonic", Box::new(resonance)),
        ("5-overturning", Box::new(overturning)),
        ("6-table2", Box::new(|d: &Path| table2(d, a.record.as_ref()))),
    ];
    for (i, (sub, step)) in studies.iter().enumerate() {
        let t = Instant::now();
        let what = step(&out.join(sub))?;
        let secs = t.elapsed().as_secs_f64();
        say(&format!(
            "[{}/6] {what}{}: {secs:.2} s",
            i + 1,
            time_steps(&out.join(sub))
        ));
    }
    let table2 = out.join("6-table2");
    for line in demo_vertical::effect(&table2.join("synthetic"), &table2.join(VERTICAL_DIR))? {
        say(&format!("      {line}"));
    }
    let t = Instant::now();
    let drawn = plot::draw_and_write(out)?;
    say(&format!(
        "figures: {} drawn into {}/figures/: {:.2} s",
        drawn.figures.len(),
        out.display(),
        t.elapsed().as_secs_f64()
    ));
    plot::failures(&drawn)?;
    let t = Instant::now();
    let path = report::write(out, &drawn)?;
    say(&format!("report: {:.2} s", t.elapsed().as_secs_f64()));
    say(&format!(
        "done in {:.1} s; the report is {}",
        start.elapsed().as_secs_f64(),
        path.display()
    ));
    Ok(())
}
