//! COSMOS Strong-Motion Data Format V2 (`.V2c`, format v01.20). Every block states its own
//! size: line 1 `Corrected acceleration (Format v01.20 with 13 text lines)`, then
//! ` 100 Integer-header values follow on  10 lines, Format= (10I8)`,
//! ` 100 Real-header values follow on  20 lines, Format= (5F15.6)`,
//! `   6 Comment line(s) follow, …`, and the data line
//! `   42000 acceleration pts, approx  210 secs, units=cm/sec2(04),Format=(1E15.6)`, closed by
//! `End-of-data for …`. The time step is real-header value #62, in milliseconds (value #34
//! is the V0 time step, not this record's). Channels may follow each other in one file.

use super::error::RecordError;
use super::text::collapse;
use super::text::{self, first_integer, fixed_field, shorten, units_in, FortranFormat};
use super::text::{contains_ci, find_ci};
use super::{orientation, Raw, Stated, Units};

/// The real-header value holding dt \[ms\] (1-based).
const DT_INDEX: usize = 62;

/// The integer-header value holding the station channel orientation (1-based): an azimuth
/// of 1 to 360 degrees, or a code (400 up, 401 down, 402 vertical; 500 to 701 horizontal).
const ORIENTATION_INDEX: usize = 54;

/// The value COSMOS writes for "unknown".
const UNKNOWN: f64 = -999.0;

pub(crate) fn is_block_start(line: &str) -> bool {
    contains_ci(line, "text lines") && contains_ci(line, "format")
}

fn is_end(line: &str) -> bool {
    line.trim_start()
        .get(..11)
        .is_some_and(|s| s.eq_ignore_ascii_case("end-of-data"))
}

fn is_section(line: &str) -> bool {
    is_end(line) || is_block_start(line)
}

struct Channel {
    data_line: usize,
    npts: usize,
    format: FortranFormat,
    dt: Option<Stated<f64>>,
    units: Option<Units>,
    label: String,
    title: String,
    /// What says the channel is vertical, if anything does.
    vertical: Option<String>,
    /// What says the channel is horizontal, if anything does.
    horizontal: Option<String>,
}

/// The header line `lines[i]`, which must contain `needle`.
fn expect<'a>(file: &str, lines: &[&'a str], i: usize, needle: &str, what: &str) -> Result<&'a str, RecordError> {
    match lines.get(i) {
        None => Err(RecordError::at_line(
            file,
            lines.len(),
            format!("the file ends at line {}: expected the {what} line", lines.len()),
        )),
        Some(l) if contains_ci(l, needle) => Ok(l),
        Some(l) => Err(RecordError::at_line(
            file,
            i + 1,
            format!(
                "expected the {what} line (`… {needle} …`), found `{}`",
                shorten(l.trim())
            ),
        )),
    }
}

/// The leading count of a header line (`  100 Integer-header values …`).
fn leading_count(file: &str, line: &str, lineno: usize) -> Result<usize, RecordError> {
    first_integer(line)
        .filter(|(off, _)| line[..*off].trim().is_empty())
        .map(|(_, v)| v)
        .ok_or_else(|| RecordError::at_line(file, lineno, "expected a count at the start of the line"))
}

/// The `N` of `… follow on  N lines`.
fn line_count(file: &str, line: &str, lineno: usize) -> Result<usize, RecordError> {
    find_ci(line, "follow on")
        .and_then(|p| first_integer(&line[p..]))
        .map(|(_, v)| v)
        .ok_or_else(|| RecordError::at_line(file, lineno, "expected `follow on N lines`"))
}

