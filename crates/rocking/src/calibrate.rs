//! Calibration of a model to identified values: the column stiffness k whose Eq. 2
//! horizontal frequency f1 = (1/2π)√(2ks²/Ms) equals an identified frequency, found by
//! bisection on ln k against the model's own ω1 (so it follows the model's definition of
//! f1, whatever it is); the sticking damping ratio ζ1; and the restitution.

use crate::error::{positive, ModelError};
use crate::model::AFrame;
use std::f64::consts::PI;

/// The column stiffness k \[N/m\] of `frame` (its own k ignored) for which its Eq. 2
/// frequency f1 is `f1_hz` (finite, > 0), to 1e-14 relative.
pub fn stiffness_for_frequency(frame: &AFrame, f1_hz: f64) -> Result<f64, ModelError> {
    positive("frequency", f1_hz, "a finite frequency > 0 [Hz]")?;
    let f1 = |ln_k: f64| -> f64 {
        let f = AFrame {
            column_stiffness: Some(ln_k.exp()),
            ..frame.clone()
        };
        f.omega1().unwrap_or(0.0) / (2.0 * PI)
    };
    let start = frame.column_stiffness.unwrap_or(1e8).ln();
    let (mut lo, mut hi) = (start, start);
    // f1 grows with k: widen the bracket by factors of e until it holds the target.
    for _ in 0..200 {
        if f1(lo) <= f1_hz {
            break;
        }
        lo -= 1.0;
    }
    for _ in 0..200 {
        if f1(hi) >= f1_hz {
            break;
        }
        hi += 1.0;
    }
    if !(f1(lo) <= f1_hz && f1(hi) >= f1_hz) {
        return Err(ModelError::out_of_range(
            "frequency",
            f1_hz,
            "a frequency the frame can reach with a finite column stiffness [Hz]",
        ));
    }
    while hi - lo > 1e-15 * hi.abs().max(1.0) {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f1(mid) < f1_hz {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok((0.5 * (lo + hi)).exp())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::samples::paper_model;

    #[test]
    fn the_paper_models_stiffness_for_6_39_hz() {
        // Eq. 2 inverted: k = (2πf)² Ms/(2 s²).
        let frame = paper_model();
        let k = stiffness_for_frequency(&frame, 6.39).unwrap();
        let s = frame.sin_cr();
        let expect = (2.0 * PI * 6.39f64).powi(2) * frame.sticking_mass() / (2.0 * s * s);
        assert!((k / expect - 1.0).abs() < 1e-13, "{k} {expect}");
        // And the listed k gives back the frame's own f1 (5.533 Hz).
        let f1 = frame.omega1().unwrap() / (2.0 * PI);
        let k0 = stiffness_for_frequency(&frame, f1).unwrap();
        assert!((k0 / 1.12e8 - 1.0).abs() < 1e-13);
        assert!(stiffness_for_frequency(&frame, -1.0).is_err());
    }
}
