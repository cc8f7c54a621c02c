//! The time step: an automatic one, chosen from the model's fastest mode and the
//! excitation's time scales, and the limits beyond which a given one is refused.
//!
//! # The fastest mode
//!
//! [`fastest_mode`] is the highest circular frequency ω \[rad/s\] that the kind's equations
//! excite: max(ω2, ωv) for the flexible pier (the vertical sticking mode rings after every
//! landing, the axial mode of the supporting leg after every impact), ω1 for the fixed-base
//! pier (its vertical mode is not forced by a horizontal motion; under a vertical one,
//! [`fastest_mode_under`], it is, and ω2 governs), and the rocking frequency parameter p for
//! a rigid structure, which has no elastic mode.
//!
//! # Stability of RKN4
//!
//! For the undamped oscillator q̈ = −ω²q one step of the method
//! ([`crate::integrator::rkn`]) maps (q, h q̇) by the matrix `[[a, b], [c, a]]` with
//! z = (ωh)², a = 1 − z/2 + z²/24, b = 1 − z/6, c = −z + z²/6 − z³/96; its determinant is
//! 1 − z³/288 and its trace 2a. Both eigenvalues lie in the unit disc while
//! |2a| ≤ 1 + det (Schur-Cohn), and the binding side, −2a ≤ 2 − z³/288, is
//! z³ − 24z² + 288z − 1152 ≤ 0: z ≤ 6.6900800 and ωh ≤ [`RKN4_STABILITY_LIMIT`] = 2.5865189
//! (the other side gives 2.964; det ≥ −1 gives 2.884). Beyond it an eigenvalue is real and
//! below −1: the numerical solution grows by that factor every step. Modal damping moves
//! the limit little for the ratios allowed (< 1); the limit is applied as is. A rigid
//! structure has no oscillating mode; the same bound is applied to p, the rate of the
//! rocking's exponential departure from the rest position.
//!
//! # Resolving the excitation
//!
//! A harmonic or a pulse of period T sampled at dt ≥ T/2 (at or below twice its frequency)
//! is not resolved: a sine at 3 Hz with dt = 1 s is seen as zero at every step. Such a dt
//! is refused ([`check`]).
//!
//! # The automatic step
//!
//! [`auto_dt`] takes the largest "round" dt that meets every target:
//!
//! * ω·dt ≤ [`ACCURACY_OMEGA_DT`] for the fastest mode;
//! * dt ≤ T / [`SAMPLES_PER_PERIOD`] for a harmonic or a pulse of period T;
//! * dt ≤ Δ / [`STEPS_PER_SAMPLE`] for a motion sampled every Δ (its samples are then on
//!   the grid, and its sharpest variations are resolved);
//! * dt ≤ [`DT_MAX`].
//!
//! "Round" is Δ/2^k for a sampled motion (the samples stay on the grid) and
//! [`ROUND_BASE`]/2^k otherwise (0.01, 0.005, 0.0025, 1.25e-3, 6.25e-4 s, ...).
//!
//! The targets were measured (`crates/rocking-io/examples/dt_study.rs`): on every preset
//! and a block, under every motion the README shows, every peak changes by less than 0.5 %
//! when the automatic dt is halved (at most 0.25 %; `crates/rocking-io/tests/dt_study.rs`
//! checks it). Responses that barely rock, with a peak ground acceleration near the uplift
//! threshold, change with any perturbation, dt included, at every dt (listed there).

use crate::dynamics::System;
use crate::error::ModelError;
use crate::model::{Analysis, Kind};
use std::f64::consts::TAU;
use std::fmt;

/// The RKN4 stability limit of ω·dt for q̈ = −ω²q \[-\]: the root of
/// z³ − 24z² + 288z − 1152 = 0 with z = (ω dt)² (see the module's documentation).
pub const RKN4_STABILITY_LIMIT: f64 = 2.586_518_894_519_562;

