//! The single-input single-output ARX model and its least-squares fit (Ljung, *System
//! Identification*, 2nd ed., §4.2 and §7.3):
//!
//! ```text
//! y_k + a_1 y_{k−1} + … + a_na y_{k−na} = b_0 u_{k−nk} + b_1 u_{k−nk−1} + … + b_{nb−1} u_{k−nk−nb+1} + e_k
//! ```
//!
//! u is the input (the table's acceleration), y the output (the deck's absolute
//! acceleration), both sampled every dt. The fit minimises Σ e_k² over the rows
//! k = max(na, nk + nb − 1) … N−1 by QR and SVD ([`super::lsq`]).
//!
//! For a linear structure whose input is linear between samples (the first-order hold of
//! a record interpolated linearly), the sampled response obeys this relation exactly with
//! na = 2n, nb = 2n + 1, nk = 0 for n modes, and the roots of z^na + a_1 z^(na−1) + … are
//! exactly e^(λ dt) for the continuous eigenvalues λ: see [`super::modes`].

use super::lsq;
use super::modes::{modes_of, Mode};
use super::signal::{check_dt, check_signal, variance};
use super::IdentifyError;
use nalgebra::{DMatrix, DVector};

/// The orders of an ARX model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ArxOrder {
    /// Number of output lags na (poles), 1 ..= 60.
    pub na: usize,
    /// Number of input coefficients nb, 1 ..= 61.
    pub nb: usize,
    /// Input delay nk in samples, 0 ..= 1000.
    pub nk: usize,
}

impl ArxOrder {
    /// Checks the orders against their ranges.
    pub fn validate(&self) -> Result<(), IdentifyError> {
        if !(1..=60).contains(&self.na) {
            return Err(IdentifyError::range("na", self.na, "an order in 1..=60"));
        }
        if !(1..=61).contains(&self.nb) {
            return Err(IdentifyError::range("nb", self.nb, "an order in 1..=61"));
        }
        if self.nk > 1000 {
            return Err(IdentifyError::range("nk", self.nk, "a delay in 0..=1000 samples"));
        }
        Ok(())
    }
    /// Number of parameters na + nb.
    pub fn parameters(&self) -> usize {
        self.na + self.nb
    }
    /// The first row of the regression, max(na, nk + nb − 1).
    pub fn first_row(&self) -> usize {
        self.na.max(self.nk + self.nb - 1)
    }
    /// The fewest samples a fit accepts: the first row plus ten rows per parameter.
    pub fn min_samples(&self) -> usize {
        self.first_row() + 10 * self.parameters()
    }
}

/// A fitted ARX model.
#[derive(Debug, Clone, PartialEq)]
pub struct ArxFit {
    /// The orders.
    pub order: ArxOrder,
    /// Sampling interval dt \[s\].
    pub dt: f64,
    /// a_1 … a_na \[-\].
    pub a: Vec<f64>,
    /// b_0 … b_{nb−1} (units of y over units of u).
    pub b: Vec<f64>,
    /// Root mean square of the equation error e_k (units of y).
    pub residual_rms: f64,
    /// 1 − var(e)/var(y) over the fitted rows \[-\], ≤ 1.
    pub variance_explained: f64,
    /// σ_max/σ_min of the regressor \[-\].
    pub condition_number: f64,
    /// Number of rows fitted.
    pub rows: usize,
    /// The poles as modes: physical ones first (largest resonance first), then the marked.
    pub modes: Vec<Mode>,
}

impl ArxFit {
    /// The physical modes (stable, 0 < ζ < 1, not duplicated, not at Nyquist, not cancelled).
    pub fn physical_modes(&self) -> impl Iterator<Item = &Mode> {
        self.modes.iter().filter(|m| m.is_physical())
    }
    /// Mean squared equation error V = Σe²/rows (units of y squared).
    pub fn loss(&self) -> f64 {
        self.residual_rms * self.residual_rms
    }
}

/// Checks a pair of signals for an ARX fit of the given order.
pub fn check_signals(u: &[f64], y: &[f64], order: &ArxOrder) -> Result<(), IdentifyError> {
    order.validate()?;
    if u.len() != y.len() {
        return Err(IdentifyError::LengthMismatch {
            input: u.len(),
            output: y.len(),
        });
    }
    check_signal("input", u)?;
    check_signal("output", y)?;
    if y.len() < order.min_samples() {
        return Err(IdentifyError::TooFewSamples {
            got: y.len(),
            needed: order.min_samples(),
            what: format!("an ARX({},{}) model with delay {}", order.na, order.nb, order.nk),
        });
    }
    Ok(())
}

/// Fits an ARX model of the given order to input `u` and output `y` sampled every `dt` \[s\].
pub fn fit_arx(u: &[f64], y: &[f64], dt: f64, order: ArxOrder) -> Result<ArxFit, IdentifyError> {
    check_dt(dt)?;
    check_signals(u, y, &order)?;
    let (phi, rhs) = regression(u, y, &order);
    let ls = lsq::solve(&phi, &rhs).ok_or(IdentifyError::RankDeficient {
        condition_number: f64::INFINITY,
        na: order.na,
        nb: order.nb,
    })?;
    let a = ls.theta[..order.na].to_vec();
    let b = ls.theta[order.na..].to_vec();
    let rows = ls.residuals.len();
    let v = ls.residuals.iter().map(|e| e * e).sum::<f64>() / rows as f64;
    let var_y = variance(rhs.as_slice());
    let modes = modes_of(&a, &b, dt);
    Ok(ArxFit {
        order,
        dt,
        a,
        b,
        residual_rms: v.sqrt(),
        variance_explained: if var_y > 0.0 { 1.0 - v / var_y } else { 0.0 },
        condition_number: ls.condition_number,
        rows,
        modes,
    })
}

/// The regressor Φ (rows k ≥ first_row; columns −y_{k−1} … −y_{k−na}, then u_{k−nk} …) and
/// the right-hand side y_k.
fn regression(u: &[f64], y: &[f64], o: &ArxOrder) -> (DMatrix<f64>, DVector<f64>) {
    let k0 = o.first_row();
    let rows = y.len() - k0;
    let phi = DMatrix::from_fn(rows, o.parameters(), |r, c| {
        let k = k0 + r;
        if c < o.na {
            -y[k - 1 - c]
        } else {
            u[k - o.nk - (c - o.na)]
        }
    });
    (phi, DVector::from_column_slice(&y[k0..]))
}
