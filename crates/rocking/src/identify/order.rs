//! Choosing the ARX order by an information criterion (Ljung, *System Identification*,
//! 2nd ed., §16.4): for N fitted rows, d = na + nb parameters and the mean squared
//! equation error V,
//!
//! ```text
//! AIC = N ln V + 2d          (Akaike)
//! MDL = N ln V + d ln N      (Rissanen's minimum description length)
//! ```
//!
//! The candidates are na = 1 … max_na with nb = na + 1 for nk = 0 (a direct feedthrough,
//! as for an absolute acceleration) and nb = na otherwise. MDL decides (it is consistent;
//! AIC tends to over-fit); the choice AIC would make is reported too.

use super::arx::{check_signals, fit_arx, ArxFit, ArxOrder};
use super::IdentifyError;

/// Which criterion chose the order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Criterion {
    /// Akaike's information criterion.
    Aic,
    /// Rissanen's minimum description length.
    Mdl,
}

impl Criterion {
    /// The name used in outputs.
    pub fn name(self) -> &'static str {
        match self {
            Criterion::Aic => "AIC",
            Criterion::Mdl => "MDL",
        }
    }
}

/// One candidate order and its fit.
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    /// The order tried.
    pub order: ArxOrder,
    /// The fit, or `None` when the regressor was rank deficient.
    pub fit: Option<ArxFit>,
    /// AIC (dimensionless; only differences matter), `None` without a fit.
    pub aic: Option<f64>,
    /// MDL (dimensionless), `None` without a fit.
    pub mdl: Option<f64>,
}

impl Candidate {
    /// Does the fit have a pole that is not a physical mode (unstable, ζ ≤ 0 or ≥ 1,
    /// duplicated, at Nyquist, cancelled)?
    pub fn has_spurious_poles(&self) -> bool {
        self.fit
            .as_ref()
            .is_some_and(|f| f.modes.iter().any(|m| !m.is_physical()))
    }
    /// Does the fit have an unstable pole?
    pub fn is_unstable(&self) -> bool {
        self.fit
            .as_ref()
            .is_some_and(|f| f.modes.iter().any(|m| m.pole.norm() >= 1.0))
    }
}

/// The candidates and the choice.
#[derive(Debug, Clone, PartialEq)]
pub struct OrderSelection {
    /// Every order tried, by increasing na.
    pub candidates: Vec<Candidate>,
    /// Index of the candidate chosen (by MDL) in `candidates`.
    pub chosen: usize,
    /// Index of the candidate AIC would choose.
    pub aic_choice: usize,
    /// The criterion that decided.
    pub decided_by: Criterion,
}

impl OrderSelection {
    /// The chosen fit.
    pub fn fit(&self) -> &ArxFit {
        self.candidates[self.chosen]
            .fit
            .as_ref()
            .expect("the chosen candidate has a fit")
    }
}

/// Fits na = 1 … `max_na` (1 ..= 60) with delay `nk` and chooses by MDL.
pub fn select_order(u: &[f64], y: &[f64], dt: f64, nk: usize, max_na: usize) -> Result<OrderSelection, IdentifyError> {
    if !(1..=60).contains(&max_na) {
        return Err(IdentifyError::range("max_na", max_na, "an order in 1..=60"));
    }
    let order = |na: usize| ArxOrder {
        na,
        nb: if nk == 0 { na + 1 } else { na },
        nk,
    };
    check_signals(u, y, &order(1))?;
    let candidates: Vec<Candidate> = (1..=max_na)
        .map(order)
        .take_while(|o| y.len() >= o.min_samples())
        .map(|o| candidate(u, y, dt, o))
        .collect::<Result<_, _>>()?;
    let best = |key: fn(&Candidate) -> Option<f64>| {
        candidates
            .iter()
            .enumerate()
            .filter_map(|(i, c)| key(c).map(|v| (i, v)))
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .map(|(i, _)| i)
    };
    let chosen = best(|c| c.mdl).ok_or(IdentifyError::RankDeficient {
        condition_number: f64::INFINITY,
        na: 1,
        nb: order(1).nb,
    })?;
    let aic_choice = best(|c| c.aic).unwrap_or(chosen);
    Ok(OrderSelection {
        candidates,
        chosen,
        aic_choice,
        decided_by: Criterion::Mdl,
    })
}

/// One candidate: a rank-deficient regressor is a candidate without a fit, not an error.
fn candidate(u: &[f64], y: &[f64], dt: f64, order: ArxOrder) -> Result<Candidate, IdentifyError> {
    match fit_arx(u, y, dt, order) {
        Ok(fit) => {
            let n = fit.rows as f64;
            let d = order.parameters() as f64;
            let lnv = fit.loss().max(f64::MIN_POSITIVE).ln();
            Ok(Candidate {
                order,
                aic: Some(n * lnv + 2.0 * d),
                mdl: Some(n * lnv + d * n.ln()),
                fit: Some(fit),
            })
        }
        Err(IdentifyError::RankDeficient { .. }) => Ok(Candidate {
            order,
            fit: None,
            aic: None,
            mdl: None,
        }),
        Err(e) => Err(e),
    }
}
