//! `rocking scale`: the scale factors of similitude, the scaled model and its distortions.

use crate::args::ScaleArgs;
use crate::commands::calibrate::write_model;
use crate::commands::identify::emit;
use crate::error::bad;
use crate::model_source;
use anyhow::{Context, Result};
use rocking::model::Structure;
use rocking::similitude::{pi_groups, scale_frame, Materials, Scaled};
use rocking_io::decimal::{significant, written};
use rocking_io::model_file::{Material, ModelFile};
use serde_json::{json, Value};
use std::fmt::Write as _;

/// Prints the similitude factors, the scaled A-frame and its distortions (text or JSON), and
/// writes the scaled model to `--out`, its time step scaled by the time factor.
pub fn run(a: &ScaleArgs) -> Result<()> {
    let (m, name) = model_source::load(&a.model)?;
    let Structure::AFrame(frame) = &m.structure else {
        return Err(bad(format!("{name}: `rocking scale` applies to an A-frame")));
    };
    let materials = materials(a, &m, &name)?;
    let s = scale_frame(frame, a.length_scale, a.acceleration_scale, materials).context("rocking scale")?;
    let mut scaled = m.clone();
    scaled.structure = Structure::AFrame(s.model.clone());
    scaled.material = materials.map(|mat| Material {
        youngs_modulus: mat.model.0,
        density: mat.model.1,
    });
    scaled.analysis.dt = m.analysis.dt * s.factors.time;
    if a.json {
        emit(&(serde_json::to_string_pretty(&scale_json(&s, &scaled))? + "\n"))?;
    } else {
        emit(&scale_text(&s, &name))?;
    }
    if let Some(out) = &a.out {
        let mut comment = vec![
            format!(
                "Scaled from {name} by `rocking scale`: length scale {}, acceleration scale {}, stress scale {}",
                written(s.scales.length),
                written(s.scales.acceleration),
                written(s.scales.stress)
            ),
            format!(
                "(time {}, force {}, stiffness {}){}.",
                written(s.factors.time),
                written(s.factors.force),
                written(s.factors.stiffness),
                dt_comment(&m, &scaled)
            ),
        ];
        for d in &s.distortions {
            comment.push(format!(
                "Distortion: {} {} (similitude requires {}): {}",
                d.quantity,
                written(d.model),
                written(d.required),
                d.effect
            ));
        }
        write_model(&scaled, &comment, Some(out))?;
    }
    Ok(())
}

/// `; dt A -> B s` for a model that gives a dt, nothing for one left to each run.
fn dt_comment(m: &ModelFile, scaled: &ModelFile) -> String {
    match m.dt {
        Some(_) => format!("; dt {} -> {} s", written(m.analysis.dt), written(scaled.analysis.dt)),
        None => String::new(),
    }
}

/// The materials of the similitude: the model's from `--model-material`, the prototype's
/// from `--prototype-material` or else the model file's `structure.material`.
fn materials(a: &ScaleArgs, m: &ModelFile, name: &str) -> Result<Option<Materials>> {
    let from_file = m.material.map(|mat| (mat.youngs_modulus, mat.density));
    match (a.model_material, a.prototype_material.or(from_file)) {
        (Some(model), Some(prototype)) => Ok(Some(Materials { prototype, model })),
        (Some(_), None) => Err(bad(format!(
            "--model-material needs the prototype's material: {name} gives no \
             structure.material; give --prototype-material E_PA,RHO_KG_M3 \
             (or material = {{ youngs_modulus, density }} in the model file's [structure])"
        ))),
        (None, _) => Ok(None),
    }
}

fn scale_json(s: &Scaled, model: &ModelFile) -> Value {
    let f = &s.factors;
    let Structure::AFrame(fr) = &model.structure else {
        unreachable!("scaled an A-frame")
    };
    json!({
        "scales": { "length": s.scales.length, "acceleration": s.scales.acceleration, "stress": s.scales.stress },
        "factors": {
            "length": f.length, "time": f.time, "frequency": f.frequency, "velocity": f.velocity,
            "acceleration": f.acceleration, "force": f.force, "mass": f.mass, "stiffness": f.stiffness,
            "stress": f.stress, "area": f.area, "density": f.density,
        },
        "model": {
            "height_m": fr.height, "half_width_m": fr.half_width, "deck_weight_n": fr.deck_weight,
            "column_weight_n": fr.column_weight, "column_stiffness_n_m": fr.column_stiffness,
            "column_capacity_n": fr.column_capacity, "gravity_m_s2": fr.gravity, "dt_s": model.analysis.dt,
            "f1_hz": fr.omega1().map(|w| w / std::f64::consts::TAU),
        },
        "distortions": s.distortions.iter().map(|d| json!({
            "quantity": d.quantity, "prototype": d.prototype, "model": d.model,
            "required": d.required, "effect": d.effect,
        })).collect::<Vec<_>>(),
        "pi_groups": pi_groups().iter().map(|g| json!({
            "variable": g.variable.symbol,
            "exponents_h_g_e": g.exponents,
        })).collect::<Vec<_>>(),
    })
}

fn scale_text(s: &Scaled, name: &str) -> String {
    let mut o = String::new();
    let f = &s.factors;
    let _ = writeln!(
        o,
        "{name} scaled: length {}, acceleration {}, stress {}",
        written(s.scales.length),
        written(s.scales.acceleration),
        written(s.scales.stress)
    );
    let _ = writeln!(o, "Π groups (q / h^a g^b E^c; each the same in model and prototype):");
    for g in pi_groups() {
        let [a, b, c] = g.exponents;
        let _ = writeln!(
            o,
            "  {:<4} {:<24} a = {a:>4}, b = {b:>4}, c = {c:>4}",
            g.variable.symbol, g.variable.name
        );
    }
    let _ = writeln!(o, "scale factors (model/prototype):");
    for (q, v) in [
        ("length", f.length),
        ("time", f.time),
        ("frequency", f.frequency),
        ("velocity", f.velocity),
        ("acceleration", f.acceleration),
        ("force", f.force),
        ("mass", f.mass),
        ("stiffness", f.stiffness),
        ("stress", f.stress),
        ("area", f.area),
        ("density", f.density),
    ] {
        let _ = writeln!(
            o,
            "  {q:<13} {:<12}  (1/{})",
            significant(v, 7),
            significant(1.0 / v, 7)
        );
    }
    let m = &s.model;
    let _ = writeln!(
        o,
        "model: h = {} m, b = {} m, W = {} N, P = {} N, k = {} N/m",
        written(m.height),
        written(m.half_width),
        significant(m.deck_weight, 7),
        significant(m.column_weight, 7),
        m.column_stiffness.map(|k| significant(k, 7)).unwrap_or("rigid".into())
    );
    if s.distortions.is_empty() {
        let _ = writeln!(o, "no distortion: the model is exactly similar");
    }
    for d in &s.distortions {
        let _ = writeln!(
            o,
            "distortion: {}: prototype {}, model {}, required {}",
            d.quantity,
            significant(d.prototype, 7),
            significant(d.model, 7),
            significant(d.required, 7)
        );
        let _ = writeln!(o, "  effect: {}", d.effect);
    }
    o
}
