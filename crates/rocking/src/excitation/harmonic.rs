//! Harmonic ground acceleration ẍg(t) = A sin(2πft + φ) for 0 ≤ t ≤ duration, 0 after.

use super::{GridStep, GroundMotion, StepMemo};
use crate::error::{non_negative, positive, ModelError};

/// Harmonic ground acceleration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    /// Amplitude A \[m/s²\], finite, ≥ 0.
    pub amplitude: f64,
    /// Frequency f \[Hz\], finite, > 0.
    pub frequency: f64,
    /// Duration \[s\], finite, ≥ 0.
    pub duration: f64,
    /// Phase φ \[rad\], finite; default 0.
    pub phase: f64,
    phase_cycles: f64,
}

impl Harmonic {
    /// A validated harmonic: `amplitude` \[m/s²\], `frequency` \[Hz\], `duration` \[s\], `phase` \[rad\].
    pub fn new(amplitude: f64, frequency: f64, duration: f64, phase: f64) -> Result<Self, ModelError> {
        non_negative("amplitude", amplitude, "a finite number >= 0 [m/s^2]")?;
        positive("frequency", frequency, "a finite number > 0 [Hz]")?;
        non_negative("duration", duration, "a finite number >= 0 [s]")?;
        if !phase.is_finite() {
            return Err(ModelError::out_of_range("phase", phase, "a finite number [rad]"));
        }
        Ok(Harmonic {
            amplitude,
            frequency,
            duration,
            phase,
            phase_cycles: phase / std::f64::consts::TAU,
        })
    }
}

/// The whole quarter cycles k of r (|r| ≤ 1/2 \[cycles\], so k ∈ {−2, …, 2}, a float) and
/// the angle left, x = 2π(r − k/4) \[rad\], |x| ≤ π/4.
#[inline(always)]
fn quarters(r: f64) -> (f64, f64) {
    // Round to nearest by adding and subtracting 1.5·2⁵² (|4r| ≤ 2).
    const ROUND: f64 = 6_755_399_441_055_744.0;
    let k = (4.0 * r + ROUND) - ROUND;
    (k, std::f64::consts::TAU * (r - 0.25 * k))
}

/// sin(2πr) for |r| ≤ 1/2 \[cycles\]: the quarter cycles are removed exactly (4r and k/4
/// are exact, and so is r − k/4 by Sterbenz's lemma), so libm works on |2πr′| ≤ π/4 and
/// needs no argument reduction of its own.
#[inline(always)]
fn sin_cycles(r: f64) -> f64 {
    let (k, x) = quarters(r);
    // k is a whole number in [−2, 2] (NaN for a NaN r, which takes the first branch, as
    // `k as i64` = 0 would): compared as a float, without a conversion.
    if k == 1.0 {
        libm::cos(x)
    } else if k == -1.0 {
        -libm::cos(x)
    } else if k == 2.0 || k == -2.0 {
        -libm::sin(x)
    } else {
        libm::sin(x)
    }
}

impl Harmonic {
    /// The phase at t in cycles, whole cycles removed: in [−1/2, 1/2]. c − round(c) is
    /// exact, so the argument's error is that of f·t alone (ulp(f t)), no larger than in ωt.
    #[inline(always)]
    fn cycles(&self, t: f64) -> f64 {
        let c = self.frequency * t + self.phase_cycles;
        // Adding and subtracting 1.5·2⁵² rounds to the nearest integer (|c| < 2⁵¹).
        const ROUND: f64 = 6_755_399_441_055_744.0;
        let whole = if c.abs() < 2.0e15 {
            (c + ROUND) - ROUND
        } else {
            c.round()
        };
        c - whole
    }
}

/// (sin 2πr, cos 2πr) for |r| ≤ 1/2 \[cycles\], with the quarter cycles removed as in
/// [`sin_cycles`].
#[inline(always)]
fn sin_cos_cycles(r: f64) -> (f64, f64) {
    let (k, x) = quarters(r);
    let (s, c) = libm::sincos(x);
    if k == 1.0 {
        (c, -s)
    } else if k == -1.0 {
        (-c, s)
    } else if k == 2.0 || k == -2.0 {
        (-s, -c)
    } else {
        (s, c)
    }
}

