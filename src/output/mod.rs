//! Where a recording goes, owned from open to finish by one type, [`Output`].
//!
//! A [`Destination`] is what the user asked for (`--save PATH`, `--stdout`, `--spawn`,
//! `--connect URL`). [`Output::prepare`] checks it before any work starts and decides how to
//! write it:
//! - a regular file, or a path where nothing is yet: written to a temporary file beside it,
//!   checked for rerun's stream footer, and renamed into place only then, so an existing file
//!   is never clobbered by a run that failed;
//! - a symbolic link: followed, so the file lands at its target and the link stays a link;
//! - a character device or a FIFO (`/dev/null`, a named pipe): written in place, never
//!   replaced, so `/dev/null` stays a device and a FIFO's reader gets the stream;
//! - `-` or `--stdout`: standard output, refused when it is a terminal;
//! - a viewer: spawned, or connected to at a checked `rerun+http://…/proxy` address.
//!
//! [`Output::record`] is then the one place that opens the stream, hands it to the caller's
//! work, drops it (the file sink writes its footer only when the last clone is dropped) and
//! moves the file into place.
//!
//! ```no_run
//! use discs::output::{Destination, Output};
//! use discs::record::{blueprint, Playback, Recorder};
//!
//! # fn main() -> anyhow::Result<()> {
//! let entry = discs::scenes::find("orbit").expect("in the table");
//! let mut params = (entry.defaults)();
//! params.n_discs = 5;
//! let mut scene = entry.build(params)?; // checked here, once
//! let output = Output::prepare(&Destination::File("orbit.rrd".into()))?;
//! let recorded = output.record(blueprint(Playback::FromStart), |rec| {
//!     let recorder = Recorder::new(rec, &scene)?.checking_writes();
//!     scene.simulate(&mut (recorder, ())) // the stream is dropped here: the file is complete
//! })?;
//! println!("final drift {:+e}; {}", recorded.value[0].final_drift, recorded.place);
//! # Ok(())
//! # }
//! ```

mod layout;
mod pending;

use layout::send_layout;
pub use layout::Layout;
use pending::{process_alive, temporary_writer, PendingFile};

use crate::error::InputError;
use rerun::{RecordingStream, RecordingStreamBuilder};
use std::path::{Path, PathBuf};

/// The application id recordings are filed under in the viewer.
pub const APP_ID: &str = "discs";

/// Rerun's default viewer address for `--connect` without a URL.
pub const DEFAULT_VIEWER_URL: &str = "rerun+http://127.0.0.1:9876/proxy";

/// The URL schemes Rerun's gRPC sink accepts.
pub const VIEWER_SCHEMES: [&str; 3] = ["rerun+http://", "rerun+https://", "rerun://"];

/// Symbolic links followed, at most, before a path counts as a loop.
const MAX_LINKS: usize = 40;

/// The reader of standard output closed it before the recording ended: the recording it got
/// is incomplete. Exits 141, as a process killed by SIGPIPE would.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ReaderGone;

impl ReaderGone {
    /// The exit code: 128 + SIGPIPE.
    #[must_use]
    pub fn exit_code(self) -> u8 {
        141
    }
}

impl std::fmt::Display for ReaderGone {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("the reader closed standard output before the recording ended; the recording is incomplete")
    }
}

impl std::error::Error for ReaderGone {}

/// Whether standard output is a pipe whose reader has closed it: poll(2) reports an error on
/// the write end then. False for a file, a terminal, or a pipe still read.
#[must_use]
pub fn stdout_reader_gone() -> bool {
    let mut fd = libc::pollfd {
        fd: libc::STDOUT_FILENO,
        events: 0,
        revents: 0,
    };
    // SAFETY: one valid pollfd, a timeout of zero (no blocking).
    let ready = unsafe { libc::poll(&mut fd, 1, 0) };
    ready > 0 && fd.revents & libc::POLLERR != 0
}

/// Where the user asked a recording to go.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Destination {
    /// `--save PATH`, or `<scene>.rrd` by default. The path `-` means standard output.
    File(PathBuf),
    /// `--stdout`: standard output, for `discs bounce --stdout | rerun -`.
    Stdout,
    /// `--spawn`: a newly started viewer (needs `rerun` on PATH).
    Spawn,
    /// `--connect [URL]`: a running viewer, at Rerun's default address when `None`.
    Connect(String),
}

