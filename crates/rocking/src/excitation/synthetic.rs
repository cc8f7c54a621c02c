//! Synthetic ground motions: Clough-Penzien filtered white noise under a Saragoni-Hart or a
//! Jennings envelope, sampled at Δt and scaled to a target PGA, so that an analysis needs
//! no record.
//!
//! # The model
//!
//! A stationary Gaussian process y(t) with the Clough-Penzien spectrum (Clough & Penzien
//! 1975, the Kanai-Tajimi ground filter followed by a high-pass filter that removes the
//! unbounded ground velocity and displacement of the Kanai-Tajimi model) is multiplied by a
//! deterministic envelope e(t) with peak 1 and scaled so that the peak |ẍg| is the target:
//!
//! ```text
//! ẍg(t_i) = k · e(t_i) · y(t_i),   t_i = i·Δt,   k = PGA / max_i |e(t_i) y(t_i)|.
//! ```
//!
//! # PSD convention
//!
//! All spectra here are **two-sided** in circular frequency ω [rad/s]: S(−ω) = S(ω) and the
//! variance is σ² = ∫_{−∞}^{∞} S(ω) dω. White noise of intensity S0 \[m²/s³\] has the
//! autocorrelation 2π S0 δ(τ). The one-sided spectrum in rad/s is 2S(ω) (ω ≥ 0), the
//! one-sided spectrum in Hz is 4π S(2πf). The Clough-Penzien spectrum is
//!
//! ```text
//! S(ω) = S0 · (ωg⁴ + 4ζg²ωg²ω²) / ((ωg² − ω²)² + 4ζg²ωg²ω²)
//!           · ω⁴ / ((ωf² − ω²)² + 4ζf²ωf²ω²).
//! ```
//!
//! # Discretisation, and why the sampled spectrum is the Clough-Penzien one
//!
//! With x = ωΔt/2 and N(0, 1) numbers z_j (see *Reproducibility*):
//!
//! 1. **White sequence.** u_j = σ_w (z_j + 22 z_{j+1} + z_{j+2}) / 24 with
//!    σ_w² = 2π S0 / Δt, held constant over [t_j, t_{j+1}). Without the 3-tap kernel the
//!    sequence σ_w z_j has the flat discrete spectrum S0 on |ω| < π/Δt; the kernel has the gain
//!    G(ω) = 1 − sin²(x)/6 (see item 4).
//! 2. **Ground filter** (Kanai-Tajimi, ω_g, ζ_g): q̈ + 2ζgωg q̇ + ωg² q = u(t), solved
//!    *exactly* for the piecewise-constant input, a₁ = ωg² q + 2ζgωg q̇ at the samples; its
//!    transfer function is (ωg² + 2iζgωgω)/(ωg² − ω² + 2iζgωgω).
//! 3. **High-pass filter** (ω_f, ζ_f): p̈ + 2ζfωf ṗ + ωf² p = a₁(t), solved *exactly* for
//!    a₁ linear between its samples (the Nigam & Jennings 1969 idea), y = a₁ − ωf² p − 2ζfωf ṗ
//!    (= p̈); its transfer function is −ω²/(ωf² − ω² + 2iζfωfω).
//!
//!    Both exact one-step maps z_{j+1} = Φ z_j + Γ₀ u_j (+ Γ₁ (u_{j+1} − u_j)) are computed
//!    from one 4×4 matrix exponential (Van Loan 1978) by scaling and squaring of a Taylor
//!    polynomial, so every damping ratio (under-, critically or over-damped) is handled alike.
//! 4. **Why it matches.** Each step is exact, so the only departure from the continuous
//!    spectrum is in how a sequence of independent steps stands for white noise. The
//!    discrete-time transfer function of item 2 is H_d(ω) = Σ_k H(ω + 2πk/Δt) ·
//!    sinc(x + kπ) e^{−i(x+kπ)} (the hold's spectrum, aliased). Far above ω_g the ground filter
//!    decays like c/(iω) and, because Σ_k 1/(x + kπ)² = 1/sin²x, the sum is exactly
//!    H(ω) · (x / sin x) e^{−ix}: the hold inflates the sampled spectrum by
//!    (x/sin x)² = 1 + x²/3 + O(x⁴), 3.3 % at 20 Hz for Δt = 0.005 s. The kernel's
//!    |G|² = (1 − sin²x/6)² = (sin x / x)² (1 + O(x⁴)) cancels that to fourth order. Well below
//!    ω_g the hold's effect and the kernel's are both O(x²) and small; what is left over the
//!    band is measured by the test below. The high-pass filter's input a₁ is a continuous process; its gain tends
//!    to 1 above ω_f, and linear interpolation of a₁ between samples changes the result by
//!    O(x²·ωf²/ω²). The unit test `sampled_spectrum_is_clough_penzien` evaluates the exact
//!    discrete transfer function of this scheme: at Δt = 0.005 s the sampled spectrum is
//!    within 0.06 % of S(ω) from 0.5 Hz to 20 Hz (0.4 % to 30 Hz) for each of the three soils
//!    below, and at Δt = 0.01 s within 0.23 % from 0.5 Hz to 10 Hz; without the kernel the
//!    error would reach 3.3 % at 20 Hz for Δt = 0.005 s. The high-frequency deviation scales
//!    like (ωΔt)⁴, so a smaller Δt only improves it.
//! 5. **Stationarity.** The filters start at rest before a warm-up of ⌈12/(σ_min Δt)⌉ steps,
//!    σ_min the slowest decay rate of the four filter poles (ζω, or ω(ζ − √(ζ²−1)) when
//!    ζ > 1), which is discarded: the remaining start-up transient in the variance is below
//!    e^{−24} ≈ 4e-11 of the stationary variance.
//!
//! # Reproducibility
//!
//! The numbers come from ChaCha20 (`rand_chacha::ChaCha20Rng`, 20 rounds) keyed with the
//! 32-byte seed whose first 8 bytes are `seed` in little-endian order and whose other bytes
//! are zero (`from_seed`, not `seed_from_u64`), read as 64-bit words (`next_u64`: two
//! consecutive 32-bit output words, the first as the low half). Each word w gives
//! v = 2·(w ≫ 11)·2⁻⁵³ − 1 ∈ [−1, 1); pairs (v₁, v₂) go through Marsaglia's polar form of the
//! Box-Muller transform (Marsaglia & Bray 1964): rejected unless 0 < s = v₁² + v₂² < 1, else
//! z = v₁·√(−2 ln s / s) and then z = v₂·√(−2 ln s / s), in that order. The logarithm and the
//! exponential (in the envelopes) are evaluated by this module's own polynomial code
//! (`portable_math`, which says why not `libm`) and every
//! other step uses only IEEE-754 +, −, ×, ÷ and √, so the same seed gives bit-identical
//! motions on every platform and with every release of the math library.
//!
//! # Files
//!
//! `clough_penzien` (the filter and its spectrum), `envelope`, `filter_map` (the exact
//! one-step map of a second-order filter) with `expm` (the 4×4 matrix exponential),
//! `stream` (ChaCha20 uniforms), `normals` (polar Box-Muller), `portable_math` (ln, exp);
//! this file holds [`Synthetic`], which strings them together.
//!
//! # Defaults and sources
//!
//! * Filter: firm soil of Der Kiureghian & Neuenhofer (1992), ωg = 15 rad/s, ζg = 0.6,
//!   ωf = 1.5 rad/s, ζf = 0.6 ([`CloughPenzien::FIRM_SOIL`]; their medium and soft soils are
//!   [`CloughPenzien::MEDIUM_SOIL`] and [`CloughPenzien::SOFT_SOIL`]).
//! * Envelope: Saragoni-Hart with ε = 0.2, η = 0.05 as in Boore (2003), reaching η at the
//!   end of the motion ([`Envelope::saragoni_hart`]).
//! * Δt = 0.005 s.
//!
//! References: R. W. Clough & J. Penzien, *Dynamics of Structures*, McGraw-Hill, 1975.
//! A. Der Kiureghian & A. Neuenhofer, Response spectrum method for multi-support seismic
//! excitations, Earthquake Eng. Struct. Dyn. 21 (1992) 713–740. G. R. Saragoni & G. C. Hart,
//! Simulation of artificial earthquakes, Earthquake Eng. Struct. Dyn. 2 (1974) 249–267.
//! D. M. Boore, Simulation of ground motion using the stochastic method, Pure Appl. Geophys.
//! 160 (2003) 635–676. P. C. Jennings, G. W. Housner & N. C. Tsai, *Simulated earthquake
//! motions*, EERL report, California Institute of Technology, 1968. N. C. Nigam &
//! P. C. Jennings, Calculation of response spectra from strong-motion earthquake records,
//! Bull. Seismol. Soc. Am. 59 (1969) 909–922. C. F. Van Loan, Computing integrals involving
//! the matrix exponential, IEEE Trans. Autom. Control 23 (1978) 395–404. G. Marsaglia &
//! T. A. Bray, A convenient method for generating normal variables, SIAM Rev. 6 (1964)
//! 260–264.

