//! The ARX estimate over sliding windows: windows of S seconds advanced by S/2 (half
//! overlap), each fitted on its own, so that frequency and damping can be followed in time
//! (a simple stand-in for an adaptive filter).

use super::arx::{fit_arx, ArxOrder};
use super::modes::Mode;
use super::signal::check_dt;
use super::IdentifyError;

/// The estimate over one window.
#[derive(Debug, Clone, PartialEq)]
pub struct WindowEstimate {
    /// Time of the window's first sample from the start of the signals \[s\].
    pub t_start: f64,
    /// Time of its last sample \[s\].
    pub t_end: f64,
    /// The physical modes found (largest resonance first); empty when none.
    pub modes: Vec<Mode>,
    /// Why the window could not be fitted (a constant or rank-deficient stretch), if so.
    pub failure: Option<String>,
}

/// Fits `order` over windows of `window_s` seconds advanced by half of it.
pub fn sliding_windows(
    u: &[f64],
    y: &[f64],
    dt: f64,
    order: ArxOrder,
    window_s: f64,
) -> Result<Vec<WindowEstimate>, IdentifyError> {
    check_dt(dt)?;
    order.validate()?;
    if !(window_s.is_finite() && window_s > 0.0) {
        return Err(IdentifyError::range("window", window_s, "a window length > 0 [s]"));
    }
    let len = (window_s / dt).round() as usize;
    if len < order.min_samples() {
        return Err(IdentifyError::TooFewSamples {
            got: len,
            needed: order.min_samples(),
            what: format!("a window of an ARX({},{}) model", order.na, order.nb),
        });
    }
    if u.len() != y.len() || y.len() < len {
        return Err(IdentifyError::TooFewSamples {
            got: y.len().min(u.len()),
            needed: len,
            what: "one window".to_string(),
        });
    }
    let hop = (len / 2).max(1);
    let starts = (0..).map(|i| i * hop).take_while(|s| s + len <= y.len());
    Ok(starts
        .map(|s| {
            let (t_start, t_end) = (s as f64 * dt, (s + len - 1) as f64 * dt);
            match fit_arx(&u[s..s + len], &y[s..s + len], dt, order) {
                Ok(fit) => WindowEstimate {
                    t_start,
                    t_end,
                    modes: fit.physical_modes().copied().collect(),
                    failure: None,
                },
                Err(e) => WindowEstimate {
                    t_start,
                    t_end,
                    modes: Vec::new(),
                    failure: Some(e.to_string()),
                },
            }
        })
        .collect())
}
