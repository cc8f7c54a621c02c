//! Sweep specifications: a grid of analyses in TOML (`rocking sweep SPEC.toml`).
//!
//! ```toml
//! [model]
//! preset = "paper-model"          # or file = "pier.toml" (relative to the spec)
//! kinds = ["flexible", "fixed"]   # optional; default: the model's own kind
//!
//! [vary]                          # optional; any numeric [structure] or [analysis] key
//! half_width = [0.16, 0.20, 0.24]
//! height = { from = 1.5, to = 3.0, count = 4 }
//!
//! [[motion]]
//! records = ["elCentro.AT2"]      # relative to the spec; or records_dir = "suite/"
//! channels = { "CE58667.V2" = 3 } # optional: the channel of a multi-channel file
//! time_scale = 0.125              # optional, default 1
//! pga = { from = 0.05, to = 0.5, count = 10 }   # [g]; or scale = [...]; neither: as recorded
//! tail = 5                        # optional, free vibration after the motion [s], default 5
//!
//! [[motion]]
//! pulse = "sine"                  # sine | cosine | ricker, or a list of them
//! amplitude = [0.1, 0.2]          # [g]
//! period = { from = 0.2, to = 1.0, count = 5 }  # [s]
//!
//! [[motion]]
//! harmonic = { amplitude = [0.2], frequency = [3.0, 5.5], duration = 10 }  # g, Hz, s
//!
//! [[motion]]
//! synthetic = { seeds = { from = 1, to = 100 }, pga = [0.3], duration = 20 }  # -, g, s
//!
//! [[motion]]                      # a vertical motion beside every motion of a block
//! records = ["a.AT2", "b.AT2"]
//! vertical_records = ["a-up.AT2", "b-up.AT2"]   # one for each record, scaled with it
//! vertical_channels = { "b-up.AT2" = 3 }        # optional, as channels
//! pga = [0.2, 0.4]
//!
//! [[motion]]
//! pulse = "sine"
//! amplitude = 0.3
//! period = 0.5
//! vertical_harmonic = { amplitude = 0.2, frequency = 5.0, duration = 3, phase = 0 }  # g, Hz, s, rad
//! ```
//!
//! A vertical motion (a_v, positive upward) goes with every case of its block:
//! `vertical_records`, one file for each of `records` in the same order (not with
//! `records_dir`), played in time with them and scaled by each case's factor of its record
//! (its `scale`, or its `pga` over the record's own), so that V/H is kept; or
//! `vertical_harmonic` (any block), played at its own amplitude. The block's `format`,
//! `units` and `time_scale` apply to its vertical records too.
//!
//! A list is an array of numbers, one number, or `{ from, to, count }` (`count` values
//! evenly spaced from `from` to `to`, both included, as decimals:
//! [`rocking::analysis::range`]), the range of the command line's FROM:TO:COUNT; seeds are whole numbers, a list or
//! `{ from, to }` (every seed from `from` to `to`, both included).
//!
//! # Case order
//!
//! Cases are numbered from 0: the motion blocks in file order; inside a block, the
//! product of its motion lists (records then `pga`/`scale`; pulse shapes, amplitudes,
//! periods; harmonic amplitudes, frequencies; seeds, PGAs), then the `[vary]` keys in
//! file order, then the kinds, the last of these varying fastest (nested loops in that
//! order, see [`rocking::analysis::Grid`]).
//!
//! # Errors
//!
//! One line, `FILE:LINE: message`, naming the key, the value and what was expected.

mod parse;
mod same;

pub use parse::parse_spec;

use std::path::PathBuf;

use crate::records::{Format, Units};
use rocking::analysis::Grid;
use rocking::excitation::PulseShape;
use rocking::model::Kind;

