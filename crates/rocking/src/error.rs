//! Errors of the library. Overturning, coming to rest and the end of the excitation
//! are outcomes, never errors: an `Err` means that the computation could not be done.
//!
//! Each error is a kind with fields (the parameter, its value, what was expected), so that
//! a caller can say it in its own words and at its own place: the model-file reader maps a
//! [`Parameter`] to its key and line, and [`ErrorKind`] tells bad input from a computation
//! that failed.

use std::fmt;
use thiserror::Error;

/// Whether an error lies in the input or in the computation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// The input is bad (a parameter out of range, an option that does not apply): fixing
    /// the input fixes the error.
    Input,
    /// The computation could not be completed for valid input.
    Computation,
}

/// The part of the model a parameter belongs to, as the tables of a model file group them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Table {
    /// The structure (`[structure]`): dimensions, weights, stiffness.
    Structure,
    /// The analysis (`[analysis]`): kind, law, restitution, time step, gravity, damping.
    Analysis,
}

impl Table {
    /// The table's name in a model file: `structure` or `analysis`.
    pub fn name(self) -> &'static str {
        match self {
            Table::Structure => "structure",
            Table::Analysis => "analysis",
        }
    }
}

/// A parameter named by an error: its name and, for a parameter of the model, its table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Parameter {
    /// The name, as in the model file or the function's argument (`height`, `dt`,
    /// `damping.rocking_axial`, `duration`).
    pub name: &'static str,
    /// The table of the model it belongs to; `None` for an argument of an analysis.
    pub table: Option<Table>,
}

impl Parameter {
    /// A parameter of the structure (`[structure]`).
    pub const fn structure(name: &'static str) -> Self {
        Parameter {
            name,
            table: Some(Table::Structure),
        }
    }
    /// A parameter of the analysis (`[analysis]`).
    pub const fn analysis(name: &'static str) -> Self {
        Parameter {
            name,
            table: Some(Table::Analysis),
        }
    }
    /// The key in a model file, `table.name`; `None` outside the model.
    pub fn key(&self) -> Option<String> {
        self.table.map(|t| format!("{}.{}", t.name(), self.name))
    }
}

/// An argument of an analysis, outside the model.
impl From<&'static str> for Parameter {
    fn from(name: &'static str) -> Self {
        Parameter { name, table: None }
    }
}

impl fmt::Display for Parameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name)
    }
}

/// The type of structure that an option was given to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// The A-frame pier.
    AFrame,
    /// The rigid block.
    Block,
}

impl Shape {
    /// The other type.
    pub fn other(self) -> Self {
        match self {
            Shape::AFrame => Shape::Block,
            Shape::Block => Shape::AFrame,
        }
    }
    /// In a sentence: `the A-frame`, `a block`.
    pub fn noun(self) -> &'static str {
        match self {
            Shape::AFrame => "the A-frame",
            Shape::Block => "a block",
        }
    }
}

