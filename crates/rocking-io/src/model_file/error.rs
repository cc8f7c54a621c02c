//! What is wrong with a model file: [`ModelFileError`], one line naming the file, the line
//! and the key (with its table) where the problem is.

/// What is wrong with a model file: one line, `FILE:LINE: message` or `FILE: message`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}: {message}", self.location())]
pub struct ModelFileError {
    file: String,
    line: Option<usize>,
    key: Option<String>,
    message: String,
}

/// A model file that cannot be read or is wrong is bad input.
impl rocking::Kinded for ModelFileError {
    fn kind(&self) -> rocking::ErrorKind {
        rocking::ErrorKind::Input
    }
}

impl ModelFileError {
    pub(super) fn new(file: &str, line: Option<usize>, key: Option<&str>, message: String) -> Self {
        ModelFileError {
            file: file.to_string(),
            line,
            key: key.map(str::to_string),
            message,
        }
    }
    /// `FILE:LINE`, or `FILE` when the problem is not at one line.
    pub fn location(&self) -> String {
        match self.line {
            Some(l) => format!("{}:{l}", self.file),
            None => self.file.clone(),
        }
    }
    /// The line (1-based) where the problem is, when it is at one place in the file.
    pub fn line(&self) -> Option<usize> {
        self.line
    }
    /// The key concerned, with its table (`structure.height`, `analysis.damping.rocking_axial`),
    /// when there is one.
    pub fn key(&self) -> Option<&str> {
        self.key.as_deref()
    }
    /// The file name given to [`super::parse_model`] / [`super::read_model`].
    pub fn file(&self) -> &str {
        &self.file
    }
    /// The message without the `FILE:LINE: ` prefix.
    pub fn message(&self) -> &str {
        &self.message
    }
}
