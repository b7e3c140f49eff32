//! The edges of a Unix tool, through the real binary: `-` for standard output, symlinked,
//! FIFO and device targets, temporary files that no planted symlink can redirect, closed
//! pipes, and interrupts.
#![cfg(unix)]

#[macro_use]
mod common;

use std::io::Read;
use std::os::unix::fs::FileTypeExt;
use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_halfcar");

fn halfcar_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(BIN)
        .current_dir(dir)
        .args(args)
        .output()
        .expect("the binary runs")
}

/// The paper's car over a 2 cm bump for 0.5 s: a run of 500 steps.
const SHORT: &str = paper_car!(
    "short bump",
    r#"[run]
speed_kmh = 10.0
duration_s = 0.5
timestep_s = 0.001
[[obstacle]]
kind = "bump"
at_m = 0.5
height_m = 0.02
length_m = 1.0
"#
);

/// The same car for 600 simulated seconds: several seconds of work even in a release build,
/// long enough to interrupt.
const LONG: &str = paper_car!(
    "long bump",
    r#"[run]
speed_kmh = 10.0
duration_s = 600.0
timestep_s = 0.001
[[obstacle]]
kind = "bump"
at_m = 0.5
height_m = 0.02
length_m = 1.0
"#
);

fn write_scene(dir: &Path, text: &str) -> String {
    let path = dir.join("scene.toml");
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn a_dash_is_standard_output() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), SHORT);
    let file = halfcar_in(dir.path(), &["linear", &scene, "--csv", "out.csv"]);
    assert!(file.status.success());
    let out = halfcar_in(dir.path(), &["linear", &scene, "--csv", "-"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        out.stdout,
        std::fs::read(dir.path().join("out.csv")).unwrap(),
        "stdout holds exactly the CSV"
    );
    let text = String::from_utf8_lossy(&out.stderr);
    assert!(
        text.contains("peak heave"),
        "the summary goes to stderr: {text}"
    );
    assert!(!dir.path().join("-").exists(), "no file named -");

    for cmd in ["run", "compare"] {
        let out = halfcar_in(dir.path(), &[cmd, &scene, "--csv", "-"]);
        assert!(out.status.success(), "{cmd}");
        assert!(out.stdout.starts_with(b"t_s,"), "{cmd}");
    }
    let out = halfcar_in(dir.path(), &["frf", &scene, "--csv", "-"]);
    assert!(out.stdout.starts_with(b"frequency_hz,"));
    assert!(!dir.path().join("-").exists());

    // /dev/stdout (a link into /proc) is the process's own stdout, written in place: run as
    // root, the old writer renamed a regular file over the link.
    let out = halfcar_in(dir.path(), &["frf", &scene, "--csv", "/dev/stdout"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stdout.starts_with(b"frequency_hz,"));
    let link = std::fs::symlink_metadata("/dev/stdout").unwrap();
    assert!(link.file_type().is_symlink(), "/dev/stdout is still a link");
}

#[test]
fn a_recording_streams_to_standard_output_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), SHORT);
    for cmd in ["run", "compare"] {
        let file = halfcar_in(dir.path(), &[cmd, &scene, "--record", "r.mcap"]);
        assert!(file.status.success());
        let out = halfcar_in(dir.path(), &[cmd, &scene, "--record", "-"]);
        assert!(out.status.success());
        assert_eq!(
            out.stdout,
            std::fs::read(dir.path().join("r.mcap")).unwrap()
        );
    }
}

#[test]
fn two_outputs_on_standard_output_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), SHORT);
    for args in [
        vec!["linear", &scene, "--csv", "-", "--json"],
        vec!["run", &scene, "--csv", "-", "--record", "-"],
        vec!["compare", &scene, "--record", "-", "--json"],
    ] {
        let out = halfcar_in(dir.path(), &args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let e = String::from_utf8_lossy(&out.stderr);
        assert!(e.contains("standard output"), "{e}");
    }
    let out = halfcar_in(dir.path(), &["compare", &scene, "--plot", "-"]);
    assert_eq!(out.status.code(), Some(2));
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains(".png or .svg"), "{e}");
    assert_eq!(names(dir.path()), ["scene.toml"]);
}

