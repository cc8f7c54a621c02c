//! The error of the record readers: one message naming the file, the line and (where it
//! helps) the column.

use std::fmt;

/// A record that could not be read.
///
/// Displayed as `FILE:LINE:COLUMN: message`, `FILE:LINE: message` or `FILE: message`;
/// lines and columns are 1-based (columns count characters).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub struct RecordError {
    file: String,
    line: Option<usize>,
    column: Option<usize>,
    message: String,
}

impl RecordError {
    /// An error about the whole file.
    pub fn new(file: &str, message: impl Into<String>) -> Self {
        RecordError {
            file: file.to_string(),
            line: None,
            column: None,
            message: message.into(),
        }
    }

    /// An error at `line` (1-based).
    pub fn at_line(file: &str, line: usize, message: impl Into<String>) -> Self {
        RecordError {
            line: Some(line),
            ..RecordError::new(file, message)
        }
    }

    /// An error at `line` and `column` (both 1-based).
    pub fn at(file: &str, line: usize, column: usize, message: impl Into<String>) -> Self {
        RecordError {
            line: Some(line),
            column: Some(column),
            ..RecordError::new(file, message)
        }
    }

    /// The file (as the caller named it).
    pub fn file(&self) -> &str {
        &self.file
    }

    /// The line (1-based), if the error is at one.
    pub fn line(&self) -> Option<usize> {
        self.line
    }

    /// The column (1-based, in characters), if it helps.
    pub fn column(&self) -> Option<usize> {
        self.column
    }

    /// The message, without the location.
    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for RecordError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.file)?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
            if let Some(column) = self.column {
                write!(f, ":{column}")?;
            }
        }
        write!(f, ": {}", self.message)
    }
}

/// A record that cannot be read is bad input.
impl rocking::Kinded for RecordError {
    fn kind(&self) -> rocking::ErrorKind {
        rocking::ErrorKind::Input
    }
}
