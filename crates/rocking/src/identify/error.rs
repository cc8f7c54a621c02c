//! What can be wrong with the signals given to an identification.

use crate::error::{ErrorKind, Kinded};
use thiserror::Error;

/// An identification that cannot be done with the signals given. Each variant names the
/// signal (`"input"`, `"output"`, or the caller's name for it) and what was expected.
///
/// Its [`ErrorKind`] (see [`IdentifyError::kind`]) is [`ErrorKind::Input`] for every
/// variant: signals or parameters that cannot be used (non-finite, constant, too short,
/// mismatched, out of range, no impact in the record), and a least-squares fit that is
/// singular ([`IdentifyError::RankDeficient`]) because the signals given do not excite the
/// model, which is a property of the data, not a failed computation.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum IdentifyError {
    /// A sample is NaN or infinite.
    #[error("{signal}: sample {index} is not a finite number")]
    NonFinite {
        /// Which signal.
        signal: String,
        /// The 0-based index of the sample.
        index: usize,
    },
    /// Every sample has the same value: nothing to identify.
    #[error("{signal}: the signal is constant ({value}); expected a varying signal")]
    Constant {
        /// Which signal.
        signal: String,
        /// Its value.
        value: f64,
    },
    /// The input and the output have different lengths.
    #[error("the input has {input} samples and the output {output}; expected the same number")]
    LengthMismatch {
        /// Samples of the input.
        input: usize,
        /// Samples of the output.
        output: usize,
    },
    /// Too few samples for the model order.
    #[error("{got} samples are too few for {what}: expected at least {needed}")]
    TooFewSamples {
        /// Samples available.
        got: usize,
        /// Samples needed.
        needed: usize,
        /// What they are needed for.
        what: String,
    },
    /// A parameter outside its range (order, time step, window).
    #[error("{parameter} = {value}: expected {expected}")]
    OutOfRange {
        /// The parameter.
        parameter: &'static str,
        /// Its value, as text.
        value: String,
        /// What was expected.
        expected: &'static str,
    },
    /// The regressor has no full rank: the signals do not excite the model.
    #[error("the regressor is rank deficient (condition number {condition_number:e}): the input does not excite an ARX({na},{nb}) model")]
    RankDeficient {
        /// σ_max/σ_min of the regressor.
        condition_number: f64,
        /// Order of A.
        na: usize,
        /// Order of B.
        nb: usize,
    },
    /// A free-rocking record in which no impact could be found.
    #[error("{signal}: {found} impact(s) found with enough samples on each side; expected at least {needed} (is it a free-rocking record?)")]
    NoImpacts {
        /// Which signal.
        signal: String,
        /// Impacts found.
        found: usize,
        /// Impacts needed.
        needed: usize,
    },
}

impl IdentifyError {
    /// Bad input, a singular fit ([`IdentifyError::RankDeficient`]) included: the signals
    /// given do not excite the model.
    pub fn kind(&self) -> ErrorKind {
        match self {
            IdentifyError::RankDeficient { .. }
            | IdentifyError::NonFinite { .. }
            | IdentifyError::Constant { .. }
            | IdentifyError::LengthMismatch { .. }
            | IdentifyError::TooFewSamples { .. }
            | IdentifyError::OutOfRange { .. }
            | IdentifyError::NoImpacts { .. } => ErrorKind::Input,
        }
    }

    pub(crate) fn range(parameter: &'static str, value: impl ToString, expected: &'static str) -> Self {
        IdentifyError::OutOfRange {
            parameter,
            value: value.to_string(),
            expected,
        }
    }
}

impl Kinded for IdentifyError {
    fn kind(&self) -> ErrorKind {
        IdentifyError::kind(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A record too short and a singular fit are both the input's fault: the signals given
    /// cannot identify the model (so the command line exits with 2 for both).
    #[test]
    fn a_short_record_and_a_singular_fit_are_input() {
        let short = IdentifyError::TooFewSamples {
            got: 3,
            needed: 10,
            what: "an ARX(2,2) model".into(),
        };
        assert_eq!(Kinded::kind(&short), ErrorKind::Input);
        assert_eq!(
            IdentifyError::range("na", 0, "an order in 1..=60").kind(),
            ErrorKind::Input
        );
        let singular = IdentifyError::RankDeficient {
            condition_number: 1e20,
            na: 2,
            nb: 2,
        };
        assert_eq!(Kinded::kind(&singular), ErrorKind::Input);
    }
}
