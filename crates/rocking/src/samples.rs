//! Canonical problems with known answers (docs/model.md#closed-forms), shared by tests, benchmarks,
//! documentation and examples.

use crate::model::{AFrame, Block};

/// MODEL: the Table I scaled model, `paper-model` (h = 2 m, b = 0.20 m, W = 1.789e4 N,
/// P = 171.2 N, k = 1.12e8 N/m, g = 9.81 m/s²).
pub fn paper_model() -> AFrame {
    AFrame::new(2.0, 0.20, 1.789e4, 171.2)
        .and_then(|f| f.with_stiffness(1.12e8))
        .expect("valid constants")
}

/// MODEL_B032: the same with b = 0.32 m, `paper-model-wide`.
pub fn paper_model_wide() -> AFrame {
    AFrame {
        half_width: 0.32,
        ..paper_model()
    }
}

/// The Table I prototype, `paper-prototype` (h = 100 m, b = 10 m, W = 6.7e6 N, P = 6.56e6 N,
/// k = 8.4e8 N/m).
pub fn paper_prototype() -> AFrame {
    AFrame::new(100.0, 10.0, 6.7e6, 6.56e6)
        .and_then(|f| f.with_stiffness(8.4e8))
        .expect("valid constants")
}

/// BLOCK: mass 1000 kg, half-width 0.2 m, half-height 1.0 m.
pub fn block() -> Block {
    Block::new(1000.0, 0.2, 1.0).expect("valid constants")
}
