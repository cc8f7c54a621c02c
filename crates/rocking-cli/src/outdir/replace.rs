//! A run that replaces an earlier one in its folder: the new files are written as partial
//! files and renamed into place together once the run is complete; only then are the
//! earlier run's files that the new run does not write removed. A run that fails or is
//! interrupted leaves the earlier run as it was.

use super::lock::{lock, FolderLock};
use super::partial::{self, partial_name};
use anyhow::Result;
use std::fs;
use std::path::{Path, PathBuf};

/// The files a run of `simulate` or `compare` writes into its folder.
pub const RUN_FILES: [&str; 5] = ["history.csv", "events.csv", "summary.json", "table.csv", "table.json"];
/// The sub-folders of a `compare` level.
const TWIN_DIRS: [&str; 2] = ["conventional", "rocking"];

/// An open run of `simulate` or `compare` into a folder, under the folder's lock. Dropped
/// without [`Replacement::finish`], it removes its partial files and leaves the folder's
/// earlier files as they were.
#[must_use = "the run's files are renamed into place only by finish"]
pub struct Replacement {
    dir: PathBuf,
    /// The files of an earlier run found in the folder.
    earlier: Vec<PathBuf>,
    finished: bool,
    /// The folder's lock, `None` once handed back by [`Replacement::finish`].
    lock: Option<FolderLock>,
}

impl Replacement {
    /// Opens a run into `dir` (`--out`): creates and locks the folder, removes the partial
    /// files a killed run left (saying so on stderr), and notes the files of an earlier run
    /// of `simulate` or `compare` there, to be replaced when this run is complete.
    pub fn begin(dir: &Path) -> Result<Self> {
        let lock = lock(dir, "--out")?;
        let mut stale = 0;
        let mut earlier = Vec::new();
        for d in run_dirs(dir) {
            for name in RUN_FILES {
                let f = d.join(name);
                if fs::remove_file(partial_name(&f)).is_ok() {
                    stale += 1;
                }
                if f.is_file() {
                    earlier.push(f);
                }
            }
        }
        let shown = super::shown(dir);
        if stale > 0 {
            eprintln!("note: removed {stale} unfinished file(s) (*.partial) that an interrupted run left in {shown}");
        }
        if !earlier.is_empty() {
            eprintln!(
                "note: {shown} holds {} file(s) of an earlier run: they are replaced once this run is complete",
                earlier.len()
            );
        }
        partial::hold(dir);
        Ok(Replacement {
            dir: dir.to_path_buf(),
            earlier,
            finished: false,
            lock: Some(lock),
        })
    }

    /// Ends the run: renames its files into place, then removes the earlier run's files
    /// that it did not write, and the level folders they leave empty. Returns the folder's
    /// lock, for a command that goes on writing there (the figures of `--plot`).
    pub fn finish(mut self) -> Result<FolderLock> {
        let earlier = std::mem::take(&mut self.earlier);
        partial::release(|written| remove_earlier(&earlier, written))?;
        self.finished = true;
        Ok(self.lock.take().expect("the lock is held until finish"))
    }
}

impl Drop for Replacement {
    fn drop(&mut self) {
        if !self.finished {
            partial::abandon(&self.dir);
            // The level folders made for files already discarded, once empty.
            for d in run_dirs(&self.dir).into_iter().skip(1) {
                if fs::remove_dir(&d).is_ok() {
                    let _ = d.parent().map(fs::remove_dir);
                }
            }
        }
    }
}

/// Removes the files `earlier` not among `written`, then their folders once empty (a level
/// folder and its twins' folders; a folder holding any other file stays).
fn remove_earlier(earlier: &[PathBuf], written: &[PathBuf]) {
    for f in earlier.iter().filter(|f| !written.contains(f)) {
        let _ = fs::remove_file(f);
        if let Some(twin) = f.parent().filter(|d| is_twin_dir(d)) {
            if fs::remove_dir(twin).is_ok() {
                let _ = twin.parent().map(fs::remove_dir);
            }
        }
    }
}

/// Whether `d` is a twin's folder of a `compare` level (`<pga>/<conventional|rocking>`).
fn is_twin_dir(d: &Path) -> bool {
    let name = |p: &Path| p.file_name().map(|n| n.to_string_lossy().into_owned());
    name(d).is_some_and(|n| TWIN_DIRS.contains(&n.as_str()))
        && d.parent().and_then(name).is_some_and(|n| is_level_dir(&n))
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn level_folders_are_numbers() {
        assert!(is_level_dir("0.2") && is_level_dir("1e-1"));
        assert!(!is_level_dir("notes") && !is_level_dir("inf"));
    }

    #[test]
    fn twin_folders_are_under_a_level() {
        assert!(is_twin_dir(Path::new("out/0.2/rocking")));
        assert!(!is_twin_dir(Path::new("out/rocking")) && !is_twin_dir(Path::new("out/0.2/notes")));
    }
}
