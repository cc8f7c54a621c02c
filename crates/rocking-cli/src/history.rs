//! What goes into `history.csv`: every N-th grid row, the columns chosen.

use crate::error::bad;
use anyhow::Result;
use clap::Args;
use rocking::analysis::EveryNth;
use rocking_io::history_columns::{parse_columns, Column, ALL};
use rocking_io::output::CsvObserver;
use std::fs::File;
use std::io::BufWriter;

/// The history writer of a run into files.
pub type Csv = EveryNth<CsvObserver<BufWriter<File>, BufWriter<File>>>;

/// Options of `history.csv`.
#[derive(Debug, Args, Clone, Default)]
pub struct HistoryArgs {
    /// Write every N-th grid row of history.csv (the rows at events and the last row always).
    #[arg(long, value_name = "N")]
    pub history_every: Option<u64>,
    /// The columns of history.csv, comma-separated names of its header (default: all; t_s is always kept).
    #[arg(long, value_name = "a,b,...")]
    pub history_columns: Option<String>,
}

/// The history options, checked.
#[derive(Debug, Clone)]
pub struct HistoryPlan {
    pub every: u64,
    pub columns: Vec<Column>,
}

impl HistoryArgs {
    /// Checks the options: N ≥ 1, every name a column of history.csv.
    pub fn plan(&self) -> Result<HistoryPlan> {
        let every = self.history_every.unwrap_or(1);
        if every == 0 {
            return Err(bad("--history-every 0: expected a whole number >= 1"));
        }
        let columns = match &self.history_columns {
            None => ALL.to_vec(),
            Some(list) => with_time(parse_columns(list).map_err(|e| bad(format!("--history-columns: {e}")))?),
        };
        Ok(HistoryPlan { every, columns })
    }
}

/// `columns` with `t_s` first when it is not among them: every reader of history.csv (the
/// figures, the report, `identify`) needs the time.
fn with_time(mut columns: Vec<Column>) -> Vec<Column> {
    if !columns.contains(&Column::Time) {
        columns.insert(0, Column::Time);
    }
    columns
}

impl HistoryPlan {
    /// Bytes of one row, about (a number takes up to 22 characters and a comma; 16 on
    /// average, 18 with the separator, measured on a long harmonic run).
    pub fn row_bytes(&self) -> f64 {
        18.0 * self.columns.len() as f64
    }

    /// The observer writing `history` and `events`.
    pub fn observer(&self, history: File, events: File, g: f64) -> Csv {
        let csv = CsvObserver::with_columns(BufWriter::new(history), BufWriter::new(events), g, self.columns.clone());
        EveryNth::new(csv, self.every)
    }
}
