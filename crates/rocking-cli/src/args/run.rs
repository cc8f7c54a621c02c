//! Single runs (simulate, compare, info, restitution, presets, records) and their outputs
//! (plot, report, demo).

use super::*;
use clap::Args;
use rocking::model::Restitution;
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub excitation: ExcitationArgs,
    #[command(flatten)]
    pub vertical: VerticalArgs,
    #[command(flatten)]
    pub analysis: AnalysisArgs,
    #[command(flatten)]
    pub record: RecordArgs,
    /// Scale the record or synthetic motion to this peak ground acceleration [g] (> 0).
    #[arg(long, value_name = "G", conflicts_with = "scale")]
    pub pga: Option<f64>,
    /// Multiply the record's or synthetic motion's accelerations by F (> 0).
    #[arg(long, value_name = "F")]
    pub scale: Option<f64>,
    /// Simulated time [s]; default: the excitation's length (the later end of the horizontal
    /// and the vertical motion) + the tail, 5 s (free rocking: until rest, at most 60 s, or
    /// the vertical motion + 5 s if longer).
    #[arg(long, value_name = "S")]
    pub duration: Option<f64>,
    /// Write history.csv, events.csv and summary.json into this folder (the files of an
    /// earlier run there are replaced once this run is complete).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Run again at dt/2 and print every peak at both steps with its relative change.
    #[arg(long)]
    pub check_convergence: bool,
    #[command(flatten)]
    pub history: crate::history::HistoryArgs,
    #[command(flatten)]
    pub budget: crate::budget::BudgetArgs,
    /// Also draw the figures into DIR/figures/ (needs --out).
    #[arg(long, requires = "out")]
    pub plot: bool,
}

#[derive(Debug, Args)]
pub struct RestitutionArgs {
    /// Aspect ratios h/b: FROM:TO:COUNT, COUNT values evenly spaced from FROM to TO, both
    /// included (2:12:21 is 2, 2.5, ..., 12).
    #[arg(long, value_name = "FROM:TO:COUNT")]
    pub aspect: String,
    /// Weight ratios W/P (deck weight over one column's weight), comma-separated
    /// (`--mass-ratio` is an older name).
    #[arg(long, value_name = "LIST", alias = "mass-ratio")]
    pub weight_ratio: String,
    /// Which formula: momentum (γ = 1 − 2Mb²/I_o, angular momentum; the corrected Eq. 9) or
    /// paper (the paper's Eq. 9 as printed).
    #[arg(long, default_value = "momentum", value_parser = named(&Restitution::NAMED, |r| r.name().unwrap_or("")))]
    pub formula: Restitution,
    /// Also write the table as CSV.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct PresetArgs {
    /// The preset's name; without it the names are listed.
    pub name: Option<String>,
}

#[derive(Debug, Args)]
pub struct RecordInfoArgs {
    /// The record file.
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    #[command(flatten)]
    pub record: RecordArgs,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Also the elastic response spectrum: PSA [g], PSV [m/s], Sd [m] of the linear
    /// oscillator, exact for the record's linear interpolation (Nigam & Jennings 1969).
    #[arg(long)]
    pub spectrum: bool,
    /// Damping ratio of the spectrum, ζ in [0, 1) [-]; default 0.05 (5 % of critical).
    #[arg(long, value_name = "ZETA", requires = "spectrum")]
    pub damping: Option<f64>,
    /// Periods of the spectrum [s]: FROM:TO:COUNT, COUNT periods log-spaced (evenly in log T)
    /// with both ends included, e.g. 0.05:5:60; or a comma-separated list, e.g. 0.2,0.5,1.
    /// Default: 100 log-spaced from 0.01 s to 10 s.
    #[arg(long, value_name = "FROM:TO:COUNT|LIST", requires = "spectrum")]
    pub periods: Option<String>,
    /// Write spectrum.csv and its figure figures/spectrum.svg into DIR (with --spectrum).
    #[arg(long, value_name = "DIR", requires = "spectrum")]
    pub out: Option<PathBuf>,
}

