//! `rocking spectrum rocking|overturning`: the rocking spectrum of the rigid block (peak
//! θ/α against p) and its overturning spectrum under a pulse (every amplitude at which
//! the outcome flips, against ωp/p). The numerics are in `rocking::analysis::spectrum`.

use crate::args::{BlockArgs, ModelArgs, OverturningSpectrumArgs, RockingSpectrumArgs, SpectrumArgs, SpectrumKind};
use crate::error::bad;
use crate::model_source;
use crate::motion;
use crate::outdir::write_atomically;
use anyhow::{Context, Result};
use rocking::analysis::spectrum::{
    block, minimum, overturning_boundaries, rocking_spectrum, rocking_spectrum_scaled, BlockOptions, Boundary,
    PulseCase, RockingPoint,
};
use rocking::excitation::{GroundMotion, Pulse};
use rocking::model::Restitution;
use rocking::units::from_g;
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

/// Computes, prints and writes the rocking or the overturning spectrum of the block.
pub fn run(a: &SpectrumArgs) -> Result<()> {
    match &a.which {
        SpectrumKind::Rocking(r) => rocking(r),
        SpectrumKind::Overturning(o) => overturning(o),
    }
}

/// α, required.
fn alpha(b: &BlockArgs) -> Result<f64> {
    b.alpha
        .ok_or_else(|| bad("--alpha RAD is required (the block's slenderness)"))
}

/// `momentum` or a number in (0, 1].
fn restitution(s: &str) -> Result<Restitution> {
    if s == "momentum" {
        return Ok(Restitution::Momentum);
    }
    let v: f64 = s
        .parse()
        .map_err(|_| bad(format!("--restitution `{s}`: expected momentum or a number in (0, 1]")))?;
    Restitution::value(v).context("--restitution")
}

/// The block's options from the command line, with α checked when it is given.
fn options(b: &BlockArgs) -> Result<BlockOptions> {
    let mut o = BlockOptions::default();
    if let Some(r) = &b.restitution {
        o.restitution = restitution(r)?;
    }
    if let Some(c) = b.overturn_angle {
        o.overturn_angle = c;
    }
    if let Some(a) = b.alpha {
        block(a, 1.0, o.gravity).map_err(|e| bad(format!("--alpha {a}: {e}")))?;
    }
    Ok(o)
}

