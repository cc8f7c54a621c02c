//! The command line, parsed once into these structures.

use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{Args, Parser, Subcommand, ValueEnum};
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
    /// Describe a ground-motion record: npts, dt, PGA, PGV, PGD, Arias intensity, D5-95.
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

/// The excitation of a run: exactly one.
#[derive(Debug, Args)]
#[group(required = true, multiple = false)]
pub struct ExcitationArgs {
    /// Free rocking released from rest at θ0 = RATIO·θcr (RATIO > 0 rocks about the right foot).
    #[arg(long, value_name = "RATIO", allow_hyphen_values = true)]
    pub free: Option<f64>,
    /// Free rocking released from rest at θ0 [rad].
    #[arg(long, value_name = "THETA0", allow_hyphen_values = true)]
    pub free_rad: Option<f64>,
    /// Harmonic ground acceleration A·g·sin(2πft + φ) for 0 ≤ t ≤ duration.
    #[arg(long, value_name = "AMP_G,FREQ_HZ,DURATION_S[,PHASE_RAD]", value_parser = parse_harmonic, allow_hyphen_values = true)]
    pub harmonic: Option<HarmonicSpec>,
    /// A single pulse: one-sine, one-cosine or Ricker, amplitude in g, period in s.
    #[arg(long, value_name = "sine|cosine|ricker,AMP_G,PERIOD_S", value_parser = parse_pulse)]
    pub pulse: Option<PulseSpec>,
    /// A recorded accelerogram (PEER .AT2, two-column text, values, COSMOS V2, CSMIP V2).
    #[arg(long, value_name = "FILE")]
    pub record: Option<PathBuf>,
    /// A synthetic Clough-Penzien motion (firm soil, Saragoni-Hart envelope, dt 0.005 s);
    /// default PGA 0.3 g, duration 20 s.
    #[arg(long, value_name = "SEED[,PGA_G[,DURATION_S]]", value_parser = parse_synthetic, allow_hyphen_values = true)]
    pub synthetic: Option<SyntheticSpec>,
}

