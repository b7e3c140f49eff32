//! A recording carries Foxglove's official JSON schemas byte for byte, and every `/tf` and
//! `/scene/*` message in it validates against them (the `jsonschema` crate). The schemas are
//! foxglove-sdk's `schemas/jsonschema/*.json`, kept in `foxglove/schemas/` with their licence.

#[macro_use]
mod common;

use halfcar::record::{
    FRAME_TRANSFORM_SCHEMA, SCENE_UPDATE_SCHEMA, TOPIC_CAR, TOPIC_ROAD, TOPIC_TF,
};
use serde_json::Value;
use std::collections::BTreeMap;
use std::process::Command;

/// Over a log, a bump, a step and a measured profile, with cylinder wheels: every primitive
/// kind the recorder draws (boxes, cylinders, triangle lists).
const SCENE: &str = paper_car!(
    "every road piece",
    r#"[run]
speed_kmh = 10.0
duration_s = 1.5
timestep_s = 0.001
[[obstacle]]
kind = "log"
at_m = 1.0
diameter_m = 0.1
[[obstacle]]
kind = "bump"
at_m = 2.0
height_m = 0.02
length_m = 0.5
[[obstacle]]
kind = "step"
at_m = 3.0
height_m = 0.01
[[obstacle]]
kind = "profile"
at_m = 4.0
file = "road.csv"
[engine]
wheel_shape = "cylinder"
"#
);

