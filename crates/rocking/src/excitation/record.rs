//! A sampled ground-acceleration record: uniform time step, linear interpolation between
//! samples, scaled by a factor, compressed in time for scale models, and at rest after its
//! last sample.

use super::GroundMotion;
use crate::error::{positive, ModelError};

/// A uniformly sampled record ready for analysis.
///
/// `accel(t)` is `scale · a(t/time_scale)` where a is the linear interpolation of the
/// samples a_i at times i·dt (i = 0 … npts−1); after the last sample the ground is at rest.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    dt: f64,
    values: Vec<f64>,
    scale: f64,
    time_scale: f64,
}

impl Record {
    /// A record from samples `values` \[m/s²\] at time step `dt` \[s\] (finite, > 0). Every value
    /// must be finite and there must be at least one.
    pub fn new(dt: f64, values: Vec<f64>) -> Result<Self, ModelError> {
        positive("dt", dt, "a finite number > 0 [s]")?;
        if values.is_empty() {
            return Err(ModelError::inconsistent(
                "record",
                "a record needs at least one value".into(),
            ));
        }
        if let Some(bad) = values.iter().find(|v| !v.is_finite()) {
            return Err(ModelError::out_of_range("accel", *bad, "finite accelerations"));
        }
        Ok(Record {
            dt,
            values,
            scale: 1.0,
            time_scale: 1.0,
        })
    }

    /// Multiplies every acceleration by `factor` (finite).
    pub fn scaled(mut self, factor: f64) -> Result<Self, ModelError> {
        if !factor.is_finite() {
            return Err(ModelError::out_of_range("scale", factor, "a finite number"));
        }
        self.scale *= factor;
        Ok(self)
    }

    /// Scales the record so that its peak |ẍg| is `pga` \[m/s²\] (finite, > 0).
    pub fn scaled_to_pga(self, pga: f64) -> Result<Self, ModelError> {
        positive("pga", pga, "a finite number > 0")?;
        let peak = self.pga();
        if peak == 0.0 {
            return Err(ModelError::inconsistent(
                "record",
                "cannot scale a record of zeros to a PGA".into(),
            ));
        }
        let f = pga / peak;
        self.scaled(f)
    }

    /// Multiplies every time by `factor` (finite, > 0): 0.125 plays a 0.02 s record at
    /// 0.0025 s, as for a shake-table model at length scale 1/64.
    pub fn time_scaled(mut self, factor: f64) -> Result<Self, ModelError> {
        positive("time_scale", factor, "a finite number > 0")?;
        self.time_scale *= factor;
        Ok(self)
    }

    /// Time step as played \[s\] (dt · time scale).
    pub fn dt(&self) -> f64 {
        self.dt * self.time_scale
    }
    /// Number of samples.
    pub fn npts(&self) -> usize {
        self.values.len()
    }
    /// Peak |ẍg| as played \[m/s²\].
    pub fn pga(&self) -> f64 {
        self.values.iter().fold(0.0_f64, |m, v| m.max(v.abs())) * self.scale.abs()
    }
    /// The samples as played \[m/s²\].
    pub fn samples(&self) -> impl Iterator<Item = f64> + '_ {
        self.values.iter().map(move |v| v * self.scale)
    }
}

impl GroundMotion for Record {
    #[inline]
    fn accel(&self, t: f64) -> f64 {
        if t < 0.0 {
            return 0.0;
        }
        let x = t / self.dt();
        // x ≥ 0: truncation is the floor (a cast, not a call); a huge x saturates and
        // falls past the end.
        let iu = x as usize;
        let i = iu as f64;
        let last = self.values.len() - 1;
        if iu < last {
            let f = x - i;
            self.scale * (self.values[iu] + f * (self.values[iu + 1] - self.values[iu]))
        } else if iu == last && x == i {
            self.scale * self.values[iu]
        } else {
            0.0
        }
    }
    fn end_time(&self) -> f64 {
        (self.values.len() - 1) as f64 * self.dt()
    }
    /// The last sample, after which the ground is at rest: a jump when its value is not
    /// zero, a jump of the slope otherwise (the kinks at the other samples are the
    /// interpolation's own and are not counted).
    fn next_discontinuity(&self, t: f64) -> f64 {
        super::stop_after(t, self.end_time())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_linearly_and_rests_after_the_end() {
        let r = Record::new(0.02, vec![0.0, 1.0, -1.0]).unwrap();
        assert!((r.accel(0.01) - 0.5).abs() < 1e-15);
        assert!((r.accel(0.03) - 0.0).abs() < 1e-15);
        assert_eq!(r.accel(0.04), -1.0);
        assert_eq!(r.accel(0.0401), 0.0);
        assert!((r.end_time() - 0.04).abs() < 1e-15);
    }

    #[test]
    fn time_scale_compresses_the_record() {
        // 0.125 turns the 0.02 s El Centro step into the paper's 0.0025 s.
        let r = Record::new(0.02, vec![0.0, 1.0, 0.0])
            .unwrap()
            .time_scaled(0.125)
            .unwrap();
        assert!((r.dt() - 0.0025).abs() < 1e-18);
        assert!((r.accel(0.0025) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn scales_to_a_target_pga() {
        let r = Record::new(0.01, vec![0.1, -0.4, 0.2])
            .unwrap()
            .scaled_to_pga(2.0)
            .unwrap();
        assert!((r.pga() - 2.0).abs() < 1e-15);
        assert!((r.accel(0.01) + 2.0).abs() < 1e-15);
    }
}
