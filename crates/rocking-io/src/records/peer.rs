//! PEER `.AT2`: four header lines (banner; event, date, station, component; quantity and
//! units; NPTS and DT), then the values, free-format (5E15.7 in PEER files, 8F10.5 in the
//! Peknold `elCentro.AT2`).

use super::error::RecordError;
use super::text::{self, collapse, number, number_error, shorten, tokens, units_in, value_after};
use super::{Raw, Stated};

/// The number of header lines.
const HEADER: usize = 4;

pub(crate) fn read(file: &str, lines: &[&str]) -> Result<Raw, RecordError> {
    if lines.len() < HEADER {
        return Err(RecordError::at_line(
            file,
            lines.len(),
            format!(
                "the file ends after line {}: expected the 4-line PEER AT2 header (NPTS and DT on line 4)",
                lines.len()
            ),
        ));
    }
    let quantity = lines[2].to_ascii_lowercase();
    if !quantity.contains("accel") {
        for other in ["velocity", "displacement"] {
            if quantity.contains(other) {
                return Err(RecordError::at_line(
                    file,
                    3,
                    format!(
                        "this is a {other} record (line 3 reads `{}`): expected acceleration",
                        shorten(lines[2].trim())
                    ),
                ));
            }
        }
    }
    let units = units_in(lines[2]).map(|value| Stated { value, line: 3 });
    let (npts, dt) = npts_dt(file, lines[3])?;
    let capacity = npts.map_or(0, |(n, _)| n.min(lines.len() * 10));
    let mut values = Vec::with_capacity(capacity);
    for (i, line) in lines.iter().enumerate().skip(HEADER) {
        for (off, tok) in tokens(line) {
            match number(tok) {
                Ok(v) => values.push(v),
                Err(e) => return Err(number_error(file, i + 1, line, off, tok, e)),
            }
        }
    }
    if values.is_empty() {
        return Err(RecordError::at_line(file, HEADER, "no values after the 4-line header"));
    }
    if let Some((n, col)) = npts {
        if n != values.len() {
            return Err(RecordError::at(
                file,
                HEADER,
                col,
                format!("NPTS = {n} but {} values follow the header", values.len()),
            ));
        }
    }
    let banner = lines[0].to_ascii_lowercase();
    let title_line = if banner.contains("peer") || lines[0].trim().is_empty() {
        lines[1]
    } else {
        lines[0]
    };
    let title = collapse(title_line);
    let vertical = component_vertical(title_line);
    let horizontal = title_line
        .rsplit_once(',')
        .and_then(|(_, c)| super::orientation::component_horizontal(c))
        .map(|why| format!("{why} in line 2"));
    Ok(Raw {
        values,
        dt: dt.map(|value| Stated { value, line: HEADER }),
        units,
        npts_declared: npts.map(|(n, _)| n),
        title: (!title.is_empty()).then_some(title),
        channel: None,
        channels: 1,
        channel_labels: Vec::new(),
        vertical,
        horizontal,
    })
}

/// What says a PEER record is a vertical component: the last comma-separated field of its
/// title line, the component (`…, El Centro Array #9, UP`; an azimuth such as `180` for a
/// horizontal one), read as a channel label is (`super::orientation::label_vertical`).
fn component_vertical(title_line: &str) -> Option<String> {
    let (_, component) = title_line.rsplit_once(',')?;
    let component = component.trim();
    super::orientation::label_vertical(component).map(|_| format!("component `{component}` in line 2"))
}

/// NPTS with its column, and DT \[s\].
type NptsDt = (Option<(usize, usize)>, Option<f64>);

/// NPTS (with its column) and DT \[s\] from line 4: `NPTS=   5372, DT=   .0100 SEC`,
/// `NPTS=  4000, DT= .01000 SEC`, `dt=` in lower case, or `5372    0.0100    NPTS, DT`.
fn npts_dt(file: &str, line: &str) -> Result<NptsDt, RecordError> {
    let keyed_n = value_after(line, "NPTS");
    let keyed_dt = value_after(line, "DT");
    let (n, dt) = if keyed_n.is_some() || keyed_dt.is_some() {
        (keyed_n, keyed_dt)
    } else if line.to_ascii_lowercase().contains("npts") {
        // The newer PEER form: the numbers first, then `NPTS, DT`.
        let mut t = tokens(line);
        (t.next(), t.next())
    } else {
        (None, None)
    };
    if n.is_none() && dt.is_none() {
        return Err(RecordError::at_line(
            file,
            HEADER,
            format!(
                "expected `NPTS= …, DT= … SEC` on line 4 of a PEER AT2 file, found `{}`",
                shorten(line.trim())
            ),
        ));
    }
    let n = match n {
        Some((off, tok)) => match tok.parse::<usize>() {
            Ok(n) => Some((n, text::column(line, off))),
            Err(_) => {
                return Err(RecordError::at(
                    file,
                    HEADER,
                    text::column(line, off),
                    format!("NPTS must be a whole number, found `{}`", shorten(tok)),
                ))
            }
        },
        None => None,
    };
    let dt = match dt {
        Some((off, tok)) => {
            let v = number(tok).map_err(|e| number_error(file, HEADER, line, off, tok, e))?;
            if v <= 0.0 {
                return Err(RecordError::at(
                    file,
                    HEADER,
                    text::column(line, off),
                    format!("DT = {tok} s: the time step must be > 0"),
                ));
            }
            Some(v)
        }
        None => None,
    };
    Ok((n, dt))
}
