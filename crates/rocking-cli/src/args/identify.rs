//! Identification from measurements, calibration and similitude.

use super::*;
use clap::{Args, Subcommand};
use rocking::identify::Signal;
use std::path::PathBuf;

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
    /// How the two record files are read where they do not say.
    #[command(flatten)]
    pub file: RecordFileArgs,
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

#[derive(Debug, Args)]
pub struct RestitutionIdArgs {
    /// The free-rocking record: a CSV file with named columns (e.g. history.csv).
    #[arg(long, value_name = "FILE")]
    pub input: PathBuf,
    /// The time and value columns (default t_s,theta_dot_rad_s, as in history.csv).
    #[arg(long, value_name = "TIME,VALUE", default_value = "t_s,theta_dot_rad_s")]
    pub columns: String,
    /// What the value column holds: theta-dot (angular velocity [rad/s]) or theta
    /// (rotation [rad]); default theta-dot, or theta for a column named theta… without `dot`.
    #[arg(long, value_parser = named(&Signal::ALL, Signal::name))]
    pub quantity: Option<Signal>,
    /// The ground acceleration column (default ground_accel_g, read when the file has it;
    /// a column named here must be there): a ground that moves is a forced record, not
    /// free rocking, and is warned of.
    #[arg(long, value_name = "COLUMN")]
    pub ground: Option<String>,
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
    /// The model's column material: Young's modulus [Pa] and density [kg/m^3]. The
    /// prototype's is --prototype-material, or else the model file's structure.material
    /// (the paper's presets carry theirs, Table I).
    #[arg(long, value_name = "E_PA,RHO_KG_M3", value_parser = parse_material)]
    pub model_material: Option<(f64, f64)>,
    /// The prototype's column material: Young's modulus [Pa] and density [kg/m^3]
    /// (default: the model file's structure.material).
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
