//! The scene loader, fuzzed (proptest): ready scenes mutated line by line and value by value,
//! in TOML and in JSON, random bytes, and random keys and values set the way sweeps set them.
//! Whatever the input: no panic; a refusal names a key or a line; through the CLI, exit code
//! 2 and no output file.
//!
//! The case counts keep `cargo test` short (a few seconds in a debug build). A longer run
//! (`PROPTEST_CASES=N` for each loader property, N/8 + 35 CLI runs):
//! `PROPTEST_CASES=20000 cargo test --test fuzz_scene` (docs/io.md).

use halfcar::scene::SceneDocument;
use proptest::prelude::*;
use proptest::test_runner::Config;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// `n`, or `PROPTEST_CASES` when set (a longer run).
fn cases(n: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(n)
}

/// Every ready scene: (path, text).
fn scenes() -> &'static [(PathBuf, String)] {
    static SCENES: OnceLock<Vec<(PathBuf, String)>> = OnceLock::new();
    SCENES.get_or_init(|| {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
        let mut v: Vec<(PathBuf, String)> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .map(|p| (p.clone(), std::fs::read_to_string(&p).unwrap()))
            .collect();
        v.sort();
        v
    })
}

/// Every key of the format, found by asking the loader itself: an unknown key in each table
/// is refused with the list of the keys allowed there.
fn known_keys() -> &'static [String] {
    static KEYS: OnceLock<Vec<String>> = OnceLock::new();
    KEYS.get_or_init(|| {
        let base = &scenes()
            .iter()
            .find(|s| s.1.contains("[[obstacle]]"))
            .unwrap()
            .1;
        let mut keys: Vec<String> = Vec::new();
        for table in ["[vehicle]", "[vehicle.front]", "[run]", "[[obstacle]]"] {
            let text = base.replacen(table, &format!("{table}\nzzz_probe = 1"), 1);
            probe(&text, &mut keys);
        }
        probe(&format!("zzz_probe = 1\n{base}"), &mut keys);
        probe(&format!("{base}\n[engine]\nzzz_probe = 1\n"), &mut keys);
        probe(&format!("{base}\n[initial]\nzzz_probe = 1\n"), &mut keys);
        keys.sort();
        keys.dedup();
        assert!(keys.len() > 40, "{keys:?}");
        keys
    })
}

fn probe(text: &str, keys: &mut Vec<String>) {
    let e = SceneDocument::from_toml_str(text.to_string(), Path::new("probe.toml")).unwrap_err();
    let m = e.to_string();
    let expected = m.split("expected ").nth(1).unwrap_or("");
    keys.extend(expected.split('`').skip(1).step_by(2).map(str::to_string));
}

/// Whether `message` names a line or a key of the format (as a whole word).
fn names_a_key_or_line(message: &str) -> bool {
    if message.contains("line ") {
        return true;
    }
    let words: Vec<&str> = message
        .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .collect();
    known_keys().iter().any(|k| words.contains(&k.as_str()))
}

/// A TOML value of any kind, often one that does not fit where it lands.
fn toml_value() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<i64>().prop_map(|i| i.to_string()),
        any::<f64>().prop_map(|f| format!("{f:?}")),
        Just("99999999999999999999".to_string()),
        Just("-0.0".to_string()),
        Just("nan".to_string()),
        Just("-inf".to_string()),
        Just("1e308".to_string()),
        Just("true".to_string()),
        Just("1979-05-27".to_string()),
        Just("[1, 2]".to_string()),
        Just("{ a = 1 }".to_string()),
        Just("[]".to_string()),
        "\"[a-z]{0,8}\"",
        Just("\"log\"".to_string()),
        Just("\"profile\"".to_string()),
        Just("\"../../etc/passwd\"".to_string()),
        Just("\"/dev/zero\"".to_string()),
    ]
}

/// A mutation of scene text.
#[derive(Debug, Clone)]
enum Mutation {
    /// The value of line `i` (if it has one) replaced.
    Value(usize, String),
    /// The key of line `i` renamed.
    Key(usize, String),
    /// Line `i` removed.
    Drop(usize),
    /// Line `i` written twice.
    Twice(usize),
    /// Bytes inserted at a fraction of the text.
    Insert(f64, Vec<u8>),
    /// The text cut at a fraction.
    Cut(f64),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        4 => (any::<usize>(), toml_value()).prop_map(|(i, v)| Mutation::Value(i, v)),
        2 => (any::<usize>(), "[a-z_]{1,24}").prop_map(|(i, k)| Mutation::Key(i, k)),
        2 => any::<usize>().prop_map(Mutation::Drop),
        1 => any::<usize>().prop_map(Mutation::Twice),
        1 => (0.0..1.0, proptest::collection::vec(any::<u8>(), 1..8))
            .prop_map(|(f, b)| Mutation::Insert(f, b)),
        1 => (0.0..1.0f64).prop_map(Mutation::Cut),
    ]
}

