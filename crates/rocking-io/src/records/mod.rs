//! Recorded ground motions: readers for the usual accelerogram files.
//!
//! | [`Format`] | files | time step | units |
//! |---|---|---|---|
//! | `peer-at2` | PEER `.AT2` (NGA-West2, NGA-West1 with filter poles, the old PEER database, `dt=` in lower case, `5372 0.0100 NPTS, DT`, 8 values a line as in the Peknold `elCentro.AT2`) | line 4 | line 3 (`IN UNITS OF G`, `(g)`, `CM/S/S` …) |
//! | `two-column` | time and acceleration separated by spaces, tabs or commas; `#` comments; one optional header line | from the time column, in seconds or in the unit the header names (`time (ms)`), which must increase and be uniform within 1e-6 relative | a comment or the header (`acc_g`, `(g)`, `(cm/s2)` …) if it says |
//! | `values` | one or several values a line (the OpenSees `Path` convention) | given by the caller | given by the caller |
//! | `cosmos-v2` | COSMOS V2 (`.V2c`), one or several channels | real-header value #62, in ms | the data line (`units=cm/sec2`) |
//! | `csmip-v2` | CSMIP/CGS V2 (`.V2`), three channels stacked | the `points of accel data` line | the same line (cm/s²) |
//!
//! The readers take any [`std::io::BufRead`]. They accept a UTF-8 byte-order mark, CRLF line
//! ends, a missing final newline, trailing commas and Ctrl-Z padding, and they reject binary
//! data. Fixed-width files (COSMOS, CSMIP) are cut by the widths of their Fortran format, not
//! by spaces, since fields can touch. Units are never guessed: if the file does not state
//! them the caller must, and a caller's units or time step that contradict the file are an
//! error. Every malformed file gives one [`RecordError`] naming the file, the line and,
//! where it helps, the column. [`GroundRecord::vertical`] says what marks the channel read
//! as vertical and [`GroundRecord::horizontal`] what marks it as horizontal (module
//! `orientation`), [`GroundRecord::coarse_dt_warning`] a time step
//! above [`COARSE_DT`].
//!
//! ```
//! use rocking_io::records::{read_record, Format, ReadOptions, Units};
//! let text = "PEER NGA STRONG MOTION DATABASE RECORD\n\
//!             Test, 1/1/2000, Station, 0\n\
//!             ACCELERATION TIME SERIES IN UNITS OF G\n\
//!             NPTS=      3, DT=   .0100 SEC,\n\
//!               .1000000E+00  -.2000000E+00   .5000000E-01\n";
//! let rec = read_record(text.as_bytes(), "test.AT2", &ReadOptions::default()).unwrap();
//! assert_eq!(rec.format, Format::PeerAt2);
//! assert_eq!(rec.units, Units::G);
//! assert_eq!(rec.dt, 0.01);
//! assert!((rec.accel[1] + 0.2 * 9.80665).abs() < 1e-12);
//! ```

mod columns;
mod cosmos;
mod csmip;
mod detect;
mod error;
mod orientation;
mod peer;
mod text;

use std::fmt;
use std::io::BufRead;
use std::str::FromStr;

use rocking::excitation::intensity::{intensity, Intensity};
use rocking::units::STANDARD_GRAVITY;

pub use detect::detect_format;
pub use error::RecordError;

/// The file formats of [`read_record`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Format {
    /// PEER `.AT2`, every dialect (`peer-at2`).
    PeerAt2,
    /// Two columns, time (\[s\], or \[ms\] when the header says `time (ms)`) and
    /// acceleration (`two-column`).
    TwoColumn,
    /// Acceleration values only, the time step given by the caller (`values`).
    Values,
    /// COSMOS Strong-Motion Data Format V2 (`cosmos-v2`).
    CosmosV2,
    /// CSMIP/CGS Volume 2 (`csmip-v2`).
    CsmipV2,
}

impl Format {
    /// Every format, in the order of the table above.
    pub const ALL: [Format; 5] = [
        Format::PeerAt2,
        Format::TwoColumn,
        Format::Values,
        Format::CosmosV2,
        Format::CsmipV2,
    ];

    /// The name used on the command line: `peer-at2`, `two-column`, `values`, `cosmos-v2`
    /// or `csmip-v2`.
    pub fn name(&self) -> &'static str {
        match self {
            Format::PeerAt2 => "peer-at2",
            Format::TwoColumn => "two-column",
            Format::Values => "values",
            Format::CosmosV2 => "cosmos-v2",
            Format::CsmipV2 => "csmip-v2",
        }
    }
}