/// A checked destination: every way it can be built is one that can be written.
#[derive(Debug)]
pub struct Output {
    target: Target,
}

#[derive(Debug)]
enum Target {
    /// A regular file, written beside its final path and renamed into place.
    File(PendingFile),
    /// A character device or FIFO, written in place.
    Special(PathBuf),
    /// Standard output, not a terminal.
    Stdout,
    /// A viewer to start.
    Spawn,
    /// A viewer at this checked URL.
    Connect(String),
}

impl Output {
    /// The destination as a line about it names it: the file's path, or "standard output",
    /// or "the viewer".
    #[must_use]
    pub fn destination(&self) -> String {
        match &self.target {
            Target::File(f) => f.dest.display().to_string(),
            Target::Special(path) => path.display().to_string(),
            Target::Stdout => "standard output".to_owned(),
            Target::Spawn | Target::Connect(_) => "the viewer stream".to_owned(),
        }
    }

    /// The temporary file a regular-file target is written to before it is renamed into
    /// place; `None` for the other targets.
    #[must_use]
    pub fn temporary_file(&self) -> Option<&Path> {
        match &self.target {
            Target::File(f) => Some(&f.temp),
            _ => None,
        }
    }
}

/// What [`Output::record`] returns: the work's own result, and where the recording went.
#[derive(Debug)]
pub struct Recorded<T> {
    /// The work's result.
    pub value: T,
    /// The saved file, for a regular file destination.
    pub saved: Option<PathBuf>,
    /// Where the recording went, for a summary line: `saved run.rrd (view: rerun run.rrd)`.
    pub place: String,
}

impl Output {
    /// Check `dest` before any work starts.
    ///
    /// # Errors
    /// One line naming the flag: a folder given as a file, a missing folder, a block device or
    /// socket, an unwritable folder, a terminal on standard output, or a viewer URL without
    /// Rerun's scheme or `/proxy` path.
    pub fn prepare(dest: &Destination) -> Result<Output, InputError> {
        let target = match dest {
            Destination::File(path) if path.as_os_str() == "-" => stdout_target("--save -")?,
            Destination::File(path) => file_target(path)?,
            Destination::Stdout => stdout_target("--stdout")?,
            Destination::Spawn => Target::Spawn,
            Destination::Connect(url) => Target::Connect(viewer_url(url)?),
        };
        Ok(Output { target })
    }

    /// Remove the temporary files that earlier runs writing to the same path left behind
    /// when they were killed (a SIGKILL leaves `.NAME.PID.partial`): those whose process is
    /// gone. A file whose writer still runs is never touched. Returns one line per file
    /// removed.
    #[must_use]
    pub fn remove_stale_temporaries(&self) -> Vec<String> {
        let Target::File(file) = &self.target else {
            return Vec::new();
        };
        let (Some(folder), Some(name)) = (file.temp.parent(), file.dest.file_name()) else {
            return Vec::new();
        };
        let Ok(entries) = std::fs::read_dir(folder) else {
            return Vec::new();
        };
        let mut removed = Vec::new();
        for entry in entries.flatten() {
            let Some(pid) = temporary_writer(name, &entry.file_name()) else {
                continue;
            };
            if pid == std::process::id() || process_alive(pid) {
                continue;
            }
            if std::fs::remove_file(entry.path()).is_ok() {
                removed.push(format!(
                    "removed {}, left by an earlier run to {} (process {pid}, no longer running) that never finished",
                    entry.path().display(),
                    file.dest.display()
                ));
            }
        }
        removed
    }

