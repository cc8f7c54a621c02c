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
    /// Overturning angle: alpha (centre of mass over the pivot; default) or theta-cr.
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