/// What is wrong with a sweep specification (or a model variant it asks for): one line,
/// `FILE:LINE: message`. Always bad input ([`rocking::ErrorKind::Input`]): fixing the spec
/// or its model fixes it.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum SpecError {
    /// Text that is not TOML: the spec (with its line) or the model file (without).
    #[error("{}: TOML syntax error: {message}", at(.file, *.line))]
    Syntax {
        /// The file, as named by the caller.
        file: String,
        /// The 1-based line, when known.
        line: Option<usize>,
        /// The TOML parser's message.
        message: String,
    },
    /// A key whose value has the wrong type or is out of range.
    #[error("{file}:{line}: {key}: expected {expected}")]
    Expected {
        /// The spec, as named by the caller.
        file: String,
        /// The 1-based line of the key.
        line: usize,
        /// The key with its value as written (`height.count = 0`), or the key alone.
        key: String,
        /// What was expected (`a whole number >= 1`).
        expected: String,
    },
    /// A key that the table does not have.
    #[error("{file}:{line}: unknown key `{key}` (expected one of: {})", .allowed.join(", "))]
    UnknownKey {
        /// The spec, as named by the caller.
        file: String,
        /// The 1-based line of the key.
        line: usize,
        /// The key, with its table (`motion.scale`).
        key: String,
        /// The keys the table has.
        allowed: Vec<String>,
    },
    /// A `[vary]` key that is not a numeric key of the model file.
    #[error("{file}:{line}: [vary] {key}: not a numeric key of the model (expected one of: {})", .allowed.join(", "))]
    NotVaried {
        /// The spec, as named by the caller.
        file: String,
        /// The 1-based line of the key.
        line: usize,
        /// The key as written.
        key: String,
        /// The numeric keys of the model file.
        allowed: Vec<String>,
    },
    /// A model variant that the model-file reader refuses (a varied value out of range).
    #[error("{file}:{line}: [vary]: {message}")]
    Variant {
        /// The spec, as named by the caller.
        file: String,
        /// The 1-based line of the `[vary]` key at fault (the first one when none is).
        line: usize,
        /// The model-file reader's message, naming the variant and the key.
        message: String,
    },
    /// Anything else at a line of the spec: a key missing, two keys that exclude each
    /// other, a value given twice, a record that cannot be read.
    #[error("{file}:{line}: {message}")]
    Invalid {
        /// The spec, as named by the caller.
        file: String,
        /// The 1-based line.
        line: usize,
        /// What is wrong and what was expected.
        message: String,
    },
}

/// `FILE:LINE`, or `FILE` when the line is not known.
fn at(file: &str, line: Option<usize>) -> String {
    match line {
        Some(l) => format!("{file}:{l}"),
        None => file.to_string(),
    }
}

impl rocking::Kinded for SpecError {
    fn kind(&self) -> rocking::ErrorKind {
        rocking::ErrorKind::Input
    }
}

/// Where the model comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ModelSource {
    /// A built-in preset, by name.
    Preset(String),
    /// A model file: the path as written, and resolved against the spec's folder.
    File {
        /// As written in the spec.
        written: String,
        /// The path to read: `written` joined to the spec's folder when relative, as is
        /// when absolute.
        path: PathBuf,
    },
}

/// One `[vary]` key: a numeric key of the model file and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// The key as written (`half_width`, `dt`, `damping.rocking_axial`).
    pub key: String,
    /// Its line in the spec.
    pub line: usize,
    /// The values, in order.
    pub values: Vec<f64>,
}

/// A record file of a motion block.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RecordFile {
    /// The name shown in `results.csv` (as written, or the file's name in `records_dir`).
    pub name: String,
    /// The path, resolved against the spec's folder.
    pub path: PathBuf,
}

/// A channel the spec names for one record file of a block.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NamedChannel {
    /// The file, as [`RecordFile::name`] shows it.
    pub file: String,
    /// The channel, numbered from 1.
    pub channel: usize,
    /// Its line in the spec.
    pub line: usize,
}

/// How a record is scaled.
#[derive(Debug, Clone, PartialEq)]
pub enum Level {
    /// To each peak ground acceleration \[g\].
    Pga(Vec<f64>),
    /// By each factor \[-\].
    Scale(Vec<f64>),
    /// Neither `pga` nor `scale` given: each record played at its own amplitude (factor 1).
    AsRecorded,
}

impl Level {
    fn len(&self) -> usize {
        match self {
            Level::Pga(v) | Level::Scale(v) => v.len(),
            Level::AsRecorded => 1,
        }
    }
}