/// The motion of a comparison: exactly one.
#[derive(Debug, Args)]
#[group(required = true, multiple = false)]
pub struct MotionArgs {
    /// A recorded accelerogram, scaled to each --pga level.
    #[arg(long, value_name = "FILE")]
    pub record: Option<PathBuf>,
    /// A synthetic Clough-Penzien motion (default duration 20 s); each --pga level sets its
    /// PGA, so the spec gives none.
    #[arg(long, value_name = "SEED[,,DURATION_S]", value_parser = parse_synthetic, allow_hyphen_values = true)]
    pub synthetic: Option<SyntheticSpec>,
    /// Harmonic ground acceleration A·g·sin(2πft + φ) for 0 ≤ t ≤ duration; A is its PGA:
    /// compared at A, or at each --pga level in place of A.
    #[arg(long, value_name = "AMP_G,FREQ_HZ,DURATION_S[,PHASE_RAD]", value_parser = parse_harmonic, allow_hyphen_values = true)]
    pub harmonic: Option<HarmonicSpec>,
    /// A single pulse (one-sine, one-cosine or Ricker) of amplitude A [g], its PGA:
    /// compared at A, or at each --pga level in place of A.
    #[arg(long, value_name = "sine|cosine|ricker,AMP_G,PERIOD_S", value_parser = parse_pulse)]
    pub pulse: Option<PulseSpec>,
    /// Refused: free rocking has no comparison (the fixed-base twin cannot be released
    /// from a rocking rotation); use `rocking simulate --free`.
    #[arg(long, value_name = "RATIO", allow_hyphen_values = true)]
    pub free: Option<f64>,
    /// Refused, as --free.
    #[arg(long, value_name = "THETA0", allow_hyphen_values = true)]
    pub free_rad: Option<f64>,
}

#[derive(Debug, Args)]
pub struct CompareArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub motion: MotionArgs,
    #[command(flatten)]
    pub vertical: VerticalArgs,
    #[command(flatten)]
    pub record: RecordArgs,
    /// The PGA levels [g], comma-separated, e.g. 0.2,0.34,0.5: required with --record and
    /// --synthetic; with --harmonic or --pulse each replaces the amplitude (default: the
    /// amplitude given, one level).
    #[arg(long, value_name = "LIST", value_parser = parse_pga_list, allow_hyphen_values = true)]
    pub pga: Option<PgaList>,
    #[command(flatten)]
    pub analysis: AnalysisArgs,
    /// Write table.csv, table.json and every run's files into this folder (the files and
    /// level folders of an earlier run there are replaced once this run is complete).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Run every level again at dt/2 and print every peak at both steps with its relative change.
    #[arg(long)]
    pub check_convergence: bool,
    #[command(flatten)]
    pub history: crate::history::HistoryArgs,
    #[command(flatten)]
    pub budget: crate::budget::BudgetArgs,
    /// Also draw the figures into DIR/figures/ (needs --out).
    #[arg(long, requires = "out")]
    pub plot: bool,
}

#[derive(Debug, Args)]
pub struct PlotArgs {
    /// An output folder of simulate, compare or demo.
    #[arg(value_name = "DIR")]
    pub dir: PathBuf,
}

#[derive(Debug, Args)]
pub struct ReportArgs {
    /// An output folder of simulate, compare or demo.
    #[arg(value_name = "DIR")]
    pub dir: PathBuf,
}

#[derive(Debug, Args)]
pub struct DemoArgs {
    /// The output folder.
    #[arg(long, value_name = "DIR", default_value = "rocking-demo")]
    pub out: PathBuf,
    /// Also compare on this recorded accelerogram (played as --time-scale 0.125, as for the
    /// shake-table model), beside the synthetic motion.
    #[arg(long, value_name = "FILE")]
    pub record: Option<PathBuf>,
}