#[test]
fn the_report_prints_on_standard_output() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), SHORT);
    let args = ["report", &scene, "--comfort-duration-s", "4", "--out"];
    let out = halfcar_in(dir.path(), &[&args[..], &["-"]].concat());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stdout.starts_with(b"<!DOCTYPE html>"));
    assert_eq!(names(dir.path()), ["scene.toml"]);
}

#[test]
fn a_symlinked_target_keeps_its_link() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), SHORT);
    std::fs::create_dir(dir.path().join("data")).unwrap();
    std::fs::write(dir.path().join("data/real.csv"), "old").unwrap();
    std::os::unix::fs::symlink("data/real.csv", dir.path().join("link.csv")).unwrap();
    std::os::unix::fs::symlink("data/new.csv", dir.path().join("dangling.csv")).unwrap();
    for link in ["link.csv", "dangling.csv"] {
        let out = halfcar_in(dir.path(), &["frf", &scene, "--csv", link]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let meta = std::fs::symlink_metadata(dir.path().join(link)).unwrap();
        assert!(meta.file_type().is_symlink(), "{link} is still a link");
    }
    for file in ["data/real.csv", "data/new.csv"] {
        let text = std::fs::read_to_string(dir.path().join(file)).unwrap();
        assert!(text.starts_with("frequency_hz,"), "{file}: {text:.40}");
    }
    assert_eq!(names(&dir.path().join("data")), ["new.csv", "real.csv"]);
}

#[test]
fn a_fifo_target_is_written_in_place() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), SHORT);
    let fifo = dir.path().join("pipe.csv");
    let made = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(made.success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read(fifo).unwrap())
    };
    let out = halfcar_in(dir.path(), &["linear", &scene, "--csv", "pipe.csv"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let got = reader.join().unwrap();
    assert!(got.starts_with(b"t_s,heave_m,"));
    assert_eq!(
        got.iter().filter(|&&b| b == b'\n').count(),
        502,
        "header + 501 rows"
    );
    let kind = std::fs::symlink_metadata(&fifo).unwrap().file_type();
    assert!(kind.is_fifo(), "the FIFO is still a FIFO");
    assert_eq!(names(dir.path()), ["pipe.csv", "scene.toml"]);
}

#[test]
fn dev_null_stays_a_device() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), SHORT);
    let out = halfcar_in(
        dir.path(),
        &["run", &scene, "--csv", "/dev/null", "--record", "/dev/null"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let kind = std::fs::symlink_metadata("/dev/null").unwrap().file_type();
    assert!(kind.is_char_device());
}

#[test]
fn a_planted_symlink_at_a_temporary_name_is_never_followed() {
    // Before: the temporary file was `.NAME.tmp-PID`, opened with File::create, so a link
    // planted under the next PIDs' names sent the output into the linked file. Plant links
    // under every nearby PID and under the new scheme's prefix, pointing at a victim file.
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), SHORT);
    let victim = dir.path().join("victim");
    std::fs::write(&victim, "secret").unwrap();
    let me = std::process::id();
    for pid in me.saturating_sub(50)..me + 2000 {
        let name = format!(".out.csv.tmp-{pid}");
        std::os::unix::fs::symlink(&victim, dir.path().join(name)).unwrap();
    }
    for suffix in ["", "a", "AAAAAA"] {
        let name = format!(".out.csv.{suffix}.tmp");
        std::os::unix::fs::symlink(&victim, dir.path().join(name)).unwrap();
    }
    let before = names(dir.path());
    let out = halfcar_in(dir.path(), &["linear", &scene, "--csv", "out.csv"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "secret");
    let after = names(dir.path());
    assert_eq!(after.len(), before.len() + 1, "only out.csv is new");
    assert!(std::fs::read_to_string(dir.path().join("out.csv"))
        .unwrap()
        .starts_with("t_s,"));
}

/// Runs `args` with stdout into a pipe whose reading end is already closed (a `head` that
/// has exited), so the first write meets a broken pipe.
fn into_closed_pipe(dir: &Path, args: &[&str]) -> std::process::ExitStatus {
    let mut reader = Command::new("true").stdin(Stdio::piped()).spawn().unwrap();
    let write_end = reader.stdin.take().unwrap();
    reader.wait().unwrap();
    let mut child = Command::new(BIN)
        .current_dir(dir)
        .args(args)
        .stdout(Stdio::from(write_end))
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let status = child.wait().unwrap();
    assert!(err.is_empty(), "{args:?}: nothing on stderr, got {err}");
    status
}

