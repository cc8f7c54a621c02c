//! Rocking and overturning spectra of the rigid rocking block (Housner 1963; Zhang &
//! Makris 2001; Makris & Konstantinidis 2003).
//!
//! A rectangular block is fixed by its slenderness α = atan(b/h) and its frequency
//! parameter p = √(3g/(4R)), R = √(b² + h²) the half-diagonal: the block of (α, p) has
//! R = 3g/(4p²), b = R sin α, h = R cos α (its mass does not enter the equations).
//!
//! * The **rocking spectrum** is the peak |θ|/α of the block under one ground motion
//!   against p, with the cases that overturn marked.
//! * The **overturning spectrum** of a pulse of circular frequency ωp = 2π/T (T the
//!   pulse's period, [`crate::excitation::Pulse`]) gives, against ωp/p, the pulse
//!   amplitudes at which the outcome flips between safe and overturned, in units of
//!   a_up, the acceleration that uplifts the block from rest under its law
//!   ([`System::a_up_rigid`]): g·tanα for the laws `nonlinear` and `linear`, g·α for
//!   Housner's linearised equations (whose response, θ/α, depends on the amplitude through
//!   a_p/(g·α) alone). Overturning is not
//!   monotonic in the amplitude (there are safe regions above the lowest overturning
//!   amplitude), so the amplitude grid is scanned and every flip between two neighbours
//!   is bisected.
//!
//! Each run starts from rest and lasts the motion plus [`TAIL_OVER_P`]/p of free rocking
//! (a run that the overturning criterion decides ends earlier). Under a pulse the time
//! step is T/2^k, the largest such step not above min(T, 2π/p)/[`STEPS_PER_PERIOD`]; the
//! one-cosine pulse's jump at its end ends a step (`GroundMotion::next_discontinuity`).

use super::{simulate, sweep, Initial, NoHistory, Outcome, Summary};
use crate::dynamics::System;
use crate::error::{ModelError, SimError};
use crate::excitation::{GroundMotion, Pulse, PulseShape};
use crate::model::{Analysis, Block, Kind, Law, OverturnAngle, Restitution, Structure};

/// Free rocking after the motion, in units of 1/p (the decay of a swing near the
/// separatrix of the unforced block takes a few 1/p).
pub const TAIL_OVER_P: f64 = 20.0;
/// Time steps per min(T, 2π/p), at least.
pub const STEPS_PER_PERIOD: f64 = 512.0;

/// How the block is analysed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlockOptions {
    /// Coefficient of restitution (default `momentum`: γ = 1 − (3/2) sin²α).
    pub restitution: Restitution,
    /// When the block counts as overturned (default [`OverturnAngle::default`]).
    pub overturn_angle: OverturnAngle,
    /// Rocking law (default `nonlinear`, the exact rigid-body rotation).
    pub law: Law,
    /// g \[m/s²\], finite, > 0; default 9.81.
    pub gravity: f64,
}

impl Default for BlockOptions {
    fn default() -> Self {
        BlockOptions {
            restitution: Restitution::Momentum,
            overturn_angle: OverturnAngle::default(),
            law: Law::Nonlinear,
            gravity: crate::units::DEFAULT_GRAVITY,
        }
    }
}

/// The block of slenderness `alpha` \[rad\], 0 < α < π/2, and frequency parameter `p`
/// \[rad/s\], > 0, with mass 1 kg.
pub fn block(alpha: f64, p: f64, gravity: f64) -> Result<Block, ModelError> {
    if !(alpha.is_finite() && alpha > 0.0 && alpha < std::f64::consts::FRAC_PI_2) {
        return Err(ModelError::out_of_range(
            "alpha",
            alpha,
            "a slenderness 0 < alpha < pi/2 [rad]",
        ));
    }
    if !(p.is_finite() && p > 0.0) {
        return Err(ModelError::out_of_range("p", p, "a frequency parameter > 0 [rad/s]"));
    }
    let r = 0.75 * gravity / (p * p);
    let b = Block {
        mass: 1.0,
        half_width: r * alpha.sin(),
        half_height: r * alpha.cos(),
        gravity,
    };
    b.validate()?;
    Ok(b)
}

/// The rigid block of (α, p) compiled with time step `dt` \[s\].
pub fn block_system(alpha: f64, p: f64, dt: f64, o: &BlockOptions) -> Result<System, ModelError> {
    let b = block(alpha, p, o.gravity)?;
    System::new(
        &Structure::Block(b),
        &Analysis {
            kind: Kind::Rigid,
            law: o.law,
            restitution: o.restitution,
            overturn_angle: o.overturn_angle,
            dt,
            ..Analysis::default()
        },
    )
}

/// The time step for the block of `p` \[rad/s\] under a motion of time scale `t` \[s\]
/// (a pulse's period): t/2^k, at most min(t, 2π/p)/[`STEPS_PER_PERIOD`], so that t is a
/// multiple of it exactly.
pub fn time_step(p: f64, t: f64) -> f64 {
    let n = (STEPS_PER_PERIOD * (t * p / std::f64::consts::TAU).max(1.0))
        .log2()
        .ceil();
    t / 2f64.powi(n as i32)
}

