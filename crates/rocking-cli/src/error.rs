//! Errors of the program and their exit codes.

use rocking::{ErrorKind, Kinded};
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

impl Kinded for BadInput {
    fn kind(&self) -> ErrorKind {
        ErrorKind::Input
    }
}

/// 2 for bad input (a cause of [`ErrorKind::Input`] anywhere in the chain), 1 for a
/// computation or write that failed.
pub fn exit_code(e: &anyhow::Error) -> u8 {
    if e.chain().filter_map(kind).any(|k| k == ErrorKind::Input) {
        2
    } else {
        1
    }
}

/// The kind of `cause`, if it is one of the errors that have one. `anyhow` erases the type,
/// so each [`Kinded`] type that reaches the binary is named here once.
fn kind(cause: &(dyn std::error::Error + 'static)) -> Option<ErrorKind> {
    fn of<T: Kinded + 'static>(cause: &(dyn std::error::Error + 'static)) -> Option<ErrorKind> {
        cause.downcast_ref::<T>().map(Kinded::kind)
    }
    of::<BadInput>(cause)
        .or_else(|| of::<rocking::ModelError>(cause))
        .or_else(|| of::<rocking::SimError>(cause))
        .or_else(|| of::<rocking_io::model_file::ModelFileError>(cause))
        .or_else(|| of::<rocking_io::records::RecordError>(cause))
        .or_else(|| of::<rocking_io::results::ResultsError>(cause))
        .or_else(|| of::<rocking_io::sweep_results::ResultsError>(cause))
        .or_else(|| of::<rocking_io::sweep_spec::SpecError>(cause))
        .or_else(|| of::<rocking_io::table::TableError>(cause))
        .or_else(|| of::<rocking::identify::IdentifyError>(cause))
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
