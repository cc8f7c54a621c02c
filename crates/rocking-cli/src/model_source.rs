//! Loads the model (preset or file) and applies the command-line overrides.

use crate::args::{AnalysisArgs, KindArg, LawArg, ModelArgs, OverturnArg};
use crate::error::bad;
use anyhow::{Context, Result};
use rocking::model::{Kind, Law, OverturnAngle, Restitution};
use rocking_io::model_file::{read_model, ModelFile};
use rocking_io::presets;
use std::fs::File;
use std::io::BufReader;

/// The model and a name for it (the preset's name or the file's path).
pub fn load(args: &ModelArgs) -> Result<(ModelFile, String)> {
    if let Some(name) = &args.preset {
        let m = presets::preset(name).ok_or_else(|| {
            bad(format!(
                "unknown preset `{name}`: expected one of {}",
                presets::names().join(", ")
            ))
        })?;
        return Ok((m, name.clone()));
    }
    let path = args.model.as_ref().expect("clap requires a preset or a model file");
    let shown = path.display().to_string();
    let file = File::open(path).map_err(|e| bad(format!("{shown}: cannot open the model file: {e}")))?;
    let m = read_model(BufReader::new(file), &shown)?;
    Ok((m, shown))
}

/// Applies `--kind`, `--law`, `--dt`, `--restitution`, `--overturn-angle`.
pub fn apply(m: &mut ModelFile, a: &AnalysisArgs) -> Result<()> {
    let an = &mut m.analysis;
    if let Some(k) = a.kind {
        an.kind = match k {
            KindArg::Flexible => Kind::Flexible,
            KindArg::Rigid => Kind::Rigid,
            KindArg::Fixed => Kind::Fixed,
        };
    }
    if let Some(l) = a.law {
        an.law = match l {
            LawArg::Nonlinear => Law::Nonlinear,
            LawArg::Linear => Law::Linear,
            LawArg::Housner => Law::Housner,
        };
    }
    if let Some(dt) = a.dt {
        an.dt = dt;
    }
    if let Some(o) = a.overturn_angle {
        an.overturn_angle = match o {
            OverturnArg::Fall => OverturnAngle::Fall,
            OverturnArg::Alpha => OverturnAngle::Alpha,
            OverturnArg::ThetaCr => OverturnAngle::ThetaCr,
        };
    }
    if let Some(r) = &a.restitution {
        an.restitution = match r.as_str() {
            "momentum" => Restitution::Momentum,
            "paper" => Restitution::Paper,
            s => {
                let v: f64 = s.parse().map_err(|_| {
                    bad(format!(
                        "--restitution `{s}`: expected momentum, paper or a number in (0, 1]"
                    ))
                })?;
                Restitution::value(v).context("--restitution")?
            }
        };
    }
    Ok(())
}
