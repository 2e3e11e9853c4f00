//! Every kind of destination either receives the recording or is refused in one line with
//! exit code 2, and none is ever replaced: a character device stays a device, a FIFO's reader
//! gets the stream, a symbolic link is followed so the file lands at its target, and
//! `--stdout` (or `--save -`) writes a complete recording into a pipe but refuses a terminal.
//! A reader that closes the pipe early is told, in one line, that its recording is
//! incomplete, and the exit is 141, as SIGPIPE's would be.

use crate::common;

use discs::rrd;
use std::ffi::CString;
use std::os::unix::ffi::OsStrExt as _;
use std::os::unix::fs::FileTypeExt as _;
use std::path::Path;
use std::process::{Command, Stdio};

/// Exit code for rejected input.
const BAD_INPUT: i32 = 2;

/// How long the FIFO's reader may still wait once the run has ended.
const FIFO_WAIT: std::time::Duration = std::time::Duration::from_secs(10);

/// A short run, so each case takes milliseconds.
const SHORT: [&str; 3] = ["bounce", "--steps", "50"];

fn c_path(p: &Path) -> CString {
    CString::new(p.as_os_str().as_bytes()).expect("no NUL in path")
}

fn run(dir: &Path, extra: &[&str]) -> std::process::Output {
    let args: Vec<&str> = SHORT.iter().chain(extra).copied().collect();
    common::discs(dir, &args)
}

fn assert_ok(out: &std::process::Output, what: &str) {
    assert!(
        out.status.success(),
        "{what}: exit {:?}, stderr {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// No temporary `.partial` file is left in `dir`.
fn assert_no_partial(dir: &Path) {
    let left: Vec<String> = common::files_in(dir)
        .into_iter()
        .filter(|f| f.ends_with(".partial"))
        .collect();
    assert!(left.is_empty(), "temporary files left behind: {left:?}");
}

#[test]
fn a_character_device_stays_a_device() {
    // SAFETY: geteuid has no preconditions.
    if unsafe { libc::geteuid() } != 0 {
        eprintln!("skipped: making a character device with mknod needs root");
        return;
    }
    let dir = common::scratch("target-device");
    let dev = dir.join("null");
    // The same device numbers as /dev/null (1, 3), so writes are thrown away.
    // SAFETY: a valid NUL-terminated path; mknod only creates a device node there.
    let made = unsafe {
        libc::mknod(
            c_path(&dev).as_ptr(),
            libc::S_IFCHR | 0o666,
            libc::makedev(1, 3),
        )
    };
    assert_eq!(made, 0, "mknod: {}", std::io::Error::last_os_error());
    let out = run(&dir, &["--save", "null"]);
    assert_ok(&out, "--save to a character device");
    let kind = std::fs::symlink_metadata(&dev)
        .expect("still there")
        .file_type();
    assert!(
        kind.is_char_device(),
        "the device was replaced by a {kind:?}"
    );
    assert_no_partial(&dir);
}

#[test]
fn a_fifo_receives_the_whole_stream() {
    let dir = common::scratch("target-fifo");
    let fifo = dir.join("pipe.rrd");
    // SAFETY: a valid NUL-terminated path; mkfifo only creates a FIFO there.
    let made = unsafe { libc::mkfifo(c_path(&fifo).as_ptr(), 0o644) };
    assert_eq!(made, 0, "mkfifo: {}", std::io::Error::last_os_error());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read(fifo).expect("read the FIFO"))
    };
    let out = run(&dir, &["--save", "pipe.rrd"]);
    assert_ok(&out, "--save to a FIFO");
    // A writer that never opened the FIFO leaves the reader blocked: fail, do not hang.
    let deadline = std::time::Instant::now() + FIFO_WAIT;
    while !reader.is_finished() && std::time::Instant::now() < deadline {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    assert!(
        reader.is_finished(),
        "nothing wrote to the FIFO within {FIFO_WAIT:?} of the run's end (was it replaced?)"
    );
    let bytes = reader.join().expect("reader thread");
    let copy = dir.join("received.rrd");
    std::fs::write(&copy, &bytes).expect("write copy");
    assert!(
        rrd::is_complete(&copy).expect("readable"),
        "the FIFO's reader got an incomplete recording ({} bytes)",
        bytes.len()
    );
    let contents = rrd::read(&copy).expect("a recording");
    assert!(
        contents.components.contains_key("/world/verlet/discs"),
        "the stream lacks the discs: {:?}",
        contents.components.keys().collect::<Vec<_>>()
    );
    let kind = std::fs::symlink_metadata(&fifo)
        .expect("still there")
        .file_type();
    assert!(kind.is_fifo(), "the FIFO was replaced by a {kind:?}");
}

#[test]
fn a_symlink_is_followed_and_stays_a_link() {
    let dir = common::scratch("target-symlink");
    std::fs::create_dir(dir.join("real")).expect("folder");
    std::fs::write(dir.join("real/old.rrd"), b"old").expect("target");
    std::os::unix::fs::symlink("real/old.rrd", dir.join("link.rrd")).expect("link");
    // A dangling link: the file is created at its target.
    std::os::unix::fs::symlink("real/new.rrd", dir.join("dangling.rrd")).expect("link");
    for (link, target) in [
        ("link.rrd", "real/old.rrd"),
        ("dangling.rrd", "real/new.rrd"),
    ] {
        let out = run(&dir, &["--save", link]);
        assert_ok(&out, link);
        let kind = std::fs::symlink_metadata(dir.join(link))
            .expect("link")
            .file_type();
        assert!(kind.is_symlink(), "{link} was replaced by a {kind:?}");
        assert!(
            rrd::is_complete(&dir.join(target)).expect("target readable"),
            "{link}: no complete recording at its target {target}"
        );
        assert_no_partial(&dir);
        assert_no_partial(&dir.join("real"));
    }
}

#[test]
fn stdout_into_a_pipe_is_a_complete_recording() {
    let dir = common::scratch("target-stdout");
    for flags in [&["--stdout"][..], &["--save", "-"][..]] {
        let out = run(&dir, flags);
        assert_ok(&out, &format!("{flags:?}"));
        let copy = dir.join("piped.rrd");
        std::fs::write(&copy, &out.stdout).expect("write copy");
        assert!(
            rrd::is_complete(&copy).expect("readable"),
            "{flags:?}: the piped stream is incomplete ({} bytes)",
            out.stdout.len()
        );
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            stderr.contains("streamed to standard output"),
            "{flags:?}: the summary belongs on stderr: {stderr:?}"
        );
        assert_eq!(
            common::files_in(&dir),
            ["piped.rrd"],
            "{flags:?} wrote a file"
        );
    }
}