mod clough_penzien;
mod envelope;
mod expm;
mod filter_map;
mod normals;
mod portable_math;
mod stream;

pub use clough_penzien::CloughPenzien;
pub use envelope::Envelope;

use super::Record;
use crate::error::{positive, ModelError};
use filter_map::Filter;
use normals::Normals;
use std::f64::consts::PI;

/// The default time step \[s\].
pub const DEFAULT_DT: f64 = 0.005;

/// The largest number of filter steps (warm-up plus samples) one motion may take.
pub const MAX_STEPS: usize = 200_000_000;

/// Warm-up length in slowest decay times (see the module documentation, item 5).
const WARMUP_DECAY_TIMES: f64 = 12.0;

/// A synthetic ground motion: Clough-Penzien filtered white noise under an envelope, sampled
/// at `dt` and scaled to `pga` (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Synthetic {
    /// Seed of the ChaCha20 stream \[-\], any value.
    pub seed: u64,
    /// Target peak ground acceleration \[m/s²\], finite, > 0.
    pub pga: f64,
    /// Duration T \[s\], finite, ≥ `dt`. The record has ⌈T/Δt⌉ + 1 samples (T/Δt is taken as
    /// the nearest integer when within 1e-9 of it), so it ends at T when T is a multiple of Δt.
    pub duration: f64,
    /// Time step Δt \[s\], finite, > 0, with ω_g·Δt ≤ π/4 and ω_f·Δt ≤ π/4 (both corner
    /// frequencies at most a quarter of the Nyquist frequency).
    pub dt: f64,
    /// The filter (default [`CloughPenzien::FIRM_SOIL`]).
    pub filter: CloughPenzien,
    /// The envelope (default [`Envelope::saragoni_hart`] of the duration).
    pub envelope: Envelope,
}

