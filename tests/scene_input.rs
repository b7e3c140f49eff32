//! Input files through the real binary and the library: a scene read once (so a pipe works),
//! only regular profile files of sane size, short escaped excerpts in errors, profiles as
//! spreadsheets write them, and scenes in JSON.
#![cfg(unix)]

#[macro_use]
mod common;

use halfcar::scene::SceneDocument;
use halfcar::Scene;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_halfcar");

fn bash(script: &str) -> Output {
    Command::new("bash").arg("-c").arg(script).output().unwrap()
}

fn halfcar(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().unwrap()
}

/// The paper's car for 0.5 s over a profile file `$file`.
fn profile_scene(file: &str) -> String {
    format!(
        "{}file = \"{file}\"\n",
        paper_car!(
            "profile",
            "[run]\nspeed_kmh = 10.0\nduration_s = 0.5\ntimestep_s = 0.001\n[[obstacle]]\nkind = \"profile\"\nat_m = 0.5\n"
        )
    )
}

const SHORT: &str = paper_car!(
    "short bump",
    "[run]\nspeed_kmh = 10.0\nduration_s = 0.5\ntimestep_s = 0.001\n[[obstacle]]\nkind = \"bump\"\nat_m = 0.5\nheight_m = 0.02\nlength_m = 1.0\n"
);

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn a_scene_from_a_pipe_is_read_once() {
    // `<(…)` is a pipe: reading it twice found it empty the second time.
    let dir = tempfile::tempdir().unwrap();
    let scene = write(dir.path(), "s.toml", SHORT);
    let s = scene.display();
    let d = dir.path().display();
    for cmd in [
        format!("'{BIN}' modes <(cat '{s}')"),
        format!("'{BIN}' run <(cat '{s}') --record '{d}/r.mcap'"),
        format!("'{BIN}' compare <(cat '{s}') --record '{d}/c.mcap'"),
        format!("'{BIN}' sweep <(cat '{s}') --set run.speed_kmh=5,10 --no-timing"),
    ] {
        let out = bash(&cmd);
        assert!(out.status.success(), "{cmd}: {}", stderr(&out));
    }
    let piped = bash(&format!(
        "'{BIN}' sweep <(cat '{s}') --set run.speed_kmh=5,10 --no-timing"
    ));
    let file = halfcar(&[
        "sweep",
        &s.to_string(),
        "--set",
        "run.speed_kmh=5,10",
        "--no-timing",
    ]);
    assert_eq!(
        piped.stdout, file.stdout,
        "the same sweep from a pipe and a file"
    );
}

