//! The vertical motion of a `[[motion]]` block: `vertical_records` (with
//! `vertical_channels`), paired one to one with the block's `records`, or
//! `vertical_harmonic = { amplitude, frequency, duration, phase }`.

use super::{Key, P};
use crate::sweep_spec::{Motions, SpecError, VerticalMotion};
use toml_edit::TableLike;

impl<'a> P<'a> {
    /// The vertical motion of the block whose keys are `keys` and whose motions are
    /// `motions`, if it has one.
    pub(super) fn vertical(&self, keys: &[Key<'a>], motions: &Motions) -> Result<Option<VerticalMotion>, SpecError> {
        let find = |name: &str| keys.iter().find(|k| k.full == format!("motion.{name}"));
        let (records, channels, harmonic) = (
            find("vertical_records"),
            find("vertical_channels"),
            find("vertical_harmonic"),
        );
        if let (Some(_), Some(h)) = (records, harmonic) {
            return Err(self.err(
                h.line,
                "[[motion]]: give vertical_records or vertical_harmonic, not both".into(),
            ));
        }
        if let (Some(c), None) = (channels, records) {
            return Err(self.err(
                c.line,
                "motion.vertical_channels names channels of vertical_records = [...], which this block does not give"
                    .into(),
            ));
        }
        if let Some(h) = harmonic {
            return self.vertical_harmonic(h).map(Some);
        }
        let Some(k) = records else { return Ok(None) };
        let files = self.paired_records(k, motions)?;
        let channels = channels.map(|c| self.channels(c)).transpose()?.unwrap_or_default();
        Ok(Some(VerticalMotion::Records { files, channels }))
    }

    /// `vertical_records = [...]`: as many files as the block's `records`, which it must
    /// have (not `records_dir`, not another kind of motion).
    fn paired_records(&self, k: &Key<'a>, motions: &Motions) -> Result<Vec<crate::sweep_spec::RecordFile>, SpecError> {
        let Motions::Records { files, dir, .. } = motions else {
            return Err(self.err(
                k.line,
                "motion.vertical_records goes with records = [...], one vertical record for each; \
                 a block of pulses, harmonics or synthetic motions takes vertical_harmonic = { ... }"
                    .into(),
            ));
        };
        if dir.is_some() {
            return Err(self.err(
                k.line,
                "motion.vertical_records pairs with records = [...], one vertical record for each in the same order, \
                 not with records_dir"
                    .into(),
            ));
        }
        let vertical = self.record_files(k)?;
        if vertical.len() != files.len() {
            let plural = |n: usize| if n == 1 { "file" } else { "files" };
            return Err(self.err(
                k.line,
                format!(
                    "motion.vertical_records has {} {} and motion.records {} {}: expected one vertical record for each record, in the same order",
                    vertical.len(),
                    plural(vertical.len()),
                    files.len(),
                    plural(files.len())
                ),
            ));
        }
        Ok(vertical)
    }

    /// `vertical_harmonic = { amplitude = A, frequency = F, duration = D, phase = P }`: one
    /// harmonic, in g, Hz, s and rad (phase optional, 0).
    fn vertical_harmonic(&self, k: &Key<'a>) -> Result<VerticalMotion, SpecError> {
        let t: &dyn TableLike = self.table(k)?;
        let (mut amplitude_g, mut frequency_hz, mut duration_s, mut phase_rad) = (None, None, None, 0.0);
        for e in self.keys("motion.vertical_harmonic.", t, k.line) {
            match e.full.rsplit('.').next() {
                Some("amplitude") => amplitude_g = Some(self.bounded(&e, "a finite number >= 0 [g]", |x| x >= 0.0)?),
                Some("frequency") => frequency_hz = Some(self.bounded(&e, "a finite number > 0 [Hz]", |x| x > 0.0)?),
                Some("duration") => duration_s = Some(self.duration(&e)?),
                Some("phase") => phase_rad = self.number(&e, "a finite number [rad]")?,
                _ => return Err(self.unknown(&e, &["amplitude", "frequency", "duration", "phase"])),
            }
        }
        let missing = |what: &str| self.err(k.line, format!("motion.vertical_harmonic: missing {what}"));
        Ok(VerticalMotion::Harmonic {
            amplitude_g: amplitude_g.ok_or_else(|| missing("amplitude = A [g]"))?,
            frequency_hz: frequency_hz.ok_or_else(|| missing("frequency = F [Hz]"))?,
            duration_s: duration_s.ok_or_else(|| missing("duration = S [s]"))?,
            phase_rad,
        })
    }

    /// One number that `ok` accepts, else the error saying `what` was expected.
    fn bounded(&self, k: &Key, what: &str, ok: fn(f64) -> bool) -> Result<f64, SpecError> {
        let x = self.number(k, what)?;
        if ok(x) {
            Ok(x)
        } else {
            Err(self.expected(k, what))
        }
    }
}
