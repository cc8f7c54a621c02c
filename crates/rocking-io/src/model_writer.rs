//! Writes a model as a TOML model file (the layout of [`crate::presets`]), with a comment
//! at the top saying where it comes from and what was changed; [`crate::model_file`]
//! reads it back to the same model. Numbers are written as a person would
//! ([`crate::decimal::written`]: `8.0`, `9.81`, `1.12e8`).

use crate::decimal::written;
use crate::model_file::ModelFile;
use rocking::model::{Restitution, Structure};
use std::fmt::Write as _;

/// The model file text of `m`, headed by `comment` (each line prefixed with `# `).
pub fn model_toml(m: &ModelFile, comment: &[String]) -> String {
    let mut s = String::new();
    for line in comment {
        let _ = writeln!(s, "# {line}");
    }
    s.push_str("# SI units.\n\n[structure]\n");
    structure(&mut s, m);
    analysis(&mut s, m);
    s
}

/// The column at which a line's comment starts, as in the presets.
const COMMENT_COLUMN: usize = 28;

/// `key = value`, then `# comment` at [`COMMENT_COLUMN`] (one space after a longer value).
fn line(s: &mut String, key: &str, value: &str, comment: &str) {
    let text = format!("{key} = {value}");
    if comment.is_empty() {
        let _ = writeln!(s, "{text}");
    } else {
        let pad = COMMENT_COLUMN.saturating_sub(text.len()).max(1);
        let _ = writeln!(s, "{text}{:pad$}# {comment}", "");
    }
}

/// `key = x` with `x` as [`written`], then its comment.
fn number(s: &mut String, key: &str, x: f64, comment: &str) {
    line(s, key, &written(x), comment);
}

fn structure(s: &mut String, m: &ModelFile) {
    match &m.structure {
        Structure::AFrame(f) => {
            line(s, "type", "\"a-frame\"", "");
            number(s, "height", f.height, "h [m]");
            number(s, "half_width", f.half_width, "b [m]");
            number(s, "deck_weight", f.deck_weight, "W [N]");
            number(s, "column_weight", f.column_weight, "P [N], one column");
            if let Some(k) = f.column_stiffness {
                number(s, "column_stiffness", k, "k = EA/R [N/m], one column");
            }
            if let Some(p) = f.column_capacity {
                number(s, "column_capacity", p, "P_cr [N], one column");
            }
            if let Some(mat) = &m.material {
                let value = format!(
                    "{{ youngs_modulus = {}, density = {} }}",
                    written(mat.youngs_modulus),
                    written(mat.density)
                );
                line(s, "material", &value, "E [Pa], rho [kg/m^3] of the columns");
            }
        }
        Structure::Block(b) => {
            line(s, "type", "\"block\"", "");
            number(s, "mass", b.mass, "[kg]");
            number(s, "half_width", b.half_width, "[m]");
            number(s, "half_height", b.half_height, "[m]");
        }
    }
}

fn analysis(s: &mut String, m: &ModelFile) {
    let a = &m.analysis;
    s.push_str("\n[analysis]\n");
    line(s, "kind", &format!("\"{}\"", a.kind.name()), "");
    line(s, "law", &format!("\"{}\"", a.law.name()), "");
    match a.restitution {
        Restitution::Momentum => line(s, "restitution", "\"momentum\"", ""),
        Restitution::Paper => line(s, "restitution", "\"paper\"", ""),
        Restitution::Value(v) => number(s, "restitution", v, ""),
    }
    line(s, "overturn_angle", &format!("\"{}\"", a.overturn_angle.name()), "");
    // A model without a dt leaves the step to each run (the automatic step).
    match &m.dt {
        Some(_) => number(s, "dt", a.dt, "[s]"),
        None => s.push_str("# dt: none, each run chooses its time step\n"),
    }
    number(s, "gravity", m.structure.gravity(), "g [m/s^2]");
    let d = &a.damping;
    let _ = writeln!(
        s,
        "damping = {{ sticking_horizontal = {}, sticking_vertical = {}, rocking_axial = {} }}",
        written(d.sticking_horizontal),
        written(d.sticking_vertical),
        written(d.rocking_axial)
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model_file::parse_model;
    use crate::presets;

    #[test]
    fn every_preset_reads_back_the_same() {
        for name in presets::names() {
            let m = presets::preset(name).unwrap();
            let text = model_toml(&m, &["test".to_string()]);
            assert_eq!(parse_model(&text, "x.toml").unwrap(), m, "{name}\n{text}");
        }
    }
}
