//! Partial files: every output file is written as `NAME.partial` and renamed `NAME` when
//! complete; the partial files in the making are removed when the program is stopped by
//! SIGINT or SIGTERM.
//!
//! Every partial file in the making is registered here. A signal handler, installed with
//! the first, removes them all and ends the program with status 130; renaming a partial
//! file takes the same lock, so a file is either complete under its final name or gone.
//!
//! While a run replaces an earlier one in a folder ([`super::Replacement`]), the files it
//! completes there are held as partial files and renamed all together at its end.

use anyhow::{Context, Result};
use std::fs::{self, File};
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard, Once};

/// The partial files of the process.
struct Registry {
    /// Every partial file that exists: in the making, or complete and held.
    files: Vec<PathBuf>,
    /// The folder whose complete files are held until its run ends, and those files (by
    /// their final names).
    held: Option<(PathBuf, Vec<PathBuf>)>,
}

static REGISTRY: Mutex<Registry> = Mutex::new(Registry {
    files: Vec::new(),
    held: None,
});

/// Exit status after SIGINT or SIGTERM (128 + SIGINT, as shells report an interrupt).
const INTERRUPTED: i32 = 130;

fn registry() -> MutexGuard<'static, Registry> {
    REGISTRY.lock().unwrap_or_else(|e| e.into_inner())
}

/// Installs the handler of SIGINT and SIGTERM, once, when the first partial file is made:
/// remove the partial files, then exit 130. A run that writes no file keeps the default
/// handling (and starts no thread for the handler).
fn catch_signals() {
    static ONCE: Once = Once::new();
    ONCE.call_once(install_handler);
}

fn install_handler() {
    let _ = ctrlc::set_handler(|| {
        let mut r = registry();
        let list: Vec<PathBuf> = r.files.drain(..).collect();
        let below = r.held.take().map(|(dir, _)| dir);
        remove_all(&list, below.as_deref());
        if list.is_empty() {
            eprintln!("interrupted");
        } else {
            eprintln!("interrupted: removed {} unfinished file(s)", list.len());
        }
        std::process::exit(INTERRUPTED);
    });
}

/// Removes the partial files `list`; with `below`, the folder of a run, also the folders
/// under it that they leave empty (the level folders of `compare`, made for them). A
/// folder that holds anything else stays, and so does `below` itself.
fn remove_all(list: &[PathBuf], below: Option<&Path>) {
    for p in list {
        let _ = fs::remove_file(p);
    }
    let Some(top) = below else { return };
    for p in list {
        for d in p.ancestors().skip(1) {
            if d == top || !d.starts_with(top) || fs::remove_dir(d).is_err() {
                break;
            }
        }
    }
}

/// `path` with `.partial` appended.
pub fn partial_name(path: &Path) -> PathBuf {
    let mut s = path.as_os_str().to_owned();
    s.push(".partial");
    PathBuf::from(s)
}

/// Creates `path.partial` and registers it.
pub fn create_partial(path: &Path) -> Result<File> {
    catch_signals();
    let p = partial_name(path);
    let mut r = registry();
    let f = File::create(&p).with_context(|| format!("cannot write {}", p.display()))?;
    r.files.push(p);
    Ok(f)
}

/// Renames `path.partial` to `path`; while the run that replaces `path`'s folder is open,
/// holds it to be renamed at the run's end instead.
pub fn commit(path: &Path) -> Result<()> {
    let p = partial_name(path);
    let mut r = registry();
    if let Some((dir, held)) = &mut r.held {
        if path.starts_with(dir) {
            held.push(path.to_path_buf());
            return Ok(());
        }
    }
    fs::rename(&p, path).with_context(|| format!("cannot write {}", path.display()))?;
    r.files.retain(|q| q != &p);
    Ok(())
}

/// Removes `path.partial` (after a failure).
pub fn discard(path: &Path) {
    let p = partial_name(path);
    let mut r = registry();
    let _ = fs::remove_file(&p);
    r.files.retain(|q| q != &p);
    if let Some((_, held)) = &mut r.held {
        held.retain(|q| q != path);
    }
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

/// From now on, holds the files completed under `dir` (see [`commit`]).
pub(super) fn hold(dir: &Path) {
    let mut r = registry();
    debug_assert!(r.held.is_none(), "one replacement at a time");
    r.held = Some((dir.to_path_buf(), Vec::new()));
}

/// Renames every held file into place, then calls `after` with their final names, both
/// under the registry's lock: a signal meets the folder before or after, never between.
pub(super) fn release(after: impl FnOnce(&[PathBuf])) -> Result<()> {
    let mut r = registry();
    let Some((_, held)) = r.held.take() else {
        return Ok(());
    };
    for path in &held {
        let p = partial_name(path);
        fs::rename(&p, path).with_context(|| format!("cannot write {}", path.display()))?;
        r.files.retain(|q| q != &p);
    }
    after(&held);
    Ok(())
}

/// Removes every partial file under `dir`, held or in the making, and ends the holding:
/// the run into `dir` failed.
pub(super) fn abandon(dir: &Path) {
    let mut r = registry();
    r.held = None;
    let (gone, kept): (Vec<PathBuf>, Vec<PathBuf>) = r.files.drain(..).partition(|p| p.starts_with(dir));
    r.files = kept;
    remove_all(&gone, Some(dir));
}
