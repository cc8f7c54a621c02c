//! Lognormal fragility functions fitted by maximum likelihood (Baker 2015, "Efficient
//! analytical fragility function fitting using dynamic structural analysis", Earthquake
//! Spectra 31(1)).
//!
//! At each intensity level x_j (e.g. a PGA), n_j analyses of which z_j exceeded a limit
//! state. The fragility P(exceed | x) = Φ((ln x − ln θ)/β) has median θ and dispersion β;
//! its parameters maximise the binomial likelihood
//!
//! ln L = Σ_j [z_j ln Φ(u_j) + (n_j − z_j) ln(1 − Φ(u_j))],  u_j = (ln x_j − ln θ)/β.
//!
//! Written as Φ(a + b ln x) (a = −ln θ/β, b = 1/β) this is a probit regression, fitted by
//! Fisher scoring (iteratively reweighted least squares); the standard errors come from
//! the inverse of the Fisher information, carried to ln θ and β by the delta method.

use crate::error::ModelError;
use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// The analyses at one intensity level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Level {
    /// The intensity measure x \[its unit\], finite, > 0.
    pub im: f64,
    /// How many analyses, ≥ 1.
    pub count: u64,
    /// How many exceeded the limit state, ≤ `count`.
    pub exceeded: u64,
}

/// A fitted lognormal fragility.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fragility {
    /// Median θ \[the unit of the intensity measure\], > 0.
    pub median: f64,
    /// Dispersion β, the standard deviation of ln IM at exceedance \[-\], > 0.
    pub beta: f64,
    /// Standard error of ln θ \[-\].
    pub se_ln_median: f64,
    /// Standard error of β \[-\].
    pub se_beta: f64,
    /// The maximised log-likelihood (without the binomial coefficients) \[-\].
    pub log_likelihood: f64,
    /// Fisher-scoring iterations taken.
    pub iterations: u32,
}

impl Fragility {
    /// P(exceed | x) = Φ((ln x − ln θ)/β) \[-\].
    pub fn probability(&self, im: f64) -> f64 {
        normal_cdf((im.ln() - self.median.ln()) / self.beta)
    }
}

/// Φ(x), the standard normal distribution function.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * libm::erfc(-x * FRAC_1_SQRT_2)
}

/// φ(x), the standard normal density.
fn normal_pdf(x: f64) -> f64 {
    (-0.5 * x * x).exp() / (2.0 * PI).sqrt()
}

/// ln L at (a, b).
fn log_likelihood(levels: &[Level], a: f64, b: f64) -> f64 {
    levels
        .iter()
        .map(|l| {
            let u = a + b * l.im.ln();
            let (z, n) = (l.exceeded as f64, l.count as f64);
            // ln Φ(u) and ln(1 − Φ(u)) = ln Φ(−u), each accurate in its tail.
            let lp = if z > 0.0 { z * normal_cdf(u).ln() } else { 0.0 };
            let lq = if n > z { (n - z) * normal_cdf(-u).ln() } else { 0.0 };
            lp + lq
        })
        .sum()
}

/// The Fisher information of (a, b) and the score, at (a, b).
fn information(levels: &[Level], a: f64, b: f64) -> ([[f64; 2]; 2], [f64; 2]) {
    let (mut i, mut s) = ([[0.0; 2]; 2], [0.0; 2]);
    for l in levels {
        let x = l.im.ln();
        let u = a + b * x;
        let (p, q, d) = (normal_cdf(u), normal_cdf(-u), normal_pdf(u));
        let n = l.count as f64;
        let w = n * d * d / (p * q).max(f64::MIN_POSITIVE);
        let r = (l.exceeded as f64 - n * p) * d / (p * q).max(f64::MIN_POSITIVE);
        for (k, xk) in [1.0, x].into_iter().enumerate() {
            s[k] += r * xk;
            i[k][0] += w * xk;
            i[k][1] += w * xk * x;
        }
    }
    (i, s)
}

fn inverse(m: [[f64; 2]; 2]) -> Option<[[f64; 2]; 2]> {
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    (det.is_finite() && det > 0.0).then(|| [[m[1][1] / det, -m[0][1] / det], [-m[1][0] / det, m[0][0] / det]])
}

/// Checks the levels: at least two distinct intensities, some exceedances and some not.
fn check(levels: &[Level]) -> Result<(), ModelError> {
    for l in levels {
        if !(l.im.is_finite() && l.im > 0.0) || l.count == 0 || l.exceeded > l.count {
            return Err(ModelError::inconsistent(
                "fragility",
                format!(
                    "intensity level {}: {} of {} exceeded; expected an intensity > 0 and 0 <= exceeded <= count >= 1",
                    l.im, l.exceeded, l.count
                ),
            ));
        }
    }
    let exceeded: u64 = levels.iter().map(|l| l.exceeded).sum();
    let count: u64 = levels.iter().map(|l| l.count).sum();
    if exceeded == 0 || exceeded == count {
        return Err(ModelError::inconsistent(
            "fragility",
            format!(
            "{exceeded} of {count} analyses exceeded the limit: a fragility needs some that did and some that did not"
        ),
        ));
    }
    match separation(levels) {
        Some(sep) => Err(ModelError::inconsistent("fragility", sep.describe("IM"))),
        None => Ok(()),
    }
}

