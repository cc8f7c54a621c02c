//! The columns of `history.csv`, by name, and choosing some of them.

use rocking::dynamics::Sample;
use rocking::units::to_g;
use std::fmt;

/// A column of `history.csv` (units in [`crate::output::HistoryCsv`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Column {
    /// `t_s`, time \[s\].
    Time,
    /// `ground_accel_g`, ground acceleration \[g\].
    GroundAccel,
    /// `ground_accel_v_g`, vertical ground acceleration a_v/g \[g\], positive upward
    /// (0 without a vertical motion).
    GroundAccelV,
    /// `phase`, the phase's name.
    Phase,
    /// `theta_rad` \[rad\].
    Theta,
    /// `theta_dot_rad_s` \[rad/s\].
    ThetaDot,
    /// `u1_m` \[m\].
    U1,
    /// `u2_m` \[m\].
    U2,
    /// `v_m` \[m\] (empty when not defined).
    V,
    /// `deck_disp_m` (= u1) \[m\].
    DeckDisp,
    /// `deck_accel_g` \[g\].
    DeckAccel,
    /// `axial_force_left_n` \[N\] (empty when not defined).
    AxialLeft,
    /// `axial_force_right_n` \[N\] (empty when not defined).
    AxialRight,
    /// `overturning_moment_n_m` \[N·m\].
    OverturningMoment,
    /// `reaction_h_n`, the ground's total horizontal reaction on the structure H \[N\],
    /// towards +x (docs/model.md#reactions).
    ReactionH,
    /// `reaction_v_n`, the ground's total vertical reaction V \[N\], upward (negative where
    /// the support would have to pull).
    ReactionV,
    /// `friction_demand`, |H|/V \[-\] (empty where V ≤ 0).
    FrictionDemand,
    /// `foot_friction_demand`, |H_j|/V_j of the most demanding foot \[-\] (empty where its
    /// V_j ≤ 0).
    FootFrictionDemand,
}

/// Every column, in the order of the full header.
pub const ALL: [Column; 18] = [
    Column::Time,
    Column::GroundAccel,
    Column::GroundAccelV,
    Column::Phase,
    Column::Theta,
    Column::ThetaDot,
    Column::U1,
    Column::U2,
    Column::V,
    Column::DeckDisp,
    Column::DeckAccel,
    Column::AxialLeft,
    Column::AxialRight,
    Column::OverturningMoment,
    Column::ReactionH,
    Column::ReactionV,
    Column::FrictionDemand,
    Column::FootFrictionDemand,
];

/// One value of a row: a number, an undefined number, or a name.
pub(crate) enum Field {
    Number(f64),
    Missing,
    Text(&'static str),
}

impl Column {
    /// The name in the header.
    pub fn name(self) -> &'static str {
        match self {
            Column::Time => "t_s",
            Column::GroundAccel => "ground_accel_g",
            Column::GroundAccelV => "ground_accel_v_g",
            Column::Phase => "phase",
            Column::Theta => "theta_rad",
            Column::ThetaDot => "theta_dot_rad_s",
            Column::U1 => "u1_m",
            Column::U2 => "u2_m",
            Column::V => "v_m",
            Column::DeckDisp => "deck_disp_m",
            Column::DeckAccel => "deck_accel_g",
            Column::AxialLeft => "axial_force_left_n",
            Column::AxialRight => "axial_force_right_n",
            Column::OverturningMoment => "overturning_moment_n_m",
            Column::ReactionH => "reaction_h_n",
            Column::ReactionV => "reaction_v_n",
            Column::FrictionDemand => "friction_demand",
            Column::FootFrictionDemand => "foot_friction_demand",
        }
    }

    /// This column's value in `s`; accelerations divided by `g` \[m/s²\].
    pub(crate) fn field(self, s: &Sample, g: f64) -> Field {
        let opt = |x: Option<f64>| x.map_or(Field::Missing, Field::Number);
        match self {
            Column::Time => Field::Number(s.t),
            Column::GroundAccel => Field::Number(to_g(s.ground_accel, g)),
            Column::GroundAccelV => Field::Number(to_g(s.ground_accel_v, g)),
            Column::Phase => Field::Text(s.phase.name()),
            Column::Theta => Field::Number(s.theta),
            Column::ThetaDot => Field::Number(s.theta_dot),
            Column::U1 | Column::DeckDisp => Field::Number(s.u1),
            Column::U2 => Field::Number(s.u2),
            Column::V => opt(s.v),
            Column::DeckAccel => Field::Number(to_g(s.deck_accel, g)),
            Column::AxialLeft => opt(s.axial_force_left),
            Column::AxialRight => opt(s.axial_force_right),
            Column::OverturningMoment => Field::Number(s.overturning_moment),
            Column::ReactionH => opt(s.reaction.map(|r| r.h)),
            Column::ReactionV => opt(s.reaction.map(|r| r.v)),
            Column::FrictionDemand => opt(s.reaction.and_then(|r| r.friction_demand())),
            Column::FootFrictionDemand => opt(s.reaction.and_then(|r| r.foot_friction_demand())),
        }
    }
}

/// A column name that `history.csv` does not have.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownColumn(pub String);

impl fmt::Display for UnknownColumn {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names: Vec<&str> = ALL.iter().map(|c| c.name()).collect();
        write!(
            f,
            "unknown history column `{}`: expected some of {}",
            self.0,
            names.join(", ")
        )
    }
}

impl std::error::Error for UnknownColumn {}

/// The columns named in a comma-separated list, in the order given (each at most once).
pub fn parse_columns(list: &str) -> Result<Vec<Column>, UnknownColumn> {
    let mut out: Vec<Column> = Vec::new();
    for name in list.split(',').map(str::trim) {
        let c = ALL
            .iter()
            .copied()
            .find(|c| c.name() == name)
            .ok_or_else(|| UnknownColumn(name.to_string()))?;
        if !out.contains(&c) {
            out.push(c);
        }
    }
    Ok(out)
}