/// The accuracy target on ω·dt of the fastest mode for the automatic step \[-\].
///
/// A peak sampled on the grid is low by up to 1 − cos(ω dt/2) ≈ (ω dt)²/8 of the part of it
/// that oscillates at ω, and the peaks of the flexible pier's column forces (P/P_cr,
/// tension) are the ringing of the 55 Hz vertical sticking mode after each landing. At
/// ω·dt = 0.22 (6.25e-4 s on `paper-model`) the tension changed by up to 0.50 % when dt
/// was halved; at ω·dt ≤ 0.15 the sampling error is below 0.28 %.
pub const ACCURACY_OMEGA_DT: f64 = 0.15;

/// Grid steps per period of a harmonic or pulse for the automatic step \[-\]. The peak of a
/// sine sampled at T/80 is within 1 − cos(π/80) = 0.08 % of its true peak; a harmonic that
/// stops at a non-zero phase (a jump of ẍg) converges at first order only (the fixed-base
/// prototype under 10 s at 5.53 Hz changed by 0.5 % when 2.5e-3 s, T/72, was halved).
pub const SAMPLES_PER_PERIOD: f64 = 80.0;

/// Grid steps per sample interval of a sampled motion for the automatic step \[-\]. A
/// rigid pier rocking in small excursions under the 0.005 s synthetic motion at 0.2 g
/// changed its peak θ by 5.2 % when dt = Δ was halved, by 0.6 % at Δ/2, 0.03 % at Δ/4.
pub const STEPS_PER_SAMPLE: f64 = 4.0;

/// The coarsest automatic step \[s\]: a history at 100 rows a second at least.
pub const DT_MAX: f64 = 0.01;

/// The round step that an automatic dt of an unsampled motion is a power-of-two fraction of \[s\].
pub const ROUND_BASE: f64 = 0.01;

/// The time scales of an excitation that a time step must resolve.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ExcitationScales {
    /// The sample interval of a sampled motion as played \[s\] (a record's dt times its time
    /// scale, a synthetic motion's dt), finite, > 0; `None` for a motion given by a formula.
    pub sample_interval: Option<f64>,
    /// The shortest period of a motion given by a formula \[s\] (1/f of a harmonic, T of a
    /// pulse), finite, > 0; `None` for a sampled motion or none.
    pub period: Option<f64>,
    /// Whether the ground also moves vertically: the vertical sticking mode f2 is then
    /// excited, and the fixed-base pier's step must resolve it too.
    pub vertical: bool,
}

impl ExcitationScales {
    /// No ground motion (free rocking, free vibration).
    pub fn none() -> Self {
        ExcitationScales::default()
    }
    /// A motion sampled every `interval` \[s\] as played.
    pub fn sampled(interval: f64) -> Self {
        ExcitationScales {
            sample_interval: Some(interval),
            ..Self::default()
        }
    }
    /// A harmonic or pulse of period `period` \[s\].
    pub fn periodic(period: f64) -> Self {
        ExcitationScales {
            period: Some(period),
            ..Self::default()
        }
    }
    /// These scales with a vertical motion of scales `vertical` beside them: the shorter
    /// sample interval and period of the two, and the vertical flag set.
    pub fn with_vertical(self, vertical: ExcitationScales) -> Self {
        let shorter = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(x), Some(y)) => Some(x.min(y)),
            (x, y) => x.or(y),
        };
        ExcitationScales {
            sample_interval: shorter(self.sample_interval, vertical.sample_interval),
            period: shorter(self.period, vertical.period),
            vertical: true,
        }
    }
}

/// A mode of vibration (or the rocking frequency parameter p).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// Its symbol: `f1`, `f2`, `fv` (elastic modes) or `p` (rocking).
    pub name: &'static str,
    /// Circular frequency ω \[rad/s\], finite, > 0.
    pub omega: f64,
}

impl fmt::Display for Mode {
    /// `fv = 39.2 Hz`, or `p = 2.21 rad/s`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.name == "p" {
            write!(f, "p = {:.3} rad/s", self.omega)
        } else {
            write!(f, "{} = {:.1} Hz", self.name, self.omega / TAU)
        }
    }
}

/// The fastest mode that the kind's equations excite under a horizontal ground motion (see
/// the module's documentation).
pub fn fastest_mode(sys: &System) -> Mode {
    fastest_mode_under(sys, &ExcitationScales::none())
}

