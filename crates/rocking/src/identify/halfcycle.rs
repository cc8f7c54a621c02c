//! The fit of θ̇ over a whole half-cycle of free rocking (from one impact to the next),
//! odd about the half-cycle's θ̇ zero m.
//!
//! Between impacts free rocking is conservative and time-reversible, so θ is even and θ̇
//! odd about m: θ̇(m + s) = −θ̇(m − s). Under the paper's constant-moment law (Eq. 5)
//! θ̇ = −a·sgn θ·s is a line; under the exact rotation it is sinh-like, an odd series in s.
//! The fit is
//!
//! θ̇(t) ≈ c₀ + c₁u (+ c₃u³ from [`CUBIC_SAMPLES`], + c₅u⁵ from [`QUINTIC_SAMPLES`]
//! samples), u = (t − m)/h,
//!
//! with h the half-width of the samples about m \[s\]; c₀ absorbs the error of m. All the
//! samples of the half-cycle enter, so θ̇ at its ends (θ̇⁺ of the impact before, θ̇⁻ of
//! the impact after) is known far better than from a local fit of a few samples.

use super::lsq;
use super::polyfit::Poly;
use nalgebra::{DMatrix, DVector};

/// Fewest samples for a fit (the line).
pub const MIN_SAMPLES: usize = 4;

/// From this many samples the fit takes the odd cubic term: a short half-cycle is nearly
/// a line under either law, and the extra term would only add noise.
pub const CUBIC_SAMPLES: usize = 30;

/// From this many samples the fit takes the odd quintic term too.
pub const QUINTIC_SAMPLES: usize = 80;

/// Fits θ̇ samples (t \[s\], x \[rad/s\]) odd about `m` \[s\]; `None` with fewer than
/// [`MIN_SAMPLES`] samples or a degenerate fit. The result is a [`Poly`] in (t − m)/h.
pub fn odd_fit(t: &[f64], x: &[f64], m: f64) -> Option<Poly> {
    let n = t.len();
    if n < MIN_SAMPLES || x.len() != n {
        return None;
    }
    let h = t
        .iter()
        .fold(0.0f64, |a, v| a.max((v - m).abs()))
        .max(f64::MIN_POSITIVE);
    let powers: &[i32] = if n >= QUINTIC_SAMPLES {
        &[0, 1, 3, 5]
    } else {
        &[0, 1, 3]
    };
    let phi = DMatrix::from_fn(n, powers.len(), |r, p| ((t[r] - m) / h).powi(powers[p]));
    let ls = lsq::solve(&phi, &DVector::from_column_slice(x))?;
    let mut c = vec![0.0; *powers.last()? as usize + 1];
    for (p, v) in powers.iter().zip(&ls.theta) {
        c[*p as usize] = *v;
    }
    let rms = (ls.residuals.iter().map(|e| e * e).sum::<f64>() / n as f64).sqrt();
    Some(Poly {
        t0: m,
        scale: h,
        c,
        residual_rms: rms,
        n,
    })
}
