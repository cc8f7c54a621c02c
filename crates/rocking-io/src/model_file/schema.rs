//! The schema of a model file: the keys of each table with what they are, their unit and
//! their range, and the defaults of an `[analysis]` table that is absent or leaves a key out.

use rocking::model::{Analysis, Damping, Kind, Law, OverturnAngle, Restitution};
use rocking::units::DEFAULT_GRAVITY;

/// A numeric key: its name, what it is, its unit and its range.
pub(super) struct NumKey {
    pub(super) name: &'static str,
    what: &'static str,
    unit: &'static str,
    range: &'static str,
}

impl NumKey {
    /// As the rocking crate words it: `a finite number > 0 [m]`.
    pub(super) fn expected(&self) -> String {
        format!("a finite number {} [{}]", self.range, self.unit)
    }
    /// `the deck weight W [N], > 0`.
    pub(super) fn described(&self) -> String {
        format!("{} [{}], {}", self.what, self.unit, self.range)
    }
}

const fn nk(name: &'static str, what: &'static str, unit: &'static str, range: &'static str) -> NumKey {
    NumKey {
        name,
        what,
        unit,
        range,
    }
}

/// The numeric keys of `type = "a-frame"`.
pub(super) const AFRAME_KEYS: [NumKey; 8] = [
    nk("height", "the height h of the apex above the feet", "m", "> 0"),
    nk("half_width", "the half-width b, axis to each foot", "m", "> 0"),
    nk("deck_weight", "the deck weight W", "N", "> 0"),
    nk("column_weight", "the weight P of one column", "N", ">= 0"),
    nk("youngs_modulus", "Young's modulus E of the columns", "Pa", "> 0"),
    nk("column_area", "the cross-section area A of one column", "m^2", "> 0"),
    nk(
        "column_stiffness",
        "the axial stiffness k = EA/R of one column",
        "N/m",
        "> 0",
    ),
    nk("column_capacity", "the axial capacity P_cr of one column", "N", "> 0"),
];
/// The keys an A-frame must give, in the order of [`rocking::model::AFrame`]'s fields.
pub(super) const AFRAME_REQUIRED: [&str; 4] = ["height", "half_width", "deck_weight", "column_weight"];

/// The numeric keys of `type = "block"`, all required.
pub(super) const BLOCK_KEYS: [NumKey; 3] = [
    nk("mass", "the mass m", "kg", "> 0"),
    nk("half_width", "the half-width b", "m", "> 0"),
    nk("half_height", "the half-height h", "m", "> 0"),
];

pub(super) const DT: NumKey = nk("dt", "the time step", "s", "> 0");
pub(super) const GRAVITY: NumKey = nk("gravity", "the gravitational acceleration g", "m/s^2", "> 0");
pub(super) const DAMPING_KEYS: [&str; 3] = ["sticking_horizontal", "sticking_vertical", "rocking_axial"];
pub(super) const DAMPING_EXPECTED: &str = "a damping ratio in [0, 1)";
pub(super) const ANALYSIS_KEYS: [&str; 7] = [
    "kind",
    "law",
    "restitution",
    "overturn_angle",
    "dt",
    "gravity",
    "damping",
];
pub(super) const RESTITUTION_EXPECTED: &str = "\"momentum\", \"paper\" or a number in (0, 1]";

/// Raw analysis options, before defaults that depend on the structure.
pub(super) struct RawAnalysis {
    pub(super) kind: Option<Kind>,
    pub(super) law: Law,
    pub(super) restitution: Restitution,
    pub(super) overturn_angle: OverturnAngle,
    /// `None` when the file does not give one.
    pub(super) dt: Option<f64>,
    pub(super) gravity: f64,
    pub(super) damping: Damping,
}

impl Default for RawAnalysis {
    /// The defaults of an `[analysis]` table that is absent or empty.
    fn default() -> Self {
        let d = Analysis::default();
        RawAnalysis {
            kind: None,
            law: d.law,
            restitution: d.restitution,
            overturn_angle: d.overturn_angle,
            dt: None,
            gravity: DEFAULT_GRAVITY,
            damping: d.damping,
        }
    }
}
