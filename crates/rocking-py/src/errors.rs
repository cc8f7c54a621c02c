//! Errors across the boundary: bad input is `ValueError`, a file that cannot be opened is
//! `OSError`, a computation that fails is `RuntimeError`, each with the message the
//! command line prints.

use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::PyErr;
use std::fmt::Display;

/// Bad input (a parameter, an option, a file's content).
pub fn bad(msg: impl Display) -> PyErr {
    PyValueError::new_err(msg.to_string())
}

/// A file that cannot be opened or read.
pub fn os(msg: impl Display) -> PyErr {
    PyOSError::new_err(msg.to_string())
}

/// A computation that failed.
pub fn failed(msg: impl Display) -> PyErr {
    PyRuntimeError::new_err(msg.to_string())
}

/// `what: error` as bad input, the command line's `context: cause`.
pub fn bad_in(what: &str, e: impl Display) -> PyErr {
    bad(format!("{what}: {e}"))
}

/// A run's error: bad input to the analysis (`SimError::Model`) is `ValueError`, as the
/// command line's exit status 2; a computation that failed is `RuntimeError`.
pub fn sim(e: rocking::SimError) -> PyErr {
    match e {
        rocking::SimError::Model(m) => bad(m),
        other => failed(other),
    }
}