#[test]
fn stdout_on_a_terminal_is_refused_in_one_line() {
    let (mut master, mut slave) = (0, 0);
    // SAFETY: valid out-pointers for the two descriptors; the other arguments may be null.
    let opened = unsafe {
        libc::openpty(
            &mut master,
            &mut slave,
            std::ptr::null_mut(),
            std::ptr::null(),
            std::ptr::null(),
        )
    };
    assert_eq!(opened, 0, "openpty: {}", std::io::Error::last_os_error());
    // SAFETY: openpty returned two open descriptors that nothing else owns.
    let (master, slave) = unsafe {
        use std::os::fd::FromRawFd as _;
        (
            std::os::fd::OwnedFd::from_raw_fd(master),
            std::os::fd::OwnedFd::from_raw_fd(slave),
        )
    };
    let dir = common::scratch("target-tty");
    let out = Command::new(env!("CARGO_BIN_EXE_discs"))
        .args(SHORT)
        .arg("--stdout")
        .current_dir(&dir)
        .stdout(Stdio::from(slave))
        .stderr(Stdio::piped())
        .output()
        .expect("run discs");
    drop(master);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(BAD_INPUT), "stderr {stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "one line: {stderr:?}");
    assert!(stderr.contains("--stdout"), "names the flag: {stderr:?}");
    assert!(
        common::files_in(&dir).is_empty(),
        "wrote {:?}",
        common::files_in(&dir)
    );
}

#[test]
fn a_name_without_rrd_is_written_with_a_one_line_warning() {
    let dir = common::scratch("target-extension");
    let out = run(&dir, &["--save", "out.png"]);
    assert_ok(&out, "--save out.png");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        stderr.lines().filter(|l| l.starts_with("warning:")).count(),
        1,
        "one warning line: {stderr:?}"
    );
    assert!(stderr.contains(".rrd"), "{stderr:?}");
    assert!(rrd::is_complete(&dir.join("out.png")).expect("written"));
    // And a .rrd name gets none.
    let out = run(&dir, &["--save", "out.rrd"]);
    assert_ok(&out, "--save out.rrd");
    assert!(
        !String::from_utf8_lossy(&out.stderr).contains("warning"),
        "no warning for .rrd"
    );
}

#[test]
fn a_viewer_address_without_rerun_scheme_is_refused_in_one_line() {
    let dir = common::scratch("target-connect");
    let out = run(&dir, &["--connect", "127.0.0.1:9876"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(BAD_INPUT), "stderr {stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "one line: {stderr:?}");
    assert!(
        stderr.contains("rerun+http://127.0.0.1:9876/proxy"),
        "the error should show the address to use: {stderr:?}"
    );
}

#[test]
fn a_reader_that_closes_stdout_early_is_told_and_the_exit_is_sigpipes() {
    // `discs gas --stdout | head -c 100`: the reader takes 100 bytes and goes. The recording
    // is megabytes, far more than a pipe holds, so the writer is still writing then.
    use std::io::Read as _;
    let dir = common::scratch("output-reader-gone");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_discs"))
        .args(["gas", "--n", "2000", "--duration", "1", "--stdout"])
        .current_dir(&dir)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("run discs");
    let mut first = [0_u8; 100];
    child
        .stdout
        .take()
        .expect("piped")
        .read_exact(&mut first)
        .expect("100 bytes of recording");
    // The read end is dropped here, as `head` exits.
    let out = child.wait_with_output().expect("discs ends");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(141),
        "a recording cut short is not a success: {stderr}"
    );
    assert!(
        stderr.contains("the reader closed standard output") && stderr.lines().count() == 1,
        "one line saying what happened: {stderr}"
    );
}
