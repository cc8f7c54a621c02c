//! The elastic response spectrum of a sampled record: the peak relative displacement
//! Sd(T) of the linear oscillator ü + 2ζωu̇ + ω²u = −ẍg(t), ω = 2π/T, from rest, and the
//! pseudo-spectra PSV = ω·Sd, PSA = ω²·Sd.
//!
//! **Exact for the piecewise-linear record** ([`Record`]: linear between samples), by the
//! recurrence of Nigam & Jennings (1969), *Calculation of response spectra from
//! strong-motion earthquake records*, BSSA 59(2), 909–922 (Chopra, *Dynamics of
//! Structures*, §5.2, Table 5.2.1): over a step of length h on which ẍg goes linearly
//! from a₀ to a₁, the state at its end is a fixed linear map of the state at its start and
//! of a₀, a₁, whatever h/T. The map is written in the scaled state (p, q) = (ω²u, ωu̇)
//! \[m/s²\], whose coefficients are functions of x = ωh and ζ only and stay bounded as
//! T → 0 and as T → ∞, so nothing is divided by ω and no coefficient overflows
//! (`docs/model.md#response-spectrum`). Its three integrals of the
//! impulse response are evaluated in closed form for x ≥ 1 and by their power series for
//! x < 1, where the closed forms lose digits to cancellation.
//!
//! **Peaks between samples.** The peak is not only taken at the samples: each step is cut
//! into equal sub-steps of at most T/8 (ωh ≤ π/4; at most [`MAX_SUBSTEPS`] per step), the
//! exact state is found at each, and wherever the velocity changes sign between two of
//! them the extreme in between is located by Newton's method on the exact solution
//! (bracketed), when a bound on the response there shows it could raise the peak. Two
//! velocity zeros within one sub-step (an extreme within about 4 % of the free
//! oscillation's amplitude of the values found) are not looked for.
//!
//! The response is followed over the record, 0 ≤ t ≤ (npts − 1)·dt (as is conventional:
//! no free vibration after it). T = 0 is the rigid limit, PSA = PGA, Sd = PSV = 0, by
//! definition (the zero-period acceleration).

use super::Record;
use crate::error::ModelError;
use std::f64::consts::PI;

/// The default damping ratio ζ \[-\]: 5 % of critical.
pub const DEFAULT_DAMPING: f64 = 0.05;
/// The default periods: [`DEFAULT_PERIOD_COUNT`] periods from this \[s\] ...
pub const DEFAULT_PERIOD_FROM: f64 = 0.01;
/// ... to this \[s\], log-spaced, both included ([`default_periods`]).
pub const DEFAULT_PERIOD_TO: f64 = 10.0;
/// The number of default periods.
pub const DEFAULT_PERIOD_COUNT: usize = 100;
/// The largest phase ωh of a sub-step \[rad\]: at least 8 exact states per natural period.
pub const MAX_SUB_PHASE: f64 = PI / 4.0;
/// At most this many sub-steps per sample step: more only for T < dt/8, where the
/// oscillator follows the ground and its PSA is close to the PGA.
pub const MAX_SUBSTEPS: usize = 64;

/// The elastic response spectrum of a record at one damping ratio.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseSpectrum {
    /// Damping ratio ζ \[-\], 0 ≤ ζ < 1.
    pub damping: f64,
    /// Periods T \[s\] (finite, ≥ 0), as given.
    pub periods: Vec<f64>,
    /// Peak relative displacement Sd = max |u| \[m\] (≥ 0) at each period.
    pub sd: Vec<f64>,
    /// Pseudo-velocity PSV = ω·Sd \[m/s\] (≥ 0).
    pub psv: Vec<f64>,
    /// Pseudo-acceleration PSA = ω²·Sd \[m/s²\] (≥ 0; the PGA at T = 0).
    pub psa: Vec<f64>,
}

/// `count` periods \[s\] from `from` to `to` (0 < from ≤ to, finite), evenly spaced in
/// log T, both included; `count` ≥ 1 (1 only when from = to).
pub fn log_periods(from: f64, to: f64, count: usize) -> Result<Vec<f64>, ModelError> {
    if !(from.is_finite() && from > 0.0) {
        return Err(ModelError::out_of_range("period", from, "a finite period > 0 [s]"));
    }
    if !(to.is_finite() && to >= from) {
        return Err(ModelError::out_of_range(
            "period",
            to,
            "a finite period >= the first [s]",
        ));
    }
    if count == 0 || (count == 1 && to != from) {
        return Err(ModelError::inconsistent(
            "periods",
            format!("{count} period(s) from {from} s to {to} s: expected at least 2, or 1 when FROM = TO"),
        ));
    }
    let n = count - 1;
    let ratio = (to / from).ln();
    Ok((0..count)
        .map(|i| match i {
            0 => from,
            _ if i == n => to,
            _ => from * (ratio * i as f64 / n as f64).exp(),
        })
        .collect())
}

