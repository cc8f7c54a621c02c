//! Recorded and synthetic ground motions as the commands use them.

use crate::args::{RecordArgs, SyntheticSpec};
use crate::error::bad;
use anyhow::{Context, Result};
use rocking::excitation::synthetic::Synthetic;
use rocking::excitation::Record;
use rocking_io::records::{read_record, GroundRecord, ReadOptions};
use serde_json::{json, Value};
use std::fs::File;
use std::io::BufReader;
use std::path::Path;

/// Free vibration after a motion, by default [s].
pub const DEFAULT_TAIL: f64 = 5.0;

/// Which ground motion a record file gives: what its notes and warnings say.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// The horizontal ground motion (`--record`).
    Horizontal,
    /// The vertical ground motion (`--vertical`).
    Vertical,
}

impl Role {
    /// What the file is, in messages.
    fn what(self) -> &'static str {
        match self {
            Role::Horizontal => "the record",
            Role::Vertical => "the vertical record (--vertical)",
        }
    }

    /// The option that chooses the channel.
    fn channel_option(self) -> &'static str {
        match self {
            Role::Horizontal => "--channel",
            Role::Vertical => "--vertical-channel",
        }
    }
}

/// Reads a record file with the options given; values in g are multiples of `gravity`
/// \[m/s²\], the model's g. Says on stderr which channel of a multi-channel file was
/// taken, and warns when it is vertical or its time step is coarse.
pub fn read(path: &Path, a: &RecordArgs, gravity: f64) -> Result<GroundRecord> {
    let opts = ReadOptions {
        channel: a.channel,
        column: a.column,
        ..a.file.read_options()
    };
    read_as(path, &opts, gravity, Role::Horizontal)
}

/// Reads the record file `path` for `role` with `opts` (its g set to `gravity` \[m/s²\]):
/// a note of the channel taken from a multi-channel file, a warning when the file says
/// the channel's orientation is the other one, or when its time step is coarse.
pub fn read_as(path: &Path, opts: &ReadOptions, gravity: f64, role: Role) -> Result<GroundRecord> {
    let shown = path.display().to_string();
    let file = File::open(path).map_err(|e| bad(format!("{shown}: cannot open {}: {e}", role.what())))?;
    let opts = ReadOptions {
        gravity: Some(gravity),
        ..*opts
    };
    let gr = read_record(BufReader::new(file), &shown, &opts)?;
    state_channel(&gr, &shown, opts.channel.is_none(), role);
    if let Some(w) = gr.coarse_dt_warning() {
        eprintln!("warning: {shown}: {w}");
    }
    Ok(gr)
}

/// The channel taken from a multi-channel file, on stderr, and a warning when the channel
/// taken (of any file) is vertical and read as the horizontal motion, or horizontal and
/// read as the vertical one.
fn state_channel(gr: &GroundRecord, shown: &str, by_default: bool, role: Role) {
    let c = gr.channel.unwrap_or(1);
    let label = gr.channel_labels.get(c - 1).map(String::as_str).unwrap_or("no label");
    if gr.channels >= 2 {
        let how = if by_default {
            format!(" (the first; choose another with {} N)", role.channel_option())
        } else {
            String::new()
        };
        eprintln!("note: {shown}: channel {c} of {}, `{label}`{how}", gr.channels);
    }
    let (other, why) = match role {
        Role::Horizontal => ("vertical", &gr.vertical),
        Role::Vertical => ("horizontal", &gr.horizontal),
    };
    if let Some(why) = why {
        let used = match role {
            Role::Horizontal => "horizontal",
            Role::Vertical => "vertical",
        };
        eprintln!(
            "warning: {shown}: channel {c} (`{label}`) is {other} ({why}), used here as the {used} ground motion"
        );
    }
}

/// The tail [s], checked.
pub fn tail(a: &RecordArgs) -> Result<f64> {
    let t = a.tail.unwrap_or(DEFAULT_TAIL);
    if !(t.is_finite() && t >= 0.0) {
        return Err(bad(format!("--tail {t}: expected a finite number >= 0 [s]")));
    }
    Ok(t)
}

/// A synthetic motion at `pga` [m/s²].
pub fn synthetic(spec: &SyntheticSpec, pga: f64) -> Result<Record> {
    Synthetic::new(spec.seed, pga, spec.duration_s)
        .and_then(|s| s.generate())
        .context("--synthetic")
}

/// Applies the time scale, then the scale factor or the target PGA \[m/s²\].
pub fn play(rec: Record, a: &RecordArgs, scale: Option<f64>, pga: Option<f64>) -> Result<Record> {
    let mut r = rec;
    if let Some(f) = a.time_scale {
        r = r.time_scaled(f).context("--time-scale")?;
    }
    if let Some(f) = scale {
        r = r.scaled(f).context("--scale")?;
    }
    if let Some(p) = pga {
        r = r.scaled_to_pga(p).context("--pga")?;
    }
    Ok(r)
}

/// Reads a record file and converts it to SI, unscaled: the record as read, the motion,
/// and a description for summaries.
pub fn record(path: &Path, a: &RecordArgs, gravity: f64) -> Result<(GroundRecord, Record, Value)> {
    let gr = read(path, a, gravity)?;
    let rec = gr.to_record().with_context(|| path.display().to_string())?;
    let details = describe(&gr, path);
    Ok((gr, rec, details))
}

/// What a record is, for summaries.
pub fn describe(g: &GroundRecord, path: &Path) -> Value {
    json!({
        "type": "record",
        "file": path.display().to_string(),
        "format": g.format.name(),
        "units": g.units.name(),
        "units_stated_in_file": g.units_stated_in_file,
        "npts": g.npts(),
        "dt_s": g.dt,
        "channel": g.channel,
        "channels": g.channels,
        "title": g.title,
    })
}
