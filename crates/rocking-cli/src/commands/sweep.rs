//! `rocking sweep SPEC.toml`: every case of a grid, in parallel, one row each in
//! `DIR/results.csv`, appended in case order and flushed as each case is done, so that a
//! sweep killed at any moment is completed by `--resume` without repeating or losing a
//! case.
//!
//! While it runs the rows go to `results.csv.partial`, renamed `results.csv` once every
//! case of the shard is in it. `sweep.json` (the spec, the version, the count, the
//! shard, the inputs' hashes, the channel read of each multi-channel record) is written
//! first; `--resume` refuses to go on when it differs from this run's.

use super::sweep_plan::Plan;
use crate::args::SweepArgs;
use crate::error::bad;
use crate::outdir::{lock, partial_name, write_atomically};
use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rocking::analysis::{sweep_in_order, Shard};
use rocking_io::sweep_results::{columns, header, manifest, manifest_change, read_prefix};
use serde_json::Value;
use std::fs::{self, File, OpenOptions};
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

/// The program's version, recorded in sweep.json.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// Runs the spec's cases (this shard's, those not yet done with `--resume`) in parallel into
/// `DIR/results.csv`, or lists them with `--list`.
pub fn run(a: &SweepArgs) -> Result<()> {
    let plan = Plan::load(&a.spec)?;
    let shard = a.shard.unwrap_or(Shard::ALL);
    let total = plan.spec.count();
    if a.list {
        return list(&plan, shard);
    }
    let out = a.out.clone().unwrap_or_else(|| default_out(&a.spec));
    let mut manifest = manifest(&plan.spec, VERSION, (shard.index, shard.count), &plan.inputs);
    let _lock = lock(&out, "--out")?;
    manifest["record_channels"] = plan.channels.iter().map(|c| c.json()).collect();
    let Some(mut start) = prepare(&out, &manifest, &plan, shard, a.resume)? else {
        return Ok(());
    };
    let cases: Vec<usize> = shard.cases(total).skip(start.done).collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.threads.map_or(0, usize::from))
        .build()
        .context("cannot start the threads")?;
    eprintln!(
        "sweep {}: {} cases{}, {} to run on {} threads, into {}",
        plan.spec.source,
        total,
        if shard.count > 1 {
            format!(" (shard {}/{}: {})", shard.index, shard.count, shard.len(total))
        } else {
            String::new()
        },
        cases.len(),
        pool.current_num_threads(),
        out.display()
    );
    warn_if_coarse(&plan);
    let bar = progress(shard.len(total) as u64, start.done as u64);
    let partial = partial_name(&out.join("results.csv"));
    let written = sweep_in_order(
        &pool,
        cases.len(),
        |k| plan.row(cases[k]),
        |_, (line, failed)| {
            start.file.write_all(line.as_bytes())?;
            start.errors += usize::from(failed);
            bar.inc(1);
            Ok::<(), std::io::Error>(())
        },
    );
    bar.finish_and_clear();
    written.with_context(|| {
        format!(
            "cannot write {} (run again with --resume to complete it)",
            partial.display()
        )
    })?;
    start
        .file
        .sync_all()
        .with_context(|| format!("cannot write {}", partial.display()))?;
    let results = out.join("results.csv");
    fs::rename(&partial, &results).with_context(|| format!("cannot write {}", results.display()))?;
    finish(&results, shard.len(total), start.errors)
}

/// One warning for the model variants whose given dt is coarse for their fastest mode,
/// one for those whose given dt skips samples of a record.
fn warn_if_coarse(plan: &Plan) {
    let v = &plan.variants;
    if let (n, Some((kind, dt, hz))) = v.coarse {
        eprintln!(
            "warning: the given dt is coarse (ω·dt > 0.5) for the fastest mode of {n} of {} model variants, e.g. the {} one (dt = {dt} s, {hz:.1} Hz); leave dt out for an automatic step",
            v.count,
            kind.name(),
        );
    }
    if let (n, Some(w)) = &v.skips {
        let more = if *n > 1 {
            format!(" (and {} more variant and motion pairs)", n - 1)
        } else {
            String::new()
        };
        eprintln!("{w}{more}");
    }
}

/// What the run found, and exit status 1 if a case failed.
fn finish(results: &Path, count: usize, errors: usize) -> Result<()> {
    println!("wrote {} ({count} cases)", results.display());
    if errors > 0 {
        anyhow::bail!(
            "{errors} of {count} cases failed: their rows in {} have outcome = error and the message",
            results.display()
        );
    }
    Ok(())
}

/// `sweep.toml` → `sweep/` beside the current folder.
fn default_out(spec: &Path) -> PathBuf {
    PathBuf::from(
        spec.file_stem()
            .map_or_else(|| "sweep".into(), |s| s.to_string_lossy().into_owned()),
    )
}

fn progress(len: u64, done: u64) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} cases, {per_sec}, ETA {eta}").expect("a valid template"),
    );
    bar.set_position(done);
    bar
}

/// The results file open for appending, and how much is already in it.
struct Start {
    file: File,
    done: usize,
    errors: usize,
}

