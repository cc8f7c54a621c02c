//! Why a run ended: a value, never an error.

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// The simulated time ran out after the excitation had ended (the excitation and its
    /// tail are over).
    EndOfExcitation,
    /// The simulated time ran out before the excitation had ended: the run was cut short
    /// (a `duration` shorter than the excitation) while the ground still moved; or, with no
    /// excitation at all (free rocking), before the structure came to rest.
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
    /// The outcome of `name` ([`Outcome::name`]), with the time `t` \[s\] of coming to rest or
    /// of overturning; `None` for another name, or without the time these need.
    pub fn from_name(name: &str, t: Option<f64>) -> Option<Outcome> {
        match name {
            "end_of_excitation" => Some(Outcome::EndOfExcitation),
            "duration_reached" => Some(Outcome::DurationReached),
            "at_rest" => t.map(|t| Outcome::AtRest { t }),
            "overturned" => t.map(|t| Outcome::Overturned { t }),
            _ => None,
        }
    }

    /// How the run ended, in words (as the terminal and the report say it): `end` is the
    /// simulated time \[s\], `excited` whether there was a ground motion at all (free
    /// rocking has none, so its time runs out before it is at rest, never at the end of an
    /// excitation).
    pub fn describe(&self, end: f64, excited: bool) -> String {
        match self {
            Outcome::EndOfExcitation => "end of excitation: standing when the run ended".into(),
            Outcome::DurationReached if excited => {
                "duration reached before the end of the excitation: standing when the run ended".into()
            }
            Outcome::DurationReached => format!("duration reached at {end:.6} s, before it came to rest"),
            Outcome::AtRest { t } => format!("at rest at {t:.6} s"),
            Outcome::Overturned { t } => format!("OVERTURNED at {t:.6} s"),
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
