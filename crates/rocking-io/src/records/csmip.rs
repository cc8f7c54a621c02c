//! CSMIP/CGS Volume 2 (`.V2`): channels stacked back to back, each a text header
//! (`CORRECTED ACCELEROGRAM … CHAN  1:  90 DEG`), 100 integers (16I5), 100 reals (8F10.x),
//! then acceleration, velocity and displacement blocks, each led by a line such as
//! `  7500 points of accel data equally spaced at  .010 sec, in cm/sec2. (8f10.6)`, and a
//! closing `/&` line. The values are fixed-width (8F10.x by default) and can touch.

use super::error::RecordError;
use super::text::{
    self, collapse, contains_ci, find_ci, first_integer, number, shorten, starts_with_ci, units_in, value_after,
    FortranFormat,
};
use super::{Raw, Stated};

/// The layout of the 1983 CDMG files, whose data line names no format.
const DEFAULT_FORMAT: FortranFormat = FortranFormat {
    letter: 'F',
    count: 8,
    width: 10,
    decimals: 3,
};

pub(crate) fn is_channel_start(line: &str) -> bool {
    starts_with_ci(line, "corrected accelerogram")
}

fn is_block_end(line: &str) -> bool {
    line.trim_start().starts_with("/&")
}

fn is_section(line: &str) -> bool {
    is_block_end(line) || is_channel_start(line) || contains_ci(line, "points of")
}

struct Channel {
    /// 0-based index of the `points of accel data` line.
    accel_line: usize,
    npts: usize,
    dt: Option<f64>,
    format: FortranFormat,
    units: Option<super::Units>,
    label: String,
    title: String,
}

pub(crate) fn read(file: &str, lines: &[&str], channel: usize) -> Result<Raw, RecordError> {
    let n = lines.len();
    let mut chans: Vec<Channel> = Vec::new();
    let mut i = 0;
    loop {
        while i < n && lines[i].trim().is_empty() {
            i += 1;
        }
        if i >= n {
            break;
        }
        if !is_channel_start(lines[i]) {
            return Err(RecordError::at_line(
                file,
                i + 1,
                format!(
                    "expected a CSMIP V2 channel header `CORRECTED ACCELEROGRAM …`, found `{}`",
                    shorten(lines[i].trim())
                ),
            ));
        }
        let start = i;
        let k = chans.len() + 1;
        let mut j = start + 1;
        while j < n && !contains_ci(lines[j], "points of accel data") {
            if is_channel_start(lines[j]) || is_block_end(lines[j]) {
                break;
            }
            j += 1;
        }
        if j >= n || !contains_ci(lines[j], "points of accel data") {
            return Err(RecordError::at_line(
                file,
                start + 1,
                format!("channel {k} has no `points of accel data` line"),
            ));
        }
        let ch = parse_accel_line(file, lines, start, j)?;
        // The end of the channel: its `/&` line, or the next channel's header.
        let mut e = j + 1;
        while e < n && !is_block_end(lines[e]) && !is_channel_start(lines[e]) {
            e += 1;
        }
        if e < n && is_block_end(lines[e]) {
            e += 1;
        }
        chans.push(ch);
        i = e;
    }
    let total = chans.len();
    let Some(ch) = chans.get(channel - 1) else {
        return Err(text::no_such_channel(file, channel, total));
    };
    let (values, decl) = text::FixedBlock {
        file,
        lines,
        data_line: ch.accel_line,
        npts: ch.npts,
        format: ch.format,
        is_section,
    }
    .read()?;
    Ok(Raw {
        values,
        dt: ch.dt.map(|value| Stated { value, line: decl }),
        units: ch.units.map(|value| Stated { value, line: decl }),
        npts_declared: Some(ch.npts),
        title: Some(ch.title.clone()).filter(|t| !t.is_empty()),
        channel: Some(channel),
        channels: total,
        channel_labels: chans.iter().map(|c| c.label.clone()).collect(),
        vertical: super::orientation::label_vertical(&ch.label),
        horizontal: super::orientation::label_horizontal(&ch.label),
    })
}

/// NPTS, dt, units and format from the `points of accel data` line `lines[j]` of the
/// channel that starts at `lines[start]`.
fn parse_accel_line(file: &str, lines: &[&str], start: usize, j: usize) -> Result<Channel, RecordError> {
    let line = lines[j];
    let lineno = j + 1;
    let Some((off, npts)) = first_integer(line).filter(|(off, _)| line[..*off].trim().is_empty()) else {
        return Err(RecordError::at_line(
            file,
            lineno,
            "expected the number of points at the start of the `points of accel data` line",
        ));
    };
    if npts == 0 {
        return Err(RecordError::at(
            file,
            lineno,
            text::column(line, off),
            "NPTS = 0: no values",
        ));
    }
    let dt = match find_ci(line, "spaced at") {
        Some(p) => match value_after(&line[p..], "at") {
            Some((o, tok)) => {
                let tok = tok.trim_end_matches('.');
                let v = number(tok).map_err(|e| text::number_error(file, lineno, line, p + o, tok, e))?;
                if v <= 0.0 {
                    return Err(RecordError::at(
                        file,
                        lineno,
                        text::column(line, p + o),
                        format!("dt = {tok} s: the time step must be > 0"),
                    ));
                }
                Some(v)
            }
            None => None,
        },
        None => None,
    };
    let format = match line.find('(') {
        Some(_) => FortranFormat::find(line).unwrap_or(DEFAULT_FORMAT),
        None => DEFAULT_FORMAT,
    };
    let first = lines[start];
    let label = match find_ci(first, "chan") {
        Some(p) => {
            let rest = &first[p..];
            let end = find_ci(rest, " from").unwrap_or(rest.len());
            collapse(&rest[..end])
        }
        None => String::new(),
    };
    let mut parts: Vec<String> = Vec::new();
    for idx in [start + 2, start + 6] {
        if idx < j {
            let s = collapse(lines[idx]);
            if !s.is_empty() {
                parts.push(s);
            }
        }
    }
    if !label.is_empty() {
        parts.push(label.clone());
    }
    Ok(Channel {
        accel_line: j,
        npts,
        dt,
        format,
        units: units_in(line),
        label,
        title: parts.join("; "),
    })
}
