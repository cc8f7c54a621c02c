//! Prefiltering before a fit (Ljung, *System Identification*, 2nd ed., §14.4): the same
//! low-pass filter L applied to the input and to the output leaves their relation
//! unchanged (A·L y = B·L u whenever A y = B u, both filters starting at rest), and weights
//! the equation error by |L|², so that a fit at a high sampling rate is not spent on the
//! noise above the band of the structure. Decimation after the filter keeps one sample in
//! `factor`.
//!
//! The filter is a Butterworth low-pass of order 4, two biquads from the bilinear
//! transform with the cut-off pre-warped (Oppenheim & Schafer, *Discrete-Time Signal
//! Processing*, 3rd ed., §7.2).

use super::signal::check_dt;
use super::IdentifyError;
use std::f64::consts::PI;

/// Order of the Butterworth low-pass.
pub const ORDER: usize = 4;

/// Filters `x` sampled every `dt` \[s\] by a Butterworth low-pass of order 4 with cut-off
/// `cutoff_hz` (0 < cutoff < 1/(2dt)), from rest.
pub fn low_pass(x: &[f64], dt: f64, cutoff_hz: f64) -> Result<Vec<f64>, IdentifyError> {
    check_dt(dt)?;
    let nyquist = 0.5 / dt;
    if !(cutoff_hz.is_finite() && cutoff_hz > 0.0 && cutoff_hz < nyquist) {
        return Err(IdentifyError::range(
            "low-pass cut-off",
            cutoff_hz,
            "a frequency between 0 and the Nyquist frequency 1/(2dt) [Hz]",
        ));
    }
    let k = (PI * cutoff_hz * dt).tan();
    let mut y = x.to_vec();
    for section in 0..ORDER / 2 {
        // Pole pair of the normalised Butterworth polynomial: 1/Q = 2 cos((2j+1)π/(2n)).
        let inv_q = 2.0 * ((2 * section + 1) as f64 * PI / (2 * ORDER) as f64).cos();
        biquad(&mut y, k, inv_q);
    }
    Ok(y)
}

/// One bilinear low-pass biquad 1/(s²/ωc² + s/(Qωc) + 1), with K = tan(ωc dt/2), in place.
fn biquad(x: &mut [f64], k: f64, inv_q: f64) {
    let norm = 1.0 + k * inv_q + k * k;
    let b0 = k * k / norm;
    let (b1, b2) = (2.0 * b0, b0);
    let a1 = 2.0 * (k * k - 1.0) / norm;
    let a2 = (1.0 - k * inv_q + k * k) / norm;
    let (mut x1, mut x2, mut y1, mut y2) = (0.0, 0.0, 0.0, 0.0);
    for v in x.iter_mut() {
        let x0 = *v;
        let y0 = b0 * x0 + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
        (x2, x1, y2, y1) = (x1, x0, y1, y0);
        *v = y0;
    }
}

/// Keeps samples 0, factor, 2·factor, … (factor ≥ 1).
pub fn decimate(x: &[f64], factor: usize) -> Vec<f64> {
    x.iter().step_by(factor.max(1)).copied().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn butterworth_gain_is_one_half_power_at_the_cut_off() {
        // |H(f_c)| = 1/√2 for every Butterworth order (pre-warped bilinear: exact at f_c).
        let (dt, fc) = (1e-3, 25.0);
        let n = 40_000;
        let x: Vec<f64> = (0..n).map(|k| (2.0 * PI * fc * k as f64 * dt).sin()).collect();
        let y = low_pass(&x, dt, fc).unwrap();
        let tail = &y[n / 2..];
        let amp = tail.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!((amp - 0.5f64.sqrt()).abs() < 1e-3, "{amp}");
        // DC gain 1.
        let ones = low_pass(&vec![1.0; 5000], dt, fc).unwrap();
        assert!((ones[4999] - 1.0).abs() < 1e-12);
    }
}