/// Bad input: a parameter outside its valid range, or an option that does not apply.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ModelError {
    /// A numeric parameter outside its valid range.
    #[error("parameter `{parameter}` = {value} is out of range: expected {expected}")]
    OutOfRange {
        /// The parameter.
        parameter: Parameter,
        /// The value given.
        value: f64,
        /// What was expected, with the unit.
        expected: &'static str,
    },
    /// An option's value that applies to the other type of structure only
    /// (`law = "housner"` for an A-frame).
    #[error(
        "{option} = \"{value}\"{} applies to {} only; use {instead} for {}",
        source_text(*.defined_in), .given.other().noun(), .given.noun()
    )]
    NotApplicable {
        /// The option.
        option: Parameter,
        /// Its value's name.
        value: &'static str,
        /// Where the value is defined (`Eq. 9`), if it names an equation.
        defined_in: Option<&'static str>,
        /// The type of structure it was given to.
        given: Shape,
        /// The values that apply to `given`.
        instead: &'static str,
    },
    /// An option's value other than the one that a type of structure admits
    /// (`kind = "flexible"` for a block, which is analysed rigid).
    #[error("{option} = \"{value}\" does not apply to {}: {} is analysed with {option} = {only}", .given.noun(), .given.noun())]
    OnlyValue {
        /// The option.
        option: Parameter,
        /// Its value's name.
        value: &'static str,
        /// The type of structure it was given to.
        given: Shape,
        /// The one value that applies, quoted.
        only: &'static str,
    },
    /// An option's value that needs parameters that were not given.
    #[error("{option} = \"{value}\" needs {needs}: give {}", alternatives(.give, |p| p.name.to_string()))]
    Needs {
        /// The option.
        option: Parameter,
        /// Its value's name.
        value: &'static str,
        /// What is missing, in words (`the column stiffness`).
        needs: &'static str,
        /// The ways to give it: each a set of parameters given together.
        give: &'static [&'static [Parameter]],
    },
    /// A parameter inside its own range that the rest of the model makes impossible (a
    /// column stiffness under which the columns would shorten by more than a tenth of
    /// their length under their static load).
    #[error("parameter `{parameter}` = {value} is impossible for this structure: {reason}")]
    Impossible {
        /// The parameter.
        parameter: Parameter,
        /// The value given.
        value: f64,
        /// Why, with the numbers, and what was expected.
        reason: String,
    },
    /// Input that is inconsistent in a way that no single parameter's range describes
    /// (an empty record, a grid axis without values, a fixed-base pier set rocking).
    #[error("{reason}")]
    Inconsistent {
        /// The input concerned (`record`, `grid`, `kind`, ...).
        input: &'static str,
        /// What is wrong and what was expected.
        reason: String,
    },
}

/// ` (Eq. 9)`, or nothing.
fn source_text(source: Option<&'static str>) -> String {
    source.map(|s| format!(" ({s})")).unwrap_or_default()
}

/// `a, or b and c`: the ways to give a missing parameter, each named by `name`.
pub fn alternatives(give: &[&[Parameter]], name: impl Fn(&Parameter) -> String) -> String {
    give.iter()
        .map(|set| set.iter().map(&name).collect::<Vec<_>>().join(" and "))
        .collect::<Vec<_>>()
        .join(", or ")
}

impl ModelError {
    /// Shorthand for [`ModelError::OutOfRange`].
    pub fn out_of_range(parameter: impl Into<Parameter>, value: f64, expected: &'static str) -> Self {
        ModelError::OutOfRange {
            parameter: parameter.into(),
            value,
            expected,
        }
    }
    /// Shorthand for [`ModelError::Inconsistent`].
    pub fn inconsistent(input: &'static str, reason: String) -> Self {
        ModelError::Inconsistent { input, reason }
    }
    /// Always [`ErrorKind::Input`].
    pub fn kind(&self) -> ErrorKind {
        ErrorKind::Input
    }
}

/// Checks that `value` is finite and > 0.
pub(crate) fn positive(parameter: impl Into<Parameter>, value: f64, unit: &'static str) -> Result<f64, ModelError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ModelError::out_of_range(parameter, value, unit))
    }
}

/// Checks that `value` is finite and >= 0.
pub(crate) fn non_negative(parameter: impl Into<Parameter>, value: f64, unit: &'static str) -> Result<f64, ModelError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(ModelError::out_of_range(parameter, value, unit))
    }
}

/// A computation that could not be completed.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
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

impl SimError {
    /// [`ErrorKind::Input`] for bad input to the analysis, [`ErrorKind::Computation`] for a
    /// run that failed.
    pub fn kind(&self) -> ErrorKind {
        match self {
            SimError::Model(e) => e.kind(),
            _ => ErrorKind::Computation,
        }
    }
}

/// An error that says whether it lies in the input or in the computation: the binary
/// chooses its exit status from it.
pub trait Kinded: std::error::Error {
    /// Bad input or a failed computation.
    fn kind(&self) -> ErrorKind;
}

impl Kinded for ModelError {
    fn kind(&self) -> ErrorKind {
        ModelError::kind(self)
    }
}

impl Kinded for SimError {
    fn kind(&self) -> ErrorKind {
        SimError::kind(self)
    }
}