/// Data whose likelihood has no finite maximum although some analyses exceeded and some
/// did not (Albert & Anderson 1984, for binary regression: a finite maximum exists only if
/// some exceedance lies below some non-exceedance).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Separation {
    /// One intensity level only, mixed: any fragility through its fraction fits it.
    OneLevelOnly(Level),
    /// None exceeded up to `last_safe`, every one did from `first_exceeding` (the next
    /// level): the likelihood grows as β → 0 with the median anywhere between them.
    Complete {
        /// The highest level at which none exceeded.
        last_safe: f64,
        /// The lowest level at which every one exceeded.
        first_exceeding: f64,
    },
    /// Exceedances and non-exceedances together at one level only, `mixed`: none below it,
    /// every one above it. The likelihood grows as β → 0 with the median at that level.
    MixedAtOneLevel {
        /// The level.
        mixed: Level,
        /// The analyses below it (none exceeded).
        below: u64,
        /// The analyses above it (all exceeded).
        above: u64,
    },
}

impl Separation {
    /// What is wrong and what to do, the intensity measure named `im` (`pga_g`).
    pub fn describe(&self, im: &str) -> String {
        match *self {
            Separation::OneLevelOnly(l) => format!(
                "one intensity level only ({} of {} exceeded at {im} = {}): a fragility needs two or more; add levels",
                l.exceeded, l.count, l.im
            ),
            Separation::Complete {
                last_safe,
                first_exceeding,
            } => format!(
                "the exceedances are perfectly separated by intensity (none up to {im} = {last_safe}, all from \
                 {first_exceeding}): beta -> 0, no lognormal fragility fits; add intensity levels between \
                 {last_safe} and {first_exceeding}"
            ),
            Separation::MixedAtOneLevel { mixed, below, above } => {
                let mut around = Vec::new();
                if below > 0 {
                    around.push(format!("none of the {below} below it"));
                }
                if above > 0 {
                    around.push(format!("all {above} above it"));
                }
                format!(
                    "the exceedances are mixed at one level only ({} of {} at {im} = {}; {}): beta -> 0 with the \
                     median at {}, no lognormal fragility fits; add levels around it",
                    mixed.exceeded,
                    mixed.count,
                    mixed.im,
                    around.join(", "),
                    mixed.im
                )
            }
        }
    }
}

/// How `levels` are separated, if they are; `None` also when none or every one exceeded
/// (a refusal of its own).
pub fn separation(levels: &[Level]) -> Option<Separation> {
    let exceeded: u64 = levels.iter().map(|l| l.exceeded).sum();
    if exceeded == 0 || exceeded == levels.iter().map(|l| l.count).sum::<u64>() {
        return None;
    }
    let lowest_exceeding = levels
        .iter()
        .filter(|l| l.exceeded > 0)
        .map(|l| l.im)
        .fold(f64::INFINITY, f64::min);
    let highest_safe = levels
        .iter()
        .filter(|l| l.exceeded < l.count)
        .map(|l| l.im)
        .fold(0.0, f64::max);
    if lowest_exceeding < highest_safe {
        return None;
    }
    let count = |keep: &dyn Fn(f64) -> bool| levels.iter().filter(|l| keep(l.im)).map(|l| l.count).sum::<u64>();
    match levels.iter().find(|l| l.im == lowest_exceeding && l.im == highest_safe) {
        Some(&mixed) if levels.iter().all(|l| l.im == mixed.im) => Some(Separation::OneLevelOnly(mixed)),
        Some(&mixed) => Some(Separation::MixedAtOneLevel {
            mixed,
            below: count(&|x| x < mixed.im),
            above: count(&|x| x > mixed.im),
        }),
        None => Some(Separation::Complete {
            last_safe: highest_safe,
            first_exceeding: lowest_exceeding,
        }),
    }
}

