//! `rocking scale`: the scale factors of similitude, the scaled model and its distortions.

use crate::args::ScaleArgs;
use crate::commands::calibrate::write_model;
use crate::commands::identify::emit;
use crate::error::bad;
use crate::model_source;
use anyhow::{Context, Result};
use rocking::model::Structure;
use rocking::similitude::{pi_groups, scale_frame, Materials, Scaled};
use rocking_io::model_file::ModelFile;
use serde_json::{json, Value};
use std::fmt::Write as _;

/// Prints the similitude factors, the scaled A-frame and its distortions (text or JSON), and
/// writes the scaled model to `--out`, its time step scaled by the time factor.
pub fn run(a: &ScaleArgs) -> Result<()> {
    let (m, name) = model_source::load(&a.model)?;
    let Structure::AFrame(frame) = &m.structure else {
        return Err(bad(format!("{name}: `rocking scale` applies to an A-frame")));
    };
    let materials = match (a.prototype_material, a.model_material) {
        (Some(p), Some(q)) => Some(Materials { prototype: p, model: q }),
        _ => None,
    };
    let s = scale_frame(frame, a.length_scale, a.acceleration_scale, materials).context("rocking scale")?;
    let mut scaled = m.clone();
    scaled.structure = Structure::AFrame(s.model.clone());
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
                s.scales.length, s.scales.acceleration, s.scales.stress
            ),
            format!(
                "(time {}, force {}, stiffness {}); dt {} -> {} s.",
                s.factors.time, s.factors.force, s.factors.stiffness, m.analysis.dt, scaled.analysis.dt
            ),
        ];
        for d in &s.distortions {
            comment.push(format!(
                "Distortion: {} {} (similitude requires {}): {}",
                d.quantity, d.model, d.required, d.effect
            ));
        }
        write_model(&scaled, &comment, Some(out))?;
    }
    Ok(())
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
        s.scales.length, s.scales.acceleration, s.scales.stress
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
        let _ = writeln!(o, "  {q:<13} {v:.6e}  (1/{:.4})", 1.0 / v);
    }
    let m = &s.model;
    let _ = writeln!(
        o,
        "model: h = {} m, b = {} m, W = {:.6e} N, P = {:.6e} N, k = {} N/m",
        m.height,
        m.half_width,
        m.deck_weight,
        m.column_weight,
        m.column_stiffness.map(|k| format!("{k:.6e}")).unwrap_or("rigid".into())
    );
    if s.distortions.is_empty() {
        let _ = writeln!(o, "no distortion: the model is exactly similar");
    }
    for d in &s.distortions {
        let _ = writeln!(
            o,
            "distortion: {}: prototype {:.6e}, model {:.6e}, required {:.6e}",
            d.quantity, d.prototype, d.model, d.required
        );
        let _ = writeln!(o, "  effect: {}", d.effect);
    }
    o
}