/// The motions of one `[[motion]]` block.
#[derive(Debug, Clone, PartialEq)]
pub enum Motions {
    /// Recorded accelerograms.
    Records {
        /// The files (empty until a `records_dir` is listed by the caller).
        files: Vec<RecordFile>,
        /// `records_dir`, resolved, when the files are every record in a folder.
        dir: Option<PathBuf>,
        /// Every time multiplied by this \[-\], > 0.
        time_scale: f64,
        /// How each record is scaled: to the PGAs of `pga`, by the factors of `scale`, or not
        /// at all; one case per value.
        level: Level,
        /// The records' format (default: detected).
        format: Option<Format>,
        /// The records' units when a file does not state them.
        units: Option<Units>,
        /// The channels the spec names (`channels = { "CE58667.V2" = 3 }`); a file of
        /// several channels not named is read at its first, and a vertical channel is
        /// taken only when named.
        channels: Vec<NamedChannel>,
    },
    /// Single pulses.
    Pulse {
        /// The pulse shapes (`sine`, `cosine`, `ricker`), each given once, in spec order; one
        /// case per shape.
        shapes: Vec<PulseShape>,
        /// Amplitudes \[g\], ≥ 0.
        amplitude_g: Vec<f64>,
        /// Periods \[s\], > 0.
        period_s: Vec<f64>,
    },
    /// Harmonic ground accelerations A·g·sin(2πft).
    Harmonic {
        /// Amplitudes \[g\], ≥ 0.
        amplitude_g: Vec<f64>,
        /// Frequencies \[Hz\], > 0.
        frequency_hz: Vec<f64>,
        /// Duration \[s\], > 0.
        duration_s: f64,
    },
    /// Clough-Penzien synthetic motions.
    Synthetic {
        /// The seeds of the synthetic generator's random stream, any whole numbers ≥ 0 in
        /// spec order; each seed gives one motion, the same on every run.
        seeds: Vec<u64>,
        /// PGAs \[g\], > 0.
        pga_g: Vec<f64>,
        /// Duration \[s\], > 0.
        duration_s: f64,
    },
}

/// The vertical ground motion of a block's cases, a_v positive upward.
#[derive(Debug, Clone, PartialEq)]
pub enum VerticalMotion {
    /// `vertical_records`: file i goes with record i of the block's `records`, scaled by
    /// the same factor.
    Records {
        /// The files, as many as the block's records, in their order.
        files: Vec<RecordFile>,
        /// The channels the spec names (`vertical_channels = { "CE58667.V2" = 3 }`); a
        /// file of several channels not named is read at its first.
        channels: Vec<NamedChannel>,
    },
    /// `vertical_harmonic`: a_v = A·g·sin(2πft + φ) for 0 ≤ t ≤ duration, the same in every
    /// case of the block.
    Harmonic {
        /// Amplitude A \[g\], finite, ≥ 0.
        amplitude_g: f64,
        /// Frequency f \[Hz\], finite, > 0.
        frequency_hz: f64,
        /// Duration \[s\], finite, > 0.
        duration_s: f64,
        /// Phase φ \[rad\], finite; default 0.
        phase_rad: f64,
    },
}

/// One `[[motion]]` block.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionBlock {
    /// Its line in the spec.
    pub line: usize,
    /// The motions of the block: their kind (records, pulses, harmonics, synthetic) and
    /// the lists whose product gives the block's cases.
    pub motions: Motions,
    /// Free vibration after each motion \[s\], ≥ 0; default 5.
    pub tail_s: f64,
    /// The vertical motion beside each of its motions, if any.
    pub vertical: Option<VerticalMotion>,
}

impl MotionBlock {
    /// The lengths of the block's motion lists, in case order.
    fn axes(&self) -> Vec<usize> {
        match &self.motions {
            Motions::Records { files, level, .. } => vec![files.len(), level.len()],
            Motions::Pulse {
                shapes,
                amplitude_g,
                period_s,
            } => vec![shapes.len(), amplitude_g.len(), period_s.len()],
            Motions::Harmonic {
                amplitude_g,
                frequency_hz,
                ..
            } => vec![amplitude_g.len(), frequency_hz.len()],
            Motions::Synthetic { seeds, pga_g, .. } => vec![seeds.len(), pga_g.len()],
        }
    }