impl fmt::Display for Format {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is not one of the accepted ones (from [`Format::from_str`] or
/// [`Units::from_str`]).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {what} `{given}`: expected {expected}")]
pub struct UnknownName {
    what: &'static str,
    given: String,
    expected: &'static str,
}

impl FromStr for Format {
    type Err = UnknownName;
    /// The [`Format::name`]s, case-insensitive; also `at2`, `peer`, `csv`, `cosmos`, `v2c`,
    /// `csmip` and `v2`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Ok(match s.trim().to_ascii_lowercase().as_str() {
            "peer-at2" | "at2" | "peer" => Format::PeerAt2,
            "two-column" | "csv" => Format::TwoColumn,
            "values" => Format::Values,
            "cosmos-v2" | "cosmos" | "v2c" => Format::CosmosV2,
            "csmip-v2" | "csmip" | "v2" => Format::CsmipV2,
            _ => {
                return Err(UnknownName {
                    what: "format",
                    given: s.to_string(),
                    expected: "peer-at2, two-column, values, cosmos-v2 or csmip-v2",
                })
            }
        })
    }
}

/// The time step above which a record is coarse for a structure's response \[s\]: 0.05 s,
/// 20 samples a second, ten times the step of the usual accelerograms.
pub const COARSE_DT: f64 = 0.05;

/// Units of the acceleration values in a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Units {
    /// Multiples of g (`g`): [`ReadOptions::gravity`] when the caller gives one (the
    /// model's g), else the standard gravity [`STANDARD_GRAVITY`] = 9.80665 m/s².
    G,
    /// m/s² (`m/s2`).
    MetersPerSecond2,
    /// cm/s², also called gal (`cm/s2`).
    CentimetersPerSecond2,
}

impl Units {
    /// The name used on the command line: `g`, `m/s2` or `cm/s2`.
    pub fn name(&self) -> &'static str {
        match self {
            Units::G => "g",
            Units::MetersPerSecond2 => "m/s2",
            Units::CentimetersPerSecond2 => "cm/s2",
        }
    }

    /// How many m/s² one unit is: 9.80665 ([`STANDARD_GRAVITY`]), 1 or 0.01 (a reader
    /// given [`ReadOptions::gravity`] uses that for `g` instead).
    pub fn si_factor(self) -> f64 {
        match self {
            Units::G => STANDARD_GRAVITY,
            Units::MetersPerSecond2 => 1.0,
            Units::CentimetersPerSecond2 => 0.01,
        }
    }

    /// Converts `x` in these units to m/s².
    pub fn to_si(self, x: f64) -> f64 {
        x * self.si_factor()
    }
}

impl fmt::Display for Units {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Units {
    type Err = UnknownName;
    /// `g`, `m/s2` or `cm/s2` (case-insensitive), also `m/s^2`, `m/s/s`, `cm/s^2`,
    /// `cm/s/s`, `gal`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Ok(match s.trim().to_ascii_lowercase().as_str() {
            "g" => Units::G,
            "m/s2" | "m/s^2" | "m/s/s" | "m/s**2" => Units::MetersPerSecond2,
            "cm/s2" | "cm/s^2" | "cm/s/s" | "cm/s**2" | "gal" => Units::CentimetersPerSecond2,
            _ => {
                return Err(UnknownName {
                    what: "units",
                    given: s.to_string(),
                    expected: "g, m/s2 or cm/s2",
                })
            }
        })
    }
}

/// What the caller knows about a file. Everything is optional: the format is detected, the
/// units and the time step are read from the file where it states them.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ReadOptions {
    /// The format; `None` to detect it from the content.
    pub format: Option<Format>,
    /// Units of the values; needed when the file does not state them, and must agree with
    /// the file when it does.
    pub units: Option<Units>,
    /// Time step \[s\] (finite, > 0); needed for `values`, and must agree (within 1e-6
    /// relative) with the file when it states one.
    pub dt: Option<f64>,
    /// Channel of a multi-channel file (COSMOS, CSMIP), 1-based; `None` for the first.
    pub channel: Option<usize>,
    /// Column of a `values` file with several columns, 1-based; needed for such a file
    /// (a file of one column needs none). Only for `values`.
    pub column: Option<usize>,
    /// The g of a file in g \[m/s²\] (finite, > 0): the model's g, so that a value in g
    /// reads back as the same number in g; `None` for the standard gravity
    /// ([`STANDARD_GRAVITY`]).
    pub gravity: Option<f64>,
}