    /// A one-line warning to print before the run, when the destination looks like a mistake
    /// but is written all the same: a file name that does not end in `.rrd`.
    #[must_use]
    pub fn warning(&self) -> Option<String> {
        let Target::File(file) = &self.target else {
            return None;
        };
        let is_rrd = file
            .dest
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("rrd"));
        (!is_rrd).then(|| {
            format!(
                "--save: '{}' does not end in .rrd; it is written as a Rerun recording all the same",
                file.dest.display()
            )
        })
    }

    /// Whether the recording goes to standard output, so that the summary and progress must go
    /// to standard error.
    #[must_use]
    pub fn is_stdout(&self) -> bool {
        matches!(self.target, Target::Stdout)
    }

    /// Whether the recording is written out (a file, a device, a FIFO or standard output)
    /// rather than streamed to a viewer, so its size matters.
    #[must_use]
    pub fn records_to_a_file(&self) -> bool {
        !matches!(self.target, Target::Spawn | Target::Connect(_))
    }

    /// Whether a run should check, every second, that the recording is still being written
    /// ([`crate::record::Recorder::checking_writes`]): true for files, devices, FIFOs and
    /// standard output, false for a live viewer, which may be closed on purpose.
    #[must_use]
    pub fn checks_writes(&self) -> bool {
        !matches!(self.target, Target::Spawn | Target::Connect(_))
    }

    /// Open the stream with `layout` as its active layout, hand it to `work`, close it and
    /// move the file into place. `work` takes the stream by value and must drop every clone of
    /// it before it returns: the file is complete only then.
    ///
    /// # Errors
    /// When the stream cannot be opened (one line per kind of destination), or `work` fails
    /// (the frames recorded before are kept, and the error says where), or the recording could
    /// not be written completely (the incomplete file is removed and an existing file at the
    /// destination is left as it was).
    pub fn record<T>(
        self,
        layout: impl Into<Layout>,
        work: impl FnOnce(RecordingStream) -> anyhow::Result<T>,
    ) -> anyhow::Result<Recorded<T>> {
        let rec = self.open()?;
        send_layout(&rec, &layout.into(), APP_ID)?;
        let result = work(rec);
        let place = self.place();
        let saved = match self.target {
            Target::File(file) => match (file.commit(), &result) {
                (Ok(path), _) => Some(path),
                (Err(e), Err(run)) => return Err(e.context(format!("{run:#}"))),
                (Err(e), Ok(_)) => return Err(e),
            },
            _ => None,
        };
        let value = match (result, &saved) {
            (Err(e), Some(path)) => {
                let resume = if e.downcast_ref::<crate::interrupt::Interrupted>().is_some() {
                    format!(
                        " and a checkpoint where it stopped (`discs resume {}` goes on from it)",
                        path.display()
                    )
                } else {
                    String::new()
                };
                return Err(e.context(format!(
                    "{} keeps every frame recorded before{resume}",
                    path.display()
                )));
            }
            (result, _) => result?,
        };
        Ok(Recorded {
            value,
            saved,
            place,
        })
    }

    fn open(&self) -> anyhow::Result<RecordingStream> {
        let builder = RecordingStreamBuilder::new(APP_ID);
        let first_line =
            |e: &dyn std::fmt::Display| e.to_string().lines().next().unwrap_or_default().to_owned();
        match &self.target {
            Target::File(file) => builder.save(&file.temp).map_err(|e| {
                anyhow::anyhow!(
                    "--save: cannot write {} ({})",
                    file.dest.display(),
                    first_line(&e)
                )
            }),
            Target::Special(path) => builder.save(path).map_err(|e| {
                anyhow::anyhow!("--save: cannot write {} ({})", path.display(), first_line(&e))
            }),
            Target::Stdout => builder
                .stdout()
                .map_err(|e| anyhow::anyhow!("--stdout: cannot write ({})", first_line(&e))),
            Target::Spawn => builder.spawn().map_err(|e| {
                anyhow::anyhow!(
                    "--spawn: no Rerun viewer could be started ({}); install one with `pip install rerun-sdk==0.36.3`, or leave out --spawn to save an .rrd file",
                    first_line(&e)
                )
            }),
            Target::Connect(url) => {
                check_viewer(url).map_err(|why| {
                    anyhow::anyhow!("--connect: {why}; start one with `rerun`, or leave out --connect to save an .rrd file")
                })?;
                builder.connect_grpc_opts(url.clone()).map_err(|e| {
                    anyhow::anyhow!(
                        "--connect: no Rerun viewer answered at {url} ({}); start one with `rerun`, or leave out --connect to save an .rrd file",
                        first_line(&e)
                    )
                })
            }
        }
    }

    fn place(&self) -> String {
        match &self.target {
            Target::File(f) => {
                format!(
                    "saved {} (view: rerun {})",
                    f.dest.display(),
                    f.dest.display()
                )
            }
            Target::Special(path) => format!("written to {}", path.display()),
            Target::Stdout => "streamed to standard output".to_owned(),
            Target::Spawn | Target::Connect(_) => "streamed to the viewer".to_owned(),
        }
    }
}

fn stdout_target(flag: &'static str) -> Result<Target, InputError> {
    use std::io::IsTerminal as _;
    if std::io::stdout().is_terminal() {
        return Err(InputError::new(
            flag,
            "standard output is a terminal; pipe it into a viewer (`discs bounce --stdout | rerun -`) or redirect it to a file",
        ));
    }
    Ok(Target::Stdout)
}

