//! The vertical motion of a sweep's case, as `rocking simulate` plays it for the same case:
//! a block's `vertical_records` (record i with record i, scaled by the case's factor of its
//! record: its `scale`, or its `pga` over the record's own PGA) or its `vertical_harmonic`
//! (at its own amplitude); the time scales and the length it adds.

use super::sweep_plan::Plan;
use rocking::analysis::timestep::ExcitationScales;
use rocking::excitation::{GroundMotion, Harmonic, Record};
use rocking::units::{from_g, to_g};
use rocking::ModelError;
use rocking_io::sweep_spec::{Case, CaseMotion, MotionBlock, VerticalMotion};

impl Plan {
    /// The factor case `case`'s record is played at \[-\] (`scale`, or `pga` over the
    /// record's PGA, in a model of gravity `g` \[m/s²\]; 1 as recorded), as `rocking
    /// simulate` computes it for `--scale` or `--pga`; `None` for a case of another motion.
    fn record_factor(&self, case: &Case, g: f64) -> Option<f64> {
        let CaseMotion::Record { file, pga_g, scale } = case.motion else {
            return None;
        };
        Some(match (scale, pga_g) {
            (Some(f), _) => f,
            (None, Some(p)) => from_g(p, g) / self.records[case.block][file].pga(),
            (None, None) => 1.0,
        })
    }

    /// The vertical record of case `case` as played in time, unscaled, if its block has one.
    fn vertical_record(&self, case: &Case) -> Option<&Record> {
        let CaseMotion::Record { file, .. } = case.motion else {
            return None;
        };
        self.verticals[case.block].get(file)
    }

    /// The vertical motion of case `case`, a_v \[m/s²\] positive upward, in a model of
    /// gravity `g` \[m/s²\], if its block has one.
    pub(super) fn vertical_motion(&self, case: &Case, g: f64) -> Result<Option<Box<dyn GroundMotion>>, ModelError> {
        if let Some(r) = self.vertical_record(case) {
            let f = self.record_factor(case, g).unwrap_or(1.0);
            return Ok(Some(Box::new(r.clone().scaled(f)?)));
        }
        match harmonic(&self.spec.motions[case.block]) {
            Some((a, f, d, phase)) => Ok(Some(Box::new(Harmonic::new(from_g(a, g), f, d, phase)?))),
            None => Ok(None),
        }
    }

    /// The time scales of case `case`'s vertical motion, if it has one.
    pub(super) fn vertical_scales(&self, case: &Case) -> Option<ExcitationScales> {
        if let Some(r) = self.vertical_record(case) {
            return Some(ExcitationScales::sampled(r.dt()));
        }
        harmonic(&self.spec.motions[case.block]).map(|(_, f, _, _)| ExcitationScales::periodic(1.0 / f))
    }

    /// The peak vertical ground acceleration of case `case` as played \[g\], if it has a
    /// vertical motion.
    pub(super) fn vertical_pga_g(&self, case: &Case, g: f64) -> Option<f64> {
        if let Some(r) = self.vertical_record(case) {
            return Some(to_g(r.pga(), g) * self.record_factor(case, g).unwrap_or(1.0).abs());
        }
        harmonic(&self.spec.motions[case.block]).map(|(a, ..)| a)
    }
}

/// The block's vertical harmonic: amplitude \[g\], frequency \[Hz\], duration \[s\], phase
/// \[rad\].
fn harmonic(block: &MotionBlock) -> Option<(f64, f64, f64, f64)> {
    match block.vertical {
        Some(VerticalMotion::Harmonic {
            amplitude_g,
            frequency_hz,
            duration_s,
            phase_rad,
        }) => Some((amplitude_g, frequency_hz, duration_s, phase_rad)),
        _ => None,
    }
}

/// The time scales `scales` of a block's motions (in the order of its motion lists; one
/// per record of a records block) with the vertical motion of each beside it: the vertical
/// record paired with each record (`verticals`), or the block's vertical harmonic.
pub fn with_vertical(
    block: &MotionBlock,
    scales: Vec<ExcitationScales>,
    verticals: &[Record],
) -> Vec<ExcitationScales> {
    if let Some((_, f, _, _)) = harmonic(block) {
        let v = ExcitationScales::periodic(1.0 / f);
        return scales.into_iter().map(|s| s.with_vertical(v)).collect();
    }
    if verticals.is_empty() {
        return scales;
    }
    scales
        .into_iter()
        .zip(verticals)
        .map(|(s, v)| s.with_vertical(ExcitationScales::sampled(v.dt())))
        .collect()
}

/// The longest vertical motion of a block \[s\] (0 without one).
pub fn longest(block: &MotionBlock, verticals: &[Record]) -> f64 {
    let records = verticals.iter().map(|r| r.end_time()).fold(0.0, f64::max);
    harmonic(block).map_or(records, |(_, _, d, _)| d.max(records))
}
