//! For the unit tests named after an equation or state map of the model (at the end of
//! `sticking.rs`, `rocking.rs` and `transitions.rs`): each is checked against a value
//! computed in the test from its own formula (docs/model.md gives the formulas and their
//! derivations), through the library's public API only. The loop's unit tests
//! (`analysis/simulate/tests.rs`) use the same constants.
//!
//! The constants are those of the presets (docs/model.md, "Values of the presets"):
//! paper-model h = 2 m, b = 0.20 m, W = 1.789e4 N, P = 171.2 N, k = 1.12e8 N/m,
//! g = 9.81 m/s²; paper-model-wide the same with b = 0.32 m.

use crate::model::AFrame;
use crate::prelude::*;

/// The Table I constants, written out here rather than taken from the library.
pub(crate) struct Frame {
    pub(crate) h: f64,
    pub(crate) b: f64,
    pub(crate) w: f64,
    pub(crate) p: f64,
    pub(crate) k: f64,
    pub(crate) g: f64,
}

pub(crate) const MODEL: Frame = Frame {
    h: 2.0,
    b: 0.20,
    w: 1.789e4,
    p: 171.2,
    k: 1.12e8,
    g: 9.81,
};

pub(crate) const MODEL_WIDE: Frame = Frame { b: 0.32, ..MODEL };

impl Frame {
    pub(crate) fn r(&self) -> f64 {
        self.h.hypot(self.b)
    }
    /// (sin θcr, cos θcr) = (b/R, h/R).
    pub(crate) fn s_c(&self) -> (f64, f64) {
        (self.b / self.r(), self.h / self.r())
    }
    /// I_o = [(W + 2P/3)R² + 2Pb²]/g, the corrected one (the paper's lacks the 1/g).
    pub(crate) fn i_o(&self) -> f64 {
        ((self.w + 2.0 * self.p / 3.0) * self.r().powi(2) + 2.0 * self.p * self.b * self.b) / self.g
    }
    /// Ms = (W + 2P/3)/g, the mass of both sticking coordinates in Eq. 2.
    pub(crate) fn ms(&self) -> f64 {
        (self.w + 2.0 * self.p / 3.0) / self.g
    }
}

pub(crate) fn system(kind: Kind, law: Law, structure: AFrame) -> System {
    let analysis = Analysis {
        kind,
        law,
        ..Analysis::default()
    };
    System::new(&Structure::AFrame(structure), &analysis).unwrap()
}