impl Synthetic {
    /// A validated motion with `seed`, `pga` \[m/s²\] (finite, > 0) and `duration` \[s\]
    /// (finite, ≥ 0.005 s), Δt = [`DEFAULT_DT`] = 0.005 s, firm soil and the default
    /// Saragoni-Hart envelope ending at the duration.
    pub fn new(seed: u64, pga: f64, duration: f64) -> Result<Self, ModelError> {
        let s = Synthetic {
            seed,
            pga,
            duration,
            dt: DEFAULT_DT,
            filter: CloughPenzien::default(),
            envelope: Envelope::saragoni_hart(duration),
        };
        s.validate()?;
        Ok(s)
    }

    /// Checks every parameter against the ranges documented on the fields, and that the
    /// motion takes at most [`MAX_STEPS`] filter steps.
    pub fn validate(&self) -> Result<(), ModelError> {
        positive("pga", self.pga, "a finite number > 0 [m/s^2]")?;
        positive("dt", self.dt, "a finite number > 0 [s]")?;
        if !(self.duration.is_finite() && self.duration >= self.dt) {
            return Err(ModelError::out_of_range(
                "duration",
                self.duration,
                "a finite number >= dt [s]",
            ));
        }
        self.filter.validate()?;
        self.envelope.validate()?;
        let limit = PI / 4.0;
        if self.filter.omega_g * self.dt > limit {
            return Err(ModelError::out_of_range(
                "dt",
                self.dt,
                "a time step with omega_g * dt <= pi/4 (omega_g at most a quarter of the Nyquist frequency) [s]",
            ));
        }
        if self.filter.omega_f * self.dt > limit {
            return Err(ModelError::out_of_range(
                "dt",
                self.dt,
                "a time step with omega_f * dt <= pi/4 (omega_f at most a quarter of the Nyquist frequency) [s]",
            ));
        }
        let steps = self.warmup_steps() + self.intervals();
        if steps.is_nan() || steps > MAX_STEPS as f64 {
            return Err(ModelError::inconsistent(
                "synthetic",
                format!(
                "a synthetic motion of {} s at dt = {} s with its filter warm-up would take {:e} steps, more than {}",
                self.duration, self.dt, steps, MAX_STEPS
            ),
            ));
        }
        Ok(())
    }