    /// The motion of digits `d` (one per motion axis).
    fn motion(&self, d: &[usize]) -> CaseMotion {
        match &self.motions {
            Motions::Records { level, .. } => CaseMotion::Record {
                file: d[0],
                pga_g: match level {
                    Level::Pga(v) => Some(v[d[1]]),
                    _ => None,
                },
                scale: match level {
                    Level::Scale(v) => Some(v[d[1]]),
                    _ => None,
                },
            },
            Motions::Pulse {
                shapes,
                amplitude_g,
                period_s,
            } => CaseMotion::Pulse {
                shape: shapes[d[0]],
                amplitude_g: amplitude_g[d[1]],
                period_s: period_s[d[2]],
            },
            Motions::Harmonic {
                amplitude_g,
                frequency_hz,
                duration_s,
            } => CaseMotion::Harmonic {
                amplitude_g: amplitude_g[d[0]],
                frequency_hz: frequency_hz[d[1]],
                duration_s: *duration_s,
            },
            Motions::Synthetic {
                seeds,
                pga_g,
                duration_s,
            } => CaseMotion::Synthetic {
                seed: seeds[d[0]],
                pga_g: pga_g[d[1]],
                duration_s: *duration_s,
            },
        }
    }
}

/// The motion of one case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CaseMotion {
    /// Record number `file` of its block, scaled to `pga_g` \[g\] or by `scale`.
    Record {
        /// Index into the block's files.
        file: usize,
        /// Target PGA \[g\].
        pga_g: Option<f64>,
        /// Scale factor \[-\].
        scale: Option<f64>,
    },
    /// A single pulse ([`rocking::excitation::Pulse`]).
    Pulse {
        /// The pulse's shape: sine, cosine or Ricker wavelet.
        shape: PulseShape,
        /// Amplitude, the peak ground acceleration \[g\], finite, ≥ 0.
        amplitude_g: f64,
        /// Period of the pulse \[s\], finite, > 0.
        period_s: f64,
    },
    /// A harmonic ground acceleration A·g·sin(2πft) ([`rocking::excitation::Harmonic`]).
    Harmonic {
        /// Amplitude A \[g\], finite, ≥ 0.
        amplitude_g: f64,
        /// Frequency f \[Hz\], finite, > 0.
        frequency_hz: f64,
        /// How long the ground shakes \[s\], finite, > 0.
        duration_s: f64,
    },
    /// A Clough-Penzien synthetic motion ([`rocking::excitation::synthetic::Synthetic`]).
    Synthetic {
        /// The seed of the generator's random stream, any whole number ≥ 0: the same seed
        /// gives the same motion.
        seed: u64,
        /// Peak ground acceleration the motion is scaled to \[g\], finite, > 0.
        pga_g: f64,
        /// Duration of the motion \[s\], finite, > 0 (the generator refuses less than one
        /// step of 0.005 s).
        duration_s: f64,
    },
}

/// One case of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// Its number, from 0.
    pub number: usize,
    /// Its motion block.
    pub block: usize,
    /// The ground motion the case plays (one element of its block's lists).
    pub motion: CaseMotion,
    /// The value of each `[vary]` key, in file order.
    pub vary: Vec<f64>,
    /// The model variant: (combination of `[vary]` values) · kinds + kind, an index into
    /// [`SweepSpec::variants`].
    pub variant: usize,
    /// The kind of analysis the case runs (flexible, rigid or fixed base), one of the
    /// spec's `kinds`.
    pub kind: Kind,
}

/// A parsed sweep specification.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSpec {
    /// The spec's name in messages.
    pub source: String,
    /// The spec's text as read.
    pub text: String,
    /// Where the model every variant starts from comes from: a preset or a model file.
    pub model: ModelSource,
    /// The kinds; empty: the model's own (the caller fills it in).
    pub kinds: Vec<Kind>,
    /// The `[vary]` keys in file order.
    pub vary: Vec<Vary>,
    /// The motion blocks in file order.
    pub motions: Vec<MotionBlock>,
}

impl SweepSpec {
    fn block_grid(&self, b: &MotionBlock) -> Grid {
        let mut axes = b.axes();
        axes.extend(self.vary.iter().map(|v| v.values.len()));
        axes.push(self.kinds.len().max(1));
        Grid::new(axes).expect("every list has a value")
    }

    /// The number of cases.
    pub fn count(&self) -> usize {
        self.motions.iter().map(|b| self.block_grid(b).count()).sum()
    }

    /// The number of model variants: combinations of `[vary]` values × kinds.
    pub fn variant_count(&self) -> usize {
        self.vary.iter().map(|v| v.values.len()).product::<usize>() * self.kinds.len()
    }