/// (sin, cos) of the angle of (s, c) turned by the angle of (se, ce).
#[inline(always)]
fn rotate((s, c): (f64, f64), (se, ce): (f64, f64)) -> (f64, f64) {
    (s * ce + c * se, c * ce - s * se)
}

/// (sin e, cos e) of the half-step angle e = πf·dt \[rad\]: by their series to e⁹ and e¹⁰
/// for |e| ≤ 0.05 (truncation below 2e-22), by libm beyond.
#[inline]
fn half_turn(e: f64) -> (f64, f64) {
    if e.abs() <= 0.05 {
        let e2 = e * e;
        const S: [f64; 4] = [-1.0 / 6.0, 1.0 / 120.0, -1.0 / 5040.0, 1.0 / 362_880.0];
        const C: [f64; 5] = [-0.5, 1.0 / 24.0, -1.0 / 720.0, 1.0 / 40_320.0, -1.0 / 3_628_800.0];
        (
            e + e * e2 * (S[0] + e2 * (S[1] + e2 * (S[2] + e2 * S[3]))),
            1.0 + e2 * (C[0] + e2 * (C[1] + e2 * (C[2] + e2 * (C[3] + e2 * C[4])))),
        )
    } else {
        libm::sincos(e)
    }
}

/// Grid steps by rotation between two evaluations of the phase by libm: each rotation
/// rounds to within about 2 ulps of A, so the 126 rotations before the next evaluation
/// stay within 6e-14 A even where the rounding errors all have one sign (the rounding of
/// f·t alone is up to 9e-14 A at t = 50 s, f = 3 Hz).
const ROTATED_STEPS: u32 = 63;

impl Harmonic {
    /// [`GroundMotion::accel_step`] where the phase is not rotated from the last step's:
    /// outside [0, duration], or a step whose length is not dt (two direct values); or
    /// afresh at t + h/2 with the rotation by πf·dt for the steps that follow. The angle is
    /// that of dt, not of h = t_n+1 − t_n: the grid's times are n·dt, each rounded, so a
    /// rotation by dt's angle follows them to within their own rounding, where h's differs
    /// from dt by up to ulp(t_n) and the rotations would carry that difference on.
    /// The step comes as pairs, (n, dt) and (t_n, t_n+1), which are passed in registers.
    #[inline(never)]
    fn anchor_step(&self, (n, dt): (u64, f64), (t, t_end): (f64, f64), memo: &mut StepMemo) -> (f64, f64) {
        let h = t_end - t;
        if !(t >= 0.0 && t_end <= self.duration && (h - dt).abs() <= 1e-9 * dt) {
            memo.left = 0;
            return (self.accel(t + 0.5 * h), self.accel(t_end));
        }
        let e = std::f64::consts::PI * self.frequency * dt;
        // The same dt gives the same angle: its rotation is kept.
        if e != memo.half_of {
            memo.half = half_turn(e);
            memo.half_of = e;
        }
        memo.dt = dt;
        memo.left = ROTATED_STEPS;
        let mid = sin_cos_cycles(self.cycles(t + 0.5 * h));
        let end = rotate(mid, memo.half);
        memo.at = end;
        memo.n_next = n + 1;
        (self.amplitude * mid.0, self.amplitude * end.0)
    }
}