    /// The number of samples, ⌈T/Δt⌉ + 1 (for validated parameters).
    pub fn npts(&self) -> usize {
        self.intervals() as usize + 1
    }

    /// The number of time steps of the motion, as a float (may be huge before validation).
    fn intervals(&self) -> f64 {
        let r = self.duration / self.dt;
        if (r - r.round()).abs() <= 1e-9 * r.max(1.0) {
            r.round()
        } else {
            r.ceil()
        }
    }

    /// The number of discarded warm-up steps, ⌈12/(σ_min Δt)⌉, as a float.
    fn warmup_steps(&self) -> f64 {
        (WARMUP_DECAY_TIMES / (self.filter.slowest_decay_rate() * self.dt)).ceil()
    }

    /// The stationary filtered noise y(t_i), i = 0 … npts−1, for the white-noise intensity
    /// S0 = 1 m²/s³: not enveloped, not scaled \[m/s²\]. Its two-sided spectrum is
    /// [`CloughPenzien::psd`]`(ω, 1.0)` (see the module documentation).
    pub fn stationary(&self) -> Result<Vec<f64>, ModelError> {
        self.validate()?;
        let n = self.npts();
        let warmup = self.warmup_steps() as usize;
        let g = Filter::new(self.filter.omega_g, self.filter.zeta_g, self.dt);
        let h = Filter::new(self.filter.omega_f, self.filter.zeta_f, self.dt);
        let sigma = (2.0 * PI / self.dt).sqrt() / 24.0;
        let mut normals = Normals::new(self.seed);
        let (mut z0, mut z1) = (normals.next(), normals.next());
        let (mut q, mut p) = ([0.0; 2], [0.0; 2]);
        let mut a_prev = 0.0;
        let mut out = Vec::with_capacity(n);
        for j in 0..warmup + n - 1 {
            let z2 = normals.next();
            let u = (z0 + 22.0 * z1 + z2) * sigma;
            (z0, z1) = (z1, z2);
            // Ground filter, exact for u constant over the step.
            q = [
                g.phi[0][0] * q[0] + g.phi[0][1] * q[1] + g.gamma0[0] * u,
                g.phi[1][0] * q[0] + g.phi[1][1] * q[1] + g.gamma0[1] * u,
            ];
            let a = g.c[0] * q[0] + g.c[1] * q[1];
            // High-pass filter, exact for a₁ linear over the step.
            let da = a - a_prev;
            p = [
                h.phi[0][0] * p[0] + h.phi[0][1] * p[1] + h.gamma0[0] * a_prev + h.gamma1[0] * da,
                h.phi[1][0] * p[0] + h.phi[1][1] * p[1] + h.gamma0[1] * a_prev + h.gamma1[1] * da,
            ];
            a_prev = a;
            if j + 1 >= warmup {
                out.push(a - (h.c[0] * p[0] + h.c[1] * p[1]));
            }
        }
        debug_assert_eq!(out.len(), n);
        Ok(out)
    }