/// The maximum-likelihood lognormal fragility of `levels`.
///
/// An error when the data cannot fix both parameters: no exceedance or only
/// exceedances, or separated data (every analysis below some intensity safe and every
/// one above it exceeding, which includes a single intensity level: β → 0).
pub fn fit(levels: &[Level]) -> Result<Fragility, ModelError> {
    check(levels)?;
    let xs: Vec<f64> = levels.iter().map(|l| l.im.ln()).collect();
    let mean = xs.iter().sum::<f64>() / xs.len() as f64;
    // Not 0: the check above found two distinct intensities.
    let spread = xs.iter().map(|x| (x - mean).abs()).fold(0.0, f64::max);
    // Start at θ = the geometric mean of the levels, β = their spread.
    let (mut a, mut b) = (-mean / spread, 1.0 / spread);
    let mut ll = log_likelihood(levels, a, b);
    for iterations in 1..=200 {
        let (info, score) = information(levels, a, b);
        let inv = inverse(info).ok_or_else(separated)?;
        let step = [
            inv[0][0] * score[0] + inv[0][1] * score[1],
            inv[1][0] * score[0] + inv[1][1] * score[1],
        ];
        // Halve the step until the likelihood does not decrease.
        let mut h = 1.0;
        let (na, nb, nll) = loop {
            let (na, nb) = (a + h * step[0], b + h * step[1]);
            let nll = log_likelihood(levels, na, nb);
            if nll >= ll - 1e-12 * ll.abs() || h < 1e-10 {
                break (na, nb, nll);
            }
            h *= 0.5;
        };
        let done = (na - a).abs() < 1e-12 * (1.0 + a.abs()) && (nb - b).abs() < 1e-12 * (1.0 + b.abs());
        (a, b, ll) = (na, nb, nll);
        if b.is_nan() || b <= 0.0 || b * spread > 1e6 {
            return Err(separated());
        }
        if done {
            return finish(levels, a, b, ll, iterations);
        }
    }
    Err(ModelError::inconsistent(
        "fragility",
        "the fragility fit did not converge in 200 iterations".into(),
    ))
}

/// The fit running away to β → 0 on data that [`separation`] let through.
fn separated() -> ModelError {
    ModelError::inconsistent(
        "fragility",
        "the fit runs away to beta -> 0 (the exceedances are nearly separated by intensity): no lognormal \
         fragility fits; add intensity levels where exceedances and non-exceedances mix"
            .into(),
    )
}

/// θ, β and their standard errors from (a, b).
fn finish(levels: &[Level], a: f64, b: f64, ll: f64, iterations: u32) -> Result<Fragility, ModelError> {
    let (info, _) = information(levels, a, b);
    let cov = inverse(info).ok_or_else(separated)?;
    // ln θ = −a/b: gradient (−1/b, a/b²); β = 1/b: gradient (0, −1/b²).
    let g = [-1.0 / b, a / (b * b)];
    let var_ln = g[0] * g[0] * cov[0][0] + 2.0 * g[0] * g[1] * cov[0][1] + g[1] * g[1] * cov[1][1];
    let var_beta = cov[1][1] / b.powi(4);
    Ok(Fragility {
        median: (-a / b).exp(),
        beta: 1.0 / b,
        se_ln_median: var_ln.sqrt(),
        se_beta: var_beta.sqrt(),
        log_likelihood: ll,
        iterations,
    })
}

/// Groups (intensity, exceeded) observations into levels, by equal intensity, in
/// increasing order of intensity.
pub fn levels(observations: &[(f64, bool)]) -> Vec<Level> {
    let mut sorted: Vec<(f64, bool)> = observations.to_vec();
    sorted.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut out: Vec<Level> = Vec::new();
    for (im, e) in sorted {
        match out.last_mut() {
            Some(l) if l.im == im => {
                l.count += 1;
                l.exceeded += u64::from(e);
            }
            _ => out.push(Level {
                im,
                count: 1,
                exceeded: u64::from(e),
            }),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_cdf_values() {
        // Φ(0.6744897501960817) = 0.75 (the upper quartile of the standard normal).
        assert!((normal_cdf(0.6744897501960817) - 0.75).abs() < 1e-15);
        assert!((normal_cdf(-1.959963984540054) - 0.025).abs() < 1e-15);
    }

    #[test]
    fn grouping() {
        let l = levels(&[(0.2, true), (0.1, false), (0.2, false)]);
        assert_eq!(
            l,
            [
                Level {
                    im: 0.1,
                    count: 1,
                    exceeded: 0
                },
                Level {
                    im: 0.2,
                    count: 2,
                    exceeded: 1
                }
            ]
        );
    }

    #[test]
    fn refusals() {
        let none = [
            Level {
                im: 0.1,
                count: 3,
                exceeded: 0,
            },
            Level {
                im: 0.2,
                count: 3,
                exceeded: 0,
            },
        ];
        assert!(fit(&none).is_err());
        let separated = [
            Level {
                im: 0.1,
                count: 3,
                exceeded: 0,
            },
            Level {
                im: 0.2,
                count: 3,
                exceeded: 3,
            },
        ];
        assert!(fit(&separated).unwrap_err().to_string().contains("perfectly separated"));
        assert!(fit(&[Level {
            im: 0.1,
            count: 3,
            exceeded: 1
        }])
        .unwrap_err()
        .to_string()
        .contains("one intensity level only (1 of 3 exceeded at IM = 0.1)"));
    }

    #[test]
    fn mixed_at_one_level_only() {
        let l = |im, count, exceeded| Level { im, count, exceeded };
        let e = fit(&[l(0.1, 14, 0), l(0.2, 14, 12), l(0.3, 14, 14)])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("mixed at one level only (12 of 14 at IM = 0.2; none of the 14 below it, all 14 above it)"),
            "{e}"
        );
        // One safe analysis above the mixed level: a finite maximum.
        assert!(fit(&[l(0.1, 14, 0), l(0.2, 14, 12), l(0.3, 14, 13)]).is_ok());
    }
}