fn format_of(file: &str, line: &str, lineno: usize) -> Result<FortranFormat, RecordError> {
    find_ci(line, "format")
        .and_then(|p| FortranFormat::find(&line[p..]))
        .ok_or_else(|| {
            RecordError::at_line(
                file,
                lineno,
                "expected a Fortran format such as `Format=(1E15.6)` that this reader supports",
            )
        })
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
        let start = i;
        let first = lines[start];
        let ntext = text_lines(file, first, start)?;
        let dh = data_header(file, lines, start.saturating_add(ntext))?;
        let j = dh.line;
        let mut e = j + 1;
        while e < n && !is_section(lines[e]) {
            e += 1;
        }
        let label = lines
            .get(e)
            .filter(|l| is_end(l))
            .map_or_else(String::new, |l| end_label(l));
        if e < n && is_end(lines[e]) {
            e += 1;
        }
        if contains_ci(dh.text, "accel") && !contains_ci(first, "velocity") && !contains_ci(first, "displacement") {
            let title = block_title(lines, start, ntext, &label);
            chans.push(Channel {
                data_line: dh.line,
                npts: dh.npts,
                format: dh.format,
                dt: dh.dt,
                units: units_in(dh.text),
                vertical: channel_vertical(lines, start, ntext, &dh, &label),
                horizontal: channel_horizontal(lines, start, ntext, &dh, &label),
                label: if label.is_empty() {
                    format!("channel {}", chans.len() + 1)
                } else {
                    label
                },
                title,
            });
        }
        i = e;
    }
    let total = chans.len();
    if total == 0 {
        return Err(RecordError::new(file, "no acceleration data in this COSMOS V2 file"));
    }
    let Some(ch) = chans.get(channel - 1) else {
        return Err(text::no_such_channel(file, channel, total));
    };
    let (values, decl) = text::FixedBlock {
        file,
        lines,
        data_line: ch.data_line,
        npts: ch.npts,
        format: ch.format,
        is_section,
    }
    .read()?;
    Ok(Raw {
        values,
        dt: ch.dt,
        units: ch.units.map(|value| Stated { value, line: decl }),
        npts_declared: Some(ch.npts),
        title: Some(ch.title.clone()).filter(|t| !t.is_empty()),
        channel: Some(channel),
        channels: total,
        channel_labels: chans.iter().map(|c| c.label.clone()).collect(),
        vertical: ch.vertical.clone(),
        horizontal: ch.horizontal.clone(),
    })
}

/// What in a block says its channel is vertical: integer-header value #54 (400, 401,
/// 402), the orientation of text line 9 (`Sta Chan   3: Up   (Rcrdr Chan  3)`), the
/// channel code of the `End-of-data for ChanHNZ …` label, or that of a `<SCNL>STA.HNZ.NET.LOC`
/// comment; the first that does.
fn channel_vertical(lines: &[&str], start: usize, ntext: usize, dh: &DataHeader, label: &str) -> Option<String> {
    if let Some(why) = dh.orientation.and_then(orientation::cosmos_code_vertical) {
        return Some(format!("{why} in integer-header value #54"));
    }
    let line9 = lines
        .get(start + 8)
        .filter(|_| ntext >= 9)
        .and_then(|l| station_channel(l));
    if let Some(o) = line9.filter(|o| orientation::label_vertical(o).is_some()) {
        return Some(format!("orientation `{o}` in text line 9"));
    }
    if let Some(why) = orientation::label_vertical(label) {
        return Some(why);
    }
    let scnl = lines[dh.comments.clone()].iter().find_map(|l| scnl_channel(l))?;
    orientation::seed_code_is_vertical(scnl).then(|| format!("channel code {scnl} in the <SCNL> comment"))
}

/// What in a block says its channel is horizontal, in the places [`channel_vertical`]
/// looks: an azimuth or horizontal code in integer-header value #54 (1 to 360, 500 to
/// 701), an azimuth in text line 9 (`Sta Chan   1: 360 deg`), a horizontal channel code in
/// the `End-of-data` label or the `<SCNL>` comment; the first that does.
fn channel_horizontal(lines: &[&str], start: usize, ntext: usize, dh: &DataHeader, label: &str) -> Option<String> {
    if let Some(why) = dh.orientation.and_then(orientation::cosmos_code_horizontal) {
        return Some(format!("{why} in integer-header value #54"));
    }
    let line9 = lines
        .get(start + 8)
        .filter(|_| ntext >= 9)
        .and_then(|l| station_channel(l));
    if let Some(o) = line9.filter(|o| orientation::label_horizontal(o).is_some()) {
        return Some(format!("orientation `{o}` in text line 9"));
    }
    if let Some(why) = orientation::label_horizontal(label) {
        return Some(why);
    }
    let scnl = lines[dh.comments.clone()].iter().find_map(|l| scnl_channel(l))?;
    orientation::seed_code_is_horizontal(scnl).then(|| format!("channel code {scnl} in the <SCNL> comment"))
}

