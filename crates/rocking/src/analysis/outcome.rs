//! Why a run ended: a value, never an error.

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// The simulated time ran out after the excitation had ended (the excitation and its
    /// tail are over).
    EndOfExcitation,
    /// The simulated time ran out before the excitation had ended: the run was cut short
    /// (a `duration` shorter than the excitation) while the ground still moved.
    DurationReached,
    /// The structure came to rest, at time `t` \[s\], with the ground at rest from then on.
    AtRest {
        /// Time \[s\].
        t: f64,
    },
    /// |θ| reached the overturning angle at time `t` \[s\].
    Overturned {
        /// Time \[s\].
        t: f64,
    },
}

impl Outcome {
    /// The name used in `summary.json`: `end_of_excitation`, `duration_reached`, `at_rest`,
    /// `overturned`.
    pub fn name(&self) -> &'static str {
        match self {
            Outcome::EndOfExcitation => "end_of_excitation",
            Outcome::DurationReached => "duration_reached",
            Outcome::AtRest { .. } => "at_rest",
            Outcome::Overturned { .. } => "overturned",
        }
    }
    /// The overturning time \[s\], if it overturned.
    pub fn overturn_time(&self) -> Option<f64> {
        match self {
            Outcome::Overturned { t } => Some(*t),
            _ => None,
        }
    }
}