    /// The motion: samples k·e(t_i)·y(t_i) at t_i = i·Δt, i = 0 … npts−1, scaled so that
    /// the peak |ẍg| is exactly `pga` (to rounding), as a [`Record`] at time step `dt`.
    pub fn generate(&self) -> Result<Record, ModelError> {
        let y = self.stationary()?;
        let values = y
            .iter()
            .enumerate()
            .map(|(i, yi)| self.envelope.value(i as f64 * self.dt) * yi)
            .collect();
        Record::new(self.dt, values)?.scaled_to_pga(self.pga)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clough_penzien::decay_rate;

    /// The exact discrete-time transfer function of the scheme at circular frequency ω:
    /// |G(ω) H₁(e^{iωΔt}) H₂(e^{iωΔt})|², with the one-step maps as implemented.
    fn sampled_gain(cp: &CloughPenzien, dt: f64, omega: f64) -> f64 {
        type C = (f64, f64);
        let mul = |a: C, b: C| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
        let div = |a: C, b: C| {
            let d = b.0 * b.0 + b.1 * b.1;
            ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
        };
        let z: C = ((omega * dt).cos(), (omega * dt).sin());
        // c (zI − Φ)⁻¹ g for a 2×2 Φ and a complex vector g.
        let resolvent = |f: &Filter, g: [C; 2]| {
            let m00 = (z.0 - f.phi[0][0], z.1);
            let m11 = (z.0 - f.phi[1][1], z.1);
            let (m01, m10) = ((-f.phi[0][1], 0.0), (-f.phi[1][0], 0.0));
            let det = {
                let a = mul(m00, m11);
                let b = mul(m01, m10);
                (a.0 - b.0, a.1 - b.1)
            };
            let x0 = {
                let a = mul(m11, g[0]);
                let b = mul(m01, g[1]);
                div((a.0 - b.0, a.1 - b.1), det)
            };
            let x1 = {
                let a = mul(m00, g[1]);
                let b = mul(m10, g[0]);
                div((a.0 - b.0, a.1 - b.1), det)
            };
            (f.c[0] * x0.0 + f.c[1] * x1.0, f.c[0] * x0.1 + f.c[1] * x1.1)
        };
        let g = Filter::new(cp.omega_g, cp.zeta_g, dt);
        let h = Filter::new(cp.omega_f, cp.zeta_f, dt);
        let h1 = resolvent(&g, [(g.gamma0[0], 0.0), (g.gamma0[1], 0.0)]);
        // FOH: Γ₀ f_j + Γ₁ (f_{j+1} − f_j) → (Γ₀ − Γ₁) + z Γ₁.
        let foh = |i: usize| (h.gamma0[i] - h.gamma1[i] + z.0 * h.gamma1[i], z.1 * h.gamma1[i]);
        let r = resolvent(&h, [foh(0), foh(1)]);
        let h2 = (1.0 - r.0, -r.1);
        let hh = mul(h1, h2);
        let x = omega * dt / 2.0;
        let kernel = 1.0 - x.sin().powi(2) / 6.0;
        kernel * kernel * (hh.0 * hh.0 + hh.1 * hh.1)
    }

    #[test]
    fn sampled_spectrum_is_clough_penzien() {
        // The claim of the module documentation, item 4: the discrete-time spectrum of the
        // scheme (white input of PSD S0 = 1 through the exact transfer function) is within
        // 0.1 % of S(ω) over 0.5–20 Hz and 0.5 % to 30 Hz for firm soil at Δt = 0.005 s
        // (measured: 6.0e-4 and 4.0e-3).
        let cp = CloughPenzien::FIRM_SOIL;
        let mut worst20 = 0.0_f64;
        let mut worst30 = 0.0_f64;
        for i in 0..=590 {
            let f = 0.5 + 0.05 * i as f64;
            let w = 2.0 * PI * f;
            let err = (sampled_gain(&cp, 0.005, w) / cp.psd(w, 1.0) - 1.0).abs();
            if f <= 20.0 {
                worst20 = worst20.max(err);
            }
            worst30 = worst30.max(err);
        }
        assert!(worst20 < 1e-3, "worst relative error 0.5-20 Hz: {worst20}");
        assert!(worst30 < 5e-3, "worst relative error 0.5-30 Hz: {worst30}");
        // All three soils at Δt = 0.005 s to 20 Hz and at Δt = 0.01 s to 10 Hz (the same
        // x = ωΔt/2 ≤ π/10).
        for cp in [
            CloughPenzien::FIRM_SOIL,
            CloughPenzien::MEDIUM_SOIL,
            CloughPenzien::SOFT_SOIL,
        ] {
            for dt in [0.005, 0.01] {
                let mut worst = 0.0_f64;
                for i in 0..=390 {
                    let f = 0.5 + 0.05 * i as f64;
                    let w = 2.0 * PI * f * (0.005 / dt);
                    let err = (sampled_gain(&cp, dt, w) / cp.psd(w, 1.0) - 1.0).abs();
                    worst = worst.max(err);
                }
                // Measured: 6.0e-4 (Δt = 0.005 s) and 2.25e-3 (Δt = 0.01 s) for all three.
                let bound = if dt == 0.005 { 1e-3 } else { 3e-3 };
                assert!(worst < bound, "{cp:?}, dt = {dt}: {worst}");
            }
        }
    }

    #[test]
    fn warmup_follows_the_slowest_pole() {
        let s = Synthetic::new(1, 1.0, 10.0).unwrap();
        // Firm soil: slowest pole ζf ωf = 0.9 1/s, 12/(0.9 · 0.005) = 2666.7.
        assert_eq!(s.warmup_steps(), 2667.0);
        assert!((decay_rate(2.0, 3.0) - 2.0 * (3.0 - 8.0_f64.sqrt())).abs() < 1e-14);
        assert_eq!(decay_rate(2.0, 1.0), 2.0);
    }
}