/// FROM:TO:N, three numbers.
fn three(opt: &str, s: &str, what: &str) -> Result<[f64; 3]> {
    let v: Vec<Option<f64>> = s
        .split(':')
        .map(|x| x.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect();
    match v.as_slice() {
        [Some(a), Some(b), Some(c)] => Ok([*a, *b, *c]),
        _ => Err(bad(format!(
            "{opt} `{s}`: expected {what}, three numbers separated by `:`"
        ))),
    }
}

/// FROM:TO:COUNT: COUNT values > 0, evenly spaced, both ends included.
fn counted(opt: &str, s: &str) -> Result<Vec<f64>> {
    let [from, to, count] = three(opt, s, "FROM:TO:COUNT")?;
    if !(from > 0.0 && to >= from && count >= 1.0 && count.fract() == 0.0 && count <= 1e5)
        || (count == 1.0 && to != from)
    {
        return Err(bad(format!(
            "{opt} `{s}`: expected 0 < FROM <= TO and a whole COUNT from 1 (FROM = TO) to 100000"
        )));
    }
    let n = count as usize;
    Ok((0..n)
        .map(|i| match i {
            0 => from,
            _ if i + 1 == n => to,
            _ => (from * (n - 1 - i) as f64 + to * i as f64) / (n - 1) as f64,
        })
        .collect())
}

/// FROM:TO:STEP: FROM, FROM + STEP, ... up to TO, both included.
fn stepped(opt: &str, s: &str) -> Result<Vec<f64>> {
    let [from, to, step] = three(opt, s, "FROM:TO:STEP")?;
    if !(from >= 0.0 && to > from && step > 0.0) {
        return Err(bad(format!("{opt} `{s}`: expected 0 <= FROM < TO and STEP > 0")));
    }
    let n = ((to - from) / step + 1e-9).floor() as usize;
    if n > 100_000 {
        return Err(bad(format!("{opt} `{s}`: more than 100000 amplitudes")));
    }
    Ok((0..=n).map(|i| from + i as f64 * step).collect())
}

/// A record or a pulse as played, and its time scale for the time step \[s\].
fn spectrum_motion(a: &RockingSpectrumArgs, g: f64) -> Result<(Box<dyn GroundMotion + Sync>, f64)> {
    if a.record.tail.is_some() {
        return Err(bad(
            "--tail does not apply: each run lasts the motion plus 20/p of free rocking",
        ));
    }
    match (&a.motion.record, &a.motion.pulse) {
        (Some(path), _) => {
            let (_, rec, _) = motion::record(path, &a.record, g)?;
            let played = motion::play(rec, &a.record, None, a.pga.map(|p| from_g(p, g)))?;
            let t = 10.0 * played.dt();
            Ok((Box::new(played), t))
        }
        (None, Some(p)) => {
            if a.pga.is_some() || a.record.time_scale.is_some() {
                return Err(bad(
                    "--pga and --time-scale apply to --record; a pulse's amplitude is in --pulse",
                ));
            }
            let pulse = Pulse::new(p.shape, from_g(p.amp_g, g), p.period_s).context("--pulse")?;
            Ok((Box::new(pulse), p.period_s))
        }
        (None, None) => Err(bad("give --record FILE or --pulse SHAPE,AMP_G,PERIOD_S")),
    }
}

/// What a rocking spectrum was computed for, for its figure's title
/// (`rocking-spectrum.json`): the motion, α \[rad\], the model if one was given, and the
/// range of p \[rad/s\].
fn rocking_about(a: &RockingSpectrumArgs, alpha: f64, ps: &[f64]) -> String {
    let motion = match (&a.motion.record, &a.motion.pulse) {
        (Some(path), _) => json!({"record": path.display().to_string(), "pga_g": a.pga}),
        (None, Some(p)) => json!({"pulse": {"shape": p.shape.name(), "amplitude_g": p.amp_g, "period_s": p.period_s}}),
        (None, None) => Value::Null,
    };
    let model = a
        .preset
        .clone()
        .or_else(|| a.model.as_ref().map(|m| m.display().to_string()));
    let v = json!({"motion": motion, "alpha_rad": alpha, "model": model,
        "p_rad_s": [ps.first(), ps.last()]});
    serde_json::to_string_pretty(&v).unwrap_or_default() + "\n"
}

fn rocking(a: &RockingSpectrumArgs) -> Result<()> {
    let o = options(&a.block)?;
    let ps = counted("--p", &a.p)?;
    let mut alpha_rad = a.block.alpha.unwrap_or(f64::NAN);
    let points = if a.preset.is_some() || a.model.is_some() {
        let args = ModelArgs {
            preset: a.preset.clone(),
            model: a.model.clone(),
        };
        let (mut m, _) = model_source::load(&args)?;
        if let Some(r) = &a.block.restitution {
            m.analysis.restitution = restitution(r)?;
        }
        if a.block.overturn_angle.is_some() {
            m.analysis.overturn_angle = o.overturn_angle;
        }
        let (ground, t) = spectrum_motion(a, m.structure.gravity())?;
        alpha_rad = m.structure.alpha();
        rocking_spectrum_scaled(&m.structure, &m.analysis, &ps, &ground, t)?
    } else {
        let alpha = alpha(&a.block)?;
        let (ground, t) = spectrum_motion(a, o.gravity)?;
        rocking_spectrum(alpha, &ps, &ground, t, &o)?
    };
    let mut csv = String::from("p_rad_s,size_r_m,theta_max_over_alpha,overturned\n");
    println!("{:>10} {:>10} {:>10}  outcome", "p (rad/s)", "R (m)", "θmax/α");
    for RockingPoint {
        p,
        size_r_m,
        theta_max_over_alpha,
        overturned,
    } in &points
    {
        // An overturned block has no peak response: its θ/α is left empty.
        if *overturned {
            writeln!(csv, "{p},{size_r_m},,true")?;
            println!("{p:>10.4} {size_r_m:>10.4} {:>10}  overturned", "—");
        } else {
            writeln!(csv, "{p},{size_r_m},{theta_max_over_alpha},false")?;
            println!("{p:>10.4} {size_r_m:>10.4} {theta_max_over_alpha:>10.4}");
        }
    }
    let about = rocking_about(a, alpha_rad, &ps);
    write_out(
        a.block.out.as_deref(),
        &[("rocking-spectrum.csv", csv), ("rocking-spectrum.json", about)],
    )
}

fn overturning(a: &OverturningSpectrumArgs) -> Result<()> {
    let o = options(&a.block)?;
    let ratios = counted("--ratio", &a.ratio)?;
    let amplitudes = stepped("--amplitude", &a.amplitude)?;
    if !(a.tol.is_finite() && a.tol > 0.0) {
        return Err(bad(format!("--tol {}: expected a number > 0", a.tol)));
    }
    let alpha = alpha(&a.block)?;
    block(alpha, a.p, o.gravity).map_err(|e| bad(format!("--p {}: {e}", a.p)))?;
    let mut csv = String::from("omega_p_over_p,boundary,amplitude_over_g_tan_alpha,direction\n");
    let mut min_csv = String::from("omega_p_over_p,minimum_amplitude_over_g_tan_alpha\n");
    for &ratio in &ratios {
        let case = PulseCase {
            shape: a.pulse,
            alpha,
            p: a.p,
            ratio,
        };
        let b = overturning_boundaries(&case, &amplitudes, a.tol, &o)?;
        for (i, Boundary { amplitude, direction }) in b.iter().enumerate() {
            writeln!(csv, "{ratio},{},{amplitude},{}", i + 1, direction.name())?;
        }
        let m = minimum(&b);
        writeln!(min_csv, "{ratio},{}", m.map_or(String::new(), |m| m.to_string()))?;
        print_ratio(ratio, &b, m, &amplitudes);
    }
    // What it was computed for, for the figure's title.
    let about = json!({"motion": {"pulse": {"shape": a.pulse.name()}}, "alpha_rad": alpha, "p_rad_s": a.p});
    let about = serde_json::to_string_pretty(&about)? + "\n";
    write_out(
        a.block.out.as_deref(),
        &[
            ("overturning-spectrum.csv", csv),
            ("overturning-minimum.csv", min_csv),
            ("overturning-spectrum.json", about),
        ],
    )
}

fn print_ratio(ratio: f64, b: &[Boundary], m: Option<f64>, amplitudes: &[f64]) {
    let flips: Vec<String> = b
        .iter()
        .map(|x| format!("{:.4} ({} above)", x.amplitude, x.direction.name()))
        .collect();
    let min = match m {
        Some(m) => format!("{m:.4}"),
        None if b.is_empty() => format!(
            "— (one outcome on the whole grid {}..{})",
            amplitudes[0],
            amplitudes[amplitudes.len() - 1]
        ),
        None => "— (it overturns at the grid's first amplitude: lower FROM)".into(),
    };
    println!(
        "ωp/p = {ratio:<8} minimum {min}; flips: {}",
        if flips.is_empty() {
            "none".into()
        } else {
            flips.join(", ")
        }
    );
}

/// Writes each (name, text) into `out`, complete or not at all.
fn write_out(out: Option<&Path>, files: &[(&str, String)]) -> Result<()> {
    let Some(dir) = out else { return Ok(()) };
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    for (name, text) in files {
        write_atomically(&dir.join(name), |w| w.write_all(text.as_bytes()))?;
    }
    println!(
        "wrote {}",
        files
            .iter()
            .map(|(n, _)| dir.join(n).display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    crate::commands::plot::plot_after_run(dir)
}