#[test]
fn a_device_or_an_oversized_scene_is_refused() {
    let out = halfcar(&["modes", "/dev/zero"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("is a character device"),
        "{}",
        stderr(&out)
    );

    let dir = tempfile::tempdir().unwrap();
    let big = dir.path().join("big.toml");
    let f = std::fs::File::create(&big).unwrap();
    f.set_len(halfcar::scene::MAX_SCENE_BYTES + 1).unwrap();
    let out = halfcar(&["modes", big.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let e = stderr(&out);
    assert!(e.contains("larger than the limit of 16777216 bytes"), "{e}");
}

/// Runs `modes` on `scene` and returns within 20 s or fails (a FIFO must not hang it).
fn modes_at_once(scene: &Path) -> Output {
    let mut child = Command::new(BIN)
        .args(["modes", scene.to_str().unwrap()])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > Duration::from_secs(20) {
            child.kill().unwrap();
            panic!("halfcar hung on {}", scene.display());
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    child.wait_with_output().unwrap()
}

#[test]
fn a_fifo_or_device_profile_is_refused_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("fifo.csv");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    for (file, kind) in [
        ("fifo.csv", "named pipe (FIFO)"),
        ("/dev/zero", "character device"),
    ] {
        let scene = write(dir.path(), "s.toml", &profile_scene(file));
        let out = modes_at_once(&scene);
        assert_eq!(out.status.code(), Some(2));
        let e = stderr(&out);
        assert!(
            e.contains(&format!("is a {kind}, not a regular file")),
            "{e}"
        );
        assert!(e.contains("`obstacle.0.file`"), "{e}");
    }
}

#[test]
fn an_oversized_profile_is_refused_naming_the_limit() {
    let dir = tempfile::tempdir().unwrap();
    let big = std::fs::File::create(dir.path().join("big.csv")).unwrap();
    big.set_len(halfcar::road::profile::MAX_PROFILE_BYTES + 1)
        .unwrap();
    let scene = write(dir.path(), "s.toml", &profile_scene("big.csv"));
    let out = modes_at_once(&scene);
    assert_eq!(out.status.code(), Some(2));
    let e = stderr(&out);
    assert!(e.contains("limit of 268435456 bytes (256 MiB)"), "{e}");
}

#[test]
fn a_profile_error_quotes_a_short_escaped_excerpt() {
    // /proc/self/environ is the child's environment, NUL-separated: before, its first line
    // was echoed whole.
    let dir = tempfile::tempdir().unwrap();
    let scene = write(dir.path(), "s.toml", &profile_scene("/proc/self/environ"));
    let secret = "S".repeat(200);
    let out = Command::new(BIN)
        .env_clear()
        .env("A_SECRET", &secret)
        .args(["modes", scene.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let e = stderr(&out);
    assert!(!e.contains(&secret), "the value is not echoed: {e}");
    assert!(e.contains('…'), "the excerpt says it is cut: {e}");
    assert!(e.len() < 400, "{} bytes: {e}", e.len());
    assert!(!e.contains('\0'), "escaped");

    let long = format!("1.0,{}\n", "9".repeat(500));
    write(
        dir.path(),
        "long.csv",
        &format!("x_m,height_m\n0,0\n{long}"),
    );
    let scene = write(dir.path(), "s.toml", &profile_scene("long.csv"));
    let out = halfcar(&["modes", scene.to_str().unwrap()]);
    let e = stderr(&out);
    assert_eq!(out.status.code(), Some(2));
    assert!(e.contains("long.csv line 3"), "{e}");
    assert!(e.len() < 400, "{e}");
}

#[test]
fn a_profile_with_a_bom_a_quoted_header_and_crlf_loads() {
    // What Excel's "CSV UTF-8" writes: a byte-order mark, quoted fields, CRLF.
    let dir = tempfile::tempdir().unwrap();
    let plain = "x_m,height_m\n0,0\n0.5,0.02\n1.0,0\n";
    let excel = "\u{feff}\"x_m\",\"height_m\"\r\n\"0\",\"0\"\r\n0.5,0.02\r\n1.0,0\r\n";
    write(dir.path(), "plain.csv", plain);
    write(dir.path(), "excel.csv", excel);
    let a = Scene::from_toml_str(&profile_scene("plain.csv"), &dir.path().join("a.toml")).unwrap();
    let b = Scene::from_toml_str(&profile_scene("excel.csv"), &dir.path().join("b.toml")).unwrap();
    assert_eq!(a.obstacles().len(), 1);
    let (ja, jb) = (
        serde_json::to_value(&a).unwrap(),
        serde_json::to_value(&b).unwrap(),
    );
    assert_eq!(ja["obstacles"][0]["heights"], jb["obstacles"][0]["heights"]);
    assert_eq!(ja["obstacles"][0]["name"], "plain.csv");

    // Errors still name the file, the line and the fault.
    write(
        dir.path(),
        "bad.csv",
        "\u{feff}x_m,height_m\r\n0,0\r\n1,abc\r\n",
    );
    let e = Scene::from_toml_str(&profile_scene("bad.csv"), &dir.path().join("c.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("bad.csv line 3: height_m \"abc\" is not a number"),
        "{e}"
    );
}

#[test]
fn the_report_shows_the_profile_relative_to_the_scene() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("roads")).unwrap();
    write(
        dir.path(),
        "roads/track.csv",
        "x_m,height_m\n0,0\n0.5,0.02\n1.0,0\n",
    );
    let scene = write(dir.path(), "s.toml", &profile_scene("roads/track.csv"));
    let out = halfcar(&[
        "report",
        scene.to_str().unwrap(),
        "--comfort-duration-s",
        "4",
        "--out",
        "-",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let html = String::from_utf8(out.stdout).unwrap();
    assert!(html.contains("measured profile roads/track.csv"));
    assert!(
        !html.contains(dir.path().to_str().unwrap()),
        "no absolute path"
    );
}

/// A TOML scene as JSON, as Python's `json.dump(tomllib.load(f))` would write it.
fn as_json(toml_text: &str) -> String {
    let v: serde_json::Value = toml::from_str(toml_text).unwrap();
    serde_json::to_string_pretty(&v).unwrap()
}

#[test]
fn every_ready_scene_reads_the_same_from_json() {
    let scenes = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    for entry in std::fs::read_dir(&scenes).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        let toml = Scene::load(&path).unwrap();
        let json = Scene::from_json_str(&as_json(&text), &path.with_extension("json")).unwrap();
        assert_eq!(toml, json, "{}", path.display());
    }
}

#[test]
fn a_json_scene_runs_through_the_cli() {
    let dir = tempfile::tempdir().unwrap();
    let toml = write(dir.path(), "s.toml", SHORT);
    let json = write(dir.path(), "s.json", &as_json(SHORT));
    let (t, j) = (toml.to_str().unwrap(), json.to_str().unwrap());
    let a = halfcar(&["modes", t, "--json"]);
    let b = halfcar(&["modes", j, "--json"]);
    assert!(b.status.success(), "{}", stderr(&b));
    assert_eq!(a.stdout, b.stdout);
    let a = halfcar(&[
        "sweep",
        t,
        "--set",
        "vehicle.mass_kg=100,110",
        "--no-timing",
    ]);
    let b = halfcar(&[
        "sweep",
        j,
        "--set",
        "vehicle.mass_kg=100,110",
        "--no-timing",
    ]);
    assert!(b.status.success(), "{}", stderr(&b));
    assert_eq!(a.stdout, b.stdout);

    // The recording's metadata holds the scene as TOML, which loads to the same scene.
    let doc = SceneDocument::load(&json).unwrap();
    let again = Scene::from_toml_str(&doc.toml_text(), &toml).unwrap();
    assert_eq!(&again, doc.scene());
}

#[test]
fn json_errors_name_the_key_and_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let good = as_json(SHORT);
    for (from, to, needles) in [
        (
            "\"mass_kg\": 103.5",
            "\"mass_kg\": \"heavy\"",
            vec![
                "vehicle.mass_kg: expected a number, found the string \"heavy\"",
                "(line ",
            ],
        ),
        (
            "\"mass_kg\": 103.5",
            "\"mas_kg\": 103.5",
            vec!["unknown field `mas_kg`", "did you mean `mass_kg`", "line "],
        ),
        (
            "\"mass_kg\": 103.5,",
            "",
            vec!["`vehicle.mass_kg` is missing"],
        ),
        (
            "\"height_m\": 0.02",
            "\"height_m\": 0.02, \"seed\": 18446744073709551616",
            vec!["obstacle.0.seed: expected an integer"],
        ),
        (
            "\"mass_kg\": 103.5",
            "\"mass_kg\": -1",
            vec!["`vehicle.mass_kg` = -1 is out of range"],
        ),
        ("{", "{ x", vec!["line 1, column 3"]),
        // A key with a newline (found by the fuzzer): quoted escaped, the message one line.
        (
            "\"mass_kg\": 103.5",
            "\"mass\\nkg\": 103.5",
            vec!["unknown field `mass\\nkg`"],
        ),
    ] {
        assert!(good.contains(from), "{from}");
        let path = write(dir.path(), "bad.json", &good.replacen(from, to, 1));
        let out = halfcar(&["modes", path.to_str().unwrap()]);
        let e = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{e}");
        assert!(e.contains("bad.json"), "{e}");
        assert_eq!(e.trim().lines().count(), 1, "{e}");
        for n in needles {
            assert!(e.contains(n), "{n:?} in {e}");
        }
    }
    // `null` is an absent key, as for any optional key.
    let nulls = good.replacen(
        "\"mass_kg\": 103.5",
        "\"mass_kg\": 103.5, \"seat_x_m\": null",
        1,
    );
    let path = write(dir.path(), "null.json", &nulls);
    assert!(halfcar(&["modes", path.to_str().unwrap()]).status.success());
}
