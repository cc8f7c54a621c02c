//! Which options apply to which excitation: an option given for an excitation it does not
//! apply to is an error naming it, never silently ignored.

use crate::args::{ExcitationArgs, RecordArgs, VerticalArgs};
use crate::error::bad;
use anyhow::Result;

/// The excitations of `simulate` and `compare`: a horizontal one, or a vertical motion
/// alone.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Excitation {
    Free,
    FreeRad,
    Harmonic,
    Pulse,
    Record,
    Synthetic,
    /// A vertical record without a horizontal motion.
    VerticalRecord,
    /// A vertical harmonic without a horizontal motion.
    VerticalHarmonic,
}

use Excitation::*;

impl Excitation {
    /// The option that chose it.
    pub fn option(self) -> &'static str {
        match self {
            Free => "--free",
            FreeRad => "--free-rad",
            Harmonic => "--harmonic",
            Pulse => "--pulse",
            Record => "--record",
            Synthetic => "--synthetic",
            VerticalRecord => "--vertical alone",
            VerticalHarmonic => "--vertical-harmonic alone",
        }
    }

    /// The excitation given to `simulate`: the horizontal one, else the vertical motion
    /// `v` alone.
    pub fn of(a: &ExcitationArgs, v: &VerticalArgs) -> Option<Self> {
        [
            (a.free.is_some(), Free),
            (a.free_rad.is_some(), FreeRad),
            (a.harmonic.is_some(), Harmonic),
            (a.pulse.is_some(), Pulse),
            (a.record.is_some(), Record),
            (a.synthetic.is_some(), Synthetic),
            (v.vertical.is_some(), VerticalRecord),
            (v.vertical_harmonic.is_some(), VerticalHarmonic),
        ]
        .into_iter()
        .find_map(|(given, e)| given.then_some(e))
    }
}

/// Every excitation-specific option and the excitations it applies to.
pub const OPTIONS: [(&str, &[Excitation]); 9] = [
    ("--pga", &[Record, Synthetic]),
    ("--scale", &[Record, Synthetic]),
    ("--time-scale", &[Record, Synthetic, VerticalRecord]),
    (
        "--tail",
        &[Record, Synthetic, Harmonic, Pulse, VerticalRecord, VerticalHarmonic],
    ),
    ("--format", &[Record]),
    ("--units", &[Record]),
    ("--dt-record", &[Record]),
    ("--channel", &[Record]),
    ("--column", &[Record]),
];

/// The record options given, by name.
pub fn record_options(r: &RecordArgs) -> Vec<&'static str> {
    [
        ("--time-scale", r.time_scale.is_some()),
        ("--tail", r.tail.is_some()),
        ("--format", r.file.format.is_some()),
        ("--units", r.file.units.is_some()),
        ("--dt-record", r.file.dt_record.is_some()),
        ("--channel", r.channel.is_some()),
        ("--column", r.column.is_some()),
    ]
    .into_iter()
    .filter_map(|(n, given)| given.then_some(n))
    .collect()
}

/// Refuses any of `given` that does not apply to `e`.
pub fn check(e: Excitation, given: &[&str]) -> Result<()> {
    for name in given {
        let applies = OPTIONS
            .iter()
            .find(|(n, _)| n == name)
            .is_none_or(|(_, to)| to.contains(&e));
        if !applies {
            let to: Vec<&str> = OPTIONS
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, to)| to.iter().map(|x| x.option()).collect())
                .unwrap_or_default();
            return Err(bad(format!(
                "{name} does not apply to {}: it applies to {}",
                e.option(),
                to.join(", ")
            )));
        }
    }
    Ok(())
}
