//! The poles of a discrete-time model as modes: natural frequency and damping ratio.
//!
//! A continuous mode with natural circular frequency ω and damping ratio ζ has the
//! eigenvalues λ = −ζω ± iω√(1−ζ²). Sampled every dt (with the input held between samples,
//! as a zero- or first-order hold), its discrete poles are exactly z = e^(λ dt), whatever
//! the hold (Åström & Wittenmark, *Computer-Controlled Systems*, 3rd ed., §2.3). Inverting:
//!
//! ```text
//! λ = ln z / dt = (ln|z| + i arg z)/dt,   ω = |λ|,   ζ = −Re λ / |λ|,   f = ω/2π
//! ```
//!
//! Poles are the roots of z^na + a_1 z^(na−1) + … + a_na, found as the eigenvalues of the
//! companion matrix (Schur decomposition).

use nalgebra::{Complex, DMatrix};
use std::f64::consts::PI;

/// Why a pole is not taken as a physical mode.
///
/// The marks other than [`ModeFlag::Weak`] follow from the pole alone; weak is relative
/// to the other modes of the same fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeFlag {
    /// Stable, 0 < ζ < 1, distinct, a resonance: a physical mode.
    Physical,
    /// |z| ≥ 1: not decaying (ζ ≤ 0).
    Unstable,
    /// A real positive pole: no oscillation (ζ ≥ 1).
    Overdamped,
    /// A real negative pole: oscillation at the Nyquist frequency, a sampling artefact.
    Nyquist,
    /// Within 1 % in frequency of a stronger physical mode.
    Duplicate,
    /// A zero of B lies nearer the pole than half its distance to the unit circle, so the
    /// resonance is cancelled: a pole fitted to noise.
    Cancelled,
    /// A resonance peak below [`WEAK_FRACTION`] of the strongest physical mode's: a pole
    /// fitted to noise, or a mode the input hardly excites.
    Weak,
}

/// Physical-looking modes whose peak gain is below this fraction of the strongest are
/// marked [`ModeFlag::Weak`].
pub const WEAK_FRACTION: f64 = 0.05;

impl ModeFlag {
    /// The name used in outputs.
    pub fn name(self) -> &'static str {
        match self {
            ModeFlag::Physical => "physical",
            ModeFlag::Unstable => "unstable",
            ModeFlag::Overdamped => "overdamped",
            ModeFlag::Nyquist => "nyquist",
            ModeFlag::Duplicate => "duplicate",
            ModeFlag::Cancelled => "cancelled",
            ModeFlag::Weak => "weak",
        }
    }
}

/// One pole (or complex-conjugate pair) of a discrete model, as a mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// Natural frequency f = |ln z|/(2π dt) \[Hz\], ≥ 0.
    pub frequency_hz: f64,
    /// Damping ratio ζ = −ln|z|/|ln z| \[-\]: in (0, 1) for a decaying oscillation, ≤ 0 when
    /// unstable, 1 for a real positive pole.
    pub damping_ratio: f64,
    /// The discrete pole z (the one with Im z ≥ 0 of a pair).
    pub pole: Complex<f64>,
    /// |B/A| of the model at the mode's damped frequency (units of y over units of u): the
    /// height of the resonance; physical modes are listed by it, largest first.
    pub peak_gain: f64,
    /// Whether the pole is a physical mode, and if not, why.
    pub flag: ModeFlag,
}

impl Mode {
    /// Is it a physical mode?
    pub fn is_physical(&self) -> bool {
        self.flag == ModeFlag::Physical
    }
}

/// The roots of c_0 z^n + c_1 z^(n−1) + … + c_n (leading zero coefficients dropped).
pub fn roots(coefficients: &[f64]) -> Vec<Complex<f64>> {
    let c: Vec<f64> = coefficients.iter().copied().skip_while(|v| *v == 0.0).collect();
    if c.len() < 2 {
        return Vec::new();
    }
    let n = c.len() - 1;
    let companion = DMatrix::from_fn(n, n, |r, k| {
        if r == 0 {
            -c[k + 1] / c[0]
        } else if r == k + 1 {
            1.0
        } else {
            0.0
        }
    });
    companion.complex_eigenvalues().iter().copied().collect()
}

/// The modes of an ARX model with A = 1 + a_1 q⁻¹ + …, B = b_0 + b_1 q⁻¹ + …, sampled every dt \[s\]: physical modes first, by peak gain, then the others by frequency.
pub fn modes_of(a: &[f64], b: &[f64], dt: f64) -> Vec<Mode> {
    let mut a_poly = vec![1.0];
    a_poly.extend_from_slice(a);
    let poles = roots(&a_poly);
    let zeros = roots(b);
    let mut modes: Vec<Mode> = poles
        .iter()
        .filter(|z| z.im >= 0.0)
        .map(|&z| classify(z, &zeros, a, b, dt))
        .collect();
    mark_duplicates(&mut modes);
    mark_weak(&mut modes);
    modes.sort_by(|x, y| {
        y.is_physical().cmp(&x.is_physical()).then(if x.is_physical() {
            y.peak_gain.total_cmp(&x.peak_gain)
        } else {
            x.frequency_hz.total_cmp(&y.frequency_hz)
        })
    });
    modes
}