/// The default periods: [`DEFAULT_PERIOD_COUNT`] = 100 from 0.01 s to 10 s, log-spaced.
pub fn default_periods() -> Vec<f64> {
    log_periods(DEFAULT_PERIOD_FROM, DEFAULT_PERIOD_TO, DEFAULT_PERIOD_COUNT).expect("valid constants")
}

/// The response spectrum of `record` (as played: scaled and time-scaled) at the periods
/// `periods` \[s\] (each finite and ≥ 0) for the damping ratio `damping` \[-\] in [0, 1).
pub fn response_spectrum(record: &Record, periods: &[f64], damping: f64) -> Result<ResponseSpectrum, ModelError> {
    if !(damping.is_finite() && (0.0..1.0).contains(&damping)) {
        return Err(ModelError::out_of_range(
            "damping",
            damping,
            "a damping ratio in [0, 1)",
        ));
    }
    if let Some(&bad) = periods.iter().find(|t| !(t.is_finite() && **t >= 0.0)) {
        return Err(ModelError::out_of_range("period", bad, "a finite period >= 0 [s]"));
    }
    let accel: Vec<f64> = record.samples().collect();
    let pga = record.pga();
    let mut s = ResponseSpectrum {
        damping,
        periods: periods.to_vec(),
        sd: Vec::with_capacity(periods.len()),
        psv: Vec::with_capacity(periods.len()),
        psa: Vec::with_capacity(periods.len()),
    };
    for &t in periods {
        let (sd, psv, psa) = if t == 0.0 {
            (0.0, 0.0, pga)
        } else {
            let omega = 2.0 * PI / t;
            let psa = peak_pseudo_acceleration(&accel, record.dt(), omega, damping);
            (psa / (omega * omega), psa / omega, psa)
        };
        s.sd.push(sd);
        s.psv.push(psv);
        s.psa.push(psa);
    }
    Ok(s)
}

/// max |ω²u(t)| \[m/s²\] over 0 ≤ t ≤ (n − 1)·h of the oscillator of circular frequency
/// `omega` \[rad/s\] (> 0) and damping ratio `zeta` in [0, 1), from rest, under the samples
/// `accel` \[m/s²\] at step `h` \[s\] (> 0), linear in between.
fn peak_pseudo_acceleration(accel: &[f64], h: f64, omega: f64, zeta: f64) -> f64 {
    let m = ((omega * h / MAX_SUB_PHASE).ceil() as usize).clamp(1, MAX_SUBSTEPS);
    let delta = h / m as f64;
    let step = Step::new(omega * delta, zeta);
    let osc = Oscillator { omega, zeta };
    let (mut p, mut q) = (0.0_f64, 0.0_f64);
    let mut peak = 0.0_f64;
    for w in accel.windows(2) {
        let slope = (w[1] - w[0]) / h;
        let mut b0 = w[0];
        for j in 1..=m {
            let b1 = if j == m {
                w[1]
            } else {
                w[0] + slope * (j as f64 * delta)
            };
            let (p1, q1) = step.advance(p, q, b0, b1);
            peak = peak.max(p1.abs());
            if q * q1 < 0.0 && osc.bound(p, q, b0, b1, slope) > peak {
                let sub = Sub { p, q, b0, b1, delta };
                peak = peak.max(osc.extreme_within(&sub, q1));
            }
            (p, q, b0) = (p1, q1, b1);
        }
    }
    peak
}

/// The oscillator: ω \[rad/s\] > 0, ζ in [0, 1).
#[derive(Debug, Clone, Copy)]
struct Oscillator {
    omega: f64,
    zeta: f64,
}

/// A sub-step: the scaled state (p, q) \[m/s²\] at its start, the ground acceleration at
/// its ends b₀, b₁ \[m/s²\], its length δ \[s\].
#[derive(Debug, Clone, Copy)]
struct Sub {
    p: f64,
    q: f64,
    b0: f64,
    b1: f64,
    delta: f64,
}

impl Oscillator {
    /// An upper bound of |p| on a sub-step that starts at (p, q) with the ground going from
    /// b₀ to b₁ at `slope` \[m/s³\]: the particular response to the linear ground,
    /// p_p = −ẍg + 2ζ·slope/ω (linear, so largest at an end), plus the amplitude of the
    /// free part, which does not grow.
    fn bound(&self, p: f64, q: f64, b0: f64, b1: f64, slope: f64) -> f64 {
        let Oscillator { omega, zeta } = *self;
        let shift = 2.0 * zeta * slope / omega;
        let (pp0, pp1) = (-b0 + shift, -b1 + shift);
        let c1 = p - pp0;
        let c2 = (q + slope / omega + zeta * c1) / (1.0 - zeta * zeta).sqrt();
        pp0.abs().max(pp1.abs()) + c1.hypot(c2)
    }