/// The orientation of a `Sta Chan   3: Up   (Rcrdr Chan  3) …` line: the text between the
/// colon and the bracket (`Up`, `360 deg`, `Other`).
fn station_channel(line: &str) -> Option<&str> {
    let p = find_ci(line, "sta chan")?;
    let rest = &line[p..];
    let colon = rest.find(':')?;
    let rest = &rest[colon + 1..];
    let end = rest.find('(').unwrap_or(rest.len());
    Some(rest[..end].trim()).filter(|s| !s.is_empty())
}

/// The channel code of a `|<SCNL>BMR.BNZ.AK.--` comment (station, channel, network,
/// location).
fn scnl_channel(line: &str) -> Option<&str> {
    let p = find_ci(line, "<scnl>")?;
    let scnl = line[p + 6..].split_whitespace().next()?;
    scnl.split('.').nth(1)
}

/// The number of text lines N of the header line `… (Format v01.20 with N text lines)` at
/// index `start`.
fn text_lines(file: &str, first: &str, start: usize) -> Result<usize, RecordError> {
    find_ci(first, "with")
        .filter(|_| is_block_start(first))
        .and_then(|p| first_integer(&first[p..]))
        .map(|(_, v)| v)
        .filter(|&v| v >= 1)
        .ok_or_else(|| {
            RecordError::at_line(
                file,
                start + 1,
                format!(
                    "expected a COSMOS V2 header line `… (Format v01.20 with N text lines)`, found `{}`",
                    shorten(first.trim())
                ),
            )
        })
}

/// From the integer header at index `j` on: the integer, real and comment headers are
/// skipped (the real header's time step kept), then the data line `… acceleration pts, …
/// Format=(…)`. Its index, text, NPTS, format and the time step.
fn data_header<'a>(file: &str, lines: &[&'a str], mut j: usize) -> Result<DataHeader<'a>, RecordError> {
    let l = expect(
        file,
        lines,
        j,
        "integer-header values follow",
        "`Integer-header values follow`",
    )?;
    let int_lines = line_count(file, l, j + 1)?;
    let orientation = int_orientation(lines, j + 1, leading_count(file, l, j + 1)?, int_lines, l);
    j = j.saturating_add(1).saturating_add(int_lines);
    let l = expect(
        file,
        lines,
        j,
        "real-header values follow",
        "`Real-header values follow`",
    )?;
    let n_real = leading_count(file, l, j + 1)?;
    let real_lines = line_count(file, l, j + 1)?;
    let real_format = format_of(file, l, j + 1)?;
    let dt = real_dt(file, lines, j + 1, n_real, real_lines, real_format)?;
    j = j.saturating_add(1).saturating_add(real_lines);
    let l = expect(file, lines, j, "comment line", "`Comment line(s) follow`")?;
    let n_comments = leading_count(file, l, j + 1)?;
    let comments = (j + 1).min(lines.len())..j.saturating_add(1).saturating_add(n_comments).min(lines.len());
    j = j.saturating_add(1).saturating_add(n_comments);
    let data = expect(file, lines, j, " pts", "data (`… acceleration pts, … Format=(…)`)")?;
    let npts = leading_count(file, data, j + 1)?;
    if npts == 0 {
        return Err(RecordError::at_line(file, j + 1, "NPTS = 0: no values"));
    }
    let format = format_of(file, data, j + 1)?;
    Ok(DataHeader {
        line: j,
        text: data,
        npts,
        format,
        dt,
        orientation,
        comments,
    })
}

