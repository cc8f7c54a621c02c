//! An error of the rocking crate said at its key and line: the library's error carries the
//! parameter (which knows its key in the file) and the kind's fields, so the reader words
//! the message without restating the library's rule.

use rocking::error::{alternatives, Shape};
use rocking::{ModelError, Parameter};

use super::reader::Parser;
use super::ModelFileError;

impl Parser<'_> {
    /// An error of the rocking crate, said at its key and line: the parameter carries its
    /// key, the kind's fields give the message.
    pub(super) fn model_error(&self, e: ModelError) -> ModelFileError {
        let (key, message) = match e {
            ModelError::OutOfRange {
                parameter,
                value,
                expected,
            } => {
                let key = key_of(&parameter);
                let shown = match self.raw.get(&key) {
                    Some(raw) => raw.clone(),
                    None => value.to_string(),
                };
                let message = format!("{key} = {shown} is out of range: expected {expected}");
                (key, message)
            }
            ModelError::NotApplicable {
                option,
                value,
                defined_in,
                given,
                instead,
            } => {
                let key = key_of(&option);
                let defined = defined_in.map(|d| format!(" (the paper's {d})")).unwrap_or_default();
                let (other, given) = (noun(given.other()), noun(given));
                let message =
                    format!("{key} = \"{value}\"{defined} applies to {other} only; use {instead} for {given}");
                (key, message)
            }
            ModelError::OnlyValue {
                option,
                value,
                given,
                only,
            } => {
                let key = key_of(&option);
                let given = noun(given);
                let message = format!(
                    "{key} = \"{value}\" does not apply to {given}: {given} is analysed with {} = {only}",
                    option.name
                );
                (key, message)
            }
            ModelError::Needs {
                option,
                value,
                needs,
                give,
            } => {
                let key = key_of(&option);
                let message = format!("{key} = \"{value}\" needs {needs}: give {}", alternatives(give, key_of));
                (key, message)
            }
            ModelError::Impossible {
                parameter,
                value,
                reason,
            } => {
                let key = key_of(&parameter);
                let shown = match self.raw.get(&key) {
                    Some(raw) => raw.clone(),
                    None => value.to_string(),
                };
                // k given as youngs_modulus and column_area: said at those keys.
                if !self.lines.contains_key(&key) && key == "structure.column_stiffness" {
                    let at = "structure.column_area";
                    let message =
                        format!("{key} = EA/R = {shown} (from youngs_modulus and column_area) is impossible: {reason}");
                    return self.err(self.lines.get(at).copied(), Some(at), message);
                }
                (key.clone(), format!("{key} = {shown} is impossible: {reason}"))
            }
            other => return self.err(None, None, other.to_string()),
        };
        self.err(self.lines.get(&key).copied(), Some(&key), message)
    }
}

/// A parameter's key in the file (`structure.height`), or its name outside the model.
fn key_of(p: &Parameter) -> String {
    p.key().unwrap_or_else(|| p.name.to_string())
}

/// A type of structure as the file names it: `an a-frame`, `a block`.
fn noun(shape: Shape) -> &'static str {
    match shape {
        Shape::AFrame => "an a-frame",
        Shape::Block => "a block",
    }
}
