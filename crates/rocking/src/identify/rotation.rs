//! Impacts in a free-rocking record of the rotation θ.
//!
//! Each impact is a zero of θ (the frame lands on its other foot), and between two impacts
//! θ is one smooth arc: a parabola under the paper's constant-moment law (Eq. 5), an even
//! cosh-like curve about its extremum under the exact rotation. Each arc, from the first
//! sample after one crossing to the last before the next, is fitted whole by a polynomial
//! ([`arc_degree`]), and each impact is where two successive arcs reach θ = 0: θ̇⁻ is the
//! slope of the arc before at its own zero, θ̇⁺ the slope of the arc after at its own zero,
//! and the impact time is the mean of the two zeros. Taking each slope at its arc's zero
//! rather than at a common time makes the ratio independent of the timing: the impact
//! happens where θ = 0, wherever the samples fall.
//!
//! With few samples to an arc the fit degrades (a short arc at 100 Hz holds a handful of
//! samples as the amplitude decays and the half-period shortens); the sample counts are
//! kept so that the caller can say so.

use super::polyfit::{polyfit, Poly};
use super::restitution::{crossings, Found, Missed, MIN_FIT_SAMPLES};

/// The degree of the polynomial fitted to an arc of `n` samples: 6 from 40 samples (the
/// exact rotation's cosh to its x⁸ term), 4 from 15, else 2 (exact under Eq. 5).
pub fn arc_degree(n: usize) -> usize {
    if n >= 30 {
        6
    } else if n >= 8 {
        4
    } else {
        2
    }
}

/// The impacts of a θ record `x(t)` whose white noise is `noise` \[rad\].
pub fn from_theta(t: &[f64], x: &[f64], noise: f64) -> Found {
    let amp = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let band = (1e-3 * amp).max(4.0 * noise);
    let cs = crossings(x, band);
    if cs.is_empty() {
        return Found::default();
    }
    let arcs: Vec<Option<Poly>> = (0..=cs.len()).map(|j| arc(t, x, &cs, j, band)).collect();
    let mut found = Found::default();
    for (j, &(i, k)) in cs.iter().enumerate() {
        match impact_between(t, (i, k), arcs[j].as_ref(), arcs[j + 1].as_ref(), noise) {
            Some(m) => found.impacts.push(m),
            None => found.unmeasured.push(Missed {
                speed: (x[k] - x[i]).abs() / (t[k] - t[i]),
                samples: arc_len(&cs, j, x.len()).min(arc_len(&cs, j + 1, x.len())),
            }),
        }
    }
    found
}

/// The fit of arc `j`: the samples after crossing j − 1 (the record's start for j = 0) and
/// before crossing j (the last sample beyond the band for the last arc).
fn arc(t: &[f64], x: &[f64], cs: &[(usize, usize)], j: usize, band: f64) -> Option<Poly> {
    let start = if j == 0 { 0 } else { cs[j - 1].1 };
    let end = match cs.get(j) {
        Some(&(i, _)) => i + 1,
        None => x.iter().rposition(|v| v.abs() > band)? + 1,
    };
    let n = end.checked_sub(start)?;
    if n < MIN_FIT_SAMPLES {
        return None;
    }
    polyfit(&t[start..end], &x[start..end], arc_degree(n))
}

/// Samples of arc `j` of a record of `len` samples with crossings `cs`.
fn arc_len(cs: &[(usize, usize)], j: usize, len: usize) -> usize {
    let start = if j == 0 { 0 } else { cs[j - 1].1 };
    cs.get(j).map_or(len, |c| c.0 + 1).saturating_sub(start)
}

/// The impact at crossing (i, k) from the arcs before and after: each arc's zero must lie
/// within a sample step of the crossing's samples, the slopes must have the same sign and
/// stand out of the noise.
fn impact_between(
    t: &[f64],
    (i, k): (usize, usize),
    before: Option<&Poly>,
    after: Option<&Poly>,
    noise: f64,
) -> Option<super::restitution::Impact> {
    let (before, after) = (before?, after?);
    let c = 0.5 * (t[i] + t[k]);
    let step = t[k] - t[i];
    let near = |z: f64| (z >= t[i] - step && z <= t[k] + step).then_some(z);
    let (zb, za) = (near(before.root_near(c)?)?, near(after.root_near(c)?)?);
    let (vb, va) = (before.slope(zb), after.slope(za));
    let clear = 5.0 * noise / step.max(f64::MIN_POSITIVE);
    (vb.signum() == va.signum() && vb.abs() > clear && va.abs() > clear)
        .then(|| super::restitution::impact(0.5 * (zb + za), vb, va, before.n.min(after.n)))
}
