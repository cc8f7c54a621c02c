//! The coefficient of restitution from a free-rocking record: each impact's angular
//! velocity just before (θ̇⁻) and just after (θ̇⁺) and their ratio θ̇⁺/θ̇⁻, which the
//! momentum model predicts as γ = 1 − 2Mb²/I_o.
//!
//! **From θ̇** (an angular-velocity record): θ̇ is nearly linear between impacts (the
//! paper's observation) and jumps towards zero at each impact. The record is cut at the
//! zeros of θ̇ (the rotation's extrema, located by a local cubic fit); between two zeros
//! lies one impact, at the split near the largest |θ̇| where a curve fitted to all the
//! samples of each side (a cubic from 10 samples, a quadratic from 6, else a line) fits
//! best (when several fit as well within the noise, the impact lies in the union of their
//! sample intervals). Free rocking is conservative and
//! time-reversible between impacts, so each stretch is symmetric about its θ̇ zero m:
//! t*_{j+1} = 2m_j − t*_j. Each impact is known to lie in its sample interval; the
//! neighbours' intervals, mirrored through the zeros between (and widened by six times
//! the zeros' standard errors at each step), narrow it down (`chain`). θ̇⁻ and θ̇⁺ at t*
//! come from fits of the whole half-cycle on each side, odd about its θ̇ zero
//! (`halfcycle`; a local fit of half the side when the neighbouring impact was not
//! found). The mirror chain leaves one shift free, +ε, −ε, +ε… from impact to impact,
//! which makes the ratios alternate; it is chosen so that they do not (`alternation`).
//!
//! An impact whose jump |θ̇⁻| − |θ̇⁺| (at the end of its interval) does not stand out of
//! the record's noise (ten times its robust deviation) is not taken; impacts slower than a tenth of the fastest are
//! left out of the statistics (and counted). The half-periods between successive impacts
//! shorten with the amplitude.
//!
//! **From θ** (a rotation record): each impact is a zero of θ, between two arcs each fitted
//! whole (`rotation`).
//!
//! Impacts whose shorter fit either side holds fewer than [`MIN_FIT_SAMPLES`] samples are
//! not taken. Impacts seen (a θ̇ stretch between zeros, a sign change of θ) but not taken
//! are counted as missed when they look at least [`MIN_SPEED_FRACTION`] of the fastest;
//! the samples of the fits about each impact are kept. What these say about the record is `quality`'s.

use super::alternation::{balance, Sides};
use super::chain::{chain_times, Zero};
use super::halfcycle::odd_fit;
use super::polyfit::{polyfit, Poly};
use super::rotation::from_theta;
use super::signal::check_signal;
use super::IdentifyError;
use crate::model::{by_name, UnknownName};
use std::str::FromStr;

/// Which quantity the record holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Signal {
    /// Angular velocity θ̇ \[rad/s\].
    ThetaDot,
    /// Rotation θ \[rad\].
    Theta,
}

impl Signal {
    /// Both quantities, in the documented order.
    pub const ALL: [Signal; 2] = [Signal::ThetaDot, Signal::Theta];

    /// The name used on the command line: `theta-dot` or `theta`.
    pub fn name(self) -> &'static str {
        match self {
            Signal::ThetaDot => "theta-dot",
            Signal::Theta => "theta",
        }
    }
}

impl FromStr for Signal {
    type Err = UnknownName;
    /// `theta-dot` or `theta`; an error names the option `quantity`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        by_name("quantity", &Signal::ALL, Signal::name, s)
    }
}

/// One impact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Impact {
    /// Time of the impact \[s\].
    pub t: f64,
    /// θ̇⁻, just before \[rad/s\].
    pub theta_dot_before: f64,
    /// θ̇⁺, just after \[rad/s\].
    pub theta_dot_after: f64,
    /// θ̇⁺/θ̇⁻ \[-\].
    pub ratio: f64,
    /// Time to the next impact found (the amplitude-dependent half-period) \[s\], if any.
    pub half_period_after: Option<f64>,
    /// Samples of the shorter of the two fits either side (θ̇⁻'s and θ̇⁺'s).
    pub samples: usize,
}

