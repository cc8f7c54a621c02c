//! `rocking calibrate`: a model file whose Eq. 2 frequency, sticking damping and restitution
//! are the identified ones, with a comment saying what was changed and from what.

use crate::args::CalibrateArgs;
use crate::commands::identify::{emit, gamma_of};
use crate::error::bad;
use crate::model_source;
use crate::outdir::write_atomically;
use anyhow::{Context, Result};
use rocking::calibrate::stiffness_for_frequency;
use rocking::model::{Restitution, Structure};
use rocking_io::decimal::written;
use rocking_io::model_file::ModelFile;
use rocking_io::model_writer::model_toml;
use std::f64::consts::PI;
use std::io::Write;
use std::path::Path;

/// Writes the model with the identified Eq. 2 frequency, sticking damping and/or restitution
/// (to `--out` or stdout) after checking it compiles; refuses a call that changes nothing.
pub fn run(a: &CalibrateArgs) -> Result<()> {
    let (mut m, name) = model_source::load(&a.model)?;
    if a.frequency.is_none() && a.damping.is_none() && a.restitution.is_none() {
        return Err(bad(
            "nothing to calibrate: give --frequency, --damping and/or --restitution",
        ));
    }
    let mut changes = vec![format!("Calibrated from {name} by `rocking calibrate`:")];
    if let Some(f) = a.frequency {
        changes.push(frequency(&mut m, f)?);
    }
    if let Some(z) = a.damping {
        let old = m.analysis.damping.sticking_horizontal;
        m.analysis.damping.sticking_horizontal = z;
        m.analysis.damping.validate().context("--damping")?;
        changes.push(format!(
            "damping.sticking_horizontal {} -> {} (identified)",
            written(old),
            written(z)
        ));
    }
    if let Some(r) = a.restitution {
        let old = gamma_of(&m.structure, m.analysis.restitution);
        let was = restitution_name(m.analysis.restitution);
        m.analysis.restitution = Restitution::value(r).context("--restitution")?;
        changes.push(format!("restitution {was} (γ = {old:.6}) -> {} (measured)", written(r)));
    }
    rocking::dynamics::System::new(&m.structure, &m.analysis).context("the calibrated model")?;
    write_model(&m, &changes, a.out.as_deref())
}

fn frequency(m: &mut ModelFile, f: f64) -> Result<String> {
    let Structure::AFrame(frame) = &mut m.structure else {
        return Err(bad(
            "--frequency applies to an A-frame (a block has no column stiffness)",
        ));
    };
    let old_k = frame.column_stiffness;
    let old_f = frame.omega1().map(|w| w / (2.0 * PI));
    let k = stiffness_for_frequency(frame, f).context("--frequency")?;
    frame.column_stiffness = Some(k);
    Ok(match (old_k, old_f) {
        (Some(k0), Some(f0)) => {
            format!(
                "column_stiffness {} -> {} N/m (Eq. 2 f1 {f0:.6} Hz -> {} Hz, identified)",
                written(k0),
                written(k),
                written(f)
            )
        }
        _ => format!(
            "column_stiffness (rigid) -> {} N/m (Eq. 2 f1 {} Hz, identified)",
            written(k),
            written(f)
        ),
    })
}

fn restitution_name(r: Restitution) -> String {
    match r {
        Restitution::Momentum => "momentum".into(),
        Restitution::Paper => "paper".into(),
        Restitution::Value(v) => written(v),
    }
}

/// Prints the model file, or writes it (complete or not at all) to `out`.
pub fn write_model(m: &ModelFile, comment: &[String], out: Option<&Path>) -> Result<()> {
    let text = model_toml(m, comment);
    match out {
        Some(p) => {
            write_atomically(p, |w| w.write_all(text.as_bytes()))?;
            eprintln!("wrote {}", p.display());
        }
        None => emit(&text)?,
    }
    Ok(())
}
