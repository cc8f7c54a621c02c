//! The command line, parsed once into these structures: the commands here, their options
//! in one file per group (`motion`: excitations and records; `vertical`: the vertical
//! ground motion; `run`: single runs and their outputs; `sweep`: sweeps, spectra and
//! fragility; `identify`: identification, calibration and similitude).

mod identify;
mod motion;
mod run;
mod sweep;
mod vertical;

pub use identify::*;
pub use motion::*;
pub use run::*;
pub use sweep::*;
pub use vertical::*;

use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{Args, Parser, Subcommand};
use rocking::model::{Kind, Law, OverturnAngle};
use std::path::PathBuf;
use std::str::FromStr;

/// Nonlinear earthquake response of rocking structures: the rocking A-frame pier of
/// Chen, Liao, Lee & Wang (2006), its fixed-base twin and the Housner block.
#[derive(Debug, Parser)]
#[command(name = "rocking", version, about, long_about = None, propagate_version = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print every derived constant of a model (frequencies, u_c, N0, I_o, γ, a_up, ...).
    Info(InfoArgs),
    /// Run one analysis and write its history, events and summary.
    #[command(allow_negative_numbers = true)]
    Simulate(SimulateArgs),
    /// Tabulate the coefficient of restitution against the aspect ratio h/b (the paper's Fig. 4).
    #[command(allow_negative_numbers = true)]
    Restitution(RestitutionArgs),
    /// Print a built-in model as a TOML file to start from (no NAME: list them).
    Preset(PresetArgs),
    /// Describe a ground-motion record: npts, dt, PGA, PGV, PGD, Arias intensity, D5-95, and
    /// with --spectrum its elastic response spectrum (PSA, PSV, Sd).
    #[command(allow_negative_numbers = true)]
    RecordInfo(RecordInfoArgs),
    /// The rocking pier against its fixed-base twin at several PGA levels (the paper's Table II).
    #[command(allow_negative_numbers = true)]
    Compare(CompareArgs),
    /// Draw every figure that the outputs in DIR support into DIR/figures/ (SVG, with index.json).
    Plot(PlotArgs),
    /// Build DIR/index.html, one self-contained file: figures, summaries, the animated pier.
    Report(ReportArgs),
    /// The paper's study on embedded defaults: figures, data and a report in DIR/index.html.
    Demo(DemoArgs),
    /// Run every case of a grid (SPEC.toml) in parallel: DIR/results.csv, one row a case.
    Sweep(SweepArgs),
    /// Merge the shards of a sweep (each DIR from `sweep --shard K/N`) into one results.csv.
    Merge(MergeArgs),
    /// Rocking and overturning spectra of the rigid rocking block.
    Spectrum(SpectrumArgs),
    /// Lognormal fragility functions (maximum likelihood) from a sweep's results.csv.
    Fragility(FragilityArgs),
    /// Identify a model from measurements: ARX modes from table and deck accelerations, or
    /// the restitution from a free-rocking record.
    Identify(IdentifyArgs),
    /// A model file calibrated to identified values (frequency, damping, restitution).
    Calibrate(CalibrateArgs),
    /// Scale a prototype to a model (or back) by similitude: factors, distortions, model file.
    Scale(ScaleArgs),
}

/// Where the model comes from: a built-in preset or a TOML file.
#[derive(Debug, Args)]
#[group(required = true, multiple = false)]
pub struct ModelArgs {
    /// A built-in model: paper-model, paper-model-wide, paper-prototype.
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// A model file (TOML, SI units; `rocking preset paper-model` prints one).
    #[arg(value_name = "MODEL.toml")]
    pub model: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct InfoArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// A parser for one of the library's options by its names (`FromStr` and `name()` on the
/// library's type); clap lists the names in the help and in its errors.
fn named<T>(all: &'static [T], name: fn(T) -> &'static str) -> impl TypedValueParser<Value = T>
where
    T: FromStr + Copy + Send + Sync + 'static,
    T::Err: std::error::Error + Send + Sync + 'static,
{
    PossibleValuesParser::new(all.iter().map(move |v| name(*v))).try_map(|s| s.parse::<T>())
}

/// Options of the analysis that override the model file.
#[derive(Debug, Args)]
pub struct AnalysisArgs {
    /// Model of the pier: flexible (default), rigid, or fixed (the conventional twin).
    #[arg(long, value_parser = named(&Kind::ALL, Kind::name))]
    pub kind: Option<Kind>,
    /// Rocking law: nonlinear (default), linear (the paper's Eq. 5), housner (blocks).
    #[arg(long, value_parser = named(&Law::ALL, Law::name))]
    pub law: Option<Law>,
    /// Time step [s] (default: chosen from the model's fastest mode and the excitation, and printed).
    #[arg(long, value_name = "S")]
    pub dt: Option<f64>,
    /// Coefficient of restitution: momentum (default), paper (Eq. 9 as printed), or a number in (0, 1].
    #[arg(long, value_name = "R")]
    pub restitution: Option<String>,
    /// Overturning criterion: fall (default: past α the motion goes on; overturned at π/2 or
    /// by the energy test once the ground is at rest), alpha (at α, conservative) or theta-cr.
    #[arg(long, value_name = "A", value_parser = named(&OverturnAngle::ALL, OverturnAngle::name))]
    pub overturn_angle: Option<OverturnAngle>,
}
