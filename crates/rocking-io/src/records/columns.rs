//! Plain text: two columns (time, acceleration), or values only.
//!
//! Fields are separated by spaces, tabs, commas or semicolons; `#` starts a comment that
//! runs to the end of the line; blank lines are skipped.

use super::error::RecordError;
use super::text::{comment_time_unit, header_time_unit, TimeUnit, TIME_UNITS_UNDERSTOOD};
use super::text::{number, number_error, short_num, tokens, units_in, NumError};
use super::{Raw, Stated, Units};

/// The relative tolerance on the uniformity of the time column.
pub(crate) const UNIFORM_TIME_TOL: f64 = 1e-6;

/// Splits off a `#` comment: (content, comment).
fn split_comment(line: &str) -> (&str, Option<&str>) {
    match line.find('#') {
        Some(p) => (&line[..p], Some(&line[p + 1..])),
        None => (line, None),
    }
}

/// The acceleration token of a data row whose time is already taken from `toks`: an error
/// unless exactly one more token follows.
fn second_column<'a>(
    file: &str,
    lineno: usize,
    line: &str,
    content: &str,
    mut toks: impl Iterator<Item = (usize, &'a str)>,
) -> Result<(usize, &'a str), RecordError> {
    let Some((off_a, tok_a)) = toks.next() else {
        return Err(RecordError::at(
            file,
            lineno,
            super::text::column(line, content.trim_end().len()),
            "expected 2 columns (time, acceleration), found 1",
        ));
    };
    if let Some((off_x, _)) = toks.next() {
        let n = 3 + toks.count();
        return Err(RecordError::at(
            file,
            lineno,
            super::text::column(line, off_x),
            format!("expected 2 columns (time, acceleration), found {n}"),
        ));
    }
    Ok((off_a, tok_a))
}

/// The time column of a two-column file as it is read, in its own unit: it must increase
/// with a uniform step.
#[derive(Default)]
struct TimeColumn {
    /// (line, time) of the first row.
    first: Option<(usize, f64)>,
    /// The step between the first two rows, in `unit`.
    step: Option<f64>,
    /// (line, time) of the previous row.
    prev: (usize, f64),
    /// The unit of the times.
    unit: TimeUnit,
}

impl TimeColumn {
    /// Takes the time `t` of data row `row` at line `lineno`, column `col`; an error if it
    /// does not increase or departs from the first step by more than 1e-6 relative.
    fn push(&mut self, file: &str, lineno: usize, col: usize, row: usize, t: f64) -> Result<(), RecordError> {
        if self.first.is_none() {
            self.first = Some((lineno, t));
        } else {
            let (prev_line, prev_t) = self.prev;
            let h = t - prev_t;
            if h <= 0.0 {
                let u = self.unit.symbol();
                let message = format!(
                    "row {row}: time {} {u} does not increase (the row before, line {prev_line}, is at {} {u})",
                    short_num(t),
                    short_num(prev_t)
                );
                return Err(RecordError::at(file, lineno, col, message));
            }
            match self.step {
                None => self.step = Some(h),
                Some(dt) => {
                    let slack = UNIFORM_TIME_TOL * dt + 8.0 * f64::EPSILON * t.abs().max(prev_t.abs());
                    if (h - dt).abs() > slack {
                        let u = self.unit.symbol();
                        let message = format!(
                            "row {row}: time step {} {u} differs from the first, {} {u}, by more than 1e-6 relative: expected a uniform time column",
                            short_num(h),
                            short_num(dt)
                        );
                        return Err(RecordError::at(file, lineno, col, message));
                    }
                }
            }
        }
        self.prev = (lineno, t);
        Ok(())
    }
}

/// What the lines before the first data row state: the header line, the title, the units
/// of the values and the unit of the time column.
#[derive(Default)]
struct Preamble {
    /// The header line (1-based), if there is one.
    header: Option<usize>,
    /// The first comment, collapsed.
    title: Option<String>,
    /// The units of the values, from a comment or the header.
    units: Option<Stated<Units>>,
    /// The unit of the time column, from the header or (before the data) a comment.
    time_unit: Option<TimeUnit>,
}

impl Preamble {
    /// Takes the comment `c` of line `lineno`; `before_data` when no data row came yet.
    fn comment(&mut self, c: &str, lineno: usize, before_data: bool) {
        if self.title.is_none() && !c.trim().is_empty() {
            self.title = Some(super::text::collapse(c));
        }
        if self.units.is_none() {
            self.units = units_in(c).map(|value| Stated { value, line: lineno });
        }
        if before_data && self.time_unit.is_none() {
            self.time_unit = comment_time_unit(c);
        }
    }

    /// Takes the header line `content` (without its comment) at line `lineno`; an error if
    /// its time column names a unit that is not understood.
    fn header(&mut self, file: &str, content: &str, lineno: usize) -> Result<(), RecordError> {
        self.header = Some(lineno);
        if self.units.is_none() {
            self.units = units_in(content).map(|value| Stated { value, line: lineno });
        }
        match header_time_unit(content) {
            Ok(Some(u)) => self.time_unit = Some(u),
            Ok(None) => {}
            Err(u) => {
                return Err(RecordError::at_line(
                    file,
                    lineno,
                    format!(
                        "the time column's unit `{u}` is not understood: expected {TIME_UNITS_UNDERSTOOD} (a header without a unit means seconds)"
                    ),
                ))
            }
        }
        Ok(())
    }
}