/// Where a record comes from and how it is played.
#[derive(Debug, Args)]
pub struct RecordArgs {
    /// The record's format (default: detected from the content).
    #[arg(long, value_name = "F", value_parser = parse_format)]
    pub format: Option<rocking_io::records::Format>,
    /// The record's units when the file does not state them: g, m/s2 or cm/s2.
    #[arg(long, value_name = "U", value_parser = parse_units)]
    pub units: Option<rocking_io::records::Units>,
    /// The record's time step [s], for files of values without a time column.
    #[arg(long, value_name = "S")]
    pub dt_record: Option<f64>,
    /// The channel of a multi-channel file (COSMOS, CSMIP), from 1.
    #[arg(long, value_name = "N")]
    pub channel: Option<usize>,
    /// The column of a values file with several columns, from 1.
    #[arg(long, value_name = "N")]
    pub column: Option<usize>,
    /// Multiply every time by F (0.125 plays a 0.02 s record at 0.0025 s, for a scale model).
    #[arg(long, value_name = "F")]
    pub time_scale: Option<f64>,
    /// Free vibration after the end of the motion [s] (default 5; a run stops earlier only
    /// when the structure has come to rest).
    #[arg(long, value_name = "S")]
    pub tail: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SyntheticSpec {
    pub seed: u64,
    pub pga_g: f64,
    pub duration_s: f64,
    /// Whether the PGA was given (`SEED,PGA`), not the default.
    pub pga_given: bool,
}

/// Default PGA of a synthetic motion [g].
pub const SYNTHETIC_PGA_G: f64 = 0.3;
/// Default duration of a synthetic motion [s].
pub const SYNTHETIC_DURATION_S: f64 = 20.0;

fn parse_synthetic(s: &str) -> Result<SyntheticSpec, String> {
    const WHAT: &str = "SEED[,PGA_G[,DURATION_S]]";
    let mut parts = s.split(',');
    let seed = parts
        .next()
        .unwrap_or("")
        .trim()
        .parse::<u64>()
        .map_err(|_| format!("the seed must be a whole number >= 0 (expected {WHAT})"))?;
    let rest: Vec<&str> = parts.collect();
    if rest.len() > 2 {
        return Err(format!("expected {WHAT}"));
    }
    // An empty field keeps its default: `42,,30` is 30 s at the default PGA.
    let field = |i: usize| -> Result<Option<f64>, String> {
        match rest.get(i).map(|p| p.trim()) {
            None | Some("") => Ok(None),
            Some(p) => numbers(p, WHAT).map(|v| Some(v[0])),
        }
    };
    let (pga, duration) = (field(0)?, field(1)?);
    if let Some(p) = pga.filter(|p| *p <= 0.0) {
        return Err(format!("the PGA {p} g must be > 0 (expected {WHAT})"));
    }
    if let Some(d) = duration.filter(|d| *d <= 0.0) {
        return Err(format!("the duration {d} s must be > 0 (expected {WHAT})"));
    }
    Ok(SyntheticSpec {
        seed,
        pga_g: pga.unwrap_or(SYNTHETIC_PGA_G),
        duration_s: duration.unwrap_or(SYNTHETIC_DURATION_S),
        pga_given: pga.is_some(),
    })
}

fn parse_format(s: &str) -> Result<rocking_io::records::Format, String> {
    s.parse().map_err(|e: rocking_io::records::UnknownName| e.to_string())
}

fn parse_units(s: &str) -> Result<rocking_io::records::Units, String> {
    s.parse().map_err(|e: rocking_io::records::UnknownName| e.to_string())
}

/// PGA levels [g].
#[derive(Debug, Clone, PartialEq)]
pub struct PgaList(pub Vec<f64>);

fn parse_pga_list(s: &str) -> Result<PgaList, String> {
    let v = numbers(s, "PGA levels in g, comma-separated")?;
    if let Some(bad) = v.iter().find(|x| **x <= 0.0) {
        return Err(format!("{bad}: a PGA level must be > 0 [g]"));
    }
    // Levels are compared as numbers: 0.2 and 0.20 are the same level (and folder).
    for (i, x) in v.iter().enumerate() {
        if v[..i].contains(x) {
            return Err(format!("{x} g is given twice: each PGA level once"));
        }
    }
    Ok(PgaList(v))
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicSpec {
    pub amp_g: f64,
    pub freq_hz: f64,
    pub duration_s: f64,
    pub phase_rad: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PulseSpec {
    pub shape: rocking::excitation::PulseShape,
    pub amp_g: f64,
    pub period_s: f64,
}

fn numbers(s: &str, what: &str) -> Result<Vec<f64>, String> {
    s.split(',')
        .map(|p| {
            let p = p.trim();
            p.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("`{p}` is not a finite number (expected {what})"))
        })
        .collect()
}

fn parse_harmonic(s: &str) -> Result<HarmonicSpec, String> {
    const WHAT: &str = "AMP_G,FREQ_HZ,DURATION_S[,PHASE_RAD]";
    let v = numbers(s, WHAT)?;
    if !(3..=4).contains(&v.len()) {
        return Err(format!(
            "expected 3 or 4 comma-separated numbers, {WHAT}; got {}",
            v.len()
        ));
    }
    if v[0] < 0.0 {
        return Err(format!("the amplitude {} g must be >= 0 (expected {WHAT})", v[0]));
    }
    if v[1] <= 0.0 {
        return Err(format!("the frequency {} Hz must be > 0 (expected {WHAT})", v[1]));
    }
    if v[2] < 0.0 {
        return Err(format!("the duration {} s must be >= 0 (expected {WHAT})", v[2]));
    }
    Ok(HarmonicSpec {
        amp_g: v[0],
        freq_hz: v[1],
        duration_s: v[2],
        phase_rad: v.get(3).copied().unwrap_or(0.0),
    })
}

fn parse_pulse(s: &str) -> Result<PulseSpec, String> {
    use rocking::excitation::PulseShape;
    let (shape, rest) = s.split_once(',').ok_or("expected sine|cosine|ricker,AMP_G,PERIOD_S")?;
    let shape = match shape.trim() {
        "sine" => PulseShape::Sine,
        "cosine" => PulseShape::Cosine,
        "ricker" => PulseShape::Ricker,
        other => {
            return Err(format!(
                "unknown pulse shape `{other}`: expected sine, cosine or ricker"
            ))
        }
    };
    let v = numbers(rest, "AMP_G,PERIOD_S")?;
    if v.len() != 2 {
        return Err(format!(
            "expected sine|cosine|ricker,AMP_G,PERIOD_S; got {} numbers",
            v.len()
        ));
    }
    if v[0] < 0.0 {
        return Err(format!("the amplitude {} g must be >= 0", v[0]));
    }
    if v[1] <= 0.0 {
        return Err(format!("the period {} s must be > 0", v[1]));
    }
    Ok(PulseSpec {
        shape,
        amp_g: v[0],
        period_s: v[1],
    })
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

#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub excitation: ExcitationArgs,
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
    /// Simulated time [s]; default: the excitation's length + 5 s (free rocking: until rest, at most 60 s).
    #[arg(long, value_name = "S")]
    pub duration: Option<f64>,
    /// Write history.csv, events.csv and summary.json into this folder (the files of an
    /// earlier run there are replaced).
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

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FormulaArg {
    /// γ = 1 − 2Mb²/I_o (angular momentum; the corrected Eq. 9).
    Momentum,
    /// The paper's Eq. 9 as printed.
    Paper,
}

#[derive(Debug, Args)]
pub struct RestitutionArgs {
    /// Aspect ratios h/b: FROM:TO:STEP (inclusive), e.g. 2:12:0.5.
    #[arg(long, value_name = "FROM:TO:STEP")]
    pub aspect: String,
    /// Weight ratios W/P (deck weight over one column's weight), comma-separated
    /// (`--mass-ratio` is an older name).
    #[arg(long, value_name = "LIST", alias = "mass-ratio")]
    pub weight_ratio: String,
    /// Which formula.
    #[arg(long, value_enum, default_value = "momentum")]
    pub formula: FormulaArg,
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
}

/// The motion of a comparison: exactly one.
#[derive(Debug, Args)]
#[group(required = true, multiple = false)]
pub struct MotionArgs {
    /// A recorded accelerogram.
    #[arg(long, value_name = "FILE")]
    pub record: Option<PathBuf>,
    /// A synthetic Clough-Penzien motion (default duration 20 s); each --pga level sets its
    /// PGA, so the spec gives none.
    #[arg(long, value_name = "SEED[,,DURATION_S]", value_parser = parse_synthetic, allow_hyphen_values = true)]
    pub synthetic: Option<SyntheticSpec>,
}

#[derive(Debug, Args)]
pub struct CompareArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub motion: MotionArgs,
    #[command(flatten)]
    pub record: RecordArgs,
    /// The PGA levels [g], comma-separated, e.g. 0.2,0.34,0.5.
    #[arg(long, value_name = "LIST", value_parser = parse_pga_list, required = true, allow_hyphen_values = true)]
    pub pga: PgaList,
    #[command(flatten)]
    pub analysis: AnalysisArgs,
    /// Write table.csv, table.json and every run's files into this folder (the files and
    /// level folders of an earlier run there are replaced).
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
    /// Frequency parameters p = √(3g/4R) [rad/s]: FROM:TO:COUNT, evenly spaced, both included.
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

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PulseShapeArg {
    Sine,
    Cosine,
    Ricker,
}

#[derive(Debug, Args)]
pub struct OverturningSpectrumArgs {
    /// The pulse's shape.
    #[arg(long, value_enum)]
    pub pulse: PulseShapeArg,
    /// The block's frequency parameter p = √(3g/4R) [rad/s].
    #[arg(long, value_name = "P")]
    pub p: f64,
    /// ωp/p (ωp = 2π/T of the pulse): FROM:TO:COUNT, evenly spaced, both included.
    #[arg(long, value_name = "FROM:TO:COUNT")]
    pub ratio: String,
    /// The amplitude grid to scan, in units of g·tanα: FROM:TO:STEP, both included.
    #[arg(long, value_name = "FROM:TO:STEP")]
    pub amplitude: String,
    /// Each flip is bisected to this, in units of g·tanα (default 1e-4).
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

#[derive(Debug, Args)]
pub struct IdentifyArgs {
    #[command(subcommand)]
    pub what: IdentifyCommand,
}

#[derive(Debug, Subcommand)]
pub enum IdentifyCommand {
    /// Modal frequencies and damping ratios from the table (input) and deck (output)
    /// accelerations by a single-input single-output ARX model.
    Arx(ArxArgs),
    /// The coefficient of restitution from a free-rocking record (θ̇ or θ against time).
    Restitution(RestitutionIdArgs),
}

#[derive(Debug, Args)]
pub struct ArxArgs {
    /// The input signal: the table's acceleration (a record file in any accepted format).
    #[arg(long, value_name = "FILE", requires = "output", conflicts_with = "columns")]
    pub input: Option<PathBuf>,
    /// The output signal: the deck's absolute acceleration (a record file).
    #[arg(long, value_name = "FILE", requires = "input")]
    pub output: Option<PathBuf>,
    /// Both signals from one CSV file with named columns: FILE:TIME,INPUT,OUTPUT.
    #[arg(long, value_name = "FILE:t,table,deck", required_unless_present = "input")]
    pub columns: Option<String>,
    /// The orders NA,NB of the model, or `auto` (by MDL, with the table of candidates).
    #[arg(long, value_name = "NA,NB|auto", default_value = "auto")]
    pub order: String,
    /// The largest NA tried by `--order auto`.
    #[arg(long, value_name = "N", default_value_t = 20)]
    pub max_order: usize,
    /// The input delay NK [samples].
    #[arg(long, value_name = "NK", default_value_t = 0)]
    pub delay: usize,
    /// The records' format (default: detected from the content).
    #[arg(long, value_name = "F", value_parser = parse_format)]
    pub format: Option<rocking_io::records::Format>,
    /// The records' units when the files do not state them: g, m/s2 or cm/s2.
    #[arg(long, value_name = "U", value_parser = parse_units)]
    pub units: Option<rocking_io::records::Units>,
    /// The records' time step [s], for files of values without a time column.
    #[arg(long, value_name = "S")]
    pub dt_record: Option<f64>,
    /// Bring signals of different time steps or lengths to the finer step over their
    /// common duration (linear interpolation).
    #[arg(long)]
    pub resample: bool,
    /// Low-pass both signals (Butterworth, order 4) at this cut-off before the fit [Hz].
    #[arg(long, value_name = "HZ")]
    pub low_pass: Option<f64>,
    /// Keep one sample in N after the low-pass (requires --low-pass).
    #[arg(long, value_name = "N", requires = "low_pass")]
    pub decimate: Option<usize>,
    /// Also fit sliding windows of S seconds (half overlap) and write them to --window-out.
    #[arg(long, value_name = "S", requires = "window_out")]
    pub window: Option<f64>,
    /// The CSV file of the sliding-window estimates.
    #[arg(long, value_name = "FILE.csv", requires = "window")]
    pub window_out: Option<PathBuf>,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum QuantityArg {
    /// Angular velocity [rad/s].
    #[value(name = "theta-dot")]
    ThetaDot,
    /// Rotation [rad].
    Theta,
}

#[derive(Debug, Args)]
pub struct RestitutionIdArgs {
    /// The free-rocking record: a CSV file with named columns (e.g. history.csv).
    #[arg(long, value_name = "FILE")]
    pub input: PathBuf,
    /// The time and value columns (default t_s,theta_dot_rad_s, as in history.csv).
    #[arg(long, value_name = "TIME,VALUE", default_value = "t_s,theta_dot_rad_s")]
    pub columns: String,
    /// What the value column holds (default: theta-dot, or theta for a column named theta…
    /// without `dot`).
    #[arg(long, value_enum)]
    pub quantity: Option<QuantityArg>,
    /// A model whose γ is shown for comparison.
    #[arg(long, value_name = "NAME", conflicts_with = "model")]
    pub preset: Option<String>,
    /// A model file whose γ is shown for comparison.
    #[arg(long, value_name = "MODEL.toml")]
    pub model: Option<PathBuf>,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Args)]
pub struct CalibrateArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// The identified horizontal frequency: sets the column stiffness so that Eq. 2 gives it [Hz].
    #[arg(long, value_name = "HZ")]
    pub frequency: Option<f64>,
    /// The identified damping ratio of the sticking (horizontal) mode, e.g. 0.0196.
    #[arg(long, value_name = "RATIO")]
    pub damping: Option<f64>,
    /// The measured coefficient of restitution, in (0, 1].
    #[arg(long, value_name = "VALUE")]
    pub restitution: Option<f64>,
    /// Write the model file here (default: print it).
    #[arg(long, value_name = "MODEL.toml")]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct ScaleArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Length scale model/prototype, a number or a fraction (1/50).
    #[arg(long, value_name = "L", value_parser = parse_ratio)]
    pub length_scale: f64,
    /// Acceleration scale model/prototype (default 1: the same g).
    #[arg(long, value_name = "A", value_parser = parse_ratio, default_value = "1")]
    pub acceleration_scale: f64,
    /// The model's column material: Young's modulus [Pa] and density [kg/m^3].
    #[arg(long, value_name = "E_PA,RHO_KG_M3", value_parser = parse_material, requires = "prototype_material")]
    pub model_material: Option<(f64, f64)>,
    /// The prototype's column material: Young's modulus [Pa] and density [kg/m^3].
    #[arg(long, value_name = "E_PA,RHO_KG_M3", value_parser = parse_material, requires = "model_material")]
    pub prototype_material: Option<(f64, f64)>,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Write the scaled model file here.
    #[arg(long, value_name = "MODEL.toml")]
    pub out: Option<PathBuf>,
}

fn parse_ratio(s: &str) -> Result<f64, String> {
    let v = match s.split_once('/') {
        Some((a, b)) => {
            let n = numbers(a, "a number or a fraction such as 1/50")?;
            let d = numbers(b, "a number or a fraction such as 1/50")?;
            n[0] / d[0]
        }
        None => numbers(s, "a number or a fraction such as 1/50")?[0],
    };
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(format!("`{s}`: expected a finite scale > 0"))
    }
}

fn parse_material(s: &str) -> Result<(f64, f64), String> {
    let v = numbers(s, "E_PA,RHO_KG_M3")?;
    if v.len() != 2 || v.iter().any(|x| *x <= 0.0) {
        return Err(format!("`{s}`: expected E_PA,RHO_KG_M3, two numbers > 0"));
    }
    Ok((v[0], v[1]))
}