/// One pole as a mode, flagged.
fn classify(z: Complex<f64>, zeros: &[Complex<f64>], a: &[f64], b: &[f64], dt: f64) -> Mode {
    let ln_z = z.ln();
    let omega = ln_z.norm() / dt;
    let zeta = if omega > 0.0 { -ln_z.re / ln_z.norm() } else { 1.0 };
    let real = z.im.abs() <= 1e-12 * z.norm().max(1e-300);
    let flag = if z.norm() >= 1.0 {
        ModeFlag::Unstable
    } else if real && z.re > 0.0 {
        ModeFlag::Overdamped
    } else if real {
        ModeFlag::Nyquist
    } else if zeros.iter().any(|q| (q - z).norm() < 0.5 * (1.0 - z.norm())) {
        ModeFlag::Cancelled
    } else {
        ModeFlag::Physical
    };
    Mode {
        frequency_hz: omega / (2.0 * PI),
        damping_ratio: zeta,
        pole: if real { Complex::new(z.re, 0.0) } else { z },
        peak_gain: gain(a, b, ln_z.im.abs()),
        flag,
    }
}

/// |B(e^{iθ})/A(e^{iθ})| at θ = ω_d dt \[rad\] (the delay has modulus 1).
pub fn gain(a: &[f64], b: &[f64], theta: f64) -> f64 {
    // Σ c_k e^{−iθ(k + shift)}
    let sum = |c: &[f64], shift: usize| -> Complex<f64> {
        c.iter()
            .enumerate()
            .map(|(k, v)| Complex::from_polar(*v, -theta * (k + shift) as f64))
            .sum()
    };
    let den = (sum(a, 1) + 1.0).norm();
    let num = sum(b, 0).norm();
    if den > 0.0 {
        num / den
    } else {
        f64::INFINITY
    }
}

/// Marks as weak the physical modes whose peak gain is below [`WEAK_FRACTION`] of the
/// strongest.
fn mark_weak(modes: &mut [Mode]) {
    let strongest = modes
        .iter()
        .filter(|m| m.is_physical())
        .map(|m| m.peak_gain)
        .fold(0.0, f64::max);
    for m in modes.iter_mut().filter(|m| m.is_physical()) {
        if m.peak_gain < WEAK_FRACTION * strongest {
            m.flag = ModeFlag::Weak;
        }
    }
}

/// Marks as duplicates the physical modes within 1 % in frequency of a stronger one.
fn mark_duplicates(modes: &mut [Mode]) {
    let n = modes.len();
    for i in 0..n {
        for j in 0..n {
            let (mi, mj) = (modes[i], modes[j]);
            if i != j
                && mi.is_physical()
                && mj.is_physical()
                && (mi.frequency_hz - mj.frequency_hz).abs() <= 0.01 * mj.frequency_hz
                && (mi.peak_gain < mj.peak_gain || (mi.peak_gain == mj.peak_gain && i > j))
            {
                modes[i].flag = ModeFlag::Duplicate;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sampled_mode_maps_back_to_its_frequency_and_damping() {
        // z = e^(λ dt), λ = −ζω ± iω√(1−ζ²): A = 1 − 2 Re z q⁻¹ + |z|² q⁻².
        let (f, zeta, dt) = (5.5, 0.0196, 0.01);
        let w = 2.0 * PI * f;
        let z = (Complex::new(-zeta * w, w * (1.0 - zeta * zeta).sqrt()) * dt).exp();
        let modes = modes_of(&[-2.0 * z.re, z.norm_sqr()], &[1.0], dt);
        assert_eq!(modes.len(), 1);
        assert!(modes[0].is_physical());
        assert!((modes[0].frequency_hz - f).abs() < 1e-12 * f);
        assert!((modes[0].damping_ratio - zeta).abs() < 1e-12 * zeta);
    }

    #[test]
    fn flags_unstable_real_and_nyquist_poles() {
        // (z − 1.1)(z − 0.5)(z + 0.5) = z³ − 1.1z² − 0.25z + 0.275.
        let modes = modes_of(&[-1.1, -0.25, 0.275], &[1.0], 0.01);
        let flags: Vec<ModeFlag> = modes.iter().map(|m| m.flag).collect();
        assert!(flags.contains(&ModeFlag::Unstable));
        assert!(flags.contains(&ModeFlag::Overdamped));
        assert!(flags.contains(&ModeFlag::Nyquist));
    }
}
