//! The vertical ground motion of `simulate` and `compare`: a record or a harmonic, a_v
//! positive upward (the ground's gravity becomes g' = g + a_v), beside the horizontal
//! motion or alone.

use super::motion::{parse_format, parse_harmonic, parse_units, HarmonicSpec};
use clap::Args;
use std::path::PathBuf;

/// A vertical ground motion: at most one of `--vertical` and `--vertical-harmonic`, and
/// the options of the vertical record.
#[derive(Debug, Args, Default)]
pub struct VerticalArgs {
    /// A recorded vertical accelerogram, positive upward (the formats of --record). It is
    /// scaled by the horizontal record's factor under --pga or --scale, so that V/H is kept,
    /// or by --vertical-scale; --time-scale plays it with the horizontal one. Its sample
    /// interval may differ from the horizontal record's: both are interpolated on the
    /// integration grid.
    #[arg(long, value_name = "FILE", conflicts_with = "vertical_harmonic")]
    pub vertical: Option<PathBuf>,
    /// A harmonic vertical ground acceleration a_v = A·g·sin(2πft + φ) for 0 ≤ t ≤ duration,
    /// positive upward, played at the amplitude given (neither --pga nor a comparison's
    /// levels scale it).
    #[arg(long, value_name = "AMP_G,FREQ_HZ,DURATION_S[,PHASE_RAD]", value_parser = parse_harmonic, allow_hyphen_values = true)]
    pub vertical_harmonic: Option<HarmonicSpec>,
    /// The channel of the vertical record in a multi-channel file (COSMOS, CSMIP), from 1.
    #[arg(long, value_name = "N")]
    pub vertical_channel: Option<usize>,
    /// The column of the vertical record in a values file with several columns, from 1.
    #[arg(long, value_name = "N")]
    pub vertical_column: Option<usize>,
    /// The vertical record's format (default: detected from the content).
    #[arg(long, value_name = "F", value_parser = parse_format)]
    pub vertical_format: Option<rocking_io::records::Format>,
    /// The vertical record's units when the file does not state them: g, m/s2 or cm/s2.
    #[arg(long, value_name = "U", value_parser = parse_units)]
    pub vertical_units: Option<rocking_io::records::Units>,
    /// The vertical record's time step [s], for files of values without a time column.
    #[arg(long, value_name = "S")]
    pub vertical_dt_record: Option<f64>,
    /// Multiply the vertical record's accelerations by exactly F (finite, > 0), in place of
    /// the horizontal record's factor.
    #[arg(long, value_name = "F")]
    pub vertical_scale: Option<f64>,
}

impl VerticalArgs {
    /// The options of a vertical record that are given, by name.
    pub fn record_options(&self) -> Vec<&'static str> {
        [
            ("--vertical-channel", self.vertical_channel.is_some()),
            ("--vertical-column", self.vertical_column.is_some()),
            ("--vertical-format", self.vertical_format.is_some()),
            ("--vertical-units", self.vertical_units.is_some()),
            ("--vertical-dt-record", self.vertical_dt_record.is_some()),
            ("--vertical-scale", self.vertical_scale.is_some()),
        ]
        .into_iter()
        .filter_map(|(n, given)| given.then_some(n))
        .collect()
    }

    /// The reader's options of the vertical record (the rest at their defaults).
    pub fn read_options(&self) -> rocking_io::records::ReadOptions {
        rocking_io::records::ReadOptions {
            format: self.vertical_format,
            units: self.vertical_units,
            dt: self.vertical_dt_record,
            channel: self.vertical_channel,
            column: self.vertical_column,
            ..rocking_io::records::ReadOptions::default()
        }
    }
}
