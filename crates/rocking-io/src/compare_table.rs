//! The comparison table of `rocking compare` (the layout of the paper's Table II): its rows,
//! and the texts of `table.json` and `table.csv`.
//!
//! `table.json` is an array, one object a level: `pga_g`, the `conventional` and `rocking`
//! peaks (as in `summary.json`; the rocking pier's also with its `outcome` and
//! `overturn_time_s`) and `reduction_percent` (null where undefined, and all null at a
//! level where the rocking pier overturned). `table.csv` has one line a row and three
//! columns a level: conventional, rocking, reduction in percent (empty where undefined);
//! at a level where the rocking pier overturned its rocking cells are empty too, and the
//! last line, [`OVERTURN_ROW`], holds the time of the overturn in its rocking column.

use rocking::analysis::{Level, Peaks, Reductions};
use serde_json::{json, Value};

use crate::output::peaks_json;

/// A row of the table: one quantity of the paper's Table II.
pub struct Row {
    /// The quantity, as the table names it.
    pub label: &'static str,
    /// The value of one run.
    pub value: fn(&Peaks) -> Option<f64>,
    /// Whether the row applies to the conventional pier (θ/θcr does not).
    pub conventional: bool,
    /// The reduction, for the rows that have one.
    pub reduction: Option<fn(&Reductions) -> Option<f64>>,
}

/// The rows, in the order of the paper's Table II.
pub const ROWS: [Row; 6] = [
    Row {
        label: "deck acceleration (g)",
        value: |p| Some(p.deck_accel_g),
        conventional: true,
        reduction: Some(|r| r.deck_accel),
    },
    Row {
        label: "v_p/v_cr",
        value: |p| p.v_over_v_cr,
        conventional: true,
        reduction: Some(|r| r.v_over_v_cr),
    },
    Row {
        label: "OM/OM_cr",
        value: |p| Some(p.om_over_om_cr),
        conventional: true,
        reduction: Some(|r| r.om_over_om_cr),
    },
    Row {
        label: "θ/θcr",
        value: |p| Some(p.theta_over_theta_cr),
        conventional: false,
        reduction: None,
    },
    // The column-force rows are changes from the static force N0, not totals.
    Row {
        label: "(N_max−N0)/P_cr",
        value: |p| p.p_over_p_cr,
        conventional: true,
        reduction: Some(|r| r.p_over_p_cr),
    },
    Row {
        label: "(N0−N_min)/P_cr",
        value: |p| p.tension_over_p_cr,
        conventional: true,
        reduction: None,
    },
];

impl Row {
    /// (conventional, rocking, reduction) at one level.
    pub fn cells<O>(&self, l: &Level<O>) -> [Option<f64>; 3] {
        let c = if self.conventional {
            (self.value)(&l.conventional.summary.peaks)
        } else {
            None
        };
        let r = (self.value)(&l.rocking.summary.peaks);
        [c, r, self.reduction.and_then(|f| f(&l.reductions))]
    }
}

/// The text of `table.json` for the levels of a comparison (pretty-printed, with a final
/// line end).
pub fn table_json<O>(results: &[Level<O>]) -> String {
    let text = serde_json::to_string_pretty(&table_value(results)).expect("a JSON value prints");
    text + "\n"
}

/// The value that `table.json` holds, for callers that want it unprinted.
pub fn table_value<O>(results: &[Level<O>]) -> Value {
    Value::Array(results.iter().map(level_json).collect())
}

fn level_json<O>(l: &Level<O>) -> Value {
    let mut rocking = peaks_json(&l.rocking.summary.peaks);
    rocking["outcome"] = json!(l.rocking.summary.outcome.name());
    rocking["overturn_time_s"] = json!(l.rocking.summary.outcome.overturn_time());
    json!({
        "pga_g": l.level,
        "conventional": peaks_json(&l.conventional.summary.peaks),
        "rocking": rocking,
        "reduction_percent": {
            "deck_accel": l.reductions.deck_accel,
            "v_over_v_cr": l.reductions.v_over_v_cr,
            "om_over_om_cr": l.reductions.om_over_om_cr,
            "p_over_p_cr": l.reductions.p_over_p_cr,
        },
    })
}

/// The label of the last line of `table.csv`: the time \[s\] at which the rocking pier
/// overturned, in a level's rocking column (empty where it did not).
pub const OVERTURN_ROW: &str = "RPS overturn time (s)";

/// The time \[s\] at which the rocking pier of a level overturned, if it did.
pub fn overturned_at<O>(l: &Level<O>) -> Option<f64> {
    l.rocking.summary.outcome.overturn_time()
}

/// The RPS cell of a level where the rocking pier overturned at `t` \[s\]:
/// `overturned at 14.423 s`, in the console's table and the report's alike.
pub fn overturn_cell(t: f64) -> String {
    format!("overturned at {t:.3} s")
}

/// The rocking pier's outcome line of the comparison: `OVERTURNED at T s` (`t` \[s\]) or
/// `not overturned`.
pub fn rps_outcome(overturned_at: Option<f64>) -> String {
    match overturned_at {
        Some(t) => format!("OVERTURNED at {t:.3} s"),
        None => "not overturned".into(),
    }
}

/// The text of `table.csv` for the levels of a comparison.
pub fn table_csv<O>(results: &[Level<O>]) -> String {
    let mut csv = String::from("quantity");
    for l in results {
        let p = l.level;
        csv += &format!(",conventional_{p}g,rocking_{p}g,reduction_{p}g_percent");
    }
    csv.push('\n');
    for row in &ROWS {
        csv += row.label;
        for l in results {
            let [c, r, red] = row.cells(l);
            // An overturned pier's peaks are those of its collapse: no value to compare.
            let r = r.filter(|_| overturned_at(l).is_none());
            csv_cells(&mut csv, [c, r, red]);
        }
        csv.push('\n');
    }
    csv += OVERTURN_ROW;
    for l in results {
        csv_cells(&mut csv, [None, overturned_at(l), None]);
    }
    csv.push('\n');
    csv
}

/// Appends `,x` for each cell (`,` alone for an empty one).
fn csv_cells(csv: &mut String, cells: [Option<f64>; 3]) {
    for x in cells {
        csv.push(',');
        if let Some(x) = x {
            *csv += &x.to_string();
        }
    }
}