    /// Model variant `i` (< `variant_count()`): the `[vary]` values and the kind, the
    /// kind fastest, then the last `[vary]` key; `case.variant` indexes these.
    pub fn variant(&self, i: usize) -> (Vec<f64>, Kind) {
        let k = self.kinds.len();
        let grid = Grid::new(self.vary.iter().map(|v| v.values.len()).collect()).expect("non-empty lists");
        let values = grid
            .digits(i / k)
            .iter()
            .zip(&self.vary)
            .map(|(&d, v)| v.values[d])
            .collect();
        (values, self.kinds[i % k])
    }

    /// Every model variant, in order.
    pub fn variants(&self) -> Vec<(Vec<f64>, Kind)> {
        (0..self.variant_count()).map(|i| self.variant(i)).collect()
    }

    /// Case number `n` (< `count()`).
    pub fn case(&self, n: usize) -> Case {
        let mut rest = n;
        for (bi, b) in self.motions.iter().enumerate() {
            let grid = self.block_grid(b);
            if rest >= grid.count() {
                rest -= grid.count();
                continue;
            }
            let d = grid.digits(rest);
            let m = b.axes().len();
            let nv = self.vary.len();
            let vary: Vec<f64> = self.vary.iter().zip(&d[m..m + nv]).map(|(v, &i)| v.values[i]).collect();
            let combo = d[m..m + nv]
                .iter()
                .zip(&self.vary)
                .fold(0, |acc, (&i, v)| acc * v.values.len() + i);
            let k = d[m + nv];
            return Case {
                number: n,
                block: bi,
                motion: b.motion(&d[..m]),
                vary,
                variant: combo * self.kinds.len() + k,
                kind: self.kinds[k],
            };
        }
        panic!("case {n} of a sweep of {} cases", self.count())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    const SPEC: &str = r#"
[model]
preset = "paper-model"
kinds = ["flexible", "fixed"]

[vary]
half_width = [0.16, 0.20, 0.24]
height = { from = 1.5, to = 3.0, count = 4 }

[[motion]]
records = ["a.AT2", "b.AT2"]
time_scale = 0.125
pga = { from = 0.05, to = 0.5, count = 10 }

[[motion]]
pulse = "sine"
amplitude = [0.1, 0.2]
period = { from = 0.2, to = 1.0, count = 5 }

[[motion]]
harmonic = { amplitude = [0.2], frequency = [3.0, 5.5], duration = 10 }

[[motion]]
synthetic = { seeds = { from = 1, to = 100 }, pga = [0.3], duration = 20 }
"#;

    #[test]
    fn the_issue_example_has_the_product_of_its_lists() {
        let s = parse_spec(SPEC, "s.toml", Path::new("/d")).unwrap();
        let g = 3 * 4 * 2; // vary × kinds
        assert_eq!(s.count(), (2 * 10 + 2 * 5 + 2 + 100) * g);
        assert_eq!(s.vary[1].values, [1.5, 2.0, 2.5, 3.0]);
        // Case 0: first record, first PGA, first of every vary list, first kind.
        let c0 = s.case(0);
        assert_eq!(c0.vary, [0.16, 1.5]);
        assert_eq!(c0.kind, Kind::Flexible);
        assert_eq!(s.case(1).kind, Kind::Fixed);
        // Case 2: the next height (the last vary key is faster than the first).
        assert_eq!(s.case(2).vary, [0.16, 2.0]);
        // Case g: the second PGA level.
        let Some(CaseMotion::Record {
            pga_g: Some(p),
            file: 0,
            ..
        }) = Some(s.case(g).motion)
        else {
            panic!()
        };
        assert!((p - 0.1).abs() < 1e-15);
        // The first pulse case follows the 20 record motions.
        assert!(
            matches!(s.case(20 * g).motion, CaseMotion::Pulse { amplitude_g, period_s, .. } if amplitude_g == 0.1 && period_s == 0.2)
        );
        let last = s.case(s.count() - 1);
        assert!(matches!(last.motion, CaseMotion::Synthetic { seed: 100, .. }));
        assert_eq!(last.variant, s.variants().len() - 1);
        assert_eq!(s.variants()[last.variant], (last.vary.clone(), last.kind));
    }

    const VERTICAL: &str = "[model]\npreset = \"paper-model\"\n\n[[motion]]\nrecords = [\"a.AT2\", \"b.AT2\"]\n\
        vertical_records = [\"a-up.AT2\", \"b-up.AT2\"]\nvertical_channels = { \"b-up.AT2\" = 3 }\npga = [0.2, 0.4]\n\n\
        [[motion]]\npulse = \"sine\"\namplitude = 0.3\nperiod = 0.5\n\
        vertical_harmonic = { amplitude = 0.2, frequency = 5.0, duration = 3 }\n";

    #[test]
    fn vertical_records_pair_with_records_and_a_harmonic_goes_with_any_block() {
        let s = parse_spec(VERTICAL, "s.toml", Path::new("/d")).unwrap();
        let Some(VerticalMotion::Records { files, channels }) = &s.motions[0].vertical else {
            panic!("{:?}", s.motions[0].vertical)
        };
        let names: Vec<&str> = files.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(names, ["a-up.AT2", "b-up.AT2"]);
        assert_eq!((channels[0].file.as_str(), channels[0].channel), ("b-up.AT2", 3));
        assert_eq!(
            s.motions[1].vertical,
            Some(VerticalMotion::Harmonic {
                amplitude_g: 0.2,
                frequency_hz: 5.0,
                duration_s: 3.0,
                phase_rad: 0.0
            })
        );
        // The vertical motion adds no case: 2 records × 2 PGAs + 1 pulse.
        assert_eq!(s.count(), 5);
    }

    #[test]
    fn a_vertical_motion_out_of_place_is_refused_at_its_line() {
        let e = |text: String| parse_spec(&text, "s.toml", Path::new(".")).unwrap_err().to_string();
        let one = VERTICAL.replace("[\"a-up.AT2\", \"b-up.AT2\"]", "[\"a-up.AT2\"]");
        assert_eq!(
            e(one),
            "s.toml:6: motion.vertical_records has 1 file and motion.records 2 files: expected one vertical record for each record, in the same order"
        );
        let dir = VERTICAL.replace("records = [\"a.AT2\", \"b.AT2\"]", "records_dir = \"suite\"");
        assert!(e(dir).contains("s.toml:6: motion.vertical_records pairs with records"));
        let both = VERTICAL.replace(
            "pga = [0.2, 0.4]",
            "pga = [0.2]\nvertical_harmonic = { amplitude = 0.1, frequency = 2, duration = 1 }",
        );
        assert!(e(both).contains("not both"));
        let harmonic = VERTICAL.replace("frequency = 5.0,", "frequency = -5.0,");
        let msg = e(harmonic);
        assert!(
            msg.contains("s.toml:14: motion.vertical_harmonic.frequency = -5.0: expected a finite number > 0 [Hz]"),
            "{msg}"
        );
        let stray = "[model]\npreset = \"paper-model\"\n[[motion]]\nharmonic = { amplitude = [0.2], frequency = [3.0], duration = 1 }\nverticl_harmonic = 1\n";
        assert!(e(stray.into()).contains("s.toml:5: unknown key `motion.verticl_harmonic`"));
    }

    #[test]
    fn errors_name_the_line_and_the_key() {
        let bad = SPEC.replace("count = 4", "count = 0");
        let e = parse_spec(&bad, "s.toml", Path::new(".")).unwrap_err().to_string();
        assert!(e.starts_with("s.toml:8: height.count = 0"), "{e}");
        let bad = SPEC.replace("amplitude = [0.1, 0.2]", "amplitude = [0.1, -0.2]");
        let e = parse_spec(&bad, "s.toml", Path::new(".")).unwrap_err().to_string();
        assert!(
            e.starts_with("s.toml:17: motion.amplitude = [0.1, -0.2]: -0.2 is out of range"),
            "{e}"
        );
        let bad = SPEC.replace("kinds = [\"flexible\", \"fixed\"]", "kinds = [\"flexible\", \"stiff\"]");
        let e = parse_spec(&bad, "s.toml", Path::new(".")).unwrap_err().to_string();
        assert!(e.contains("s.toml:4:") && e.contains("flexible, rigid, fixed"), "{e}");
        let e = parse_spec("[model]\npreset = \"x\"\n", "s.toml", Path::new("."))
            .unwrap_err()
            .to_string();
        assert!(e.contains("missing [[motion]]"), "{e}");
    }
}