/// Two columns: time and acceleration. The time is in seconds, or in the unit the header
/// line (or a comment before the data) names for it: `time (ms),acc (g)`. One header line
/// (text in the first field) is allowed before the data. `dt_given` says whether the
/// caller gives the time step, which lets a single row through.
pub(crate) fn read_two_column(file: &str, lines: &[&str], dt_given: bool) -> Result<Raw, RecordError> {
    let mut values = Vec::with_capacity(lines.len());
    let mut pre = Preamble::default();
    let mut time = TimeColumn::default();
    for (i, line) in lines.iter().enumerate() {
        let lineno = i + 1;
        let (content, comment) = split_comment(line);
        if let Some(c) = comment {
            pre.comment(c, lineno, time.first.is_none());
        }
        let mut toks = tokens(content);
        let Some((off_t, tok_t)) = toks.next() else {
            continue;
        };
        let t = match number(tok_t) {
            Ok(t) => t,
            Err(NumError::NotANumber) if time.first.is_none() && pre.header.is_none() => {
                pre.header(file, content, lineno)?;
                continue;
            }
            Err(e) => return Err(number_error(file, lineno, line, off_t, tok_t, e)),
        };
        let (off_a, tok_a) = second_column(file, lineno, line, content, toks)?;
        let a = number(tok_a).map_err(|e| number_error(file, lineno, line, off_a, tok_a, e))?;
        let row = values.len() + 1;
        let col_t = super::text::column(line, off_t);
        time.unit = pre.time_unit.unwrap_or_default();
        time.push(file, lineno, col_t, row, t)?;
        values.push(a);
    }
    let dt = time_step(file, lines.len(), &time, pre.header, values.len(), dt_given)?;
    Ok(Raw {
        values,
        dt,
        units: pre.units,
        npts_declared: None,
        title: pre.title,
        channel: None,
        channels: 1,
        channel_labels: Vec::new(),
        vertical: None,
        horizontal: None,
    })
}

/// The time step \[s\] of a time column of `n` rows: its mean step in seconds; `None` for a
/// single row when the caller gives the step, an error without one or without rows.
fn time_step(
    file: &str,
    last: usize,
    time: &TimeColumn,
    header: Option<usize>,
    n: usize,
    dt_given: bool,
) -> Result<Option<Stated<f64>>, RecordError> {
    let Some((first_line, t0)) = time.first else {
        return Err(match header {
            Some(h) => RecordError::at_line(file, h, "no data rows after the header line"),
            None => RecordError::at_line(file, last, "no data rows (time, acceleration)"),
        });
    };
    if n >= 2 {
        return Ok(Some(Stated {
            // The mean step, rounded to 12 significant digits so that 0.005 reads as 0.005
            // and not one unit in the last place below it.
            value: round_sig12((time.prev.1 - t0) / (n - 1) as f64 * time.unit.seconds()),
            line: first_line,
        }));
    }
    if dt_given {
        return Ok(None);
    }
    Err(RecordError::at_line(
        file,
        first_line,
        "a single data row: two rows are needed to find the time step (or give --dt-record SECONDS)",
    ))
}

fn round_sig12(x: f64) -> f64 {
    format!("{x:.11e}").parse().unwrap_or(x)
}

/// Values only: one column, or a table whose column `column` (1-based) is taken. Every row
/// has the same number of fields; a table of several columns needs `column`. `dt_given`
/// says whether the caller gives the time step: without it, a first column that does not
/// increase is reported as a time column that does not increase.
pub(crate) fn read_values(
    file: &str,
    lines: &[&str],
    column: Option<usize>,
    dt_given: bool,
) -> Result<Raw, RecordError> {
    let mut rows: Vec<(usize, Vec<f64>)> = Vec::with_capacity(lines.len());
    for (i, line) in lines.iter().enumerate() {
        let (content, _) = split_comment(line);
        let mut row = Vec::new();
        for (off, tok) in tokens(content) {
            match number(tok) {
                Ok(v) => row.push(v),
                Err(e) => return Err(number_error(file, i + 1, line, off, tok, e)),
            }
        }
        if !row.is_empty() {
            rows.push((i + 1, row));
        }
    }
    let Some((first_line, first)) = rows.first() else {
        return Err(RecordError::at_line(file, lines.len(), "no values"));
    };
    let width = first.len();
    if let Some((l, r)) = rows.iter().find(|(_, r)| r.len() != width) {
        return Err(RecordError::at_line(
            file,
            *l,
            format!(
                "{} values on this row but {width} on line {first_line}: a values file has the same number of columns on every row",
                r.len()
            ),
        ));
    }
    let col = match column {
        Some(c) if c > width => {
            return Err(RecordError::new(
                file,
                format!("column {c} does not exist: the rows have {width} values"),
            ))
        }
        Some(c) => c - 1,
        None if width == 1 => 0,
        None => return Err(several_columns(file, &rows, width, dt_given)),
    };
    Ok(Raw {
        values: rows.iter().map(|(_, r)| r[col]).collect(),
        channels: 1,
        ..Raw::default()
    })
}

/// The error for a table of values without `--column`.
fn several_columns(file: &str, rows: &[(usize, Vec<f64>)], width: usize, dt_given: bool) -> RecordError {
    if !dt_given {
        if let Some(w) = rows.windows(2).find(|w| w[1].1[0] <= w[0].1[0]) {
            return RecordError::at_line(
                file,
                w[1].0,
                format!(
                    "the first column, read as time, does not increase: {} s on line {}, then {} s: expected a time column that increases (or give --dt-record S and --column N for a table of values)",
                    short_num(w[0].1[0]),
                    w[0].0,
                    short_num(w[1].1[0])
                ),
            );
        }
    }
    RecordError::new(
        file,
        format!("{width} values on every row: give --column N (1 to {width}) to choose the acceleration column"),
    )
}
