//! Output folders: files written as `NAME.partial` and renamed when complete, removed when
//! the program is stopped by SIGINT or SIGTERM, stale ones removed by the next run, and the
//! files of an earlier run replaced.
//!
//! Every partial file in the making is registered here. A signal handler, installed with
//! the first, removes them all and ends the program with status 130; renaming a partial
//! file takes the same lock, so a file is either complete under its final name or gone.

use anyhow::{Context, Result};
use std::fs::{self, File};
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, Once};

/// The files a run of `simulate` or `compare` writes into its folder.
pub const RUN_FILES: [&str; 5] = ["history.csv", "events.csv", "summary.json", "table.csv", "table.json"];
/// The sub-folders of a `compare` level.
const TWIN_DIRS: [&str; 2] = ["conventional", "rocking"];

/// Partial files in the making.
static PARTIALS: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Exit status after SIGINT or SIGTERM (128 + SIGINT, as shells report an interrupt).
const INTERRUPTED: i32 = 130;

/// Installs the handler of SIGINT and SIGTERM, once, when the first partial file is made:
/// remove the partial files, then exit 130. A run that writes no file keeps the default
/// handling (and starts no thread for the handler).
fn catch_signals() {
    static ONCE: Once = Once::new();
    ONCE.call_once(install_handler);
}

fn install_handler() {
    let _ = ctrlc::set_handler(|| {
        let mut list = PARTIALS.lock().unwrap_or_else(|e| e.into_inner());
        let n = list.len();
        for p in list.drain(..) {
            let _ = fs::remove_file(p);
        }
        if n > 0 {
            eprintln!("interrupted: removed {n} unfinished file(s)");
        } else {
            eprintln!("interrupted");
        }
        std::process::exit(INTERRUPTED);
    });
}

/// `path` with `.partial` appended.
pub fn partial_name(path: &Path) -> PathBuf {
    let mut s = path.as_os_str().to_owned();
    s.push(".partial");
    PathBuf::from(s)
}

fn lock() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    PARTIALS.lock().unwrap_or_else(|e| e.into_inner())
}

/// Creates `path.partial` and registers it.
pub fn create_partial(path: &Path) -> Result<File> {
    catch_signals();
    let p = partial_name(path);
    let mut list = lock();
    let f = File::create(&p).with_context(|| format!("cannot write {}", p.display()))?;
    list.push(p);
    Ok(f)
}

/// Renames `path.partial` to `path`.
pub fn commit(path: &Path) -> Result<()> {
    let p = partial_name(path);
    let mut list = lock();
    fs::rename(&p, path).with_context(|| format!("cannot write {}", path.display()))?;
    list.retain(|q| q != &p);
    Ok(())
}

/// Removes `path.partial` (after a failure).
pub fn discard(path: &Path) {
    let p = partial_name(path);
    let mut list = lock();
    let _ = fs::remove_file(&p);
    list.retain(|q| q != &p);
}

/// Flushes and syncs a partial file written through a buffer, before its [`commit`]. The
/// one way of writing a file: [`create_partial`], write, `close`, [`commit`] (or
/// [`discard`] on failure); [`write_atomically`] does all four for a file written at once.
pub fn close(w: BufWriter<File>) -> Result<()> {
    w.into_inner().map_err(|e| e.into_error())?.sync_all()?;
    Ok(())
}

/// Writes `path` through `path.partial`, renamed only once complete.
pub fn write_atomically(path: &Path, f: impl FnOnce(&mut BufWriter<File>) -> std::io::Result<()>) -> Result<()> {
    let result = (|| -> Result<()> {
        let mut w = BufWriter::new(create_partial(path)?);
        f(&mut w)?;
        close(w)?;
        commit(path)
    })();
    if let Err(e) = result {
        discard(path);
        return Err(e.context(format!("cannot write {}", path.display())));
    }
    Ok(())
}

/// Whether `name` is a level folder of `compare` (a PGA level, a number).
fn is_level_dir(name: &str) -> bool {
    name.parse::<f64>().is_ok_and(|x| x.is_finite())
}

/// The folders a run into `dir` writes files in: `dir` itself and the level folders of an
/// earlier `compare`.
fn run_dirs(dir: &Path) -> Vec<PathBuf> {
    let mut out = vec![dir.to_path_buf()];
    let Ok(entries) = fs::read_dir(dir) else {
        return out;
    };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        if is_level_dir(&name) && e.path().is_dir() {
            out.extend(TWIN_DIRS.iter().map(|t| e.path().join(t)));
        }
    }
    out
}

/// Prepares `dir` for a new run: creates it, removes the partial files a killed run left
/// (saying so on stderr), and removes every file and level folder an earlier run of
/// `simulate` or `compare` wrote there. Only the program's own file names are removed, and
/// a folder only once it is empty: other files are left alone.
pub fn prepare(dir: &Path) -> Result<()> {
    fs::create_dir_all(dir).with_context(|| format!("cannot create the output folder {}", dir.display()))?;
    let dirs = run_dirs(dir);
    let mut stale = 0;
    let mut earlier = 0;
    for d in &dirs {
        for name in RUN_FILES {
            let f = d.join(name);
            if fs::remove_file(partial_name(&f)).is_ok() {
                stale += 1;
            }
            if fs::remove_file(&f).is_ok() {
                earlier += 1;
            }
        }
    }
    for d in dirs.iter().skip(1) {
        let _ = fs::remove_dir(d);
        if let Some(level) = d.parent() {
            let _ = fs::remove_dir(level);
        }
    }
    if stale > 0 {
        eprintln!(
            "note: removed {stale} unfinished file(s) (*.partial) that an interrupted run left in {}",
            dir.display()
        );
    }
    if earlier > 0 {
        eprintln!(
            "note: replacing the {earlier} file(s) of an earlier run in {}",
            dir.display()
        );
    }
    Ok(())
}

/// `dir/name` for display, without a doubled separator.
pub fn shown(dir: &Path) -> String {
    let s = dir.display().to_string();
    let t = s.trim_end_matches('/');
    if t.is_empty() {
        s
    } else {
        t.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn level_folders_are_numbers() {
        assert!(is_level_dir("0.2") && is_level_dir("1e-1"));
        assert!(!is_level_dir("notes") && !is_level_dir("inf"));
    }
}
