//! Writing a result file so that a reader never sees it half-written, whatever stops the
//! run: every output of the library goes through [`write_atomic`].

use crate::error::OutputError;
use anyhow::{Context, Result};
use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` atomically: temporary file, fsync, rename, fsync of the folder.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("a.txt");
/// orca_optimiser::files::write_atomic(&path, b"one").unwrap();
/// orca_optimiser::files::write_atomic(&path, b"two").unwrap();
/// assert_eq!(std::fs::read(&path).unwrap(), b"two");
/// assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1, "no temporary file left");
/// ```
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let tmp = temporary_name(path);
    let mut f =
        std::fs::File::create(&tmp).with_context(|| format!("cannot write {}", tmp.display()))?;
    if KILL_HALFWAY.swap(false, std::sync::atomic::Ordering::SeqCst) {
        let _ = f.write_all(&bytes[..bytes.len() / 2]);
        let _ = f.sync_all();
        // SAFETY: kill(2) on this process with a valid signal number.
        unsafe { libc::kill(libc::getpid(), libc::SIGKILL) };
    }
    f.write_all(bytes)
        .with_context(|| format!("cannot write {} (disk full?)", tmp.display()))?;
    f.sync_all()
        .with_context(|| format!("cannot flush {}", tmp.display()))?;
    drop(f);
    std::fs::rename(&tmp, path).with_context(|| format!("cannot replace {}", path.display()))?;
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
    Ok(())
}

static KILL_HALFWAY: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// A test hook (the run driver's `ORCA_OPT_TEST_KILL_IN_CHECKPOINT_WRITE`): the next
/// [`write_atomic`] writes half its bytes, then the process kills itself with SIGKILL.
#[doc(hidden)]
pub fn kill_halfway_through_next_write() {
    KILL_HALFWAY.store(true, std::sync::atomic::Ordering::SeqCst);
}

/// The file [`write_atomic`] writes before it renames it to `path`: `.NAME.tmp` beside it.
///
/// ```
/// use std::path::Path;
/// let t = orca_optimiser::files::temporary_name(Path::new("out/checkpoint.bin"));
/// assert_eq!(t, Path::new("out/.checkpoint.bin.tmp"));
/// ```
pub fn temporary_name(path: &Path) -> std::path::PathBuf {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    dir.join(format!(
        ".{}.tmp",
        path.file_name().and_then(|n| n.to_str()).unwrap_or("file")
    ))
}

/// Creates the output folder `dir` (and its parents) and checks that it is writable, so
/// that a run fails before its work, not after; an [`OutputError`] otherwise.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// orca_optimiser::files::create_dir(&dir.path().join("a/b")).unwrap();
/// assert!(dir.path().join("a/b").is_dir());
/// ```
pub fn create_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| {
        OutputError(format!(
            "cannot create output folder {}: {e}",
            dir.display()
        ))
    })?;
    let probe = dir.join(".orca-write-test");
    std::fs::write(&probe, b"x").map_err(|e| {
        OutputError(format!(
            "output folder {} is not writable: {e}",
            dir.display()
        ))
    })?;
    let _ = std::fs::remove_file(probe);
    Ok(())
}
