//! Shared test fixtures: the paper's car, the short log scene, the shipped scenes, the CLI
//! runner and the helpers that read what it prints.
//!
//! Each test file includes this with `mod common;` (`#[macro_use]` for `paper_car!`) and uses
//! a part of it.
#![allow(dead_code)]

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Scene text for the paper's car (Table 1, ζ = 0.4 on both axles) named `$name`, followed by
/// `$rest` (the `[run]` table, obstacles, `[engine]`). A `const`-friendly macro: `concat!`
/// of literals.
#[macro_export]
macro_rules! paper_car {
    ($name:literal, $rest:literal) => {
        concat!(
            "\nname = \"",
            $name,
            "\"\n",
            "[vehicle]\nmass_kg = 103.5\npitch_inertia_kg_m2 = 64.35\n",
            "[vehicle.front]\ncg_distance_m = 0.708\nstiffness_n_per_m = 9859.46\ndamping_ratio = 0.4\n",
            "[vehicle.rear]\ncg_distance_m = 0.630\nstiffness_n_per_m = 18402.70\ndamping_ratio = 0.4\n",
            $rest
        )
    };
}

/// The paper's car over its 40 cm log at 20 km/h, cut to 1 s at 1 ms (1000 steps) with the
/// log at 1 m: short enough for a debug build, and both wheels still leave the ground.
pub const SHORT_LOG: &str = paper_car!(
    "short log run",
    r#"[run]
speed_kmh = 20.0
duration_s = 1.0
timestep_s = 0.001
[[obstacle]]
kind = "log"
at_m = 1.0
diameter_m = 0.4
"#
);

/// [`SHORT_LOG`] with an absurd initial heave rate (900 m/s) that flies the car off: the
/// engine stops it as diverged.
pub fn diverging_log() -> String {
    SHORT_LOG.replace(
        "[[obstacle]]",
        "[initial]\nheave_velocity_m_s = 900.0\n[[obstacle]]",
    )
}

/// A command for the `halfcar` binary under test, for what `halfcar` cannot set (the
/// working directory).
pub fn command() -> Command {
    Command::new(env!("CARGO_BIN_EXE_halfcar"))
}

/// Runs `halfcar ARGS` to the end.
pub fn halfcar(args: &[&str]) -> Output {
    command().args(args).output().expect("the binary runs")
}

/// Runs `halfcar ARGS` like [`halfcar`], killing it and failing the test if it takes longer
/// than `limit` (a hang guard, not a timing check: limits are many times the expected time).
pub fn halfcar_within(args: &[&str], limit: std::time::Duration) -> Output {
    let dir = tempfile::tempdir().unwrap();
    let out = std::fs::File::create(dir.path().join("stdout")).unwrap();
    let err = std::fs::File::create(dir.path().join("stderr")).unwrap();
    let mut child = command()
        .args(args)
        .stdout(out)
        .stderr(err)
        .spawn()
        .expect("the binary runs");
    let start = std::time::Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > limit {
            child.kill().unwrap();
            child.wait().unwrap();
            panic!("halfcar {args:?} ran over {limit:?}");
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    };
    Output {
        status,
        stdout: std::fs::read(dir.path().join("stdout")).unwrap(),
        stderr: std::fs::read(dir.path().join("stderr")).unwrap(),
    }
}

/// Runs `halfcar ARGS` with its output discarded and returns whether it exited 0 and its peak
/// resident memory, KiB (the kernel's `ru_maxrss` of the child).
#[cfg(target_os = "linux")]
pub fn peak_rss_kib(args: &[&str]) -> (bool, u64) {
    #[allow(clippy::zombie_processes)] // reaped by wait4 below
    let child = command()
        .args(args)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("the binary runs");
    let mut status = 0;
    // SAFETY: rusage is plain data, and wait4 reaps only our own child, once.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = unsafe { libc::wait4(child.id() as i32, &mut status, 0, &mut usage) };
    assert_eq!(pid, child.id() as i32, "wait4 reaps the child");
    let exited_0 = libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0;
    (exited_0, usage.ru_maxrss as u64)
}

/// Asserts the run exited 0 (printing its exit code and stderr if not) and returns stdout.
pub fn ok(out: &Output) -> String {
    assert!(
        out.status.success(),
        "exit {:?}: {}",
        out.status.code(),
        stderr(out)
    );
    String::from_utf8(out.stdout.clone()).expect("stdout is UTF-8")
}

/// [`ok`], then stdout parsed as JSON.
pub fn json(out: &Output) -> Value {
    serde_json::from_str(&ok(out)).expect("stdout is JSON")
}

/// The keys of a JSON object in the order printed (serde_json's `preserve_order`).
pub fn keys(v: &Value) -> Vec<&str> {
    v.as_object()
        .expect("a JSON object")
        .keys()
        .map(|k| k.as_str())
        .collect()
}

/// The run's stderr as text.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The shipped scenes' folder, `scenes/` at the crate root.
pub fn scenes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes")
}

/// A shipped scene, `scenes/NAME` (e.g. `"baja-paper.toml"`).
pub fn scene_path(name: &str) -> PathBuf {
    scenes_dir().join(name)
}

/// A shipped scene's path as a command-line argument.
pub fn scene_arg(name: &str) -> String {
    let path = scene_path(name);
    path.to_str().expect("a UTF-8 path").to_string()
}

/// The text of a shipped scene, `scenes/NAME`.
pub fn scene_text(name: &str) -> String {
    let path = scene_path(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A new temporary directory holding `contents` as the file `name`; the directory is removed
/// when the returned guard drops.
pub fn temp_scene(name: &str, contents: impl AsRef<[u8]>) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join(name);
    std::fs::write(&path, contents).expect("the scene file writes");
    (dir, path)
}

/// The names of the entries of `dir`, sorted.
pub fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("the directory reads")
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// A CSV of numbers: its header's column names and its rows.
pub fn parse_csv(csv: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = csv.lines();
    let header = lines
        .next()
        .expect("a header")
        .split(',')
        .map(String::from)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect())
        .collect();
    (header, rows)
}

/// Relative difference |a − b| / |b|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}
