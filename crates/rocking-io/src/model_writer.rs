//! Writes a model as a TOML model file (the layout of [`crate::presets`]), with a comment
//! at the top saying where it comes from and what was changed; [`crate::model_file`]
//! reads it back to the same model.

use crate::model_file::ModelFile;
use rocking::model::{Kind, Restitution, Structure};
use std::fmt::Write as _;

/// The model file text of `m`, headed by `comment` (each line prefixed with `# `).
pub fn model_toml(m: &ModelFile, comment: &[String]) -> String {
    let mut s = String::new();
    for line in comment {
        let _ = writeln!(s, "# {line}");
    }
    s.push_str("# SI units.\n\n[structure]\n");
    structure(&mut s, &m.structure);
    analysis(&mut s, m);
    s
}

fn structure(s: &mut String, st: &Structure) {
    match st {
        Structure::AFrame(f) => {
            let _ = writeln!(s, "type = \"a-frame\"");
            let _ = writeln!(s, "height = {:e}              # h [m]", f.height);
            let _ = writeln!(s, "half_width = {:e}          # b [m]", f.half_width);
            let _ = writeln!(s, "deck_weight = {:e}         # W [N]", f.deck_weight);
            let _ = writeln!(s, "column_weight = {:e}       # P [N], one column", f.column_weight);
            if let Some(k) = f.column_stiffness {
                let _ = writeln!(s, "column_stiffness = {k:e}    # k = EA/R [N/m], one column");
            }
            if let Some(p) = f.column_capacity {
                let _ = writeln!(s, "column_capacity = {p:e}     # P_cr [N], one column");
            }
        }
        Structure::Block(b) => {
            let _ = writeln!(s, "type = \"block\"");
            let _ = writeln!(s, "mass = {:e}                # [kg]", b.mass);
            let _ = writeln!(s, "half_width = {:e}          # [m]", b.half_width);
            let _ = writeln!(s, "half_height = {:e}         # [m]", b.half_height);
        }
    }
}

fn analysis(s: &mut String, m: &ModelFile) {
    let a = &m.analysis;
    s.push_str("\n[analysis]\n");
    let kind = match a.kind {
        Kind::Flexible => "flexible",
        Kind::Rigid => "rigid",
        Kind::Fixed => "fixed",
    };
    let _ = writeln!(s, "kind = \"{kind}\"");
    let _ = writeln!(s, "law = \"{}\"", a.law.name());
    match a.restitution {
        Restitution::Momentum => s.push_str("restitution = \"momentum\"\n"),
        Restitution::Paper => s.push_str("restitution = \"paper\"\n"),
        Restitution::Value(v) => {
            let _ = writeln!(s, "restitution = {v:e}");
        }
    }
    let _ = writeln!(s, "overturn_angle = \"{}\"", a.overturn_angle.name());
    // A model without a dt leaves the step to each run (the automatic step).
    match &m.dt {
        Some(_) => {
            let _ = writeln!(s, "dt = {:e}                  # [s]", a.dt);
        }
        None => s.push_str("# dt: none, each run chooses its time step\n"),
    }
    let _ = writeln!(s, "gravity = {:e}             # g [m/s^2]", m.structure.gravity());
    let d = &a.damping;
    let _ = writeln!(
        s,
        "damping = {{ sticking_horizontal = {:e}, sticking_vertical = {:e}, rocking_axial = {:e} }}",
        d.sticking_horizontal, d.sticking_vertical, d.rocking_axial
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
