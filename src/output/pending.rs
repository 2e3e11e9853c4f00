//! A regular output file while it is written: beside its destination under a temporary name,
//! and renamed into place only once it is complete.

use crate::error::InputError;
use anyhow::Context as _;
use std::path::{Path, PathBuf};

/// The temporary file that process `pid` writes a recording named `name` to, in the same
/// folder: `.NAME.PID.partial`.
fn temporary_name(name: &std::ffi::OsStr, pid: u32) -> String {
    format!(".{}.{pid}.partial", name.to_string_lossy())
}

/// The process whose temporary file for a recording named `name` the file `found` is, as
/// [`temporary_name`] names it; `None` for any other file.
pub(super) fn temporary_writer(name: &std::ffi::OsStr, found: &std::ffi::OsStr) -> Option<u32> {
    let prefix = format!(".{}.", name.to_string_lossy());
    found
        .to_string_lossy()
        .strip_prefix(&prefix)?
        .strip_suffix(".partial")?
        .parse()
        .ok()
}

/// Whether process `pid` still runs (or exists but is not ours to signal).
pub(super) fn process_alive(pid: u32) -> bool {
    let Ok(pid) = libc::pid_t::try_from(pid) else {
        return false;
    };
    // SAFETY: signal 0 only checks that the process exists; nothing is sent.
    let sent = unsafe { libc::kill(pid, 0) };
    sent == 0 || std::io::Error::last_os_error().raw_os_error() == Some(libc::EPERM)
}

/// A regular output file being written: the stream writes `temp`, and [`PendingFile::commit`]
/// renames it to `dest`. Dropped without commit, it deletes `temp`, so `dest` is never clobbered
/// by a run that did not finish writing.
#[derive(Debug)]
pub(super) struct PendingFile {
    /// Where the stream writes while the run lasts.
    pub(super) temp: PathBuf,
    /// Where the file goes once it is complete.
    pub(super) dest: PathBuf,
    committed: bool,
}

impl PendingFile {
    /// Check that `dest` can be written, by creating the temporary file beside it.
    pub(super) fn prepare(dest: &Path) -> Result<Self, InputError> {
        let shown = dest.display();
        let name = dest
            .file_name()
            .ok_or_else(|| InputError::new("--save", format!("'{shown}' has no file name")))?;
        let folder = match dest.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if !folder.is_dir() {
            return Err(InputError::new(
                "--save",
                format!("folder '{}' does not exist", folder.display()),
            ));
        }
        let temp = folder.join(temporary_name(name, std::process::id()));
        std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&temp)
            .map_err(|e| {
                InputError::new(
                    "--save",
                    format!("cannot write in folder '{}': {e}", folder.display()),
                )
            })?;
        Ok(PendingFile {
            temp,
            dest: dest.to_path_buf(),
            committed: false,
        })
    }

    /// Move the finished file into place, once every clone of the stream is dropped.
    pub(super) fn commit(mut self) -> anyhow::Result<PathBuf> {
        if !crate::rrd::is_complete(&self.temp)? {
            anyhow::bail!(
                "could not write the recording {} completely (disk full or a write error); \
                 the incomplete file was removed and {} was left as it was",
                self.dest.display(),
                self.dest.display()
            );
        }
        std::fs::rename(&self.temp, &self.dest).with_context(|| {
            format!(
                "could not move {} to {}",
                self.temp.display(),
                self.dest.display()
            )
        })?;
        self.committed = true;
        Ok(self.dest.clone())
    }
}

impl Drop for PendingFile {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_file(&self.temp);
        }
    }
}
