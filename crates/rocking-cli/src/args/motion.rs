//! The excitation of a run and how a record is read and played.

use clap::Args;
use std::path::PathBuf;

/// The horizontal excitation of a run: exactly one, or none with a vertical motion alone.
#[derive(Debug, Args)]
#[group(required = false, multiple = false)]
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

/// What a record file may not state itself: its format, units and time step (the options
/// every command that reads records takes).
#[derive(Debug, Args)]
pub struct RecordFileArgs {
    /// The record's format (default: detected from the content).
    #[arg(long, value_name = "F", value_parser = parse_format)]
    pub format: Option<rocking_io::records::Format>,
    /// The record's units when the file does not state them: g, m/s2 or cm/s2.
    #[arg(long, value_name = "U", value_parser = parse_units)]
    pub units: Option<rocking_io::records::Units>,
    /// The record's time step [s], for files of values without a time column.
    #[arg(long, value_name = "S")]
    pub dt_record: Option<f64>,
}

impl RecordFileArgs {
    /// The reader's options these give (the rest at their defaults).
    pub fn read_options(&self) -> rocking_io::records::ReadOptions {
        rocking_io::records::ReadOptions {
            format: self.format,
            units: self.units,
            dt: self.dt_record,
            ..rocking_io::records::ReadOptions::default()
        }
    }
}

/// Where a record comes from and how it is played.
#[derive(Debug, Args)]
pub struct RecordArgs {
    #[command(flatten)]
    pub file: RecordFileArgs,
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

pub(crate) fn parse_synthetic(s: &str) -> Result<SyntheticSpec, String> {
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

pub(crate) fn parse_format(s: &str) -> Result<rocking_io::records::Format, String> {
    s.parse().map_err(|e: rocking_io::records::UnknownName| e.to_string())
}

pub(crate) fn parse_units(s: &str) -> Result<rocking_io::records::Units, String> {
    s.parse().map_err(|e: rocking_io::records::UnknownName| e.to_string())
}

/// PGA levels [g].
#[derive(Debug, Clone, PartialEq)]
pub struct PgaList(pub Vec<f64>);

pub(crate) fn parse_pga_list(s: &str) -> Result<PgaList, String> {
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

pub(crate) fn numbers(s: &str, what: &str) -> Result<Vec<f64>, String> {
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

pub(crate) fn parse_harmonic(s: &str) -> Result<HarmonicSpec, String> {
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

pub(crate) fn parse_pulse(s: &str) -> Result<PulseSpec, String> {
    use rocking::excitation::PulseShape;
    let (shape, rest) = s.split_once(',').ok_or("expected sine|cosine|ricker,AMP_G,PERIOD_S")?;
    let shape = shape.trim().parse::<PulseShape>().map_err(|e| e.to_string())?;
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
