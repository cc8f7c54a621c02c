//! The quantities a time-history panel can show, each with its axis label, its unit and
//! how it is computed from a run's `history.csv` and `summary.json`.

use crate::history_columns::Column;
use crate::results::Run;

/// A quantity of a time history.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// θ/θcr \[-\].
    ThetaRatio,
    /// θ̇ \[rad/s\].
    ThetaDot,
    /// Deck absolute acceleration \[g\].
    DeckAccel,
    /// Deck horizontal displacement \[mm\].
    DeckDisp,
    /// Elongation of the supporting column v \[mm\] (rocking phases only).
    Elongation,
    /// Column foot-end forces, left and right \[kN\].
    AxialForces,
    /// Base overturning moment over OM_cr \[-\].
    OmRatio,
    /// Ground acceleration \[g\].
    GroundAccel,
    /// Vertical ground acceleration a_v/g \[g\], positive upward.
    GroundAccelV,
}

impl Quantity {
    /// Every quantity, in the order of a history figure.
    pub const ALL: [Quantity; 9] = [
        Quantity::ThetaRatio,
        Quantity::ThetaDot,
        Quantity::DeckAccel,
        Quantity::DeckDisp,
        Quantity::Elongation,
        Quantity::AxialForces,
        Quantity::OmRatio,
        Quantity::GroundAccel,
        Quantity::GroundAccelV,
    ];

    /// The machine name (index.json's `quantities`, study.json's `quantities`).
    pub fn key(self) -> &'static str {
        match self {
            Quantity::ThetaRatio => "theta_over_theta_cr",
            Quantity::ThetaDot => "theta_dot_rad_s",
            Quantity::DeckAccel => "deck_accel_g",
            Quantity::DeckDisp => "deck_disp_mm",
            Quantity::Elongation => "v_mm",
            Quantity::AxialForces => "axial_forces_kn",
            Quantity::OmRatio => "om_over_om_cr",
            Quantity::GroundAccel => "ground_accel_g",
            Quantity::GroundAccelV => "ground_accel_v_g",
        }
    }

    /// The quantity of a machine name.
    pub fn from_key(key: &str) -> Option<Quantity> {
        Quantity::ALL.into_iter().find(|q| q.key() == key)
    }

    /// The axis label, with its unit.
    pub fn label(self) -> &'static str {
        match self {
            Quantity::ThetaRatio => "θ/θcr [-]",
            Quantity::ThetaDot => "θ̇ [rad/s]",
            Quantity::DeckAccel => "deck accel. [g]",
            Quantity::DeckDisp => "deck displ. [mm]",
            Quantity::Elongation => "v [mm]",
            Quantity::AxialForces => "column force [kN]",
            Quantity::OmRatio => "OM/OM_cr [-]",
            Quantity::GroundAccel => "ground accel. [g]",
            Quantity::GroundAccelV => "vertical ground accel. [g]",
        }
    }

    /// The columns of `history.csv` it is computed from.
    pub fn columns(self) -> &'static [Column] {
        match self {
            Quantity::ThetaRatio => &[Column::Theta],
            Quantity::ThetaDot => &[Column::ThetaDot],
            Quantity::DeckAccel => &[Column::DeckAccel],
            Quantity::DeckDisp => &[Column::DeckDisp],
            Quantity::Elongation => &[Column::V],
            Quantity::AxialForces => &[Column::AxialLeft, Column::AxialRight],
            Quantity::OmRatio => &[Column::OverturningMoment],
            Quantity::GroundAccel => &[Column::GroundAccel],
            Quantity::GroundAccelV => &[Column::GroundAccelV],
        }
    }

    /// Whether the run's kind, structure and excitation have the quantity at all (the
    /// fixed-base pier does not rock; a rigid frame or a block has no column forces, only
    /// the flexible frame an elongation; free rocking and a vertical motion alone have no
    /// horizontal ground motion, and only a run
    /// with a vertical motion, summary.json's `excitation.vertical`, a vertical one).
    pub fn relevant(self, run: &Run) -> bool {
        let kind = run.kind();
        match self {
            Quantity::ThetaRatio | Quantity::ThetaDot => kind != "fixed",
            Quantity::Elongation => kind == "flexible",
            Quantity::AxialForces => kind != "rigid" && run.summary["structure"].as_str() != Some("block"),
            Quantity::GroundAccel => !matches!(run.summary["excitation"]["type"].as_str(), Some("free" | "none")),
            Quantity::GroundAccelV => run.summary["excitation"]["vertical"].is_object(),
            _ => true,
        }
    }

    /// Whether the run's `history.csv` has the columns of the quantity.
    pub fn recorded(self, run: &Run) -> bool {
        self.columns().iter().all(|c| run.history.has(*c))
    }

    /// Whether the quantity is relevant to the run but left out of its `history.csv`.
    pub fn left_out(self, run: &Run) -> bool {
        self.relevant(run) && !self.recorded(run)
    }

    /// Whether the run defines the quantity: relevant, recorded and with values (the column
    /// forces of a rigid frame are empty; free rocking's ground is at rest throughout, and
    /// the vertical ground of a run without a vertical motion).
    pub fn applies(self, run: &Run) -> bool {
        let kind = run.kind();
        let defined = match self {
            Quantity::ThetaRatio | Quantity::ThetaDot => kind != "fixed",
            Quantity::Elongation => kind == "flexible",
            Quantity::AxialForces => run.history.axial_left.iter().any(|x| x.is_finite()),
            Quantity::GroundAccel => run.history.ground_accel_g.iter().any(|x| *x != 0.0),
            Quantity::GroundAccelV => run.history.ground_accel_v_g.iter().any(|x| *x != 0.0 && x.is_finite()),
            _ => true,
        };
        defined && self.recorded(run)
    }

    /// The series of the run (one, or two for the column forces: left, right), with the
    /// names of the series.
    pub fn series(self, run: &Run) -> Vec<(&'static str, Vec<f64>)> {
        let h = &run.history;
        let scaled = |v: &[f64], f: f64| v.iter().map(|x| x * f).collect::<Vec<f64>>();
        match self {
            Quantity::ThetaRatio => vec![("", scaled(&h.theta, 1.0 / run.theta_cr()))],
            Quantity::ThetaDot => vec![("", h.theta_dot.clone())],
            Quantity::DeckAccel => vec![("", h.deck_accel_g.clone())],
            Quantity::DeckDisp => vec![("", scaled(&h.deck_disp, 1e3))],
            Quantity::Elongation => vec![("", scaled(&h.v, 1e3))],
            Quantity::AxialForces => vec![
                ("left", scaled(&h.axial_left, 1e-3)),
                ("right", scaled(&h.axial_right, 1e-3)),
            ],
            Quantity::OmRatio => vec![("", scaled(&h.om, 1.0 / run.om_cr()))],
            Quantity::GroundAccel => vec![("", h.ground_accel_g.clone())],
            Quantity::GroundAccelV => vec![("", h.ground_accel_v_g.clone())],
        }
    }
}