/// The impacts of a record and their statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct RestitutionEstimate {
    /// The impacts, in time order.
    pub impacts: Vec<Impact>,
    /// Mean of the ratios \[-\].
    pub mean_ratio: f64,
    /// Sample standard deviation of the ratios (0 for one impact) \[-\].
    pub std_ratio: f64,
    /// Robust estimate of the record's white noise (units of the record).
    pub noise: f64,
    /// Impacts found but left out: slower than [`MIN_SPEED_FRACTION`] of the fastest.
    pub skipped: usize,
    /// Impacts seen but not taken (a fit either side of fewer than [`MIN_FIT_SAMPLES`], or a
    /// jump lost in the noise) that look at least [`MIN_SPEED_FRACTION`] of the fastest.
    pub missed: Vec<Missed>,
    /// Fewest samples in a fit either side of an impact taken (the shortest half-cycle).
    pub fewest_samples: usize,
}

/// An impact seen but not taken.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Missed {
    /// A crude |θ̇⁻| (the largest |θ̇| of its stretch, or the secant of θ across its
    /// crossing) \[rad/s\].
    pub speed: f64,
    /// Samples of the shorter side (the half-cycle before or after).
    pub samples: usize,
}

/// What a record's search gives: the impacts measured and the crude speeds |θ̇⁻|
/// \[rad/s\] of the impacts seen but not measured.
#[derive(Debug, Clone, Default)]
pub struct Found {
    /// The impacts measured, in time order.
    pub impacts: Vec<Impact>,
    /// The impacts seen but not measured.
    pub unmeasured: Vec<Missed>,
}

/// The impact is looked for this many samples either side of the largest |θ̇|.
pub const SPLIT_REACH: usize = 5;

/// An impact's jump |θ̇⁻| − |θ̇⁺| must exceed this many times the record's noise.
pub const JUMP_NOISES: f64 = 10.0;

/// Fewest samples on each side of an impact.
pub const MIN_SIDE: usize = 3;

/// Impacts whose shorter fit holds fewer samples are not taken (and counted as missed):
/// from a θ̇ record at 50 Hz, a half-cycle of 5 samples gave a ratio 0.47 off.
pub const MIN_FIT_SAMPLES: usize = 6;

/// Impacts with |θ̇⁻| below this fraction of the fastest are left out: near rest they have
/// few samples between them and the noise dominates, so their ratios are unreliable.
pub const MIN_SPEED_FRACTION: f64 = 0.1;

/// Finds the impacts of a free-rocking record `x(t)` of quantity `signal`; `name` names
/// the record in errors. `t` strictly increasing \[s\].
pub fn identify_restitution(
    t: &[f64],
    x: &[f64],
    signal: Signal,
    name: &str,
) -> Result<RestitutionEstimate, IdentifyError> {
    check_record(t, x, name)?;
    let (noise, mut found) = match signal {
        Signal::ThetaDot => {
            let noise = noise_level(x, 2);
            (noise, from_theta_dot(t, x, noise))
        }
        Signal::Theta => {
            let noise = noise_level(x, 3);
            (noise, from_theta(t, x, noise))
        }
    };
    let (kept, short): (Vec<Impact>, Vec<Impact>) =
        found.impacts.into_iter().partition(|i| i.samples >= MIN_FIT_SAMPLES);
    found.unmeasured.extend(short.iter().map(|i| Missed {
        speed: i.theta_dot_before.abs(),
        samples: i.samples,
    }));
    found.impacts = with_half_periods(kept);
    let fastest = found
        .impacts
        .iter()
        .fold(0.0f64, |m, i| m.max(i.theta_dot_before.abs()));
    let fast_enough = |v: f64| v.abs() >= MIN_SPEED_FRACTION * fastest;
    let missed: Vec<Missed> = found.unmeasured.into_iter().filter(|m| fast_enough(m.speed)).collect();
    let (impacts, slow): (Vec<Impact>, Vec<Impact>) =
        found.impacts.into_iter().partition(|i| fast_enough(i.theta_dot_before));
    let fewest_samples = impacts.iter().map(|i| i.samples).min().unwrap_or(0);
    if impacts.is_empty() {
        return Err(IdentifyError::NoImpacts {
            signal: name.to_string(),
            found: 0,
            needed: 1,
        });
    }
    let (mean_ratio, std_ratio) = mean_std(impacts.iter().map(|i| i.ratio));
    Ok(RestitutionEstimate {
        impacts,
        mean_ratio,
        std_ratio,
        noise,
        skipped: slow.len(),
        missed,
        fewest_samples,
    })
}

