//! What a free-rocking record can support: the conditions under which the ratios θ̇⁺/θ̇⁻
//! of a [`RestitutionEstimate`] are not, or not all of, the coefficient of restitution,
//! each a [`Warning`] with a code and a sentence naming what would help.
//!
//! | code | condition | why it matters |
//! | --- | --- | --- |
//! | `ratio_above_one` | an impact's ratio > 1 | an impact cannot add energy: that ratio is a fit's error, larger than 1 − γ |
//! | `too_few_samples` | impacts not taken because a half-cycle beside them holds fewer than [`MIN_FIT_SAMPLES`] samples | the decay is cut short; a rate of [`MIN_FIT_SAMPLES`]/T½ would take them |
//! | `impacts_missed` | impacts seen (a θ̇ stretch between zeros, a sign change of θ) but not measured, at least [`MIN_SPEED_FRACTION`] of the fastest | the record does not resolve them (noise, or a jump not found) |
//! | `ground_moves` | the ground's acceleration is not zero | the record is forced, not free rocking: θ̇ changes at the impact and between impacts under the ground's push, and the ratios are not the restitution |

use super::restitution::{Missed, RestitutionEstimate, Signal, MIN_FIT_SAMPLES, MIN_SPEED_FRACTION};

/// What is wrong with a record.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WarningCode {
    /// Impacts whose ratio exceeds 1 (energy gained).
    RatioAboveOne,
    /// Impacts not taken: a half-cycle beside them is too short for the sampling rate.
    TooFewSamples,
    /// Impacts seen but not measured.
    ImpactsMissed,
    /// The ground moves: not free rocking.
    GroundMoves,
}

impl WarningCode {
    /// The machine-readable name: `ratio_above_one`, `too_few_samples`, `impacts_missed`,
    /// `ground_moves`.
    pub fn name(self) -> &'static str {
        match self {
            WarningCode::RatioAboveOne => "ratio_above_one",
            WarningCode::TooFewSamples => "too_few_samples",
            WarningCode::ImpactsMissed => "impacts_missed",
            WarningCode::GroundMoves => "ground_moves",
        }
    }
}

/// A condition the record's estimate does not meet, and what would help.
#[derive(Debug, Clone, PartialEq)]
pub struct Warning {
    /// Which condition.
    pub code: WarningCode,
    /// One sentence: what was found, and what would help.
    pub message: String,
}

/// The warnings of an estimate from a record of `signal` sampled every `dt` \[s\].
pub fn check_estimate(est: &RestitutionEstimate, signal: Signal, dt: f64) -> Vec<Warning> {
    [
        above_one(est, signal),
        too_few_samples(&est.missed, dt),
        missed(&est.missed, signal),
    ]
    .into_iter()
    .flatten()
    .collect()
}

/// "1 impact", "2 impacts".
fn impacts(n: usize) -> String {
    format!("{n} impact{}", if n == 1 { "" } else { "s" })
}

/// What a record of `signal` would be better as.
fn remedy(signal: Signal) -> &'static str {
    match signal {
        Signal::Theta => "give θ̇ (--columns t_s,theta_dot_rad_s in a history.csv) or sample faster",
        Signal::ThetaDot => "sample faster, or with less noise",
    }
}

fn above_one(est: &RestitutionEstimate, signal: Signal) -> Option<Warning> {
    let above: Vec<_> = est.impacts.iter().filter(|i| i.ratio > 1.0).collect();
    let worst = above.iter().max_by(|a, b| a.ratio.total_cmp(&b.ratio))?;
    Some(Warning {
        code: WarningCode::RatioAboveOne,
        message: format!(
            "{} of {} impacts gain energy (θ̇⁺/θ̇⁻ up to {:.4} at t = {:.4} s): an impact cannot, \
             so their fits are off by more than 1 − γ and the mean is not to be trusted; {}",
            above.len(),
            est.impacts.len(),
            worst.ratio,
            worst.t,
            remedy(signal)
        ),
    })
}

fn too_few_samples(missed: &[Missed], dt: f64) -> Option<Warning> {
    let short: Vec<&Missed> = missed.iter().filter(|m| m.samples < MIN_FIT_SAMPLES).collect();
    let fewest = short.iter().map(|m| m.samples).min()?;
    let rate = MIN_FIT_SAMPLES as f64 / (fewest.max(1) as f64 * dt);
    Some(Warning {
        code: WarningCode::TooFewSamples,
        message: format!(
            "{} faster than {} of the fastest not taken: a half-cycle beside them holds \
             fewer than {MIN_FIT_SAMPLES} samples (as few as {fewest} at {:.1} Hz); sample at \
             {rate:.0} Hz or more to take them",
            impacts(short.len()),
            MIN_SPEED_FRACTION,
            1.0 / dt
        ),
    })
}

fn missed(missed: &[Missed], signal: Signal) -> Option<Warning> {
    let n = missed.iter().filter(|m| m.samples >= MIN_FIT_SAMPLES).count();
    (n > 0).then(|| Warning {
        code: WarningCode::ImpactsMissed,
        message: format!(
            "{} faster than {MIN_SPEED_FRACTION} of the fastest seen but not measured \
             (no jump found clear of the noise); {}",
            impacts(n),
            remedy(signal)
        ),
    })
}

/// The warning for a ground acceleration `ground` (column `column`, any unit) that is not
/// zero everywhere: the record is forced.
pub fn ground_moves(ground: &[f64], column: &str) -> Option<Warning> {
    let peak = ground.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    (peak > 0.0).then(|| Warning {
        code: WarningCode::GroundMoves,
        message: format!(
            "the ground moves (|{column}| up to {peak:.4}): this is not free rocking, the ground's \
             push changes θ̇ between and at the impacts, and the ratios are not the restitution; \
             give a free-rocking record (the ground at rest)"
        ),
    })
}
