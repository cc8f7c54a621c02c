//! What an `identify arx` result cannot be trusted for: a response that rocked (the
//! structure was not linear, so the ARX poles are not its modes) and an order chosen at
//! the top of the search (the criterion would have gone higher). Each warning has a code
//! (`not_linear`, `order_at_limit`) and a sentence naming what would help.

use super::identify::grid_mask;
use crate::error::bad;
use anyhow::Result;
use rocking::identify::OrderSelection;
use rocking_io::plot::csv_table::Table;
use serde_json::{json, Value};
use std::path::Path;

/// A condition the fit does not meet.
pub struct ArxWarning {
    /// `not_linear` or `order_at_limit`.
    pub code: &'static str,
    /// What was found, and what would help.
    pub message: String,
}

impl ArxWarning {
    /// `{"code": …, "message": …}`.
    pub fn json(&self) -> Value {
        json!({ "code": self.code, "message": self.message })
    }
}

/// The fraction of the sample grid's rows of the CSV file `file` (time column `time`)
/// whose `phase` is a rocking phase (`rock+`, `rock-`); `None` when the file has no
/// `phase` column (a record that is not a history.csv).
pub fn rocking_share(file: &str, time: &str) -> Result<Option<f64>> {
    let path = Path::new(file);
    let table = Table::read(path, &[time]).map_err(|e| bad(e.to_string()))?;
    if !table.header.iter().any(|h| h == "phase") {
        return Ok(None);
    }
    let mut t = Vec::with_capacity(table.rows.len());
    for row in 0..table.rows.len() {
        t.push(
            table
                .num(row, time)
                .map_err(|e| bad(e.to_string()))?
                .unwrap_or(f64::NAN),
        );
    }
    let on: Vec<usize> = grid_mask(&t)
        .iter()
        .enumerate()
        .filter_map(|(k, on)| on.then_some(k))
        .collect();
    let rocking = on
        .iter()
        .filter(|&&k| table.text(k, "phase").starts_with("rock"))
        .count();
    Ok((!on.is_empty()).then(|| rocking as f64 / on.len() as f64))
}

/// The warnings of a fit: `share` of the time rocking, and `sel`, the order search, if
/// there was one.
pub fn warnings(share: Option<f64>, sel: Option<&OrderSelection>) -> Vec<ArxWarning> {
    let mut out = Vec::new();
    if let Some(s) = share.filter(|s| *s > 0.0) {
        out.push(ArxWarning {
            code: "not_linear",
            message: format!(
                "the response rocked {:.1} % of the time: the system is not linear, and the ARX \
                 modes are not the structure's; fit a stretch where it sticks (or a fixed-base run)",
                100.0 * s
            ),
        });
    }
    if let Some(sel) = sel.filter(|s| s.chosen + 1 == s.candidates.len()) {
        out.push(ArxWarning {
            code: "order_at_limit",
            message: format!(
                "the order chosen, na = {}, is the largest searched: the criterion may want more; \
                 raise --max-order, or read the modes as a fit, not the structure's",
                sel.candidates[sel.chosen].order.na
            ),
        });
    }
    out
}