/// Runs `sys` (a block of frequency parameter `p`) from rest under `motion`.
fn run<G: GroundMotion>(sys: &System, p: f64, motion: &G) -> Result<Summary, SimError> {
    simulate(
        sys,
        motion,
        Initial::AtRest,
        motion.end_time() + TAIL_OVER_P / p,
        &mut NoHistory,
    )
}

/// One point of a rocking spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RockingPoint {
    /// Frequency parameter p \[rad/s\].
    pub p: f64,
    /// The block's half-diagonal R = 3g/(4p²) \[m\].
    pub size_r_m: f64,
    /// Peak |θ|/α \[-\]; for a block that overturned, the largest |θ|/α before the
    /// overturning criterion decided (under `fall`, perhaps still below 1).
    pub theta_max_over_alpha: f64,
    /// Whether it overturned.
    pub overturned: bool,
}

/// The rocking spectrum of the block of slenderness `alpha` \[rad\] under `motion` at every
/// p of `ps` \[rad/s\], in parallel; `time_scale` \[s\] is the motion's shortest time of
/// interest (a pulse's period, a record's sample interval × 10), for the time step.
pub fn rocking_spectrum<G: GroundMotion + Sync>(
    alpha: f64,
    ps: &[f64],
    motion: &G,
    time_scale: f64,
    o: &BlockOptions,
) -> Result<Vec<RockingPoint>, SimError> {
    sweep(ps, |_, &p| {
        let sys = block_system(alpha, p, time_step(p, time_scale), o)?;
        let s = run(&sys, p, motion)?;
        Ok(RockingPoint {
            p,
            size_r_m: 0.75 * o.gravity / (p * p),
            theta_max_over_alpha: s.peaks.theta_rad / alpha,
            overturned: matches!(s.outcome, Outcome::Overturned { .. }),
        })
    })
    .into_iter()
    .collect()
}

/// `structure` scaled in size by `s` (finite, > 0): every length multiplied by s, the
/// weights and the mass kept, so that its slenderness is kept and its frequency parameter
/// p = √(M g R_cm / I_o) becomes p/√s.
pub fn scaled(structure: &Structure, s: f64) -> Structure {
    match structure {
        Structure::AFrame(f) => Structure::AFrame(crate::model::AFrame {
            height: f.height * s,
            half_width: f.half_width * s,
            ..f.clone()
        }),
        Structure::Block(b) => Structure::Block(Block {
            half_width: b.half_width * s,
            half_height: b.half_height * s,
            ..b.clone()
        }),
    }
}

/// The frequency parameter p = √(M g R_cm / I_o) \[rad/s\] of a structure rocking as a
/// rigid body, and the distance R_cm from a pivot to its centre of mass \[m\].
pub fn frequency_parameter(structure: &Structure) -> (f64, f64) {
    match structure {
        Structure::AFrame(f) => (f.p(), f.r_cm()),
        Structure::Block(b) => (b.p(), b.r()),
    }
}

/// The rocking spectrum of `structure` (as a rigid body, with the law, restitution and
/// overturning criterion of `analysis`) scaled in size to each p of `ps` \[rad/s\]: the
/// same frame, larger or smaller. θ/α uses the structure's α; `size_r_m` is its R_cm.
pub fn rocking_spectrum_scaled<G: GroundMotion + Sync>(
    structure: &Structure,
    analysis: &Analysis,
    ps: &[f64],
    motion: &G,
    time_scale: f64,
) -> Result<Vec<RockingPoint>, SimError> {
    let (p0, _) = frequency_parameter(structure);
    sweep(ps, |_, &p| {
        if !(p.is_finite() && p > 0.0) {
            return Err(ModelError::out_of_range("p", p, "a frequency parameter > 0 [rad/s]").into());
        }
        let st = scaled(structure, (p0 / p).powi(2));
        let a = Analysis {
            kind: Kind::Rigid,
            dt: time_step(p, time_scale),
            ..*analysis
        };
        let sys = System::new(&st, &a)?;
        let s = run(&sys, p, motion)?;
        Ok(RockingPoint {
            p,
            size_r_m: frequency_parameter(&st).1,
            theta_max_over_alpha: s.peaks.theta_rad / st.alpha(),
            overturned: matches!(s.outcome, Outcome::Overturned { .. }),
        })
    })
    .into_iter()
    .collect()
}

/// Which side of a boundary overturns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// Safe below, overturns above.
    Overturns,
    /// Overturns below, safe above (the lower edge of a safe island).
    Safe,
}

impl Direction {
    /// `overturns` or `safe`: what happens above the boundary.
    pub fn name(self) -> &'static str {
        match self {
            Direction::Overturns => "overturns",
            Direction::Safe => "safe",
        }
    }
}

/// An amplitude at which the outcome flips.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Boundary {
    /// The amplitude \[-\], in units of the block's a_up ([`System::a_up_rigid`]), to the
    /// tolerance of the bisection.
    pub amplitude: f64,
    /// What happens above it.
    pub direction: Direction,
}

