//! A small reader of CSV files with named columns (a header line, then numbers), such as
//! `history.csv` or a data-acquisition export: the columns asked for, by name.
//!
//! Fields are separated by commas (spaces around them are trimmed); lines starting with
//! `#` and blank lines are skipped. A row whose field in an asked column is empty is
//! skipped (history.csv leaves fields a phase does not define empty). Every other field of
//! an asked column must be a finite number.

use std::io::BufRead;

/// What is wrong with a CSV table: one line, `FILE:LINE: message` or `FILE: message`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct TableError(String);

/// The columns `names` of the CSV table read from `reader`; `source` names the file in
/// errors. Each returned vector holds one column, rows in file order.
pub fn read_columns<R: BufRead>(reader: R, source: &str, names: &[&str]) -> Result<Vec<Vec<f64>>, TableError> {
    let mut lines = reader.lines().enumerate().filter_map(|(i, l)| match l {
        Ok(l) if l.trim().is_empty() || l.trim_start().starts_with('#') => None,
        other => Some((i + 1, other)),
    });
    let (hline, header) = match lines.next() {
        Some((n, Ok(h))) => (n, h),
        Some((n, Err(e))) => return Err(TableError(format!("{source}:{n}: cannot read: {e}"))),
        None => {
            return Err(TableError(format!(
                "{source}: empty file: expected a header line with column names"
            )))
        }
    };
    let fields: Vec<&str> = header.split(',').map(str::trim).collect();
    let index: Vec<usize> = names
        .iter()
        .map(|n| {
            fields.iter().position(|f| f == n).ok_or_else(|| {
                TableError(format!(
                    "{source}:{hline}: no column `{n}`; the columns are {}",
                    fields.join(", ")
                ))
            })
        })
        .collect::<Result<_, _>>()?;
    let mut out = vec![Vec::new(); names.len()];
    for (n, line) in lines {
        let line = line.map_err(|e| TableError(format!("{source}:{n}: cannot read: {e}")))?;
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
                    return Err(TableError(format!(
                        "{source}:{n}: column `{name}` = `{f}`: expected a finite number"
                    )))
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
    }
}