/// The fastest mode that the kind's equations excite under an excitation of `scales`: a
/// vertical motion excites the vertical sticking mode f2 of the fixed-base pier as well.
pub fn fastest_mode_under(sys: &System, scales: &ExcitationScales) -> Mode {
    let p = Mode {
        name: "p",
        omega: sys.rotation.p2.sqrt(),
    };
    let Some(f) = sys.flex else { return p };
    let f1 = Mode {
        name: "f1",
        omega: f.omega1,
    };
    let f2 = Mode {
        name: "f2",
        omega: f.omega2,
    };
    match sys.analysis().kind {
        Kind::Fixed if scales.vertical && f2.omega > f1.omega => f2,
        Kind::Fixed => f1,
        Kind::Rigid => p,
        Kind::Flexible => {
            let fv = Mode {
                name: "fv",
                omega: sys.axial.map(|a| (a.k / a.mv).sqrt()).unwrap_or(0.0),
            };
            if fv.omega > f2.omega {
                fv
            } else {
                f2
            }
        }
    }
}

/// What sets an automatic step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Governing {
    /// The accuracy target on the fastest mode.
    Mode(Mode),
    /// [`SAMPLES_PER_PERIOD`] steps per period of a harmonic or pulse of this period \[s\].
    Period(f64),
    /// [`STEPS_PER_SAMPLE`] steps per sample interval of this length \[s\].
    SampleInterval(f64),
    /// [`DT_MAX`].
    Ceiling,
}

/// An automatic time step and why it is what it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AutoStep {
    /// The time step \[s\], finite, > 0.
    pub dt: f64,
    /// The target that set it.
    pub governed_by: Governing,
    /// The sample interval of the motion, when dt is a power-of-two fraction of it \[s\].
    pub sample_interval: Option<f64>,
}

impl AutoStep {
    /// Why, in a few words: `fv = 39.2 Hz`, `period 0.3333 s / 80`, `4 steps per sample of
    /// 0.02 s`, with `, 1/4 of the sample interval 0.0025 s` for a sampled motion.
    pub fn reason(&self) -> String {
        let what = match self.governed_by {
            Governing::Mode(m) => m.to_string(),
            Governing::Period(t) => format!("period {} s / {SAMPLES_PER_PERIOD}", short(t)),
            Governing::SampleInterval(s) => format!("{STEPS_PER_SAMPLE} steps per sample of {} s", short(s)),
            Governing::Ceiling => format!("the ceiling {DT_MAX} s"),
        };
        match self.sample_interval {
            Some(s) if !matches!(self.governed_by, Governing::SampleInterval(_)) => {
                format!(
                    "{what}; 1/{} of the sample interval {} s",
                    (s / self.dt).round(),
                    short(s)
                )
            }
            _ => what,
        }
    }
}

/// A number in 4 significant digits, without trailing zeros.
fn short(x: f64) -> String {
    let s = format!("{x:.3e}");
    let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
    let m = m.trim_end_matches('0').trim_end_matches('.');
    let e: i32 = e.parse().unwrap_or(0);
    if (-3..4).contains(&e) {
        let v: f64 = format!("{m}e{e}").parse().unwrap_or(x);
        format!("{v}")
    } else {
        format!("{m}e{e}")
    }
}

/// The automatic time step of `sys` under an excitation of time scales `scales` (see the
/// module's documentation).
pub fn auto_dt(sys: &System, scales: &ExcitationScales) -> AutoStep {
    let mode = fastest_mode_under(sys, scales);
    let mut target = (DT_MAX, Governing::Ceiling);
    let mut tighten = |dt: f64, why: Governing| {
        if dt.is_finite() && dt > 0.0 && dt < target.0 {
            target = (dt, why);
        }
    };
    tighten(ACCURACY_OMEGA_DT / mode.omega, Governing::Mode(mode));
    if let Some(t) = scales.period {
        tighten(t / SAMPLES_PER_PERIOD, Governing::Period(t));
    }
    if let Some(s) = scales.sample_interval {
        tighten(s / STEPS_PER_SAMPLE, Governing::SampleInterval(s));
    }
    let base = scales.sample_interval.filter(|s| s.is_finite() && *s > 0.0);
    let mut dt = base.unwrap_or(ROUND_BASE);
    // Halve until within the target (a relative 1e-12 keeps Δ itself when Δ is the target).
    while dt > target.0 * (1.0 + 1e-12) {
        dt *= 0.5;
    }
    AutoStep {
        dt,
        governed_by: target.1,
        sample_interval: base,
    }
}