/// The target for `--save PATH`: links followed, devices and FIFOs written in place, regular
/// files through a [`PendingFile`].
fn file_target(path: &Path) -> Result<Target, InputError> {
    use std::os::unix::fs::FileTypeExt as _;
    let resolved = follow_links(path)?;
    let shown = resolved.display();
    match std::fs::metadata(&resolved) {
        Ok(m) if m.is_dir() => Err(InputError::new(
            "--save",
            format!("'{shown}' is a folder; give a file path such as run.rrd"),
        )),
        Ok(m) if m.file_type().is_char_device() || m.file_type().is_fifo() => {
            Ok(Target::Special(resolved))
        }
        Ok(m) if !m.is_file() => Err(InputError::new(
            "--save",
            format!("'{shown}' is a block device or socket; give a file path such as run.rrd"),
        )),
        _ => Ok(Target::File(PendingFile::prepare(&resolved)?)),
    }
}

/// `path` with every symbolic link along its final component followed.
fn follow_links(path: &Path) -> Result<PathBuf, InputError> {
    let mut p = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let target = std::fs::read_link(&p).map_err(|e| {
                    InputError::new("--save", format!("cannot read link '{}': {e}", p.display()))
                })?;
                p = match p.parent() {
                    Some(parent) if target.is_relative() => parent.join(target),
                    _ => target,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(InputError::new(
        "--save",
        format!(
            "'{}' is a loop of symbolic links (more than {MAX_LINKS})",
            path.display()
        ),
    ))
}

/// A checked viewer URL: Rerun's scheme, a host:port and the `/proxy` path.
fn viewer_url(url: &str) -> Result<String, InputError> {
    let shown = url.trim_end_matches('/');
    let Some(rest) = VIEWER_SCHEMES.iter().find_map(|s| shown.strip_prefix(s)) else {
        let bare = shown.split_once("://").map_or(shown, |(_, rest)| rest);
        let bare = bare.trim_end_matches("/proxy");
        return Err(InputError::new(
            "--connect",
            format!("'{url}' lacks Rerun's rerun+http:// scheme; use rerun+http://{bare}/proxy"),
        ));
    };
    if !rest.ends_with("/proxy") {
        let host_port = rest.split('/').next().unwrap_or_default();
        return Err(InputError::new(
            "--connect",
            format!("'{url}' must end in /proxy, as in rerun+http://{host_port}/proxy"),
        ));
    }
    Ok(shown.to_owned())
}

/// Check that a viewer listens at `url`, with a one-second TCP connection. Rerun's gRPC sink
/// connects lazily and would otherwise drop the whole run silently when nothing listens.
///
/// # Errors
/// One line naming the address, when nothing answers or the URL has no host:port.
pub fn check_viewer(url: &str) -> Result<(), String> {
    use std::net::ToSocketAddrs as _;
    let after_scheme = url.split_once("://").map_or(url, |(_, rest)| rest);
    let host_port = after_scheme.split('/').next().unwrap_or_default();
    let addrs: Vec<_> = host_port
        .to_socket_addrs()
        .map_err(|e| format!("cannot read host:port from '{url}' ({e})"))?
        .collect();
    let timeout = std::time::Duration::from_secs(1);
    if addrs
        .iter()
        .any(|a| std::net::TcpStream::connect_timeout(a, timeout).is_ok())
    {
        Ok(())
    } else {
        Err(format!("no Rerun viewer answered at {host_port}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_viewer_address_needs_rerun_scheme_and_proxy_path() {
        let e = viewer_url("127.0.0.1:9876").expect_err("no scheme");
        assert!(
            e.message.contains("rerun+http://127.0.0.1:9876/proxy"),
            "{e}"
        );
        let e = viewer_url("http://127.0.0.1:9876/proxy").expect_err("http scheme");
        assert!(
            e.message.contains("rerun+http://127.0.0.1:9876/proxy"),
            "{e}"
        );
        let e = viewer_url("rerun+http://127.0.0.1:9876").expect_err("no /proxy");
        assert!(e.message.contains("/proxy"), "{e}");
        assert_eq!(
            viewer_url("rerun+http://127.0.0.1:9876/proxy/").as_deref(),
            Ok("rerun+http://127.0.0.1:9876/proxy")
        );
    }
}