fn file(name: &str) -> Vec<u8> {
    let path = format!("{}/foxglove/schemas/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read(path).unwrap()
}

/// Records SCENE with `compare --record` through the CLI; returns the file's bytes.
fn recording() -> Vec<u8> {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("road.csv"),
        "x_m,height_m\n0,0\n0.2,0.01\n0.4,0\n",
    )
    .unwrap();
    std::fs::write(dir.path().join("s.toml"), SCENE).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_halfcar"))
        .current_dir(dir.path())
        .args(["compare", "s.toml", "--record", "r.mcap"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read(dir.path().join("r.mcap")).unwrap()
}

#[test]
fn the_embedded_schemas_are_the_official_files() {
    assert_eq!(
        FRAME_TRANSFORM_SCHEMA.as_bytes(),
        file("FrameTransform.json")
    );
    assert_eq!(SCENE_UPDATE_SCHEMA.as_bytes(), file("SceneUpdate.json"));
    let licence = String::from_utf8(file("LICENSE")).unwrap();
    assert!(licence.starts_with("MIT License"));

    let bytes = recording();
    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    let by_name: BTreeMap<&str, &[u8]> = summary
        .schemas
        .values()
        .map(|s| (s.name.as_str(), &s.data[..]))
        .collect();
    assert_eq!(
        by_name["foxglove.FrameTransform"],
        file("FrameTransform.json")
    );
    assert_eq!(by_name["foxglove.SceneUpdate"], file("SceneUpdate.json"));
}

#[test]
fn every_tf_and_scene_message_validates() {
    let tf =
        jsonschema::validator_for(&serde_json::from_str(FRAME_TRANSFORM_SCHEMA).unwrap()).unwrap();
    let scene =
        jsonschema::validator_for(&serde_json::from_str(SCENE_UPDATE_SCHEMA).unwrap()).unwrap();
    let bytes = recording();
    let mut counts = BTreeMap::new();
    let mut primitives = BTreeMap::new();
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        let topic = m.channel.topic.as_str();
        let v: Value = serde_json::from_slice(&m.data).unwrap();
        let validator = match topic {
            TOPIC_TF => &tf,
            TOPIC_ROAD | TOPIC_CAR => &scene,
            _ => continue,
        };
        let errors: Vec<String> = validator.iter_errors(&v).map(|e| e.to_string()).collect();
        assert!(
            errors.is_empty(),
            "{topic} at {} ns: {errors:?}",
            m.log_time
        );
        *counts.entry(topic.to_string()).or_insert(0) += 1;
        for entity in v["entities"].as_array().into_iter().flatten() {
            for kind in ["cubes", "cylinders", "triangles"] {
                *primitives.entry(kind).or_insert(0) += entity[kind].as_array().unwrap().len();
            }
        }
    }
    // 1.5 s at 100 Hz: 151 samples, three transforms each; one update per scene topic.
    assert_eq!(counts[TOPIC_TF], 3 * 151);
    assert_eq!(counts[TOPIC_ROAD], 1);
    assert_eq!(counts[TOPIC_CAR], 1);
    for (kind, n) in &primitives {
        assert!(*n > 0, "the recording draws {kind}");
    }
}

#[test]
fn the_validator_rejects_what_foxglove_would() {
    // The check can fail: a transform without its rotation, and an entity lacking a list.
    let tf =
        jsonschema::validator_for(&serde_json::from_str(FRAME_TRANSFORM_SCHEMA).unwrap()).unwrap();
    let bad: Value = serde_json::json!({
        "timestamp": {"sec": 0, "nsec": 0},
        "parent_frame_id": "world",
        "child_frame_id": "chassis",
        "translation": {"x": 0, "y": 0, "z": 0}
    });
    assert!(!tf.is_valid(&bad));
    let scene =
        jsonschema::validator_for(&serde_json::from_str(SCENE_UPDATE_SCHEMA).unwrap()).unwrap();
    let bad: Value = serde_json::json!({
        "deletions": [],
        "entities": [{"timestamp": {"sec": 0, "nsec": 0}, "frame_id": "world", "id": "x"}]
    });
    assert!(!scene.is_valid(&bad));
}

/// Records `scenes/NAME` with `compare --record` through the CLI; returns the file's bytes.
fn shipped_recording(name: &str) -> Vec<u8> {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("r.mcap");
    let scene = format!("{}/scenes/{name}", env!("CARGO_MANIFEST_DIR"));
    let out = Command::new(env!("CARGO_BIN_EXE_halfcar"))
        .args(["compare", &scene, "--record", target.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read(target).unwrap()
}

/// The dotted paths of every number in `v` that `schema` does not describe.
fn undescribed(v: &Value, schema: &Value, at: &str, out: &mut Vec<String>) {
    match v {
        Value::Object(o) => {
            for (k, x) in o {
                let path = format!("{at}.{k}");
                match schema["properties"].get(k) {
                    Some(s) => undescribed(x, s, &path, out),
                    None => out.push(path),
                }
            }
        }
        _ => {
            if schema.get("type").is_none() {
                out.push(at.to_string());
            }
        }
    }
}

/// `halfcar.Signals` is this crate's own schema: every `/signals` message of a rigid-wheel
/// car and of a car with tyres validates against the schema its recording carries, and the
/// schema describes every field the messages hold.
#[test]
fn every_signals_message_validates_against_its_own_schema() {
    for (what, bytes) in [
        ("rigid wheel", recording()),
        ("tyres", shipped_recording("baja-4dof.toml")),
    ] {
        let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
        let schema = summary
            .schemas
            .values()
            .find(|s| s.name == "halfcar.Signals")
            .unwrap();
        let schema: Value = serde_json::from_slice(&schema.data).unwrap();
        let validator = jsonschema::validator_for(&schema).unwrap();
        let mut n = 0;
        for m in mcap::MessageStream::new(&bytes).unwrap() {
            let m = m.unwrap();
            if m.channel.topic != "/signals" {
                continue;
            }
            let v: Value = serde_json::from_slice(&m.data).unwrap();
            let errors: Vec<String> = validator.iter_errors(&v).map(|e| e.to_string()).collect();
            assert!(errors.is_empty(), "{what} at {} ns: {errors:?}", m.log_time);
            let mut missing = Vec::new();
            undescribed(&v, &schema, "", &mut missing);
            assert!(missing.is_empty(), "{what}: not in the schema: {missing:?}");
            n += 1;
        }
        assert!(n > 100, "{what}: {n} messages");
    }
}