/// Why a given time step is refused.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Refusal {
    /// ω·dt of the fastest mode is beyond [`RKN4_STABILITY_LIMIT`].
    Unstable {
        /// The fastest mode.
        mode: Mode,
        /// The kind analysed.
        kind: Kind,
        /// The step \[s\].
        dt: f64,
    },
    /// A harmonic or pulse of period `period` \[s\] sampled at dt ≥ period/2.
    Undersampled {
        /// The period \[s\].
        period: f64,
        /// The step \[s\].
        dt: f64,
    },
}

impl Refusal {
    /// The largest step that is not refused on this ground \[s\] (exclusive for a period).
    pub fn limit(&self) -> f64 {
        match self {
            Refusal::Unstable { mode, .. } => RKN4_STABILITY_LIMIT / mode.omega,
            Refusal::Undersampled { period, .. } => 0.5 * period,
        }
    }
}

impl fmt::Display for Refusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Refusal::Unstable { mode, kind, dt } => write!(
                f,
                "ω·dt = {:.3} for the fastest mode of the {} model ({mode}) is beyond the stability limit {:.4} \
                 of the RKN4 integrator; the step must be below {} s",
                mode.omega * dt,
                kind.name(),
                RKN4_STABILITY_LIMIT,
                short(self.limit())
            ),
            Refusal::Undersampled { period, dt } => write!(
                f,
                "a step of {} s is at least half the excitation's period {} s (it samples the excitation \
                 at or below twice its frequency) and cannot resolve it; the step must be below {} s",
                short(dt),
                short(period),
                short(self.limit())
            ),
        }
    }
}

/// Checks a given time step `dt` \[s\] against the stability limit of the fastest mode of
/// `sys` and against the excitation's period (see the module's documentation).
pub fn check(sys: &System, scales: &ExcitationScales, dt: f64) -> Result<(), Refusal> {
    let mode = fastest_mode_under(sys, scales);
    if mode.omega * dt > RKN4_STABILITY_LIMIT {
        return Err(Refusal::Unstable {
            mode,
            kind: sys.analysis().kind,
            dt,
        });
    }
    if let Some(period) = scales.period {
        if dt >= 0.5 * period {
            return Err(Refusal::Undersampled { period, dt });
        }
    }
    Ok(())
}