/// A pulse of one shape against one block.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PulseCase {
    /// The pulse's shape.
    pub shape: PulseShape,
    /// Slenderness α \[rad\].
    pub alpha: f64,
    /// Frequency parameter p \[rad/s\].
    pub p: f64,
    /// ωp/p \[-\], > 0: the pulse's period is T = 2π/(ratio·p).
    pub ratio: f64,
}

impl PulseCase {
    /// The pulse's period T = 2π/ωp \[s\].
    pub fn period(&self) -> f64 {
        std::f64::consts::TAU / (self.ratio * self.p)
    }

    /// Whether the block `sys` overturns under the pulse of amplitude `a`·a_up (a_up its
    /// uplift acceleration from rest, [`System::a_up_rigid`]).
    pub fn overturns(&self, sys: &System, a: f64) -> Result<bool, SimError> {
        let pulse = Pulse::new(self.shape, a * sys.a_up_rigid(), self.period())?;
        Ok(matches!(run(sys, self.p, &pulse)?.outcome, Outcome::Overturned { .. }))
    }

    /// The compiled block.
    pub fn system(&self, o: &BlockOptions) -> Result<System, ModelError> {
        block_system(self.alpha, self.p, time_step(self.p, self.period()), o)
    }
}

/// Every amplitude, on the grid `amplitudes` (in units of the block's a_up, increasing), at which
/// the outcome under the pulse of `case` flips, each bisected to `tol` (> 0), in
/// increasing order.
pub fn overturning_boundaries(
    case: &PulseCase,
    amplitudes: &[f64],
    tol: f64,
    o: &BlockOptions,
) -> Result<Vec<Boundary>, SimError> {
    if !(tol.is_finite() && tol > 0.0) {
        return Err(ModelError::out_of_range("tol", tol, "a finite number > 0").into());
    }
    if amplitudes.windows(2).any(|w| w[0] >= w[1]) || amplitudes.iter().any(|a| !(a.is_finite() && *a >= 0.0)) {
        return Err(ModelError::inconsistent(
            "amplitudes",
            "the amplitudes must increase, each finite and >= 0".into(),
        )
        .into());
    }
    let sys = case.system(o)?;
    let outcomes: Vec<bool> = sweep(amplitudes, |_, &a| case.overturns(&sys, a))
        .into_iter()
        .collect::<Result<_, _>>()?;
    let flips: Vec<usize> = (1..amplitudes.len())
        .filter(|&i| outcomes[i] != outcomes[i - 1])
        .collect();
    sweep(&flips, |_, &i| {
        let (mut lo, mut hi) = (amplitudes[i - 1], amplitudes[i]);
        let above = outcomes[i];
        while hi - lo > tol {
            let mid = 0.5 * (lo + hi);
            if case.overturns(&sys, mid)? == above {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        Ok(Boundary {
            amplitude: 0.5 * (lo + hi),
            direction: if above { Direction::Overturns } else { Direction::Safe },
        })
    })
    .into_iter()
    .collect()
}

/// The lowest amplitude above which the block overturns: the first boundary, if it is an
/// `overturns` one (`None` if the block is safe on the whole grid, or overturns already at
/// its first amplitude).
pub fn minimum(boundaries: &[Boundary]) -> Option<f64> {
    boundaries
        .first()
        .filter(|b| b.direction == Direction::Overturns)
        .map(|b| b.amplitude)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scaling_keeps_alpha_and_divides_p_by_the_root_of_the_factor() {
        for st in [
            Structure::AFrame(crate::samples::paper_model()),
            Structure::Block(crate::samples::block()),
        ] {
            let big = scaled(&st, 4.0);
            assert!((big.alpha() - st.alpha()).abs() < 1e-15);
            let (p0, r0) = frequency_parameter(&st);
            let (p1, r1) = frequency_parameter(&big);
            assert!((p1 - p0 / 2.0).abs() < 1e-12 * p0);
            assert!((r1 - 4.0 * r0).abs() < 1e-12 * r0);
        }
    }

    #[test]
    fn the_pulse_ends_on_the_grid() {
        for (p, t) in [(2.0, 0.7), (2.0, 62.83), (0.3, 0.1), (7.0, 3.0)] {
            let dt = time_step(p, t);
            let n = (t / dt).round();
            assert_eq!(n * dt, t);
            assert!(dt <= t.min(std::f64::consts::TAU / p) / STEPS_PER_PERIOD);
            assert!(dt > 0.5 * t.min(std::f64::consts::TAU / p) / STEPS_PER_PERIOD);
        }
    }

    #[test]
    fn the_block_of_alpha_and_p() {
        let b = block(0.25, 2.0, 9.81).unwrap();
        assert!((b.alpha() - 0.25).abs() < 1e-15);
        assert!((b.p() - 2.0).abs() < 1e-14);
        assert!(block(0.0, 2.0, 9.81).is_err());
        assert!(block(0.2, -1.0, 9.81).is_err());
    }
}
