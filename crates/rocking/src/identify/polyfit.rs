//! Low-degree polynomial fits of a few samples, x(t) ≈ Σ c_p ((t − t0)/s)^p, by
//! [`super::lsq`]: the local curves of the restitution estimate.

use super::lsq;
use nalgebra::{DMatrix, DVector};

/// A fitted polynomial in the local variable (t − t0)/scale.
#[derive(Debug, Clone, PartialEq)]
pub struct Poly {
    /// Origin t0 \[s\].
    pub t0: f64,
    /// Time scale \[s\], > 0.
    pub scale: f64,
    /// Coefficients c_0 … c_degree (units of x).
    pub c: Vec<f64>,
    /// Root mean square of the residuals (units of x).
    pub residual_rms: f64,
    /// Number of samples fitted.
    pub n: usize,
}

impl Poly {
    /// x(t).
    pub fn value(&self, t: f64) -> f64 {
        let s = (t - self.t0) / self.scale;
        self.c.iter().rev().fold(0.0, |acc, c| acc * s + c)
    }
    /// dx/dt (units of x per second).
    pub fn slope(&self, t: f64) -> f64 {
        let s = (t - self.t0) / self.scale;
        let d = self
            .c
            .iter()
            .enumerate()
            .skip(1)
            .rev()
            .fold(0.0, |acc, (p, c)| acc * s + p as f64 * c);
        d / self.scale
    }
    /// The root of x(t) nearest `guess` by Newton's method (at most 50 steps), if it converges.
    pub fn root_near(&self, guess: f64) -> Option<f64> {
        let mut t = guess;
        for _ in 0..50 {
            let d = self.slope(t);
            if d == 0.0 || !d.is_finite() {
                return None;
            }
            let step = self.value(t) / d;
            t -= step;
            if step.abs() <= 1e-15 * self.scale.max(t.abs()) {
                return Some(t);
            }
        }
        t.is_finite().then_some(t)
    }
}

/// Fits a polynomial of `degree` to (t, x), n > degree samples; `None` if degenerate.
pub fn polyfit(t: &[f64], x: &[f64], degree: usize) -> Option<Poly> {
    let n = t.len();
    if n <= degree || x.len() != n {
        return None;
    }
    let t0 = t[n - 1];
    let scale = (t[n - 1] - t[0]).abs().max(f64::MIN_POSITIVE);
    let phi = DMatrix::from_fn(n, degree + 1, |r, p| ((t[r] - t0) / scale).powi(p as i32));
    let ls = lsq::solve(&phi, &DVector::from_column_slice(x))?;
    let rms = (ls.residuals.iter().map(|e| e * e).sum::<f64>() / n as f64).sqrt();
    Some(Poly {
        t0,
        scale,
        c: ls.theta,
        residual_rms: rms,
        n,
    })
}
