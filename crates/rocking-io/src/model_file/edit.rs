//! A model with some of its keys changed, as a program (the Python package's
//! `Model.with_`) changes them: the model written as a model file
//! ([`crate::model_writer`]), the keys set in it, and the text read again, so that a
//! changed model is checked exactly as a file with those values would be.

use toml_edit::{DocumentMut, InlineTable, Item, Table, Value};

use super::schema::{AFRAME_KEYS, ANALYSIS_KEYS, BLOCK_KEYS};
use super::{parse_model, ModelFile, ModelFileError};
use crate::model_writer::model_toml;

/// A value given to a key.
#[derive(Debug, Clone, PartialEq)]
pub enum KeyValue {
    /// A number (SI units, those of the key).
    Number(f64),
    /// A name (`kind = "rigid"`, `restitution = "paper"`).
    Text(String),
    /// A table of numbers (`damping`, `material`).
    Table(Vec<(String, f64)>),
    /// The key removed (an optional key: `column_capacity`, `column_stiffness`, `material`).
    Absent,
}

/// The keys of the column stiffness's two ways of being given: setting one way removes
/// the other.
const BY_MODULUS: [&str; 2] = ["youngs_modulus", "column_area"];

/// Every key a change may name, in the order they are listed in messages.
fn known_keys() -> Vec<&'static str> {
    let mut keys: Vec<&'static str> = vec!["type"];
    for k in AFRAME_KEYS.iter().chain(BLOCK_KEYS.iter()) {
        if !keys.contains(&k.name) {
            keys.push(k.name);
        }
    }
    keys.push("material");
    keys.extend(ANALYSIS_KEYS);
    keys
}

/// `m` with `changes` applied, in order, each key of `[structure]` or `[analysis]` by its
/// name alone (`height`, `damping`); checked as a model file named `source` would be. An
/// error names `source` and the key, without a line (there is no file).
pub fn with_keys(m: &ModelFile, source: &str, changes: &[(String, KeyValue)]) -> Result<ModelFile, ModelFileError> {
    let mut doc: DocumentMut = model_toml(m, &[]).parse().expect("a written model file is TOML");
    let known = known_keys();
    for (key, value) in changes {
        if !known.contains(&key.as_str()) {
            let message = format!("unknown key `{key}` (expected one of: {})", known.join(", "));
            return Err(ModelFileError::new(source, None, Some(key), message));
        }
        let table = if ANALYSIS_KEYS.contains(&key.as_str()) {
            "analysis"
        } else {
            "structure"
        };
        set(&mut doc, table, key, value);
    }
    let text = doc.to_string();
    let mut read =
        parse_model(&text, source).map_err(|e| ModelFileError::new(source, None, e.key(), e.message().to_string()))?;
    // The step stays the one the model had, given where it was given.
    if read.dt.is_some() && m.dt.is_some() && !changes.iter().any(|(k, _)| k == "dt") {
        read.dt.clone_from(&m.dt);
    }
    Ok(read)
}

/// Sets (or removes) `table.key`; a column stiffness given one way removes the other way.
fn set(doc: &mut DocumentMut, table: &str, key: &str, value: &KeyValue) {
    let t: &mut Table = doc[table].as_table_mut().expect("the writer writes both tables");
    if key == "column_stiffness" {
        for k in BY_MODULUS {
            t.remove(k);
        }
    } else if BY_MODULUS.contains(&key) {
        t.remove("column_stiffness");
    }
    match value {
        KeyValue::Absent => {
            t.remove(key);
        }
        KeyValue::Number(x) => t[key] = Item::Value(Value::from(*x)),
        KeyValue::Text(s) => t[key] = Item::Value(Value::from(s.as_str())),
        KeyValue::Table(entries) => {
            let mut inline = InlineTable::new();
            for (k, x) in entries {
                inline.insert(k, Value::from(*x));
            }
            t[key] = Item::Value(Value::InlineTable(inline));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets::preset;

    #[test]
    fn a_changed_key_is_read_as_a_file_would_be() {
        let m = preset("paper-model").unwrap();
        let changes = [
            ("height".to_string(), KeyValue::Number(3.0)),
            ("column_capacity".to_string(), KeyValue::Absent),
            ("kind".to_string(), KeyValue::Text("rigid".into())),
            (
                "damping".to_string(),
                KeyValue::Table(vec![("sticking_horizontal".into(), 0.05)]),
            ),
        ];
        let c = with_keys(&m, "with_()", &changes).unwrap();
        let rocking::model::Structure::AFrame(f) = &c.structure else {
            panic!()
        };
        assert_eq!(f.height, 3.0);
        assert_eq!(f.column_capacity, None);
        assert_eq!(c.analysis.kind, rocking::model::Kind::Rigid);
        assert_eq!(c.analysis.damping.sticking_horizontal, 0.05);
        assert_eq!(c.analysis.damping.rocking_axial, 0.0);
    }

    #[test]
    fn the_stiffness_given_by_modulus_replaces_the_stiffness() {
        let m = preset("paper-model").unwrap();
        // Table I: E = 203 GPa, A = 0.00111 m², R = √(2² + 0.2²): k = EA/R = 1.121e8 N/m.
        let changes = [
            ("youngs_modulus".to_string(), KeyValue::Number(203e9)),
            ("column_area".to_string(), KeyValue::Number(0.00111)),
        ];
        let c = with_keys(&m, "with_()", &changes).unwrap();
        let rocking::model::Structure::AFrame(f) = &c.structure else {
            panic!()
        };
        let k = 203e9 * 0.00111 / (4.04_f64).sqrt();
        assert!((f.column_stiffness.unwrap() - k).abs() < 1e-6 * k);
    }

    #[test]
    fn errors_name_the_key_without_a_line() {
        let m = preset("paper-model").unwrap();
        let e = with_keys(&m, "with_()", &[("height".into(), KeyValue::Number(-1.0))]).unwrap_err();
        assert_eq!(e.line(), None);
        assert_eq!(e.key(), Some("structure.height"));
        assert!(e.to_string().starts_with("with_(): structure.height = -1"), "{e}");
        let e = with_keys(&m, "with_()", &[("hieght".into(), KeyValue::Number(1.0))]).unwrap_err();
        assert!(
            e.to_string().contains("unknown key `hieght`") && e.to_string().contains("damping"),
            "{e}"
        );
    }
}