/// The same structure and analysis options as `sys`, at the time step `dt` \[s\] (finite, > 0).
pub fn at_dt(sys: &System, dt: f64) -> Result<System, ModelError> {
    let analysis = Analysis { dt, ..*sys.analysis() };
    System::new(sys.structure(), &analysis)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrator::rkn::rkn4_step;
    use crate::model::Structure;
    use crate::samples;

    /// max |q| over steps 1000..2000 against max |q| over steps 0..1000 of q̈ = −q at
    /// h = ω·dt, from q = 1, q̇ = 0.
    fn growth(h: f64) -> f64 {
        let mut f = |_t: f64, q: &[f64; 1], _v: &[f64; 1]| [-q[0]];
        let (mut q, mut v, mut peak) = ([1.0], [0.0], [0.0_f64; 2]);
        for n in 0..2000 {
            let k1 = f(0.0, &q, &v);
            let s = rkn4_step(0.0, h, &q, &v, &k1, &mut f);
            (q, v) = (s.q, s.qd);
            peak[n / 1000] = peak[n / 1000].max(q[0].abs());
        }
        peak[1] / peak[0]
    }

    #[test]
    fn the_stability_limit_is_where_the_oscillator_starts_to_grow() {
        // Spectral radius of the step matrix: 0.99825 at 1e-3 inside the limit (the
        // oscillation decays), 1.00174 at 1e-3 beyond it (it grows 5.7-fold over 1000 steps).
        assert!(growth(RKN4_STABILITY_LIMIT - 1e-3) < 1.0);
        assert!(growth(RKN4_STABILITY_LIMIT + 1e-3) > 3.0);
        assert!(growth(2.8) > 1e10, "2.8, the round figure, is well beyond the limit");
        // It is the root of z³ − 24z² + 288z − 1152 with z = (ωh)².
        let z = RKN4_STABILITY_LIMIT.powi(2);
        assert!((z.powi(3) - 24.0 * z * z + 288.0 * z - 1152.0).abs() < 1e-9);
    }

    fn system(kind: Kind) -> System {
        let s = Structure::AFrame(samples::paper_model());
        System::new(
            &s,
            &Analysis {
                kind,
                ..Analysis::default()
            },
        )
        .unwrap()
    }

    #[test]
    fn the_fastest_mode_of_each_kind() {
        // docs/model.md#values: f1 = 5.533 Hz, f2 = 55.33 Hz, fv = 39.19 Hz; p = 2.2126 rad/s.
        let hz = |k| fastest_mode(&system(k)).omega / TAU;
        assert!((hz(Kind::Flexible) - 55.326).abs() < 1e-2);
        assert!((hz(Kind::Fixed) - 5.5326).abs() < 1e-3);
        assert!((fastest_mode(&system(Kind::Rigid)).omega - 2.2126).abs() < 1e-3);
    }

    #[test]
    fn the_automatic_step_is_a_round_fraction_within_every_target() {
        let sys = system(Kind::Flexible);
        // ω2 = 347.6 rad/s: 0.15/ω2 = 4.3e-4 s; a record at 0.0025 s gives 0.0025/8.
        let a = auto_dt(&sys, &ExcitationScales::sampled(0.0025));
        assert_eq!(a.dt, 3.125e-4);
        assert!(matches!(a.governed_by, Governing::Mode(m) if m.name == "f2"));
        assert_eq!(a.reason(), "f2 = 55.3 Hz; 1/8 of the sample interval 0.0025 s");
        // No excitation: 0.01/32.
        assert_eq!(auto_dt(&sys, &ExcitationScales::none()).dt, 3.125e-4);
        // Rigid, 3 Hz harmonic: T/80 = 4.2e-3 s, so 0.0025 s.
        let r = auto_dt(&system(Kind::Rigid), &ExcitationScales::periodic(1.0 / 3.0));
        assert_eq!(r.dt, 0.0025);
        assert!(matches!(r.governed_by, Governing::Period(_)));
        assert_eq!(r.reason(), "period 0.3333 s / 80");
        // A sampled motion: Δ/4, its samples on the grid.
        let s = auto_dt(&system(Kind::Rigid), &ExcitationScales::sampled(0.02));
        assert_eq!(s.dt, 0.005);
        assert!(matches!(s.governed_by, Governing::SampleInterval(_)));
        // Nothing but the rocking frequency p: the ceiling.
        let c = auto_dt(&system(Kind::Rigid), &ExcitationScales::none());
        assert_eq!((c.dt, c.governed_by), (DT_MAX, Governing::Ceiling));
    }

    #[test]
    fn unstable_and_undersampling_steps_are_refused() {
        let sys = system(Kind::Flexible);
        let h = ExcitationScales::periodic(1.0 / 3.0);
        // 2.5865/ω2 = 7.44e-3 s.
        assert!(check(&sys, &h, 7.4e-3).is_ok());
        let e = check(&sys, &h, 7.5e-3).unwrap_err();
        assert!(matches!(e, Refusal::Unstable { .. }));
        assert!((e.limit() - 7.4405e-3).abs() < 1e-6, "{}", e.limit());
        // The rigid kind: p·dt = 2.2 at 1 s is stable, but 1 s is 1/3 of the 3 Hz period.
        let rigid = system(Kind::Rigid);
        let e = check(&rigid, &h, 1.0).unwrap_err();
        assert!(matches!(e, Refusal::Undersampled { .. }), "{e}");
        assert!(check(&rigid, &h, 0.16).is_ok());
        assert!(check(&rigid, &h, 1.0 / 6.0).is_err(), "exactly twice the frequency");
    }
}
