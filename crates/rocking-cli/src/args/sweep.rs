//! Sweeps, shards, spectra and fragility.

use super::*;
use clap::{Args, Subcommand};
use rocking::excitation::PulseShape;
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct SweepArgs {
    /// The sweep specification (TOML; see examples/sweeps/).
    #[arg(value_name = "SPEC.toml")]
    pub spec: PathBuf,
    /// The output folder (default: the spec's name without .toml, in the current folder).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Threads (default: one per core).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    pub threads: Option<u16>,
    /// Complete a sweep that was stopped, in the same DIR.
    #[arg(long)]
    pub resume: bool,
    /// Run every N-th case starting at K (0 <= K < N), for a cluster's job array.
    #[arg(long, value_name = "K/N", value_parser = parse_shard)]
    pub shard: Option<rocking::analysis::Shard>,
    /// Print the cases (CSV) and their count without running them.
    #[arg(long)]
    pub list: bool,
}

fn parse_shard(s: &str) -> Result<rocking::analysis::Shard, String> {
    let (k, n) = s.split_once('/').ok_or("expected K/N, e.g. 0/4")?;
    let num = |x: &str| {
        x.trim()
            .parse::<usize>()
            .map_err(|_| format!("`{x}` is not a whole number (expected K/N, e.g. 0/4)"))
    };
    rocking::analysis::Shard::new(num(k)?, num(n)?).map_err(|e| e.to_string())
}

#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The shards' output folders.
    #[arg(value_name = "DIR", required = true)]
    pub dirs: Vec<PathBuf>,
    /// The folder of the merged results.csv and sweep.json.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

#[derive(Debug, Args)]
pub struct SpectrumArgs {
    #[command(subcommand)]
    pub which: SpectrumKind,
}

#[derive(Debug, Subcommand)]
pub enum SpectrumKind {
    /// Peak θ/α of the rigid block of slenderness α against its frequency parameter p.
    Rocking(RockingSpectrumArgs),
    /// The pulse amplitudes at which the block's outcome flips, against ωp/p.
    Overturning(OverturningSpectrumArgs),
}

/// The block and how it is analysed.
#[derive(Debug, Args)]
pub struct BlockArgs {
    /// Slenderness α = atan(b/h) [rad], 0 < α < π/2, of the rectangular block.
    #[arg(long, value_name = "RAD")]
    pub alpha: Option<f64>,
    /// Coefficient of restitution: momentum (γ = 1 − 1.5 sin²α; default) or a number in (0, 1].
    #[arg(long, value_name = "R")]
    pub restitution: Option<String>,
    /// When the block counts as overturned: fall (default), alpha or theta-cr.
    #[arg(long, value_name = "A", value_parser = named(&OverturnAngle::ALL, OverturnAngle::name))]
    pub overturn_angle: Option<OverturnAngle>,
    /// Rocking law: nonlinear (the exact rotation; default, or the model's with --preset or
    /// --model), linear, or housner (Housner's linearised equations, uplift at g·α).
    #[arg(long, value_parser = named(&Law::ALL, Law::name))]
    pub law: Option<Law>,
    /// Write the spectrum's CSV files into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// The motion of a rocking spectrum: exactly one.
#[derive(Debug, Args)]
#[group(required = true, multiple = false)]
pub struct SpectrumMotionArgs {
    /// A recorded accelerogram.
    #[arg(long, value_name = "FILE")]
    pub record: Option<PathBuf>,
    /// A single pulse: one-sine, one-cosine or Ricker, amplitude in g, period in s.
    #[arg(long, value_name = "sine|cosine|ricker,AMP_G,PERIOD_S", value_parser = parse_pulse)]
    pub pulse: Option<PulseSpec>,
}

#[derive(Debug, Args)]
pub struct RockingSpectrumArgs {
    #[command(flatten)]
    pub motion: SpectrumMotionArgs,
    #[command(flatten)]
    pub record: RecordArgs,
    /// Scale the record to this peak ground acceleration [g].
    #[arg(long, value_name = "G")]
    pub pga: Option<f64>,
    /// Frequency parameters p = √(3g/4R) [rad/s]: FROM:TO:COUNT, COUNT values evenly spaced
    /// from FROM to TO, both included (1:5:41 is 1, 1.1, ..., 5).
    #[arg(long, value_name = "FROM:TO:COUNT")]
    pub p: String,
    #[command(flatten)]
    pub block: BlockArgs,
    /// Instead of --alpha: a built-in model, rocking as a rigid body, scaled in size to each p.
    #[arg(long, value_name = "NAME", conflicts_with_all = ["alpha", "model"])]
    pub preset: Option<String>,
    /// Instead of --alpha: a model file, rocking as a rigid body, scaled in size to each p.
    #[arg(long, value_name = "MODEL.toml", conflicts_with = "alpha")]
    pub model: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct OverturningSpectrumArgs {
    /// The pulse's shape.
    #[arg(long, value_parser = named(&PulseShape::ALL, PulseShape::name))]
    pub pulse: PulseShape,
    /// The block's frequency parameter p = √(3g/4R) [rad/s].
    #[arg(long, value_name = "P")]
    pub p: f64,
    /// ωp/p (ωp = 2π/T of the pulse): FROM:TO:COUNT, COUNT values evenly spaced from FROM to
    /// TO, both included (1:6:26 is 1, 1.2, ..., 6).
    #[arg(long, value_name = "FROM:TO:COUNT")]
    pub ratio: String,
    /// The amplitude grid to scan, in units of a_up, the block's uplift acceleration from
    /// rest (g·tanα; g·α under --law housner): FROM:TO:COUNT, COUNT values evenly spaced from
    /// FROM to TO, both included (1:12:221 is 1, 1.05, ..., 12).
    #[arg(long, value_name = "FROM:TO:COUNT")]
    pub amplitude: String,
    /// Each flip is bisected to this, in units of a_up (default 1e-4).
    #[arg(long, value_name = "TOL", default_value_t = 1e-4)]
    pub tol: f64,
    #[command(flatten)]
    pub block: BlockArgs,
}

#[derive(Debug, Args)]
pub struct FragilityArgs {
    /// The folder of a finished sweep (its results.csv).
    #[arg(value_name = "SWEEP_DIR")]
    pub dir: PathBuf,
    /// The intensity measure: a column of results.csv (e.g. pga_g).
    #[arg(long, value_name = "COLUMN")]
    pub im: String,
    /// The demand compared with the limits: a column of results.csv (e.g. theta_over_theta_cr).
    #[arg(long, value_name = "COLUMN")]
    pub edp: String,
    /// Limit states: values of the demand, or `overturned`, comma-separated.
    #[arg(long, value_name = "LIST")]
    pub limits: String,
    /// Write fragility.csv and fragility-fit.csv here (default: SWEEP_DIR).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}
