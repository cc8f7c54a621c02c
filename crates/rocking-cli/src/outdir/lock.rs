//! The lock of an output folder: one run writes into a folder at a time.
//!
//! The lock is advisory (`flock`), on the file `.rocking.lock` in the folder, which holds
//! the writer's process id as text for the message a second writer gets. The operating
//! system releases it when the process ends, however it ends, so a killed run leaves no
//! stale lock; the file itself stays (removing it could let two runs hold locks on two
//! files of one name). A process that holds the lock of a folder writes into its
//! sub-folders without locking them again.

use crate::error::bad;
use anyhow::Result;
use std::fs::{self, File, OpenOptions, TryLockError};
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};
use std::time::Duration;

/// The name of the lock file in a locked folder.
pub const LOCK_FILE: &str = ".rocking.lock";

/// The folders this process holds the lock of (canonical paths).
static HELD: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn held() -> MutexGuard<'static, Vec<PathBuf>> {
    HELD.lock().unwrap_or_else(|e| e.into_inner())
}

/// The lock of a folder, held until dropped (or until the process ends). Inside a folder
/// this process holds already, it holds nothing.
#[must_use = "the folder is unlocked when this is dropped"]
pub struct FolderLock {
    held: Option<(File, PathBuf)>,
}

impl Drop for FolderLock {
    fn drop(&mut self) {
        if let Some((file, path)) = self.held.take() {
            held().retain(|p| p != &path);
            drop(file);
        }
    }
}

/// Creates the folder `dir` (given as `what`, e.g. `--out`) if need be and takes its lock;
/// refuses a path that is a file, and a folder another run is writing.
pub fn lock(dir: &Path, what: &str) -> Result<FolderLock> {
    refuse_file(dir, what)?;
    fs::create_dir_all(dir).map_err(|e| bad(format!("{what} {}: cannot create the folder: {e}", dir.display())))?;
    take(dir, what)
}

/// Takes the lock of the existing folder `dir` (given as `what`); refuses a missing folder,
/// a file, and a folder another run is writing.
pub fn lock_existing(dir: &Path, what: &str) -> Result<FolderLock> {
    refuse_file(dir, what)?;
    if !dir.is_dir() {
        return Err(bad(format!("{what} {}: no such folder", dir.display())));
    }
    take(dir, what)
}

/// Refuses a `dir` that is a file, or lies under one, or is a link to nothing.
fn refuse_file(dir: &Path, what: &str) -> Result<()> {
    if let (Ok(target), false) = (fs::read_link(dir), dir.exists()) {
        return Err(bad(format!(
            "{what} {}: is a link to {}, which does not exist",
            dir.display(),
            target.display()
        )));
    }
    let Some(existing) = dir.ancestors().find(|a| !a.as_os_str().is_empty() && a.exists()) else {
        return Ok(());
    };
    if existing.is_dir() {
        return Ok(());
    }
    if existing == dir {
        Err(bad(format!("{what} {}: is a file, not a folder", dir.display())))
    } else {
        Err(bad(format!(
            "{what} {}: {} is a file, not a folder",
            dir.display(),
            existing.display()
        )))
    }
}

/// Locks the existing folder `dir`, unless this process holds it or a folder above it.
fn take(dir: &Path, what: &str) -> Result<FolderLock> {
    let canonical = fs::canonicalize(dir).map_err(|e| bad(format!("{what} {}: {e}", dir.display())))?;
    let mut list = held();
    if list.iter().any(|h| canonical.starts_with(h)) {
        return Ok(FolderLock { held: None });
    }
    let path = dir.join(LOCK_FILE);
    let mut file = OpenOptions::new()
        .read(true)
        .write(true)
        .create(true)
        .truncate(false)
        .open(&path)
        .map_err(|e| {
            bad(format!(
                "{what} {}: cannot write {}: {e}",
                dir.display(),
                path.display()
            ))
        })?;
    match file.try_lock() {
        Ok(()) => {}
        Err(TryLockError::WouldBlock) => {
            return Err(bad(format!(
                "{} is being written by another run (pid {}): wait for it to end, or choose another {what}",
                dir.display(),
                holder(&mut file)
            )));
        }
        Err(TryLockError::Error(e)) => {
            eprintln!(
                "warning: cannot lock {} ({e}): another run into this folder at the same time would not be refused",
                path.display()
            );
            return Ok(FolderLock { held: None });
        }
    }
    // The id is only for the message of a second writer: failing to write it is no error.
    let pid = std::process::id().to_string();
    let _ = file.set_len(0).and_then(|()| file.write_all(pid.as_bytes()));
    list.push(canonical.clone());
    Ok(FolderLock {
        held: Some((file, canonical)),
    })
}

/// The process id in the lock file `file` that another run holds, read again for a
/// moment if that run has not written it yet; "unknown" if it never appears.
fn holder(file: &mut File) -> String {
    for _ in 0..20 {
        let mut text = String::new();
        if file.rewind().is_ok() && file.read_to_string(&mut text).is_ok() {
            if let Ok(pid) = text.trim().parse::<u32>() {
                return pid.to_string();
            }
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    "unknown".into()
}