#[test]
fn a_closed_pipe_ends_every_command_quietly() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), SHORT);
    let s = scene.as_str();
    let commands: Vec<Vec<&str>> = vec![
        vec!["modes", s],
        vec!["modes", s, "--json"],
        vec!["linear", s],
        vec!["linear", s, "--json"],
        vec!["linear", s, "--csv", "-"],
        vec!["frf", s],
        vec!["frf", s, "--json"],
        vec!["run", s],
        vec!["run", s, "--json"],
        vec!["run", s, "--record", "-"],
        vec!["compare", s],
        vec!["compare", s, "--json"],
        vec!["sweep", s, "--set", "run.speed_kmh=5,10", "--no-timing"],
        vec!["report", s, "--comfort-duration-s", "4", "--out", "-"],
        vec!["completions", "bash"],
        vec!["--help"],
    ];
    for args in &commands {
        let status = into_closed_pipe(dir.path(), args);
        assert_eq!(
            status.signal(),
            Some(13),
            "{args:?}: SIGPIPE ends it (141 in a shell)"
        );
    }
    assert_eq!(names(dir.path()), ["scene.toml"], "nothing left behind");
}

#[test]
fn piped_into_head_every_command_exits_without_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), SHORT);
    for cmd in [
        "modes",
        "modes --json",
        "linear --json",
        "frf",
        "run",
        "run --json",
        "compare --json",
        "linear --csv -",
    ] {
        let (name, rest) = cmd.split_once(' ').unwrap_or((cmd, ""));
        let script =
            format!("'{BIN}' {name} '{scene}' {rest} | head -1; echo \"${{PIPESTATUS[0]}}\" >&2");
        let out = Command::new("bash")
            .arg("-c")
            .arg(&script)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        let status = err.lines().last().unwrap_or("");
        assert!(status == "0" || status == "141", "{cmd}: status {status}");
        assert!(!err.contains("panicked"), "{cmd}: {err}");
        assert_eq!(String::from_utf8_lossy(&out.stdout).lines().count(), 1);
    }
}

/// Starts `args` in `dir`, waits until `ready` holds (or 60 s), sends `signal`, and returns
/// the exit status.
fn interrupt(dir: &Path, args: &[&str], ready: impl Fn() -> bool, signal: i32) -> Option<i32> {
    let mut child = Command::new(BIN)
        .current_dir(dir)
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while !ready() {
        assert!(start.elapsed() < Duration::from_secs(60), "never ready");
        assert!(
            child.try_wait().unwrap().is_none(),
            "ended before the signal"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    // SAFETY: kill(2) on our own child's pid.
    let sent = unsafe { libc::kill(child.id() as i32, signal) };
    assert_eq!(sent, 0);
    child.wait().unwrap().code()
}

fn temporaries(dir: &Path) -> Vec<PathBuf> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.file_name().unwrap().to_string_lossy().ends_with(".tmp"))
        .collect()
}

#[test]
fn sigint_during_a_recording_leaves_no_temporary_file_and_the_target_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), LONG);
    std::fs::write(dir.path().join("run.mcap"), "keep").unwrap();
    let d = dir.path();
    let code = interrupt(
        d,
        &["run", &scene, "--record", "run.mcap"],
        || !temporaries(d).is_empty(),
        libc::SIGINT,
    );
    assert_eq!(code, Some(130));
    assert!(temporaries(d).is_empty(), "{:?}", names(d));
    assert_eq!(std::fs::read_to_string(d.join("run.mcap")).unwrap(), "keep");
    assert_eq!(names(d), ["run.mcap", "scene.toml"]);
}

#[test]
fn sigterm_during_a_csv_run_exits_143_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), LONG);
    std::fs::write(dir.path().join("run.csv"), "keep").unwrap();
    let d = dir.path();
    let started = Instant::now();
    let code = interrupt(
        d,
        &[
            "compare", &scene, "--csv", "run.csv", "--record", "run.mcap",
        ],
        || !temporaries(d).is_empty() && started.elapsed() > Duration::from_millis(300),
        libc::SIGTERM,
    );
    assert_eq!(code, Some(143));
    assert!(temporaries(d).is_empty(), "{:?}", names(d));
    assert_eq!(std::fs::read_to_string(d.join("run.csv")).unwrap(), "keep");
    assert_eq!(names(d), ["run.csv", "scene.toml"]);
}