/// A ground-acceleration record as read from a file, in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct GroundRecord {
    /// Time step \[s\] (finite, > 0); sample i is at t = i·dt.
    pub dt: f64,
    /// Ground acceleration \[m/s²\] (finite; at least one value).
    pub accel: Vec<f64>,
    /// The format that was read.
    pub format: Format,
    /// The units of the values in the file (converted to m/s² in `accel`).
    pub units: Units,
    /// Whether the file states its units (else the caller gave them).
    pub units_stated_in_file: bool,
    /// The number of points the file declares (NPTS), if it does; equal to `accel.len()`.
    pub npts_declared: Option<usize>,
    /// A one-line description from the header (event, station, component), if any.
    pub title: Option<String>,
    /// The channel read (1-based) for multi-channel formats (COSMOS, CSMIP); `None` else.
    pub channel: Option<usize>,
    /// The number of acceleration channels in the file (≥ 1).
    pub channels: usize,
    /// A label of every channel, as the file names them (`CHAN 1: 90 DEG`), for
    /// multi-channel formats; empty else.
    pub channel_labels: Vec<String>,
    /// What in the file says that the channel read is vertical (`channel code BNZ`,
    /// `orientation code 400 (up) in integer-header value #54`, ``label `CHAN 2: UP` ``),
    /// or `None` when nothing does: a SEED channel code whose third letter is Z, a COSMOS
    /// orientation code (400 up, 401 down, 402 vertical) or orientation text, a label word
    /// (`UP`, `DOWN`, `VERT…`, `Z`, `V`).
    pub vertical: Option<String>,
    /// What in the file says that the channel read is horizontal (`channel code HNE`,
    /// ``label `CHAN 1: 90 DEG` ``, `orientation code 360 (azimuth) in integer-header value
    /// #54`, ``component `180` in line 2``), or `None` when nothing does; never set with
    /// [`GroundRecord::vertical`].
    pub horizontal: Option<String>,
}

impl GroundRecord {
    /// Number of samples.
    pub fn npts(&self) -> usize {
        self.accel.len()
    }

    /// Time of the last sample, (npts − 1)·dt \[s\].
    pub fn duration(&self) -> f64 {
        self.accel.len().saturating_sub(1) as f64 * self.dt
    }

    /// Intensity measures: PGA and its time, PGV, PGD, Arias intensity, D5-95.
    pub fn intensity(&self) -> Intensity {
        intensity(self.dt, &self.accel)
    }

    /// A warning when the time step is above [`COARSE_DT`]: coarser than a structure's
    /// response needs, and most often a time column in another unit than seconds.
    pub fn coarse_dt_warning(&self) -> Option<String> {
        if self.dt <= COARSE_DT {
            return None;
        }
        let hint = match self.format {
            Format::TwoColumn => {
                "is the time column in seconds? (a header such as `time (ms),acc (g)` names another unit)"
            }
            _ => "check the time step the file states",
        };
        Some(format!(
            "sample interval {} s is coarse for a structure's response: {hint}",
            text::short_num(self.dt)
        ))
    }

    /// A [`rocking::excitation::Record`] of these samples, ready for analysis.
    pub fn to_record(&self) -> Result<rocking::excitation::Record, rocking::ModelError> {
        rocking::excitation::Record::new(self.dt, self.accel.clone())
    }
}

/// A value the file states, with the line that states it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Stated<T> {
    value: T,
    line: usize,
}

/// What a parser found, in the file's units.
#[derive(Debug, Default)]
pub(crate) struct Raw {
    values: Vec<f64>,
    dt: Option<Stated<f64>>,
    units: Option<Stated<Units>>,
    npts_declared: Option<usize>,
    title: Option<String>,
    channel: Option<usize>,
    channels: usize,
    channel_labels: Vec<String>,
    vertical: Option<String>,
    horizontal: Option<String>,
}

/// Reads a ground-acceleration record from `reader`; `source` names it in errors (a path,
/// or `-` for standard input).
///
/// The format is `opts.format`, or detected from the content ([`detect_format`]).
pub fn read_record<R: BufRead>(mut reader: R, source: &str, opts: &ReadOptions) -> Result<GroundRecord, RecordError> {
    let mut bytes = Vec::new();
    reader
        .read_to_end(&mut bytes)
        .map_err(|e| RecordError::new(source, format!("cannot read: {e}")))?;
    read_bytes(&bytes, source, opts)
}

