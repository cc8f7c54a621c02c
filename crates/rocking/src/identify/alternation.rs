//! The one timing shift that the mirror chain of impact times leaves free, taken out of
//! the ratios' alternation.
//!
//! Free rocking is symmetric about each θ̇ zero m, so successive impact times obey
//! t*ᵢ₊₁ = 2mᵢ − t*ᵢ: shifting one impact by ε shifts the next by −ε, the one after by +ε,
//! and so on. Within a sample interval θ̇ alone cannot tell these shifts apart, and the
//! ratio at impact i moves by sᵢ·ε·dᵢ, sᵢ = (−1)ⁱ, with
//!
//! dᵢ = d(θ̇⁺/θ̇⁻)/dt = (θ̈⁺ − rᵢ θ̈⁻)/θ̇⁻ \[1/s\] (≈ (1+γ)θ̈/θ̇ in magnitude),
//!
//! so a wrong ε makes the ratios alternate from one side to the other. The shift is chosen
//! locally, over the [`REACH`] impacts either side, as the least-squares ε of
//! rₖ ≈ r̄ − sₖ dₖ ε (r̄ free): the momentum model's ratio is the same at every impact. A
//! structure whose ratio truly differs from one side to the other would have that
//! difference taken out. Each shifted time stays inside its impact's sample interval.

use super::polyfit::Poly;

/// Impacts either side of the one whose shift is estimated.
pub const REACH: usize = 4;

/// An impact before its time is balanced: the time, the sample interval it must lie in,
/// and the fits of θ̇ on each side.
#[derive(Debug, Clone)]
pub struct Sides {
    /// Impact time \[s\].
    pub t: f64,
    /// Last sample time before the impact \[s\].
    pub lo: f64,
    /// First sample time after the impact \[s\].
    pub hi: f64,
    /// θ̇ before the impact \[rad/s\] (as a function of time).
    pub before: Poly,
    /// θ̇ after the impact \[rad/s\].
    pub after: Poly,
}

impl Sides {
    /// θ̇⁺/θ̇⁻ at time `t` \[-\].
    pub fn ratio(&self, t: f64) -> f64 {
        self.after.value(t) / self.before.value(t)
    }
    /// d(θ̇⁺/θ̇⁻)/dt at time `t` \[1/s\].
    fn ratio_rate(&self, t: f64) -> f64 {
        (self.after.slope(t) - self.ratio(t) * self.before.slope(t)) / self.before.value(t)
    }
}

/// Shifts the times of each run of successive impacts (`None` breaks a run).
pub fn balance(impacts: &mut [Option<Sides>]) {
    let mut start = 0;
    while start < impacts.len() {
        let len = impacts[start..].iter().take_while(|s| s.is_some()).count();
        let run: Vec<Sides> = impacts[start..start + len].iter().flatten().cloned().collect();
        for (k, t) in balanced_times(&run).into_iter().enumerate() {
            if let Some(s) = impacts[start + k].as_mut() {
                s.t = t;
            }
        }
        start += len + 1;
    }
}

/// The balanced times of one run.
fn balanced_times(run: &[Sides]) -> Vec<f64> {
    let points: Vec<Point> = run
        .iter()
        .enumerate()
        .map(|(k, s)| Point {
            r: s.ratio(s.t),
            u: parity(k) * s.ratio_rate(s.t),
            w: s.before.value(s.t).powi(2),
        })
        .collect();
    (0..run.len())
        .map(|k| {
            let window = k.saturating_sub(REACH)..(k + REACH + 1).min(run.len());
            let eps = shift(&points[window]);
            (run[k].t + parity(k) * eps).clamp(run[k].lo, run[k].hi)
        })
        .collect()
}

fn parity(k: usize) -> f64 {
    if k.is_multiple_of(2) {
        1.0
    } else {
        -1.0
    }
}

/// One impact in the regression: its ratio r \[-\], sₖdₖ \[1/s\] and weight θ̇⁻²
/// \[rad²/s²\] (white noise of the record moves r by about σ/|θ̇⁻|).
struct Point {
    r: f64,
    u: f64,
    w: f64,
}

/// Weighted least-squares ε of r ≈ r̄ − u ε: ε = −Σw(u − ū)(r − r̄)/Σw(u − ū)² \[s\]
/// (weighted means ū, r̄); 0 with fewer than three impacts or no spread in u.
fn shift(p: &[Point]) -> f64 {
    let sw: f64 = p.iter().map(|q| q.w).sum();
    if p.len() < 3 || sw <= 0.0 || !sw.is_finite() {
        return 0.0;
    }
    let rm = p.iter().map(|q| q.w * q.r).sum::<f64>() / sw;
    let um = p.iter().map(|q| q.w * q.u).sum::<f64>() / sw;
    let suu: f64 = p.iter().map(|q| q.w * (q.u - um).powi(2)).sum();
    let sur: f64 = p.iter().map(|q| q.w * (q.u - um) * (q.r - rm)).sum();
    if suu > 0.0 && suu.is_finite() {
        -sur / suu
    } else {
        0.0
    }
}