/// The data line of a block and what it and the real header declare.
struct DataHeader<'a> {
    /// 0-based index of the data line.
    line: usize,
    /// The data line's text, as read.
    text: &'a str,
    /// The number of values the block declares (its NPTS).
    npts: usize,
    /// The layout of the values.
    format: FortranFormat,
    /// The time step of the real header, if it gives one.
    dt: Option<Stated<f64>>,
    /// The station channel orientation, integer-header value #54, if the header has it.
    orientation: Option<i64>,
    /// 0-based indices of the comment lines.
    comments: std::ops::Range<usize>,
}

/// A channel's title: the text lines 2 and 5 of its block (within its `ntext` text lines)
/// and its label, joined by `; `.
fn block_title(lines: &[&str], start: usize, ntext: usize, label: &str) -> String {
    let mut parts: Vec<String> = [start + 1, start + 4]
        .iter()
        .filter(|&&k| k < start.saturating_add(ntext))
        .filter_map(|&k| lines.get(k))
        .map(|l| collapse(l))
        .filter(|s| !s.is_empty())
        .collect();
    if !label.is_empty() {
        parts.push(label.to_string());
    }
    parts.join("; ")
}

/// The channel label of an `End of data for …` line: the text up to ` acceleration`.
fn end_label(line: &str) -> String {
    let rest = line.trim_start()[11..].trim();
    let rest = rest.strip_prefix("for").unwrap_or(rest).trim();
    let end = find_ci(rest, " acceleration").unwrap_or(rest.len());
    collapse(&rest[..end])
}

/// Value `index` (1-based) of the header of `n_values` values on `n_lines` lines from
/// `lines[first]`, laid out as `fmt`: its line's index, its byte offset and its text.
/// `None` if the header is shorter.
fn header_field<'a>(
    lines: &[&'a str],
    first: usize,
    n_values: usize,
    n_lines: usize,
    fmt: FortranFormat,
    index: usize,
) -> Option<(usize, usize, &'a str)> {
    if n_values < index {
        return None;
    }
    let k = index - 1;
    if k / fmt.count >= n_lines {
        return None;
    }
    let li = first + k / fmt.count;
    let line = lines.get(li)?;
    let a = (k % fmt.count) * fmt.width;
    Some((li, a, line.get(a..(a + fmt.width).min(line.len())).unwrap_or("")))
}

/// Integer-header value #54, the station channel orientation, from the header of `n_int`
/// values on `n_lines` lines from `lines[first]` whose count line is `count_line`; `None`
/// if it is missing, unknown or not a whole number (the reader needs it for no number).
fn int_orientation(lines: &[&str], first: usize, n_int: usize, n_lines: usize, count_line: &str) -> Option<i64> {
    let fmt = find_ci(count_line, "format").and_then(|p| FortranFormat::find(&count_line[p..]))?;
    let (_, _, field) = header_field(lines, first, n_int, n_lines, fmt, ORIENTATION_INDEX)?;
    field.trim().parse().ok()
}

/// dt \[s\] from real-header value #62 \[ms\]; the header's first line is `lines[first]`.
/// `None` if the header is shorter or the value is the unknown flag −999.
fn real_dt(
    file: &str,
    lines: &[&str],
    first: usize,
    n_real: usize,
    real_lines: usize,
    fmt: FortranFormat,
) -> Result<Option<Stated<f64>>, RecordError> {
    let Some((li, a, field)) = header_field(lines, first, n_real, real_lines, fmt, DT_INDEX) else {
        return Ok(None);
    };
    let line = lines[li];
    match fixed_field(field, fmt.decimals) {
        None => Ok(None),
        Some(Err(e)) => Err(text::number_error(
            file,
            li + 1,
            line,
            a + field.len() - field.trim_start().len(),
            field.trim(),
            e,
        )),
        Some(Ok(v)) if v == UNKNOWN => Ok(None),
        Some(Ok(v)) if v <= 0.0 => Err(RecordError::at(
            file,
            li + 1,
            text::column(line, a + field.len() - field.trim_start().len()),
            format!(
                "real-header value #62 (dt) = {} ms: the time step must be > 0",
                field.trim()
            ),
        )),
        Some(Ok(v)) => Ok(Some(Stated {
            value: v / 1000.0,
            line: li + 1,
        })),
    }
}