/// [`read_record`] on bytes already in memory.
pub fn read_bytes(bytes: &[u8], source: &str, opts: &ReadOptions) -> Result<GroundRecord, RecordError> {
    if let Some(dt) = opts.dt {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(RecordError::new(
                source,
                format!("the time step given, {dt} s, is not a finite number > 0"),
            ));
        }
    }
    if opts.channel == Some(0) {
        return Err(RecordError::new(
            source,
            "channel 0 does not exist: channels are numbered from 1",
        ));
    }
    if opts.column == Some(0) {
        return Err(RecordError::new(
            source,
            "column 0 does not exist: columns are numbered from 1",
        ));
    }
    if let Some(g) = opts.gravity.filter(|g| !(g.is_finite() && *g > 0.0)) {
        return Err(RecordError::new(
            source,
            format!("g = {g} m/s2 is not a finite number > 0"),
        ));
    }
    let text = text::decode(bytes, source)?;
    let lines: Vec<&str> = text.lines().collect();
    if lines.iter().all(|l| l.trim().is_empty()) {
        return Err(RecordError::new(source, "the file is empty"));
    }
    let format = match opts.format {
        Some(f) => f,
        None => detect_format(&text).ok_or_else(|| {
            RecordError::new(
                source,
                "cannot tell the format from the content: give --format peer-at2|two-column|values|cosmos-v2|csmip-v2",
            )
        })?,
    };
    let raw = match format {
        Format::PeerAt2 => peer::read(source, &lines)?,
        Format::TwoColumn => columns::read_two_column(source, &lines, opts.dt.is_some())?,
        Format::Values => columns::read_values(source, &lines, opts.column, opts.dt.is_some())?,
        Format::CosmosV2 => cosmos::read(source, &lines, opts.channel.unwrap_or(1))?,
        Format::CsmipV2 => csmip::read(source, &lines, opts.channel.unwrap_or(1))?,
    };
    if opts.column.is_some() && format != Format::Values {
        return Err(RecordError::new(
            source,
            format!("--column applies to a values file, not to a {} file", format.name()),
        ));
    }
    finish(raw, format, source, opts)
}

/// Resolves units, time step and channel against the caller's options and converts to SI.
fn finish(raw: Raw, format: Format, source: &str, opts: &ReadOptions) -> Result<GroundRecord, RecordError> {
    let Raw {
        mut values,
        dt,
        units,
        npts_declared,
        title,
        channel,
        channels,
        channel_labels,
        vertical,
        horizontal,
    } = raw;
    if channel.is_none() {
        single_channel(format, source, opts)?;
    }
    let (units, units_stated_in_file) = resolve_units(units, source, opts)?;
    let dt = resolve_dt(dt, source, opts)?;
    to_si(&mut values, units, source, opts)?;
    Ok(GroundRecord {
        dt,
        accel: values,
        format,
        units,
        units_stated_in_file,
        npts_declared,
        title,
        channel,
        channels: channels.max(1),
        channel_labels,
        horizontal: horizontal.filter(|_| vertical.is_none()),
        vertical,
    })
}

/// A file of one channel refuses a channel other than 1.
fn single_channel(format: Format, source: &str, opts: &ReadOptions) -> Result<(), RecordError> {
    match opts.channel.filter(|&c| c != 1) {
        Some(c) => Err(RecordError::new(
            source,
            format!("channel {c} does not exist: a {} file has 1 channel", format.name()),
        )),
        None => Ok(()),
    }
}

/// The record's units, and whether the file states them: the file's, which the caller's
/// must then agree with, or else the caller's.
fn resolve_units(
    stated: Option<Stated<Units>>,
    source: &str,
    opts: &ReadOptions,
) -> Result<(Units, bool), RecordError> {
    match (stated, opts.units) {
        (Some(s), Some(given)) if s.value != given => Err(RecordError::at_line(
            source,
            s.line,
            format!("the file states its units as {}, but {} was given", s.value, given),
        )),
        (Some(s), _) => Ok((s.value, true)),
        (None, Some(given)) => Ok((given, false)),
        (None, None) => Err(RecordError::new(
            source,
            "the file does not state its units: give --units g|m/s2|cm/s2",
        )),
    }
}

/// The record's time step \[s\]: the file's, which the caller's must then agree with to
/// within 1e-6 of it, or else the caller's.
fn resolve_dt(stated: Option<Stated<f64>>, source: &str, opts: &ReadOptions) -> Result<f64, RecordError> {
    match (stated, opts.dt) {
        (Some(s), Some(given)) if (s.value - given).abs() > 1e-6 * s.value => Err(RecordError::at_line(
            source,
            s.line,
            format!(
                "the file states dt = {} s, but {} s was given",
                text::short_num(s.value),
                given
            ),
        )),
        (Some(s), _) => Ok(s.value),
        (None, Some(given)) => Ok(given),
        (None, None) => Err(RecordError::new(
            source,
            "the file does not state its time step: give --dt-record SECONDS",
        )),
    }
}

/// `values` from `units` to m/s² (g by the caller's `--gravity` when given); a value that
/// overflows is an error.
fn to_si(values: &mut [f64], units: Units, source: &str, opts: &ReadOptions) -> Result<(), RecordError> {
    let factor = match (units, opts.gravity) {
        (Units::G, Some(g)) => g,
        _ => units.si_factor(),
    };
    for v in values.iter_mut() {
        *v *= factor;
    }
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(RecordError::new(
            source,
            format!("value {} overflows when converted from {} to m/s2", i + 1, units),
        )),
        None => Ok(()),
    }
}