/// Applies `ms` to `text`, line by line (bytes for Insert and Cut).
fn mutate(text: &str, ms: &[Mutation]) -> Vec<u8> {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut tail: Option<(f64, Option<Vec<u8>>)> = None;
    for m in ms {
        let n = lines.len().max(1);
        match m {
            Mutation::Value(i, v) => {
                if let Some((k, _)) = lines[i % n].split_once('=') {
                    lines[i % n] = format!("{k}= {v}");
                }
            }
            Mutation::Key(i, key) => {
                if let Some((_, v)) = lines[i % n].split_once('=') {
                    lines[i % n] = format!("{key} ={v}");
                }
            }
            Mutation::Drop(i) if !lines.is_empty() => {
                lines.remove(i % n);
            }
            Mutation::Twice(i) if !lines.is_empty() => {
                let l = lines[i % n].clone();
                lines.insert(i % n, l);
            }
            Mutation::Insert(f, b) => tail = Some((*f, Some(b.clone()))),
            Mutation::Cut(f) => tail = Some((*f, None)),
            _ => {}
        }
    }
    let mut bytes = lines.join("\n").into_bytes();
    if let Some((f, insert)) = tail {
        let at = ((bytes.len() as f64) * f) as usize;
        match insert {
            Some(b) => {
                bytes.splice(at..at, b);
            }
            None => bytes.truncate(at),
        }
    }
    bytes
}

/// A TOML scene as JSON text (pretty, so mutating lines touches one key each).
fn as_json(text: &str) -> String {
    let v: serde_json::Value = toml::from_str(text).unwrap();
    serde_json::to_string_pretty(&v).unwrap()
}

/// Loads `bytes` as the file `name` beside the ready scenes (so profile files resolve) and
/// checks the outcome. Files are written to a temporary directory, named as given.
fn check_load(bytes: &[u8], name: &str) -> Result<(), TestCaseError> {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, bytes).unwrap();
    if let Err(e) = SceneDocument::load(&path) {
        let m = e.to_string();
        prop_assert!(
            m.starts_with(&path.display().to_string()),
            "names the file: {m}"
        );
        prop_assert!(!m.contains('\n'), "one line: {m}");
        prop_assert!(names_a_key_or_line(&m), "names no key or line: {m}");
    }
    Ok(())
}

proptest! {
    #![proptest_config(Config { cases: cases(384), failure_persistence: None, ..Config::default() })]

    #[test]
    fn a_mutated_toml_scene_is_loaded_or_refused_by_key_or_line(
        which in any::<usize>(),
        ms in proptest::collection::vec(mutation(), 1..4),
    ) {
        let (_, text) = &scenes()[which % scenes().len()];
        check_load(&mutate(text, &ms), "scene.toml")?;
    }

    #[test]
    fn a_mutated_json_scene_is_loaded_or_refused_by_key_or_line(
        which in any::<usize>(),
        ms in proptest::collection::vec(mutation(), 1..4),
    ) {
        let (_, text) = &scenes()[which % scenes().len()];
        let json = as_json(text).replace(": ", " = ");
        // Mutate with `=` as the separator, then back to JSON's `:`.
        let mutated = String::from_utf8_lossy(&mutate(&json, &ms)).replace(" = ", ": ");
        check_load(mutated.as_bytes(), "scene.json")?;
    }

    #[test]
    fn random_bytes_are_refused_by_key_or_line(
        bytes in proptest::collection::vec(any::<u8>(), 0..256),
        json in any::<bool>(),
    ) {
        check_load(&bytes, if json { "r.json" } else { "r.toml" })?;
    }

    #[test]
    fn random_keys_and_values_set_as_a_sweep_does(
        which in any::<usize>(),
        key in proptest::collection::vec(prop_oneof![
            3 => proptest::sample::select(known_keys().to_vec()),
            1 => "[a-z_]{1,10}",
            1 => "[0-9]{1,2}",
        ], 1..4),
        value in any::<f64>(),
    ) {
        let (path, _) = &scenes()[which % scenes().len()];
        let doc = SceneDocument::load(path).unwrap();
        let key = key.join(".");
        if let Err(e) = doc.edited(&[(&key, value)]) {
            let m = e.to_string();
            prop_assert!(names_a_key_or_line(&m) || m.contains(&key), "{key} = {value}: {m}");
        }
    }
}

proptest! {
    #![proptest_config(Config { cases: cases(40) / 8 + 35, failure_persistence: None, ..Config::default() })]

    #[test]
    fn the_cli_refuses_a_mutated_scene_with_exit_2_and_writes_nothing(
        which in any::<usize>(),
        ms in proptest::collection::vec(mutation(), 1..4),
        json in any::<bool>(),
    ) {
        let (_, text) = &scenes()[which % scenes().len()];
        let (bytes, name) = if json {
            let j = as_json(text).replace(": ", " = ");
            let m = String::from_utf8_lossy(&mutate(&j, &ms)).replace(" = ", ": ");
            (m.into_bytes(), "scene.json")
        } else {
            (mutate(text, &ms), "scene.toml")
        };
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join(name), &bytes).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_halfcar"))
            .current_dir(dir.path())
            .args(["frf", name, "--csv", "out.csv"])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        let files = std::fs::read_dir(dir.path()).unwrap().count();
        match out.status.code() {
            Some(0) => prop_assert_eq!(files, 2, "the scene and out.csv"),
            Some(2) => {
                prop_assert!(err.starts_with(&format!("halfcar: error: {name}: ")), "{}", err);
                prop_assert_eq!(err.trim().lines().count(), 1, "{}", err);
                prop_assert!(names_a_key_or_line(&err), "{}", err);
                prop_assert_eq!(files, 1, "nothing written beside the scene");
            }
            other => prop_assert!(false, "exit {:?}: {}", other, err),
        }
    }
}
