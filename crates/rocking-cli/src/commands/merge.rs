//! `rocking merge DIR... --out DIR`: the shards of one sweep (`sweep --shard K/N`) into
//! one `results.csv`, byte for byte the file the unsharded sweep writes. It checks that
//! the shards come from the same spec, inputs and version, and that together they hold
//! every case exactly once.

use crate::args::MergeArgs;
use crate::error::bad;
use crate::outdir::{lock, write_atomically};
use anyhow::Result;
use rocking_io::sweep_results::{manifest_change, merge};
use serde_json::{json, Value};
use std::fs;
use std::io::Write;
use std::path::Path;

/// A shard's sweep.json and results.csv.
fn read_shard(dir: &Path) -> Result<(Value, Vec<u8>)> {
    let json = dir.join("sweep.json");
    let text = fs::read_to_string(&json).map_err(|e| {
        bad(format!(
            "{}: cannot read: {e} (is {} a sweep's folder?)",
            json.display(),
            dir.display()
        ))
    })?;
    let m: Value =
        serde_json::from_str(&text).map_err(|e| bad(format!("{}: not a sweep.json: {e}", json.display())))?;
    let results = dir.join("results.csv");
    let bytes = fs::read(&results).map_err(|e| {
        let hint = if dir.join("results.csv.partial").exists() {
            ": the shard is incomplete, complete it with --resume"
        } else {
            ""
        };
        bad(format!("{}: cannot read: {e}{hint}", results.display()))
    })?;
    Ok((m, bytes))
}

/// Merges the shards' `results.csv` into `--out` with an unsharded `sweep.json`; refuses
/// folders of another sweep and a set of shards that misses or repeats a case.
pub fn run(a: &MergeArgs) -> Result<()> {
    let mut shards = Vec::new();
    let mut first: Option<Value> = None;
    for dir in &a.dirs {
        let (m, bytes) = read_shard(dir)?;
        if let Some(f) = &first {
            if let Some(change) = manifest_change(f, &m, false) {
                return Err(bad(format!(
                    "{} is not a shard of the sweep of {}: {change}",
                    dir.display(),
                    a.dirs[0].display()
                )));
            }
        } else {
            first = Some(m);
        }
        shards.push((dir.join("results.csv").display().to_string(), bytes));
    }
    let mut m = first.expect("clap requires a folder");
    let total = m["cases"].as_u64().ok_or_else(|| bad("sweep.json: no case count"))? as usize;
    let cols: Vec<&str> = m["columns"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(Value::as_str)
        .collect();
    let header = format!("{}\n", cols.join(","));
    let merged = merge(&shards, &header, total)?;
    m["shard"] = json!("0/1");
    let _lock = lock(&a.out, "--out")?;
    let text = serde_json::to_string_pretty(&m)?;
    write_atomically(&a.out.join("sweep.json"), |w| writeln!(w, "{text}"))?;
    write_atomically(&a.out.join("results.csv"), |w| w.write_all(&merged))?;
    println!(
        "merged {} shards: {} ({total} cases)",
        a.dirs.len(),
        a.out.join("results.csv").display()
    );
    Ok(())
}
