//! A small CSV table read for a figure: its header checked against the columns the figure
//! needs, its fields as text, numbers read on demand (an empty field is no value).

use std::path::{Path, PathBuf};

use crate::results::ResultsError;

/// A CSV table: its header and rows, as text.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The file it was read from.
    pub path: PathBuf,
    /// The column names.
    pub header: Vec<String>,
    /// The rows, each as long as the header.
    pub rows: Vec<Vec<String>>,
}

fn error(path: &Path, line: Option<u64>, message: String) -> ResultsError {
    ResultsError {
        file: path.to_path_buf(),
        line,
        message,
    }
}

impl Table {
    /// Reads `path`; bad input when a column of `needed` is missing or a row is short.
    pub fn read(path: &Path, needed: &[&str]) -> Result<Table, ResultsError> {
        let mut r = csv::ReaderBuilder::new()
            .has_headers(true)
            .from_path(path)
            .map_err(|e| error(path, None, format!("cannot be read ({e})")))?;
        let header: Vec<String> = r
            .headers()
            .map_err(|e| error(path, Some(1), e.to_string()))?
            .iter()
            .map(str::to_string)
            .collect();
        if let Some(missing) = needed.iter().find(|n| !header.iter().any(|h| h == *n)) {
            return Err(error(
                path,
                Some(1),
                format!("no column `{missing}` (expected {})", needed.join(",")),
            ));
        }
        let mut rows = Vec::new();
        for (i, rec) in r.records().enumerate() {
            let rec = rec.map_err(|e| error(path, Some(i as u64 + 2), e.to_string()))?;
            rows.push(rec.iter().map(str::to_string).collect());
        }
        Ok(Table {
            path: path.to_path_buf(),
            header,
            rows,
        })
    }

    /// The field of column `name` in row `row` as a number; `None` when empty; bad input
    /// naming the line when it is not a number.
    pub fn num(&self, row: usize, name: &str) -> Result<Option<f64>, ResultsError> {
        let col = self
            .header
            .iter()
            .position(|h| h == name)
            .expect("a column checked by read");
        let s = self.rows[row].get(col).map_or("", |s| s.trim());
        if s.is_empty() {
            return Ok(None);
        }
        s.parse().map(Some).map_err(|_| {
            error(
                &self.path,
                Some(row as u64 + 2),
                format!("`{name}` = `{s}`: expected a number"),
            )
        })
    }

    /// The text of column `name` in row `row`.
    pub fn text(&self, row: usize, name: &str) -> &str {
        let col = self
            .header
            .iter()
            .position(|h| h == name)
            .expect("a column checked by read");
        self.rows[row].get(col).map_or("", |s| s.as_str())
    }
}

/// The smallest and largest of `values`, widened when they are equal; `None` if there is
/// no finite value.
pub fn range(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !lo.is_finite() {
        return None;
    }
    if hi > lo {
        Some((lo, hi))
    } else {
        let d = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        Some((lo - d, hi + d))
    }
}
