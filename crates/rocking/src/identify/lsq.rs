//! Linear least squares min ‖Φθ − y‖₂ by a Householder QR of the column-scaled regressor
//! followed by an SVD of its small triangular factor (Golub & Van Loan, *Matrix
//! Computations*, §5.3–5.5). The normal equations ΦᵀΦθ = Φᵀy are never formed: they
//! square the condition number.

use nalgebra::{DMatrix, DVector};

/// Singular values below this fraction of the largest are treated as zero.
pub const RANK_TOLERANCE: f64 = 1e-13;

/// A least-squares solution.
#[derive(Debug, Clone, PartialEq)]
pub struct LeastSquares {
    /// The parameters θ (units of y over units of the regressor's columns).
    pub theta: Vec<f64>,
    /// The residuals y − Φθ, one per row.
    pub residuals: Vec<f64>,
    /// σ_max/σ_min of the regressor Φ as given (∞ when σ_min = 0) \[-\].
    pub condition_number: f64,
    /// σ_max/σ_min of Φ with its columns scaled to unit norm \[-\]: the rank test.
    pub scaled_condition_number: f64,
}

/// Solves min ‖Φθ − y‖₂ for a tall `phi` (rows ≥ columns ≥ 1); `None` when a column is
/// zero or the scaled regressor is rank deficient (σ_min < [`RANK_TOLERANCE`]·σ_max).
pub fn solve(phi: &DMatrix<f64>, y: &DVector<f64>) -> Option<LeastSquares> {
    let (m, n) = phi.shape();
    if n == 0 || m < n || y.len() != m {
        return None;
    }
    let norms: Vec<f64> = (0..n).map(|j| phi.column(j).norm()).collect();
    if norms.iter().any(|&s| !(s > 0.0 && s.is_finite())) {
        return None;
    }
    let mut scaled = phi.clone();
    for (j, s) in norms.iter().enumerate() {
        scaled.column_mut(j).unscale_mut(*s);
    }
    let qr = scaled.qr();
    let r = qr.r();
    let mut qty = y.clone();
    qr.q_tr_mul(&mut qty);
    let rhs = qty.rows(0, n).into_owned();
    let svd = r.clone().svd(true, true);
    let scaled_cond = ratio(&svd.singular_values);
    if !(scaled_cond.is_finite() && scaled_cond < 1.0 / RANK_TOLERANCE) {
        return None;
    }
    let z = svd.solve(&rhs, 0.0).ok()?;
    let theta: Vec<f64> = (0..n).map(|j| z[j] / norms[j]).collect();
    let residuals = (y - phi * DVector::from_column_slice(&theta)).as_slice().to_vec();
    // R·D = the triangular factor of Φ itself (Φ = Q R D), so its singular values are Φ's.
    let mut rd = r;
    for (j, s) in norms.iter().enumerate() {
        rd.column_mut(j).scale_mut(*s);
    }
    let condition_number = ratio(&rd.singular_values());
    Some(LeastSquares {
        theta,
        residuals,
        condition_number,
        scaled_condition_number: scaled_cond,
    })
}

/// σ_max/σ_min of a list of singular values (∞ when σ_min = 0).
fn ratio(s: &DVector<f64>) -> f64 {
    let max = s.iter().cloned().fold(0.0, f64::max);
    let min = s.iter().cloned().fold(f64::INFINITY, f64::min);
    if min > 0.0 {
        max / min
    } else {
        f64::INFINITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fits_a_line_exactly_and_reports_the_condition_number() {
        // y = 2 + 3x at x = 0, 1, 2, 3: exact, residuals zero.
        let phi = DMatrix::from_row_slice(4, 2, &[1.0, 0.0, 1.0, 1.0, 1.0, 2.0, 1.0, 3.0]);
        let y = DVector::from_column_slice(&[2.0, 5.0, 8.0, 11.0]);
        let s = solve(&phi, &y).unwrap();
        assert!((s.theta[0] - 2.0).abs() < 1e-14 && (s.theta[1] - 3.0).abs() < 1e-14);
        assert!(s.residuals.iter().all(|r| r.abs() < 1e-13));
        // ΦᵀΦ = [[4, 6], [6, 14]]: eigenvalues 9 ± √61, cond(Φ) = √(λmax/λmin).
        let expect = ((9.0 + 61f64.sqrt()) / (9.0 - 61f64.sqrt())).sqrt();
        assert!((s.condition_number - expect).abs() < 1e-12 * expect);
    }

    #[test]
    fn rejects_a_rank_deficient_regressor() {
        let phi = DMatrix::from_row_slice(3, 2, &[1.0, 2.0, 2.0, 4.0, 3.0, 6.0]);
        let y = DVector::from_column_slice(&[1.0, 2.0, 3.0]);
        assert!(solve(&phi, &y).is_none());
    }
}
