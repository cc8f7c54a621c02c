//! Loads the model (preset or file) and applies the command-line overrides.

use crate::args::{AnalysisArgs, ModelArgs};
use crate::error::bad;
use anyhow::Result;
use rocking::model::{static_load, ParseRestitutionError, Restitution, Structure};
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
    warn_if_columns_shorten(&m, &shown);
    Ok((m, shown))
}

/// Warns on stderr when the columns shorten by more than 1 % of their length under the
/// static load (docs/model.md#static-checks; more than 10 % is refused by the reader).
fn warn_if_columns_shorten(m: &ModelFile, shown: &str) {
    if let Structure::AFrame(f) = &m.structure {
        if let Some(w) = static_load::shortening_warning(f) {
            eprintln!("warning: {shown}: {w}");
        }
    }
}

/// Applies `--kind`, `--law`, `--dt`, `--restitution`, `--overturn-angle`.
pub fn apply(m: &mut ModelFile, a: &AnalysisArgs) -> Result<()> {
    let an = &mut m.analysis;
    if let Some(k) = a.kind {
        an.kind = k;
    }
    if let Some(l) = a.law {
        an.law = l;
    }
    if let Some(dt) = a.dt {
        an.dt = dt;
    }
    if let Some(o) = a.overturn_angle {
        an.overturn_angle = o;
    }
    if let Some(r) = &a.restitution {
        an.restitution = match r.parse::<Restitution>() {
            Ok(r) => r,
            Err(ParseRestitutionError::OutOfRange(e)) => return Err(anyhow::Error::new(e).context("--restitution")),
            Err(e) => return Err(bad(format!("--restitution {e}"))),
        };
    }
    Ok(())
}
