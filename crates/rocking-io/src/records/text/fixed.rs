//! Fixed-width blocks of numbers (COSMOS, CSMIP): a channel's values read field by field,
//! with the declared count checked at both ends.

use super::super::error::RecordError;
use super::{column, number, number_error, FortranFormat, NumError};

/// One channel's block of fixed-width values (COSMOS, CSMIP): `npts` values laid out as
/// `format` (`format.count` fields of `format.width` characters a line, the last line short)
/// on the lines after the one that declares NPTS.
pub(crate) struct FixedBlock<'a> {
    /// The file's name, for messages.
    pub(crate) file: &'a str,
    /// The file's lines.
    pub(crate) lines: &'a [&'a str],
    /// 0-based index of the line that declares NPTS; the values start on the next line.
    pub(crate) data_line: usize,
    /// The declared number of values.
    pub(crate) npts: usize,
    /// The layout of a line of values.
    pub(crate) format: FortranFormat,
    /// Whether a line starts another section (a header, a block end), which must not come
    /// before `npts` values.
    pub(crate) is_section: fn(&str) -> bool,
}

impl FixedBlock<'_> {
    /// The values, and the 1-based line of the declaration. Errors name the line and column
    /// of a bad field, or the declaration when the values are too few or too many.
    pub(crate) fn read(&self) -> Result<(Vec<f64>, usize), RecordError> {
        let cap = self.npts.min(self.lines.len().saturating_mul(self.format.count));
        let mut values = Vec::with_capacity(cap);
        let next = self.read_values(&mut values)?;
        if let Some(l) = self.lines.get(next) {
            if !l.trim().is_empty() && !(self.is_section)(l) {
                return Err(self.at_line(
                    next + 1,
                    format!("NPTS = {} (line {}) but more values follow", self.npts, self.decl()),
                ));
            }
        }
        Ok((values, self.decl()))
    }

    /// The 1-based line that declares NPTS.
    fn decl(&self) -> usize {
        self.data_line + 1
    }

    fn at_line(&self, lineno: usize, message: String) -> RecordError {
        RecordError::at_line(self.file, lineno, message)
    }

    /// Reads the `npts` values into `out`; returns the index of the line after the last
    /// one read.
    fn read_values(&self, out: &mut Vec<f64>) -> Result<usize, RecordError> {
        let (npts, decl) = (self.npts, self.decl());
        let mut i = self.data_line + 1;
        let mut count = 0;
        while count < npts {
            let Some(line) = self.lines.get(i) else {
                let end = self.lines.len();
                return Err(self.at_line(
                    decl,
                    format!("NPTS = {npts} but only {count} values follow (the file ends at line {end})"),
                ));
            };
            if (self.is_section)(line) {
                return Err(self.at_line(
                    decl,
                    format!(
                        "NPTS = {npts} but only {count} values follow (line {} ends the data)",
                        i + 1
                    ),
                ));
            }
            let want = self.format.count.min(npts - count);
            self.read_line(i, count, want, out)?;
            count += want;
            i += 1;
        }
        Ok(i)
    }

    /// Reads the `want` fields of line index `i` (after `count` values) into `out`, and
    /// checks that nothing but blanks follows them.
    fn read_line(&self, i: usize, count: usize, want: usize, out: &mut Vec<f64>) -> Result<(), RecordError> {
        let (line, fmt, w) = (self.lines[i], self.format, self.format.width);
        let len = line.len();
        for k in 0..want {
            let a = k * w;
            let field = if a < len {
                line.get(a..(a + w).min(len))
            } else {
                Some("")
            };
            let Some(field) = field else {
                let message = format!("expected a number in columns {}-{} (format {fmt})", a + 1, a + w);
                return Err(RecordError::at(self.file, i + 1, column(line, a), message));
            };
            match fixed_field(field, fmt.decimals) {
                Some(Ok(v)) => out.push(v),
                Some(Err(e)) => {
                    let lead = field.len() - field.trim_start().len();
                    return Err(number_error(self.file, i + 1, line, a + lead, field.trim(), e));
                }
                None => return Err(self.short_line(i, count + k, k, want)),
            }
        }
        let end = (want * w).min(len);
        if line.get(end..).is_some_and(|r| r.trim().is_empty()) {
            return Ok(());
        }
        let message = if want < fmt.count {
            format!("NPTS = {} (line {}) but more values follow", self.npts, self.decl())
        } else {
            format!("unexpected text after {want} values of {w} characters (format {fmt})")
        };
        Err(RecordError::at(self.file, i + 1, column(line, end), message))
    }

    /// The error for a blank field `k` of line index `i` after `read` values in all: a short
    /// last line means too few values; a short line in the middle is a broken layout.
    fn short_line(&self, i: usize, read: usize, k: usize, want: usize) -> RecordError {
        let last = match self.lines.get(i + 1) {
            None => true,
            Some(l) => (self.is_section)(l) || l.trim().is_empty(),
        };
        let (line, fmt) = (self.lines[i], self.format);
        if last {
            self.at_line(
                self.decl(),
                format!("NPTS = {} but only {read} values follow (to line {})", self.npts, i + 1),
            )
        } else {
            let col = column(line, (k * fmt.width).min(line.len()));
            let message = format!(
                "expected {want} values of {} characters on this line (format {fmt}), found {k}",
                fmt.width
            );
            RecordError::at(self.file, i + 1, col, message)
        }
    }
}

/// The error for a channel number past the last.
pub(crate) fn no_such_channel(file: &str, channel: usize, total: usize) -> RecordError {
    RecordError::new(
        file,
        format!(
            "channel {channel} does not exist: the file has {total} channel{}",
            if total == 1 { "" } else { "s" }
        ),
    )
}

/// The value of a fixed-width Fortran field (already cut to its width); `None` if blank.
/// A field without a decimal point or exponent gets `decimals` implied digits, as Fortran
/// reads `F10.3` from `     12345` as 12.345.
#[inline]
pub(crate) fn fixed_field(field: &str, decimals: u32) -> Option<Result<f64, NumError>> {
    let t = field.trim();
    if t.is_empty() {
        return None;
    }
    let plain = t.bytes().all(|c| c.is_ascii_digit() || c == b'-' || c == b'+');
    Some(match number(t) {
        Ok(v) if plain && decimals > 0 => Ok(v / 10f64.powi(decimals as i32)),
        other => other,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_fields() {
        assert_eq!(fixed_field("  -.001239", 6), Some(Ok(-0.001239)));
        assert_eq!(fixed_field("     12345", 3), Some(Ok(12.345)));
        assert_eq!(fixed_field("          ", 3), None);
    }
}
