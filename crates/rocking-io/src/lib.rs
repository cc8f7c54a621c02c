//! # rocking-io
//!
//! Files for `rocking`: model files (TOML) and presets, ground-motion records, and the
//! CSV/JSON writers of results. Readers work on any `BufRead`, writers on any `Write`;
//! only the command-line program opens paths.

pub mod compare_table;
pub mod decimal;
pub mod history_columns;
pub mod model_file;
pub mod model_writer;
pub mod output;
pub mod plot;
pub mod presets;
pub mod record_info;
pub mod records;
pub mod report;
pub mod results;
pub mod sweep_model;
pub mod sweep_results;
pub mod sweep_spec;
pub mod table;