impl GroundMotion for Harmonic {
    #[inline]
    fn accel(&self, t: f64) -> f64 {
        if (0.0..=self.duration).contains(&t) {
            self.amplitude * sin_cycles(self.cycles(t))
        } else {
            0.0
        }
    }
    fn end_time(&self) -> f64 {
        self.duration
    }
    /// By rotation of the phase: (sin, cos) at t + dt/2 and t + dt from those at t, turned
    /// by πf·dt twice (eight multiplications), when the step continues the grid of the last
    /// (the next n, the same dt). Every 64th step, or when the grid changes, the phase at
    /// t + h/2 is evaluated afresh (one libm sincos, whole quarter cycles removed exactly)
    /// and the end is one rotation from it. The rotations add at most a few ulps of A per
    /// step between re-anchorings, within 6e-14 A in all ([`ROTATED_STEPS`]), the size of
    /// the rounding of f·t itself. The rotation is inlined into the loop; the re-anchoring
    /// is a call.
    #[inline(always)]
    fn accel_step(&self, step: GridStep, memo: &mut StepMemo) -> (f64, f64) {
        if !(memo.left > 0 && step.n == memo.n_next && step.dt == memo.dt && step.t_end <= self.duration) {
            return self.anchor_step((step.n, step.dt), (step.t, step.t_end), memo);
        }
        memo.left -= 1;
        let mid = rotate(memo.at, memo.half);
        let end = rotate(mid, memo.half);
        memo.at = end;
        memo.n_next = step.n + 1;
        (self.amplitude * mid.0, self.amplitude * end.0)
    }
    /// The cut-off at `duration` (a jump of ẍg, or of its slope where the sine is 0 there).
    fn next_discontinuity(&self, t: f64) -> f64 {
        super::stop_after(t, self.duration)
    }
}

#[cfg(test)]
mod cycle_tests {
    use super::sin_cycles;

    /// The quarter-cycle reduction agrees with libm's sin(2πr) to 2 ulps of 1 (the two
    /// differ only in where the argument is rounded).
    #[test]
    fn sin_cycles_matches_libm() {
        let mut worst: f64 = 0.0;
        for i in 0..=100_000 {
            let r = -0.5 + i as f64 / 100_000.0;
            worst = worst.max((sin_cycles(r) - libm::sin(std::f64::consts::TAU * r)).abs());
        }
        assert!(worst < 4.5e-16, "{worst:e}");
    }
}

#[cfg(test)]
mod step_tests {
    use super::*;

    /// The pair of each step, rotated from the step before, agrees with two calls of `accel`
    /// to within the rounding of the times themselves: A(16ε + 8εω·max(t, 1)), inside the
    /// duration and across its end, for steps of every size.
    #[test]
    fn accel_step_matches_accel() {
        let g = Harmonic::new(2.0, 3.7, 10.0, 0.3).unwrap();
        let eps = f64::EPSILON;
        for (i, h) in [1e-4, 2.5e-3, 0.02, 0.3].into_iter().enumerate() {
            let t0 = 0.013 * i as f64;
            let mut memo = StepMemo::default();
            for n in 0..((10.5 - t0) / h) as u64 {
                let (t, t_end) = (t0 + n as f64 * h, t0 + (n + 1) as f64 * h);
                let tol = 2.0 * (16.0 * eps + 8.0 * eps * std::f64::consts::TAU * 3.7 * t.max(1.0));
                let (m, e) = g.accel_step(GridStep { n, dt: h, t, t_end }, &mut memo);
                assert!((m - g.accel(t + 0.5 * (t_end - t))).abs() <= tol, "{t} {h}");
                assert!((e - g.accel(t_end)).abs() <= tol, "{t} {h}");
            }
        }
    }

    /// Over the benchmarks' run (3 Hz, 53.7 s, dt = 2.5 ms: 336 re-anchorings of 63
    /// rotated steps), every pair stays within the rotations' 6e-14 A ([`ROTATED_STEPS`])
    /// plus the rounding of the times themselves, A·8εω·t, of two calls of `accel`.
    #[test]
    fn rotations_stay_within_their_bound_over_a_long_run() {
        let (a, f, dt) = (2.0, 3.0, 0.0025);
        let g = Harmonic::new(a, f, 53.7, 0.0).unwrap();
        let mut memo = StepMemo::default();
        for n in 0..21_480u64 {
            let (t, t_end) = (n as f64 * dt, (n + 1) as f64 * dt);
            let (m, e) = g.accel_step(GridStep { n, dt, t, t_end }, &mut memo);
            let tol = a * (6e-14 + 8.0 * f64::EPSILON * std::f64::consts::TAU * f * t_end);
            let err = (m - g.accel(t + 0.5 * (t_end - t)))
                .abs()
                .max((e - g.accel(t_end)).abs());
            assert!(err <= tol, "{t} {err:e} {tol:e}");
        }
    }
}