/// Readies `out`: a fresh sweep, or the rest of one already begun (`resume`). `None`
/// when there is nothing left to do.
fn prepare(out: &Path, manifest: &Value, plan: &Plan, shard: Shard, resume: bool) -> Result<Option<Start>> {
    let results = out.join("results.csv");
    let partial = partial_name(&results);
    let json = out.join("sweep.json");
    let begun = json.exists() || partial.exists() || results.exists();
    if begun && !resume {
        return Err(bad(format!(
            "{} holds a sweep already: add --resume to complete it, or choose another --out",
            out.display()
        )));
    }
    if begun {
        check_manifest(&json, manifest)?;
        if results.exists() {
            println!("{} is complete: nothing to resume", results.display());
            return Ok(None);
        }
    }
    fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let text = serde_json::to_string_pretty(manifest)?;
    write_atomically(&json, |w| writeln!(w, "{text}"))?;
    let head = header(&plan.spec);
    if !partial.exists() {
        fs::write(&partial, &head).with_context(|| format!("cannot write {}", partial.display()))?;
    }
    let bytes = fs::read(&partial).with_context(|| format!("cannot read {}", partial.display()))?;
    let total = plan.spec.count();
    let name = partial.display().to_string();
    let prefix = read_prefix(&bytes, &name, &head, shard.cases(total))?;
    // Cut the file after its last complete row (a torn line, or a torn header, goes).
    let keep = prefix.len;
    let mut file = OpenOptions::new()
        .append(true)
        .open(&partial)
        .and_then(|f| f.set_len(keep as u64).map(|()| f))
        .with_context(|| format!("cannot write {}", partial.display()))?;
    if keep == 0 {
        file.write_all(head.as_bytes())
            .with_context(|| format!("cannot write {}", partial.display()))?;
    }
    if resume && begun {
        let redo = if prefix.torn { ", its torn last line redone" } else { "" };
        eprintln!(
            "resuming: {} of {} cases already done{redo}",
            prefix.rows,
            shard.len(total)
        );
    }
    let errors = count_errors(&bytes[..keep], &plan.spec);
    Ok(Some(Start {
        file,
        done: prefix.rows,
        errors,
    }))
}

/// Refuses to resume a sweep of another spec, inputs or version.
fn check_manifest(json: &Path, manifest: &Value) -> Result<()> {
    let Ok(text) = fs::read_to_string(json) else {
        return Err(bad(format!(
            "{}: missing or unreadable: cannot tell which sweep this is",
            json.display()
        )));
    };
    let old: Value =
        serde_json::from_str(&text).map_err(|e| bad(format!("{}: not a sweep.json: {e}", json.display())))?;
    if let Some(change) = manifest_change(&old, manifest, true) {
        return Err(bad(format!(
            "--resume refused: {} is another sweep: {change}; start it afresh in another --out",
            json.parent().unwrap_or(Path::new(".")).display()
        )));
    }
    Ok(())
}

/// The rows with outcome = error in the complete rows `bytes`.
fn count_errors(bytes: &[u8], spec: &rocking_io::sweep_spec::SweepSpec) -> usize {
    let Some(col) = columns(spec).iter().position(|c| c == "outcome") else {
        return 0;
    };
    csv::ReaderBuilder::new()
        .from_reader(bytes)
        .byte_records()
        .filter_map(|r| r.ok())
        .filter(|r| r.get(col) == Some(b"error".as_slice()))
        .count()
}

/// `--list`: the cases of the shard and their motion columns, without running them.
fn list(plan: &Plan, shard: Shard) -> Result<()> {
    let total = plan.spec.count();
    let cols = columns(&plan.spec);
    let upto = cols.iter().position(|c| c == "dt_s").expect("a dt_s column") + 1;
    let mut out = std::io::stdout().lock();
    let mut emit = |line: String| -> bool { out.write_all(line.as_bytes()).is_ok() };
    if !emit(format!("{}\n", cols[..upto].join(","))) {
        return Ok(());
    }
    for n in shard.cases(total) {
        let case = plan.spec.case(n);
        let sys = plan.system(&case).map_err(anyhow::Error::msg)?;
        let row = rocking_io::sweep_results::row(&plan.spec, &case, plan.played(&case, &sys), Err(""));
        let fields: Vec<&str> = split_fields(&row, upto);
        if !emit(format!("{}\n", fields.join(","))) {
            return Ok(());
        }
    }
    eprintln!(
        "{} cases{}",
        shard.len(total),
        if shard.count > 1 {
            format!(" in shard {}/{} of {total}", shard.index, shard.count)
        } else {
            String::new()
        }
    );
    Ok(())
}

/// The first `n` fields of a CSV row as written (quoted fields kept quoted).
fn split_fields(row: &str, n: usize) -> Vec<&str> {
    let mut out = Vec::new();
    let (mut start, mut quoted) = (0, false);
    for (i, c) in row.char_indices() {
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => {
                out.push(&row[start..i]);
                start = i + 1;
                if out.len() == n {
                    return out;
                }
            }
            _ => {}
        }
    }
    out.push(row[start..].trim_end());
    out.truncate(n);
    out
}