/// The mean and the sample standard deviation (0 for one value) of `v`.
fn mean_std(v: impl Iterator<Item = f64> + Clone) -> (f64, f64) {
    let n = v.clone().count() as f64;
    let mean = v.clone().sum::<f64>() / n;
    let var = if n > 1.0 {
        v.map(|r| (r - mean).powi(2)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    (mean, var.sqrt())
}

fn check_record(t: &[f64], x: &[f64], name: &str) -> Result<(), IdentifyError> {
    if t.len() != x.len() {
        return Err(IdentifyError::LengthMismatch {
            input: t.len(),
            output: x.len(),
        });
    }
    check_signal(&format!("{name} (time)"), t)?;
    check_signal(name, x)?;
    if t.len() < 4 * MIN_SIDE {
        return Err(IdentifyError::TooFewSamples {
            got: t.len(),
            needed: 4 * MIN_SIDE,
            what: format!("{name}: a free-rocking record"),
        });
    }
    if let Some(k) = t.windows(2).position(|w| w[1] <= w[0]) {
        return Err(IdentifyError::range(
            "time",
            format!("{} after {} (sample {})", t[k + 1], t[k], k + 1),
            "strictly increasing times [s]",
        ));
    }
    Ok(())
}

/// The white noise of a piecewise-smooth record from its differences of `order` 2 (θ̇,
/// nearly linear between impacts) or 3 (θ, nearly parabolic): 1.4826·median|Δᵏx|/√C(2k, k)
/// (Δᵏx of white noise of deviation σ has deviation σ√C(2k, k), √6 and √20; the median
/// ignores the few impacts).
fn noise_level(x: &[f64], order: usize) -> f64 {
    let (taps, norm): (&[f64], f64) = if order == 3 {
        (&[-1.0, 3.0, -3.0, 1.0], 20f64.sqrt())
    } else {
        (&[1.0, -2.0, 1.0], 6f64.sqrt())
    };
    let mut d: Vec<f64> = x
        .windows(taps.len())
        .map(|w| w.iter().zip(taps).map(|(a, b)| a * b).sum::<f64>().abs())
        .collect();
    if d.is_empty() {
        return 0.0;
    }
    let mid = d.len() / 2;
    let (_, m, _) = d.select_nth_unstable_by(mid, f64::total_cmp);
    1.4826 * *m / norm
}

/// Sign changes of x with hysteresis: pairs (last sample beyond −band/+band on one side,
/// first beyond it on the other).
pub(super) fn crossings(x: &[f64], band: f64) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut last: Option<(usize, bool)> = None;
    for (k, &v) in x.iter().enumerate() {
        if v.abs() <= band {
            continue;
        }
        let positive = v > 0.0;
        match last {
            Some((i, s)) if s != positive => out.push((i, k)),
            _ => {}
        }
        last = Some((k, positive));
    }
    out
}

/// Samples whose times lie in [a, b], as an index range.
fn span(t: &[f64], a: f64, b: f64) -> std::ops::Range<usize> {
    let lo = t.partition_point(|v| *v < a);
    let hi = t.partition_point(|v| *v <= b);
    lo..hi.max(lo)
}

/// The zeros of θ̇ by a local cubic (a line with fewer than 12 samples) over a quarter of
/// the distance to the neighbouring crossings on each side.
fn zeros(t: &[f64], x: &[f64], band: f64) -> Vec<Zero> {
    let crude: Vec<f64> = crossings(x, band).iter().map(|&(i, k)| 0.5 * (t[i] + t[k])).collect();
    let (first, last) = (t[0], t[t.len() - 1]);
    (0..crude.len())
        .filter_map(|j| {
            let before = if j > 0 { crude[j - 1] } else { first };
            let after = crude.get(j + 1).copied().unwrap_or(last);
            let w = 0.25 * (crude[j] - before).min(after - crude[j]);
            let r = span(t, crude[j] - w, crude[j] + w);
            let degree = if r.len() >= 12 { 3 } else { 1 };
            let p = polyfit(&t[r.clone()], &x[r.clone()], degree)?;
            let z = p.root_near(crude[j])?;
            let slope = p.slope(z).abs();
            let sigma = p.residual_rms / (slope * (p.n as f64).sqrt()).max(f64::MIN_POSITIVE);
            (z > crude[j] - w && z < crude[j] + w).then_some(Zero { t: z, sigma })
        })
        .collect()
}

/// An impact's sample interval and the fits on either side.
struct Bracket {
    lo: f64,
    hi: f64,
    left: Poly,
    right: Poly,
}

/// The local fit of the `n` samples ending at `end` (inclusive) or starting at `start`.
fn side_fit(t: &[f64], x: &[f64], r: std::ops::Range<usize>) -> Option<Poly> {
    let degree = if r.len() >= 8 { 2 } else { 1 };
    polyfit(&t[r.clone()], &x[r], degree)
}

/// The samples k_lo ..= k_hi after which the impact may lie (split between k and k+1):
/// those near the largest |θ̇| whose split fits best, within the noise. Each side's curve
/// is fitted to all its samples, so a wrong split puts a sample of the other side into one
/// of them; a sample near where the two curves cross may belong to either side.
fn split(t: &[f64], x: &[f64], r: std::ops::Range<usize>, noise: f64) -> Option<(usize, usize)> {
    let peak = r.clone().max_by(|&a, &b| x[a].abs().total_cmp(&x[b].abs()))?;
    let split_sse = |k: usize| -> Option<f64> {
        let (l, rr) = (r.start..k + 1, k + 1..r.end);
        if l.len() < MIN_SIDE || rr.len() < MIN_SIDE {
            return None;
        }
        let deg = |n: usize| {
            if n >= 10 {
                3
            } else if n >= 6 {
                2
            } else {
                1
            }
        };
        let a = polyfit(&t[l.clone()], &x[l.clone()], deg(l.len()))?;
        let b = polyfit(&t[rr.clone()], &x[rr.clone()], deg(rr.len()))?;
        Some(a.residual_rms.powi(2) * l.len() as f64 + b.residual_rms.powi(2) * rr.len() as f64)
    };
    let reach = SPLIT_REACH;
    let sse: Vec<(usize, f64)> = (peak.saturating_sub(reach)..=peak + reach)
        .filter(|&k| k >= r.start && k + 1 < r.end)
        .filter_map(|k| split_sse(k).map(|s| (k, s)))
        .collect();
    let best = sse.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let tie = best + 2.0 * (3.0 * noise).powi(2);
    let near = sse.iter().filter(|p| p.1 <= tie).map(|p| p.0);
    let (k_lo, k_hi) = near.fold((usize::MAX, 0), |(a, b), k| (a.min(k), b.max(k)));
    (k_lo != usize::MAX).then_some((k_lo, k_hi))
}

/// The impact between two θ̇ zeros (or the record's ends): samples `r`.
fn bracket(t: &[f64], x: &[f64], r: std::ops::Range<usize>, noise: f64) -> Option<Bracket> {
    if r.len() < 2 * MIN_SIDE {
        return None;
    }
    let (k_lo, k_hi) = split(t, x, r.clone(), noise)?;
    let (n_left, n_right) = (k_lo + 1 - r.start, r.end - k_hi - 1);
    if n_left < MIN_SIDE || n_right < MIN_SIDE {
        return None;
    }
    let left = side_fit(t, x, k_lo + 1 - (n_left / 2).max(MIN_SIDE).min(n_left)..k_lo + 1)?;
    let right = side_fit(t, x, k_hi + 1..k_hi + 1 + (n_right / 2).max(MIN_SIDE).min(n_right))?;
    // Both sides at the end of the impact's interval: |θ̇| has grown on the way in and
    // fallen on the way out since the impact, so this is the largest the jump can look.
    let hi = t[k_hi + 1];
    let (before, after) = (left.value(hi), right.value(hi));
    // The jump must stand out of the noise, or the split is a guess.
    let clear = JUMP_NOISES * noise;
    let jump = before.abs() - after.abs();
    (before.signum() == after.signum() && after.abs() > clear && jump.abs() > clear).then_some(Bracket {
        lo: t[k_lo],
        hi,
        left,
        right,
    })
}

fn from_theta_dot(t: &[f64], x: &[f64], noise: f64) -> Found {
    let amp = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let band = (0.02 * amp).max(4.0 * noise);
    let zs = zeros(t, x, band);
    if zs.is_empty() {
        // No rotation extremum: no rocking back and forth, no impact to find.
        return Found::default();
    }
    let mut bounds = vec![t[0]];
    bounds.extend(zs.iter().map(|z| z.t));
    bounds.push(t[t.len() - 1]);
    let brackets: Vec<Option<Bracket>> = bounds
        .windows(2)
        .map(|w| bracket(t, x, span(t, w[0], w[1]), noise))
        .collect();
    let intervals: Vec<Option<(f64, f64)>> = brackets.iter().map(|b| b.as_ref().map(|b| (b.lo, b.hi))).collect();
    let times = chain_times(&intervals, &zs);
    let mut sides: Vec<Option<Sides>> = (0..brackets.len())
        .map(|j| {
            let b = brackets[j].as_ref()?;
            let before = j
                .checked_sub(1)
                .and_then(|i| half_cycle(t, x, &brackets, zs[i].t, i))
                .unwrap_or_else(|| b.left.clone());
            let after = half_cycle(t, x, &brackets, zs.get(j)?.t, j).unwrap_or_else(|| b.right.clone());
            Some(Sides {
                t: times[j],
                lo: b.lo,
                hi: b.hi,
                before,
                after,
            })
        })
        .collect();
    balance(&mut sides);
    let sides: Vec<&Sides> = sides.iter().flatten().collect();
    Found {
        impacts: sides
            .iter()
            .map(|s| impact(s.t, s.before.value(s.t), s.after.value(s.t), s.before.n.min(s.after.n)))
            .collect(),
        unmeasured: unmeasured(x, &bounds, &brackets, t),
    }
}

/// Each stretch between two θ̇ zeros whose impact was not found: its largest |θ̇| and half
/// its samples (the stretches at the record's ends may hold no impact, and are not counted).
fn unmeasured(x: &[f64], bounds: &[f64], brackets: &[Option<Bracket>], t: &[f64]) -> Vec<Missed> {
    let interior = 1..brackets.len().saturating_sub(1);
    interior
        .filter(|&j| brackets[j].is_none())
        .map(|j| {
            let r = span(t, bounds[j], bounds[j + 1]);
            Missed {
                samples: r.len() / 2,
                speed: r.fold(0.0f64, |m, k| m.max(x[k].abs())),
            }
        })
        .collect()
}

/// The odd fit of the half-cycle about θ̇ zero `m` between brackets `j` and `j + 1`: the
/// samples after the one impact's interval and before the next's; `None` when either
/// impact was not found.
fn half_cycle(t: &[f64], x: &[f64], brackets: &[Option<Bracket>], m: f64, j: usize) -> Option<Poly> {
    let (a, b) = (brackets[j].as_ref()?, brackets.get(j + 1)?.as_ref()?);
    let r = span(t, a.hi, b.lo);
    odd_fit(&t[r.clone()], &x[r], m)
}

/// The impact at `t` of θ̇⁻ `before` and θ̇⁺ `after`, from fits of at least `samples`.
pub(super) fn impact(t: f64, before: f64, after: f64, samples: usize) -> Impact {
    Impact {
        t,
        theta_dot_before: before,
        theta_dot_after: after,
        ratio: after / before,
        half_period_after: None,
        samples,
    }
}

fn with_half_periods(mut impacts: Vec<Impact>) -> Vec<Impact> {
    for j in 1..impacts.len() {
        impacts[j - 1].half_period_after = Some(impacts[j].t - impacts[j - 1].t);
    }
    impacts
}