    /// The largest |p| found while locating, by bracketed Newton iterations on the exact
    /// solution, the velocity zero inside the sub-step `s`, whose velocity goes from s.q to
    /// `q_end` of the other sign.
    fn extreme_within(&self, s: &Sub, q_end: f64) -> f64 {
        let Oscillator { omega, zeta } = *self;
        let (mut lo, mut hi) = (0.0_f64, s.delta);
        let mut tau = (s.delta * s.q / (s.q - q_end)).clamp(0.0, s.delta);
        if !(tau > lo && tau < hi) {
            tau = 0.5 * s.delta;
        }
        let mut best = 0.0_f64;
        for _ in 0..60 {
            let bt = s.b0 + (s.b1 - s.b0) * (tau / s.delta);
            let (pt, qt) = Step::new(omega * tau, zeta).advance(s.p, s.q, s.b0, bt);
            best = best.max(pt.abs());
            if qt == 0.0 {
                break;
            }
            if (qt > 0.0) == (s.q > 0.0) {
                lo = tau;
            } else {
                hi = tau;
            }
            let qdot = omega * (-bt - 2.0 * zeta * qt - pt);
            let mut next = tau - qt / qdot;
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            if (next - tau).abs() <= 1e-13 * s.delta {
                break;
            }
            tau = next;
        }
        best
    }
}

/// The exact map over a step of phase x = ωh of the scaled state (p, q) = (ω²u, ωu̇) under
/// a ground acceleration linear from b₀ to b₁:
///
/// p₁ = a₁₁p + γ₀q − (γ₁ − γ₂/x)b₀ − (γ₂/x)b₁,
/// q₁ = −γ₀p + a₂₂q − (γ₀ − γ₁/x)b₀ − (γ₁/x)b₁,
///
/// with γ₀ = ωg(h), γ₁ = ω²∫₀ʰg, γ₂ = ω³∫₀ʰ(h − τ)g(τ)dτ of the impulse response
/// g(t) = e^(−ζωt) sin(ω_D t)/ω_D, a₁₁ = 1 − γ₁, a₂₂ = a₁₁ − 2ζγ₀.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Step {
    a11: f64,
    a12: f64,
    a22: f64,
    p0: f64,
    p1: f64,
    q0: f64,
    q1: f64,
}

impl Step {
    /// The map over a step of phase `x` = ωh ≥ 0 for damping `zeta` in [0, 1) (x = 0: the
    /// identity).
    fn new(x: f64, zeta: f64) -> Step {
        if x <= 0.0 {
            return Step {
                a11: 1.0,
                a12: 0.0,
                a22: 1.0,
                p0: 0.0,
                p1: 0.0,
                q0: 0.0,
                q1: 0.0,
            };
        }
        let (g0, g1, g2) = if x < 1.0 {
            gammas_series(x, zeta)
        } else {
            gammas_closed(x, zeta)
        };
        let a11 = 1.0 - g1;
        Step {
            a11,
            a12: g0,
            a22: a11 - 2.0 * zeta * g0,
            p0: g1 - g2 / x,
            p1: g2 / x,
            q0: g0 - g1 / x,
            q1: g1 / x,
        }
    }

    /// The scaled state at the step's end from (p, q) at its start, the ground going from
    /// b0 to b1 \[m/s²\].
    #[inline(always)]
    fn advance(&self, p: f64, q: f64, b0: f64, b1: f64) -> (f64, f64) {
        (
            self.a11 * p + self.a12 * q - self.p0 * b0 - self.p1 * b1,
            -self.a12 * p + self.a22 * q - self.q0 * b0 - self.q1 * b1,
        )
    }
}

/// (γ₀, γ₁, γ₂) in closed form: with r = √(1 − ζ²), e = e^(−ζx), s, c = sin, cos(rx),
/// γ₀ = e·s/r, γ₁ = 1 − e(c + ζs/r), γ₂ = x − γ₀ − 2ζγ₁.
fn gammas_closed(x: f64, zeta: f64) -> (f64, f64, f64) {
    let r = (1.0 - zeta * zeta).sqrt();
    let e = (-zeta * x).exp();
    let (s, c) = (r * x).sin_cos();
    let g0 = e * s / r;
    let g1 = 1.0 - e * (c + zeta * s / r);
    (g0, g1, x - g0 - 2.0 * zeta * g1)
}

