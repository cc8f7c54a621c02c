//! Checks of sampled signals before an identification: finite and not constant.

use super::IdentifyError;

/// Checks that every sample of `x` is finite and that `x` is not constant.
pub fn check_signal(name: &str, x: &[f64]) -> Result<(), IdentifyError> {
    if let Some(index) = x.iter().position(|v| !v.is_finite()) {
        return Err(IdentifyError::NonFinite {
            signal: name.to_string(),
            index,
        });
    }
    if let Some(&first) = x.first() {
        if x.iter().all(|&v| v == first) {
            return Err(IdentifyError::Constant {
                signal: name.to_string(),
                value: first,
            });
        }
    }
    Ok(())
}

/// Checks a time step \[s\]: finite and > 0.
pub fn check_dt(dt: f64) -> Result<(), IdentifyError> {
    if dt.is_finite() && dt > 0.0 {
        Ok(())
    } else {
        Err(IdentifyError::range("dt", dt, "a finite time step > 0 [s]"))
    }
}

/// Root mean square of `x` (0 for an empty slice).
pub fn rms(x: &[f64]) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// Variance of `x` about its mean (0 for fewer than two samples).
pub fn variance(x: &[f64]) -> f64 {
    if x.len() < 2 {
        return 0.0;
    }
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n
}
