//! The model of each case of a sweep: the model file with the `[vary]` values and the kind
//! written into it, then read and validated like any model file, so that a varied value
//! out of range gets the same message as in a file, with the spec's line.
//!
//! A `[vary]` key is a numeric key of the model file: a `[structure]` key (`height`,
//! `half_width`, `deck_weight`, `column_weight`, `column_stiffness`, `youngs_modulus`,
//! `column_area`, `column_capacity`; `mass`, `half_height` of a block) or an `[analysis]`
//! key (`dt`, `gravity`, `restitution`, `damping.sticking_horizontal`,
//! `damping.sticking_vertical`, `damping.rocking_axial`), bare or with its table
//! (`structure.height`, `analysis.dt`).

use crate::model_file::{parse_model, ModelFile};
use crate::sweep_spec::{SpecError, SweepSpec};
use rocking::model::Kind;
use toml_edit::{value, DocumentMut};

const STRUCTURE_KEYS: [&str; 10] = [
    "height",
    "half_width",
    "deck_weight",
    "column_weight",
    "column_stiffness",
    "youngs_modulus",
    "column_area",
    "column_capacity",
    "mass",
    "half_height",
];
const ANALYSIS_KEYS: [&str; 6] = [
    "dt",
    "gravity",
    "restitution",
    "damping.sticking_horizontal",
    "damping.sticking_vertical",
    "damping.rocking_axial",
];

/// The table path of a `[vary]` key: `["structure", "height"]`, `["analysis", "damping",
/// "rocking_axial"]`; `None` for a key that is not a numeric model key.
pub fn key_path(key: &str) -> Option<Vec<&str>> {
    let (table, rest) = match key.split_once('.') {
        Some(("structure", r)) if STRUCTURE_KEYS.contains(&r) => ("structure", r),
        Some(("analysis", r)) if ANALYSIS_KEYS.contains(&r) => ("analysis", r),
        _ if STRUCTURE_KEYS.contains(&key) => ("structure", key),
        _ if ANALYSIS_KEYS.contains(&key) => ("analysis", key),
        _ => return None,
    };
    let mut path = vec![table];
    path.extend(rest.split('.'));
    Some(path)
}

/// Checks every `[vary]` key of `spec`.
pub fn check_keys(spec: &SweepSpec) -> Result<(), SpecError> {
    for v in &spec.vary {
        if key_path(&v.key).is_none() {
            return Err(SpecError::NotVaried {
                file: spec.source.clone(),
                line: v.line,
                key: v.key.clone(),
                allowed: STRUCTURE_KEYS
                    .iter()
                    .chain(&ANALYSIS_KEYS)
                    .map(|k| (*k).to_string())
                    .collect(),
            });
        }
    }
    Ok(())
}

/// The model file `model_text` (named `model_name`) with `values` (one per `[vary]` key of
/// `spec`) and `kind` written into it, read and validated.
pub fn variant(
    spec: &SweepSpec,
    model_text: &str,
    model_name: &str,
    values: &[f64],
    kind: Option<Kind>,
) -> Result<ModelFile, SpecError> {
    check_keys(spec)?;
    let mut doc: DocumentMut = model_text
        .parse()
        .map_err(|e: toml_edit::TomlError| SpecError::Syntax {
            file: model_name.into(),
            line: None,
            message: e.to_string(),
        })?;
    for (v, &x) in spec.vary.iter().zip(values) {
        let path = key_path(&v.key).expect("checked");
        let mut item = doc.as_item_mut();
        for p in &path[..path.len() - 1] {
            item = &mut item[p];
        }
        item[path[path.len() - 1]] = value(x);
    }
    if let Some(k) = kind {
        doc["analysis"]["kind"] = value(k.name());
    }
    let shown: Vec<String> = spec
        .vary
        .iter()
        .zip(values)
        .map(|(v, x)| format!("{} = {x}", v.key))
        .collect();
    let what = match kind {
        Some(k) => format!(
            "{model_name} with kind = {}{}{}",
            k.name(),
            if shown.is_empty() { "" } else { ", " },
            shown.join(", ")
        ),
        None => format!("{model_name} with {}", shown.join(", ")),
    };
    parse_model(&doc.to_string(), &what).map_err(|e| {
        let line = e
            .key()
            .and_then(|k| {
                spec.vary
                    .iter()
                    .find(|v| key_path(&v.key).is_some_and(|p| p.join(".") == k))
            })
            .map_or(spec.vary.first().map_or(1, |v| v.line), |v| v.line);
        SpecError::Variant {
            file: spec.source.clone(),
            line,
            message: e.to_string(),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets::preset_toml;
    use crate::sweep_spec::parse_spec;
    use rocking::model::Structure;
    use std::path::Path;

    fn spec(vary: &str) -> SweepSpec {
        let text = format!("[model]\npreset = \"paper-model\"\n[vary]\n{vary}\n[[motion]]\npulse = \"sine\"\namplitude = 0.1\nperiod = 0.5\n");
        parse_spec(&text, "s.toml", Path::new(".")).unwrap()
    }

    #[test]
    fn values_reach_the_model() {
        let s = spec("half_width = [0.3]\nanalysis.dt = [1e-3]\ndamping.rocking_axial = [0.05]");
        let m = variant(
            &s,
            &preset_toml("paper-model").unwrap(),
            "paper-model",
            &[0.3, 1e-3, 0.05],
            Some(Kind::Rigid),
        )
        .unwrap();
        let Structure::AFrame(f) = &m.structure else { panic!() };
        assert_eq!(f.half_width, 0.3);
        assert_eq!(m.analysis.dt, 1e-3);
        assert_eq!(m.analysis.damping.rocking_axial, 0.05);
        assert_eq!(m.analysis.kind, Kind::Rigid);
    }

    #[test]
    fn a_bad_value_names_the_spec_line() {
        let s = spec("half_width = [-0.3]");
        let e = variant(&s, &preset_toml("paper-model").unwrap(), "paper-model", &[-0.3], None)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("s.toml:4: [vary]: ") && e.contains("structure.half_width = -0.3 is out of range"),
            "{e}"
        );
        let s = spec("width = [0.3]");
        let e = check_keys(&s).unwrap_err().to_string();
        assert!(e.starts_with("s.toml:4: [vary] width: not a numeric key"), "{e}");
    }
}
