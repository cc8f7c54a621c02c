//! Errors of the program and their exit codes.

use std::fmt;

/// Bad input from the user: exit status 2.
#[derive(Debug)]
pub struct BadInput(pub String);

impl fmt::Display for BadInput {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BadInput {}

/// Shorthand: an `anyhow::Error` for bad input.
pub fn bad(msg: impl Into<String>) -> anyhow::Error {
    anyhow::Error::new(BadInput(msg.into()))
}

/// 2 for bad input (anywhere in the chain), 1 otherwise.
pub fn exit_code(e: &anyhow::Error) -> u8 {
    for cause in e.chain() {
        if cause.is::<BadInput>()
            || cause.is::<rocking_io::model_file::ModelFileError>()
            || cause.is::<rocking_io::records::RecordError>()
            || cause.is::<rocking_io::results::ResultsError>()
            || cause.is::<rocking::ModelError>()
            || matches!(
                cause.downcast_ref::<rocking::SimError>(),
                Some(rocking::SimError::Model(_))
            )
        {
            return 2;
        }
    }
    1
}

/// The error and its causes on one line.
pub fn one_line(e: &anyhow::Error) -> String {
    let mut parts: Vec<String> = Vec::new();
    for cause in e.chain() {
        let s = cause.to_string();
        if !parts.iter().any(|p| p.contains(&s)) {
            parts.push(s);
        }
    }
    parts.join(": ")
}
