//! A small reader of CSV files with named columns (a header line, then numbers), such as
//! `history.csv` or a data-acquisition export: the columns asked for, by name.
//!
//! Fields are separated by commas (spaces around them are trimmed); lines starting with
//! `#` and blank lines are skipped. A row whose field in an asked column is empty is
//! skipped (history.csv leaves fields a phase does not define empty). Every other field of
//! an asked column must be a finite number.

use std::io::BufRead;

/// What is wrong with a CSV table: one line, `FILE:LINE: message` or `FILE: message`.
/// Always bad input ([`rocking::ErrorKind::Input`]): the file given cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum TableError {
    /// A line could not be read (an I/O error, or text that is not UTF-8).
    #[error("{file}:{line}: cannot read: {message}")]
    Read {
        /// The file, as named by the caller.
        file: String,
        /// The 1-based line.
        line: usize,
        /// The reader's message.
        message: String,
    },
    /// The file holds no header line.
    #[error("{file}: empty file: expected a header line with column names")]
    Empty {
        /// The file, as named by the caller.
        file: String,
    },
    /// A column asked for is not in the header.
    #[error("{file}:{line}: no column `{column}`; the columns are {}", .columns.join(", "))]
    NoColumn {
        /// The file, as named by the caller.
        file: String,
        /// The 1-based line of the header.
        line: usize,
        /// The column asked for.
        column: String,
        /// The columns of the header.
        columns: Vec<String>,
    },
    /// A field of an asked column that is not a finite number.
    #[error("{file}:{line}: column `{column}` = `{field}`: expected a finite number")]
    NotANumber {
        /// The file, as named by the caller.
        file: String,
        /// The 1-based line.
        line: usize,
        /// The column.
        column: String,
        /// The field as written.
        field: String,
    },
}

impl rocking::Kinded for TableError {
    fn kind(&self) -> rocking::ErrorKind {
        rocking::ErrorKind::Input
    }
}

/// The columns `names` of the CSV table read from `reader`; `source` names the file in
/// errors. Each returned vector holds one column, rows in file order.
pub fn read_columns<R: BufRead>(reader: R, source: &str, names: &[&str]) -> Result<Vec<Vec<f64>>, TableError> {
    let mut lines = reader.lines().enumerate().filter_map(|(i, l)| match l {
        Ok(l) if l.trim().is_empty() || l.trim_start().starts_with('#') => None,
        other => Some((i + 1, other)),
    });
    let (hline, header) = match lines.next() {
        Some((n, Ok(h))) => (n, h),
        Some((n, Err(e))) => return Err(read_error(source, n, &e)),
        None => return Err(TableError::Empty { file: source.into() }),
    };
    let fields: Vec<&str> = header.split(',').map(str::trim).collect();
    let index: Vec<usize> = names
        .iter()
        .map(|n| {
            fields.iter().position(|f| f == n).ok_or_else(|| TableError::NoColumn {
                file: source.into(),
                line: hline,
                column: (*n).into(),
                columns: fields.iter().map(|f| (*f).to_string()).collect(),
            })
        })
        .collect::<Result<_, _>>()?;
    let mut out = vec![Vec::new(); names.len()];
    for (n, line) in lines {
        let line = line.map_err(|e| read_error(source, n, &e))?;
        let row: Vec<&str> = line.split(',').map(str::trim).collect();
        let mut values = Vec::with_capacity(index.len());
        for (&i, name) in index.iter().zip(names) {
            let f = row.get(i).copied().unwrap_or("");
            if f.is_empty() {
                break;
            }
            match f.parse::<f64>() {
                Ok(v) if v.is_finite() => values.push(v),
                _ => {
                    return Err(TableError::NotANumber {
                        file: source.into(),
                        line: n,
                        column: (*name).into(),
                        field: f.into(),
                    })
                }
            }
        }
        if values.len() == index.len() {
            for (col, v) in out.iter_mut().zip(values) {
                col.push(v);
            }
        }
    }
    Ok(out)
}

/// [`TableError::Read`] of line `line` of `file`.
fn read_error(file: &str, line: usize, e: &std::io::Error) -> TableError {
    TableError::Read {
        file: file.into(),
        line,
        message: e.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_named_columns_and_names_the_line_of_a_bad_value() {
        let text = "# a comment\nt_s, a, b\n0, 1, 2\n0.5, , 3\n1, 4, 5\n";
        let c = read_columns(text.as_bytes(), "x.csv", &["b", "t_s"]).unwrap();
        assert_eq!(c, vec![vec![2.0, 3.0, 5.0], vec![0.0, 0.5, 1.0]]);
        let c = read_columns(text.as_bytes(), "x.csv", &["t_s", "a"]).unwrap();
        assert_eq!(c[1], vec![1.0, 4.0]);
        let e = read_columns("t,a\n0,1\n1,nan\n".as_bytes(), "x.csv", &["t", "a"]).unwrap_err();
        assert_eq!(e.to_string(), "x.csv:3: column `a` = `nan`: expected a finite number");
        let e = read_columns("t,a\n".as_bytes(), "x.csv", &["t", "z"]).unwrap_err();
        assert_eq!(e.to_string(), "x.csv:1: no column `z`; the columns are t, a");
        assert!(matches!(e, TableError::NoColumn { line: 1, ref column, .. } if column == "z"));
        let e = read_columns("# only a comment\n".as_bytes(), "x.csv", &["t"]).unwrap_err();
        assert_eq!(e, TableError::Empty { file: "x.csv".into() });
        assert_eq!(rocking::Kinded::kind(&e), rocking::ErrorKind::Input);
    }
}
