//! Errors of the library. Overturning, coming to rest and the end of the excitation
//! are outcomes, never errors: an `Err` means that the computation could not be done.

use thiserror::Error;

/// A parameter outside its valid range, or a combination of options that does not apply.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    /// A numeric parameter outside its valid range.
    #[error("parameter `{parameter}` = {value} is out of range: expected {expected}")]
    OutOfRange {
        /// The parameter's name, as in the model file.
        parameter: &'static str,
        /// The value given.
        value: f64,
        /// What was expected, with the unit.
        expected: &'static str,
    },
    /// An option that does not apply to this structure or analysis kind.
    #[error("{0}")]
    NotApplicable(String),
}

impl ModelError {
    /// Shorthand for [`ModelError::OutOfRange`].
    pub fn out_of_range(parameter: &'static str, value: f64, expected: &'static str) -> Self {
        ModelError::OutOfRange {
            parameter,
            value,
            expected,
        }
    }
}

/// Checks that `value` is finite and > 0.
pub(crate) fn positive(parameter: &'static str, value: f64, unit: &'static str) -> Result<f64, ModelError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ModelError::out_of_range(parameter, value, unit))
    }
}

/// Checks that `value` is finite and >= 0.
pub(crate) fn non_negative(parameter: &'static str, value: f64, unit: &'static str) -> Result<f64, ModelError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(ModelError::out_of_range(parameter, value, unit))
    }
}

/// A computation that could not be completed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimError {
    /// Bad input to the analysis (time step, duration, initial condition).
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The state became NaN or infinite.
    #[error("the state became non-finite at t = {t} s in phase {phase}")]
    NonFinite {
        /// Time \[s\].
        t: f64,
        /// The phase's name (`stick`, `rock+`, ...).
        phase: &'static str,
    },
    /// More events inside one time step than the limit: the phase switching chatters.
    #[error(
        "more than {limit} events inside the step ending at t = {t} s (phase {phase}): the phase switching chatters"
    )]
    Chatter {
        /// Time at the end of the step \[s\].
        t: f64,
        /// The phase at the moment the limit was reached.
        phase: &'static str,
        /// The limit.
        limit: usize,
    },
    /// The root finder could not bracket an event that was detected.
    #[error("event `{event}` detected in the step from t = {t} s could not be located")]
    EventLocation {
        /// Start of the step \[s\].
        t: f64,
        /// The event's name.
        event: &'static str,
    },
    /// The state left a physical bound (energy, rotation, column force): the numbers can
    /// no longer be trusted.
    #[error("the run left its physical bounds at t = {t} s in phase {phase}: {bound}; likely cause: {cause}")]
    OutOfBounds {
        /// Time \[s\].
        t: f64,
        /// The phase's name.
        phase: &'static str,
        /// Which bound was left.
        bound: String,
        /// The likely cause.
        cause: String,
    },
}
