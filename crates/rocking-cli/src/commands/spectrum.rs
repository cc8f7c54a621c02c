//! `rocking spectrum rocking|overturning`: the rocking spectrum of the rigid block (peak
//! θ/α against p) and its overturning spectrum under a pulse (every amplitude at which
//! the outcome flips, against ωp/p). The numerics are in `rocking::analysis::spectrum`.

use crate::args::{BlockArgs, ModelArgs, OverturningSpectrumArgs, RockingSpectrumArgs, SpectrumArgs, SpectrumKind};
use crate::error::bad;
use crate::model_source;
use crate::motion;
use crate::outdir::{lock, write_atomically, FolderLock};
use crate::range::{self, Lowest, RangeOption};
use anyhow::{Context, Result};
use rocking::analysis::spectrum::{
    block, block_system, minimum, overturning_boundaries, rocking_spectrum, rocking_spectrum_scaled, BlockOptions,
    Boundary, PulseCase, RockingPoint,
};
use rocking::excitation::{GroundMotion, Pulse};
use rocking::model::{Law, Restitution};
use rocking::units::from_g;
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

/// `--p` of `spectrum rocking`.
const P_RANGE: RangeOption = RangeOption {
    name: "--p",
    lowest: Lowest::Positive,
    was_step: false,
};
/// `--ratio` of `spectrum overturning`.
const RATIO_RANGE: RangeOption = RangeOption {
    name: "--ratio",
    lowest: Lowest::Positive,
    was_step: false,
};
/// `--amplitude` of `spectrum overturning` (FROM:TO:STEP before).
const AMPLITUDE_RANGE: RangeOption = RangeOption {
    name: "--amplitude",
    lowest: Lowest::NonNegative,
    was_step: true,
};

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
    if let Some(l) = b.law {
        o.law = l;
    }
    if let Some(a) = b.alpha {
        block(a, 1.0, o.gravity).map_err(|e| bad(format!("--alpha {a}: {e}")))?;
    }
    Ok(o)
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
    let ps = range::values(&P_RANGE, &a.p)?;
    let _lock = out_lock(&a.block)?;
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
        if a.block.law.is_some() {
            m.analysis.law = o.law;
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
    let ratios = range::values(&RATIO_RANGE, &a.ratio)?;
    let amplitudes = range::values(&AMPLITUDE_RANGE, &a.amplitude)?;
    if !(a.tol.is_finite() && a.tol > 0.0) {
        return Err(bad(format!("--tol {}: expected a number > 0", a.tol)));
    }
    let alpha = alpha(&a.block)?;
    block(alpha, a.p, o.gravity).map_err(|e| bad(format!("--p {}: {e}", a.p)))?;
    let _lock = out_lock(&a.block)?;
    print_unit(alpha, a.p, &o)?;
    let digits = (-a.tol.log10()).ceil().clamp(1.0, 12.0) as usize;
    // Amplitudes in units of a_up, the block's uplift acceleration under its law.
    let mut csv = String::from("omega_p_over_p,boundary,amplitude_over_a_up,direction\n");
    let mut min_csv = String::from("omega_p_over_p,minimum_amplitude_over_a_up\n");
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
        print_ratio(ratio, &b, m, &amplitudes, digits);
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

/// The unit of the amplitudes, a_up, in words and in m/s².
fn print_unit(alpha: f64, p: f64, o: &BlockOptions) -> Result<()> {
    let a_up = block_system(alpha, p, 1e-3, o)?.a_up_rigid();
    let formula = match o.law {
        Law::Housner => "g·α",
        _ => "g·tanα",
    };
    println!(
        "amplitudes in units of a_up = {formula} = {a_up:.6} m/s², the block's uplift acceleration from rest (law {})",
        o.law.name()
    );
    Ok(())
}

/// One ratio's line: the least overturning amplitude and every flip, to `digits` decimals
/// (those of the bisection's tolerance).
fn print_ratio(ratio: f64, b: &[Boundary], m: Option<f64>, amplitudes: &[f64], digits: usize) {
    let flips: Vec<String> = b
        .iter()
        .map(|x| format!("{:.digits$} ({} above)", x.amplitude, x.direction.name()))
        .collect();
    let min = match m {
        Some(m) => format!("{m:.digits$}"),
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

/// The lock of `--out DIR`, taken before the spectrum is computed.
fn out_lock(b: &BlockArgs) -> Result<Option<FolderLock>> {
    b.out.as_deref().map(|d| lock(d, "--out")).transpose()
}

/// Writes each (name, text) into `out` (locked by [`out_lock`]), complete or not at all.
fn write_out(out: Option<&Path>, files: &[(&str, String)]) -> Result<()> {
    let Some(dir) = out else { return Ok(()) };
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