/// (γ₀, γ₁, γ₂) by their Taylor series, for 0 < x < 1: with d₀ = 0, d₁ = 1,
/// d_{k+2} = −2ζd_{k+1} − d_k (the derivatives of ωg at 0 in units of ω^k),
/// γ_j = Σ d_k x^(k+j)/(k+j)!. |d_k| ≤ k, so 24 terms leave less than 1e-20 of them.
fn gammas_series(x: f64, zeta: f64) -> (f64, f64, f64) {
    let (mut d_prev, mut d) = (0.0_f64, 1.0_f64);
    // t_k = x^k / k!, here t_1, t_2, t_3 for k = 1.
    let mut t = [x, x * x / 2.0, x * x * x / 6.0];
    let (mut g0, mut g1, mut g2) = (0.0, 0.0, 0.0);
    for k in 1..=24 {
        g0 += d * t[0];
        g1 += d * t[1];
        g2 += d * t[2];
        let next = -2.0 * zeta * d - d_prev;
        (d_prev, d) = (d, next);
        t = [t[1], t[2], t[2] * x / (k + 3) as f64];
    }
    (g0, g1, g2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_series_and_the_closed_forms_agree_where_both_are_accurate() {
        // At x = 1 the closed forms lose at most a few ulps of terms of size 1 to
        // cancellation (γ₂ ≈ x³/6): agreement to 1e-14 of the value, for either damping.
        for zeta in [0.0, 0.05, 0.5, 0.95] {
            for x in [0.7, 0.999] {
                let (a, b) = (gammas_series(x, zeta), gammas_closed(x, zeta));
                for (u, v) in [(a.0, b.0), (a.1, b.1), (a.2, b.2)] {
                    assert!(
                        (u - v).abs() <= 1e-14 * v.abs().max(1e-300),
                        "ζ {zeta}, x {x}: {u} against {v}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_map_matches_chopras_table_5_2_1() {
        // Chopra, Dynamics of Structures, Table 5.2.1: the coefficients A, B, C, D, A', B',
        // C', D' of u and u̇ for m = 1, k = ω², load p = −ẍg, written here as printed. The
        // two forms are algebraically equal: to 1e-13 at moderate ωh.
        let (omega, h, zeta) = (7.0_f64, 0.3_f64, 0.05_f64);
        let k = omega * omega;
        let r = (1.0 - zeta * zeta).sqrt();
        let wd = omega * r;
        let e = (-zeta * omega * h).exp();
        let (s, c) = (wd * h).sin_cos();
        let a = e * (zeta / r * s + c);
        let b = e * s / wd;
        let cc = (2.0 * zeta / (omega * h)
            + e * (((1.0 - 2.0 * zeta * zeta) / (wd * h) - zeta / r) * s - (1.0 + 2.0 * zeta / (omega * h)) * c))
            / k;
        let dd = (1.0 - 2.0 * zeta / (omega * h)
            + e * ((2.0 * zeta * zeta - 1.0) / (wd * h) * s + 2.0 * zeta / (omega * h) * c))
            / k;
        let a_ = -e * (omega / r * s);
        let b_ = e * (c - zeta / r * s);
        let c_ = (-1.0 / h + e * ((omega / r + zeta / (h * r)) * s + c / h)) / k;
        let d_ = (1.0 - e * (zeta / r * s + c)) / (k * h);
        let st = Step::new(omega * h, zeta);
        // p = ω²u, q = ωu̇, load −ẍg: u₁ = A u + B u̇ − C b₀ − D b₁.
        let close = |x: f64, y: f64| assert!((x - y).abs() <= 1e-13 * y.abs().max(1e-6), "{x} against {y}");
        close(st.a11, a);
        close(st.a12, b * omega);
        close(-st.a12, a_ / omega);
        close(st.a22, b_);
        close(st.p0, cc * k);
        close(st.p1, dd * k);
        close(st.q0, c_ * omega);
        close(st.q1, d_ * omega);
    }

    #[test]
    fn log_periods_are_log_spaced_with_both_ends() {
        let t = log_periods(0.1, 10.0, 3).unwrap();
        assert_eq!(t[0], 0.1);
        assert_eq!(t[2], 10.0);
        assert!((t[1] - 1.0).abs() < 1e-15);
        assert_eq!(default_periods().len(), 100);
        assert!(log_periods(0.0, 1.0, 3).is_err());
        assert!(log_periods(1.0, 0.5, 3).is_err());
        assert!(log_periods(1.0, 2.0, 1).is_err());
        assert_eq!(log_periods(2.0, 2.0, 1).unwrap(), vec![2.0]);
    }
}
