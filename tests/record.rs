//! MCAP recordings: read back with the `mcap` crate's reader, schemas, channels,
//! counts against duration × rate, monotonic log times, heave equal to the engine's own run,
//! byte-identical files, metadata, and atomic output through the CLI.

mod common;

use common::{diverging_log, files_in, halfcar, json, ok, stderr, temp_scene, SHORT_LOG};
use halfcar::engine;
use halfcar::record::{
    LinearPoint, RecordFile, RecordOptions, Recorder, FRAME_CHASSIS, FRAME_WORLD, TOPIC_CAR,
    TOPIC_ROAD, TOPIC_SIGNALS, TOPIC_TF,
};
use halfcar::Scene;
use serde_json::Value;
use std::collections::BTreeMap;
use std::io::Cursor;
use std::path::Path;

fn scene(text: &str) -> Scene {
    Scene::from_toml_str(text, Path::new("test.toml")).expect("a valid scene")
}

fn options(rate_hz: f64, text: &str) -> RecordOptions {
    RecordOptions {
        rate_hz,
        scene_text: Some(text.to_string()),
        command: "run".into(),
    }
}

/// Records a scene in memory; returns the bytes and the run.
fn record(text: &str, rate_hz: f64, linear: bool) -> (Vec<u8>, engine::EngineRun) {
    let scene = scene(text);
    let mut rec = Recorder::new(Cursor::new(Vec::new()), &scene, &options(rate_hz, text)).unwrap();
    let run = engine::run_observed(&scene, &mut |s| {
        let l = linear.then_some(LinearPoint {
            heave_m: 0.5 * s.heave_m,
            pitch_rad: -s.pitch_rad,
        });
        rec.observe(s, l)
    })
    .unwrap();
    let (cursor, stats) = rec.finish().unwrap();
    let bytes = cursor.into_inner();
    assert_eq!(stats.messages, 4 * stats.samples + 2);
    (bytes, run)
}

/// Every message: (topic, log time ns, JSON).
fn messages(bytes: &[u8]) -> Vec<(String, u64, Value)> {
    messages_text(bytes)
        .into_iter()
        .map(|(topic, t, text)| (topic, t, serde_json::from_str(&text).unwrap()))
        .collect()
}

/// Every message: (topic, log time ns, JSON text).
fn messages_text(bytes: &[u8]) -> Vec<(String, u64, String)> {
    mcap::MessageStream::new(bytes)
        .unwrap()
        .map(|m| {
            let m = m.unwrap();
            assert_eq!(m.channel.message_encoding, "json");
            (
                m.channel.topic.clone(),
                m.log_time,
                String::from_utf8(m.data.into_owned()).unwrap(),
            )
        })
        .collect()
}

/// A number in a message's JSON text, parsed exactly with `str::parse::<f64>` (serde_json's
/// default float parser may be one ulp off). `path` is a sequence of keys searched in order
/// (the recorder writes fields in a fixed order), e.g. `["front", "deflection_m"]`.
fn exact(text: &str, path: &[&str]) -> f64 {
    let mut at = 0;
    for key in path {
        let pat = format!("\"{key}\":");
        at += text[at..]
            .find(&pat)
            .unwrap_or_else(|| panic!("{key} in {text}"))
            + pat.len();
    }
    let end = text[at..].find([',', '}']).map_or(text.len(), |e| at + e);
    text[at..end].parse().unwrap()
}

fn on<'a>(all: &'a [(String, u64, Value)], topic: &str) -> Vec<&'a (String, u64, Value)> {
    all.iter().filter(|m| m.0 == topic).collect()
}

#[test]
fn summary_has_the_schemas_channels_statistics_and_indexes() {
    let (bytes, _) = record(SHORT_LOG, 100.0, false);
    let summary = mcap::Summary::read(&bytes)
        .unwrap()
        .expect("a summary section");
    let mut schemas: Vec<(String, String)> = summary
        .schemas
        .values()
        .map(|s| (s.name.clone(), s.encoding.clone()))
        .collect();
    schemas.sort();
    assert_eq!(
        schemas,
        [
            (
                "foxglove.FrameTransform".to_string(),
                "jsonschema".to_string()
            ),
            ("foxglove.SceneUpdate".into(), "jsonschema".into()),
            ("halfcar.Signals".into(), "jsonschema".into()),
        ]
    );
    for s in summary.schemas.values() {
        let v: Value = serde_json::from_slice(&s.data).expect("schemas are JSON");
        assert_eq!(v["title"], s.name.as_str());
    }
    let channels: BTreeMap<String, String> = summary
        .channels
        .values()
        .map(|c| (c.topic.clone(), c.schema.as_ref().unwrap().name.clone()))
        .collect();
    assert_eq!(channels[TOPIC_TF], "foxglove.FrameTransform");
    assert_eq!(channels[TOPIC_SIGNALS], "halfcar.Signals");
    assert_eq!(channels[TOPIC_ROAD], "foxglove.SceneUpdate");
    assert_eq!(channels[TOPIC_CAR], "foxglove.SceneUpdate");
    assert_eq!(channels.len(), 4);

    let stats = summary.stats.as_ref().expect("statistics");
    let count = |topic: &str| {
        let id = summary
            .channels
            .values()
            .find(|c| c.topic == topic)
            .unwrap()
            .id;
        stats.channel_message_counts[&id]
    };
    // 1 s at 100 Hz: ticks 0, 10, ..., 1000 ms.
    assert_eq!(count(TOPIC_SIGNALS), 101);
    assert_eq!(count(TOPIC_TF), 3 * 101);
    assert_eq!(count(TOPIC_ROAD), 1);
    assert_eq!(count(TOPIC_CAR), 1);
    assert_eq!(stats.message_start_time, 0);
    assert_eq!(stats.message_end_time, 1_000_000_000);
    assert_eq!(stats.metadata_count, 1);

    assert!(!summary.chunk_indexes.is_empty());
    for ci in &summary.chunk_indexes {
        assert_eq!(ci.compression, "lz4");
        assert!(ci.compressed_size < ci.uncompressed_size);
        let indexes = summary.read_message_indexes(&bytes, ci).unwrap();
        assert!(!indexes.is_empty(), "message indexes for every chunk");
    }
}

#[test]
fn log_times_rise_and_heave_is_the_engines_own() {
    let text = SHORT_LOG;
    let (bytes, observed_run) = record(text, 100.0, false);
    let run = engine::run(&scene(text)).unwrap();
    assert_eq!(
        run.heave_m, observed_run.heave_m,
        "recording does not disturb the run"
    );
    let all = messages(&bytes);
    // Log times never go back across the file, and rise strictly on /signals.
    for w in all.windows(2) {
        assert!(w[1].1 >= w[0].1, "{} then {}", w[0].1, w[1].1);
    }
    let signals = on(&all, TOPIC_SIGNALS);
    assert_eq!(signals.len(), 101);
    for w in signals.windows(2) {
        assert!(w[1].1 > w[0].1);
    }
    let texts = messages_text(&bytes);
    let texts: Vec<&String> = texts
        .iter()
        .filter(|m| m.0 == TOPIC_SIGNALS)
        .map(|m| &m.2)
        .collect();
    let dt = 0.001;
    for (k, ((_, t_ns, v), text)) in signals.iter().zip(&texts).enumerate() {
        assert_eq!(*t_ns, 10_000_000 * k as u64, "one sample every 10 ms");
        let i = (exact(text, &["t_s"]) / dt).round() as usize;
        assert_eq!(i, 10 * k);
        assert_eq!(exact(text, &["t_s"]), run.t_s[i]);
        assert_eq!(
            exact(text, &["heave_m"]),
            run.heave_m[i],
            "t = {}",
            run.t_s[i]
        );
        assert_eq!(exact(text, &["pitch_rad"]), run.pitch_rad[i]);
        assert_eq!(
            exact(text, &["front", "deflection_m"]),
            run.wheels[0].deflection_m[i]
        );
        assert_eq!(exact(text, &["rear", "force_n"]), run.wheels[1].force_n[i]);
        assert_eq!(exact(text, &["front", "contact"]), run.wheels[0].contact[i]);
        assert_eq!(
            v["timestamp"]["sec"].as_u64().unwrap(),
            t_ns / 1_000_000_000
        );
        assert_eq!(
            v["timestamp"]["nsec"].as_u64().unwrap(),
            t_ns % 1_000_000_000
        );
        assert!(v.get("linear").is_none(), "no linear prediction on run");
    }
    // The log throws the car: the front wheel leaves the road in the recording too.
    assert!(signals.iter().any(|m| m.2["front"]["contact"] == 0));
}

#[test]
fn transforms_follow_the_chassis_in_foxglove_axes() {
    let (bytes, run) = record(SHORT_LOG, 100.0, false);
    let all = messages(&bytes);
    let tf = on(&all, TOPIC_TF);
    assert_eq!(tf.len(), 303);
    let dt = 0.001;
    for (k, m) in tf.chunks(3).enumerate() {
        let i = 10 * k;
        let chassis = &m[0].2;
        assert_eq!(chassis["parent_frame_id"], FRAME_WORLD);
        assert_eq!(chassis["child_frame_id"], FRAME_CHASSIS);
        assert_eq!(m[1].2["child_frame_id"], "front_wheel");
        assert_eq!(m[2].2["child_frame_id"], "rear_wheel");
        assert_eq!(m[1].2["parent_frame_id"], FRAME_CHASSIS);
        // z-up: the chassis height is Foxglove z; it moves along x; nothing across.
        let t = &chassis["translation"];
        let cg_height_m = 0.29;
        assert!((t["z"].as_f64().unwrap() - (cg_height_m + run.heave_m[i])).abs() < 1e-5);
        assert!((t["x"].as_f64().unwrap() - (-0.708 + 20.0 / 3.6 * i as f64 * dt)).abs() < 1e-3);
        assert_eq!(t["y"].as_f64().unwrap(), 0.0);
        // Pitch about halfcar +z is about Foxglove −y, same angle.
        let q = &chassis["rotation"];
        let angle = 2.0 * (-q["y"].as_f64().unwrap()).atan2(q["w"].as_f64().unwrap());
        assert!(
            (angle - run.pitch_rad[i]).abs() < 1e-12,
            "{angle} vs {}",
            run.pitch_rad[i]
        );
        // The front wheel sits ahead of the CG in the chassis frame, the rear behind.
        let fx = m[1].2["translation"]["x"].as_f64().unwrap();
        let rx = m[2].2["translation"]["x"].as_f64().unwrap();
        assert!(
            (fx - 0.708).abs() < 0.05 && (rx + 0.630).abs() < 0.05,
            "{fx} {rx}"
        );
    }
}

#[test]
fn the_static_scene_is_sent_once_with_the_real_shapes() {
    let (bytes, _) = record(SHORT_LOG, 100.0, false);
    let all = messages(&bytes);
    let road = on(&all, TOPIC_ROAD);
    assert_eq!(road.len(), 1);
    assert_eq!(road[0].1, 0);
    let e = &road[0].2["entities"][0];
    assert_eq!(e["frame_id"], FRAME_WORLD);
    assert_eq!(e["lifetime"]["sec"], 0);
    // The log: a cylinder 0.4 m across, centred 0.2 m up at s = 1.2 m, lying across (±y).
    let logs = e["cylinders"].as_array().unwrap();
    assert_eq!(logs.len(), 1);
    let log = &logs[0];
    assert!((log["size"]["x"].as_f64().unwrap() - 0.4).abs() < 1e-6);
    assert!((log["pose"]["position"]["x"].as_f64().unwrap() - 1.2).abs() < 1e-6);
    assert!((log["pose"]["position"]["z"].as_f64().unwrap() - 0.2).abs() < 1e-6);
    let q = &log["pose"]["orientation"];
    // A rotation about x by ±90° turns the cylinder's z axis onto y.
    assert!((q["x"].as_f64().unwrap().abs() - 0.5_f64.sqrt()).abs() < 1e-6);
    // The ground: a box whose top is at z = 0.
    let ground = &e["cubes"][0];
    let top = ground["pose"]["position"]["z"].as_f64().unwrap()
        + 0.5 * ground["size"]["z"].as_f64().unwrap();
    assert!(top.abs() < 1e-6, "{top}");

    let car = on(&all, TOPIC_CAR);
    assert_eq!(car.len(), 1);
    let frames: Vec<&str> = car[0].2["entities"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            assert_eq!(e["frame_locked"], true);
            e["frame_id"].as_str().unwrap()
        })
        .collect();
    assert_eq!(frames, ["chassis", "front_wheel", "rear_wheel"]);
    let wheel = &car[0].2["entities"][1]["cylinders"][0];
    assert!(
        (wheel["size"]["x"].as_f64().unwrap() - 0.58).abs() < 1e-9,
        "2 × 0.29 m"
    );
}

#[test]
fn a_bump_profile_is_drawn_as_triangles_on_its_heights() {
    let text = SHORT_LOG.replace(
        "kind = \"log\"\nat_m = 1.0\ndiameter_m = 0.4",
        "kind = \"bump\"\nat_m = 1.0\nheight_m = 0.05\nlength_m = 2.0",
    );
    let (bytes, _) = record(&text, 100.0, false);
    let all = messages(&bytes);
    let e = &on(&all, TOPIC_ROAD)[0].2["entities"][0];
    let tris = e["triangles"].as_array().unwrap();
    assert_eq!(tris.len(), 1);
    let t = &tris[0];
    let origin_x = t["pose"]["position"]["x"].as_f64().unwrap();
    let points = t["points"].as_array().unwrap();
    assert_eq!(points.len() % 3, 0);
    let top = points
        .iter()
        .map(|p| p["z"].as_f64().unwrap())
        .fold(f64::NEG_INFINITY, f64::max);
    assert!((top - 0.05).abs() < 1e-4, "crest {top}");
    let xs: Vec<f64> = points
        .iter()
        .map(|p| origin_x + p["x"].as_f64().unwrap())
        .collect();
    let (lo, hi) = xs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(*x), b.max(*x))
        });
    assert!(
        (lo - 1.0).abs() < 1e-4 && (hi - 3.0).abs() < 1e-4,
        "{lo}..{hi}"
    );
}

#[test]
fn decimation_keeps_the_first_sample_at_or_after_each_tick() {
    // 30 Hz does not divide 1 kHz: ticks at k/30 s, samples every 1 ms.
    let (bytes, _) = record(SHORT_LOG, 30.0, false);
    let all = messages(&bytes);
    let times: Vec<u64> = on(&all, TOPIC_SIGNALS).iter().map(|m| m.1).collect();
    assert_eq!(times.len(), 31, "floor(1 s × 30 Hz) + 1");
    for (k, t) in times.iter().enumerate() {
        let want_ms = (k as u64 * 1000).div_ceil(30);
        assert_eq!(*t, want_ms * 1_000_000, "tick {k}");
    }
    // Above the physics rate: every sample, once.
    let (bytes, run) = record(SHORT_LOG, 5000.0, false);
    let all = messages(&bytes);
    assert_eq!(on(&all, TOPIC_SIGNALS).len(), run.t_s.len());
}

#[test]
fn the_linear_prediction_is_recorded_beside_the_engines() {
    let (bytes, run) = record(SHORT_LOG, 100.0, true);
    let texts = messages_text(&bytes);
    let signals: Vec<&String> = texts
        .iter()
        .filter(|m| m.0 == TOPIC_SIGNALS)
        .map(|m| &m.2)
        .collect();
    assert_eq!(signals.len(), 101);
    for (k, text) in signals.iter().enumerate() {
        let i = 10 * k;
        let l = |key: &str| exact(text, &["linear", key]);
        assert_eq!(l("heave_m"), 0.5 * run.heave_m[i]);
        assert_eq!(l("pitch_rad"), -run.pitch_rad[i]);
        assert_eq!(
            l("heave_difference_m"),
            run.heave_m[i] - 0.5 * run.heave_m[i]
        );
        assert_eq!(l("pitch_difference_rad"), 2.0 * run.pitch_rad[i]);
    }
}

#[test]
fn metadata_explains_the_recording() {
    let (bytes, _) = record(SHORT_LOG, 100.0, false);
    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    assert_eq!(summary.metadata_indexes.len(), 1);
    let md = mcap::read::metadata(&bytes, &summary.metadata_indexes[0]).unwrap();
    assert_eq!(md.name, "halfcar");
    let m = &md.metadata;
    assert_eq!(m["scene_toml"], SHORT_LOG);
    assert_eq!(m["halfcar_version"], env!("CARGO_PKG_VERSION"));
    let s = scene(SHORT_LOG);
    let e = s.engine();
    assert_eq!(m["solver_iterations"], e.solver_iterations.to_string());
    assert_eq!(m["timestep_s"], "0.001");
    assert_eq!(m["record_hz"], "100");
    assert_eq!(
        m["contact_natural_frequency_hz"],
        e.contact_natural_frequency_hz.to_string()
    );
    assert_eq!(
        m["contact_damping_ratio"],
        e.contact_damping_ratio.to_string()
    );
    assert_eq!(m["drive"], "rig");
    assert_eq!(m["scene_name"], "short log run");
    // The validated scene, with every default filled in, as JSON (not a Rust Debug dump).
    let v: Value = serde_json::from_str(&m["scene_validated"]).unwrap();
    assert_eq!(v["name"], "short log run");
    assert_eq!(v["vehicle"]["mass_kg"], 103.5);
    assert_eq!(v["vehicle"]["front"]["wheel_radius_m"], 0.29);
    assert_eq!(v["run"]["timestep_s"], 0.001);
    assert_eq!(v["engine"]["drive"], "rig");
    assert_eq!(v["engine"]["solver_iterations"], e.solver_iterations);
    assert_eq!(v["obstacles"][0]["kind"], "log");
    assert_eq!(v["obstacles"][0]["diameter_m"], 0.4);
}

#[test]
fn a_recording_into_a_missing_directory_says_the_os_error_once() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("s.toml");
    std::fs::write(&scene, SHORT_LOG).unwrap();
    let target = dir.path().join("missing/x.mcap");
    let out = halfcar(&[
        "run",
        scene.to_str().unwrap(),
        "--record",
        target.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1));
    let e = String::from_utf8_lossy(&out.stderr);
    assert_eq!(e.matches("No such file or directory").count(), 1, "{e}");
    assert!(
        e.contains(&format!("cannot write the recording {}", target.display())),
        "{e}"
    );
    assert!(!e.contains(".x.mcap."), "no temporary name: {e}");
}

#[test]
fn the_same_scene_gives_byte_identical_recordings() {
    let (a, _) = record(SHORT_LOG, 100.0, false);
    let (b, _) = record(SHORT_LOG, 100.0, false);
    assert!(
        a == b,
        "two recordings differ ({} vs {} bytes)",
        a.len(),
        b.len()
    );
    let (c, _) = record(SHORT_LOG, 50.0, false);
    assert!(a != c, "the rate shows in the file");
}

#[test]
fn a_bad_rate_is_refused() {
    let s = scene(SHORT_LOG);
    for hz in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let r = Recorder::new(Cursor::new(Vec::new()), &s, &options(hz, SHORT_LOG));
        assert!(r.is_err(), "{hz}");
    }
}

#[test]
fn a_record_file_dropped_without_commit_leaves_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("run.mcap");
    let s = scene(SHORT_LOG);
    let mut rec = RecordFile::create(&target, &s, &options(100.0, SHORT_LOG)).unwrap();
    let tmp = rec.temp_path().unwrap().to_path_buf();
    assert_ne!(tmp, target);
    assert_eq!(
        tmp.parent(),
        target.parent(),
        "the temporary file is beside the target"
    );
    assert!(tmp.exists());
    let mut sim = engine::Simulation::new(&s).unwrap();
    rec.observe(sim.sample(), None);
    for _ in 0..100 {
        let sample = *sim.step().unwrap();
        rec.observe(&sample, None);
    }
    drop(rec);
    assert!(!target.exists());
    assert!(files_in(dir.path()).is_empty());

    // Committed, the target appears and the temporary file is gone.
    let mut rec = RecordFile::create(&target, &s, &options(100.0, SHORT_LOG)).unwrap();
    engine::run_observed(&s, &mut |x| rec.observe(x, None)).unwrap();
    let stats = rec.commit().unwrap();
    assert_eq!(stats.samples, 101);
    assert_eq!(files_in(dir.path()), ["run.mcap"]);
    let (mem, _) = record(SHORT_LOG, 100.0, false);
    assert!(
        std::fs::read(&target).unwrap() == mem,
        "file and memory recordings agree"
    );
}

#[test]
fn cli_run_record_writes_a_readable_recording() {
    let (dir, scene_file) = temp_scene("log.toml", SHORT_LOG);
    let out_file = dir.path().join("log.mcap");
    let v = json(&halfcar(&[
        "run",
        scene_file.to_str().unwrap(),
        "--record",
        out_file.to_str().unwrap(),
        "--record-hz",
        "50",
        "--json",
    ]));
    assert_eq!(v["steps"], 1000);
    let bytes = std::fs::read(&out_file).unwrap();
    let all = messages(&bytes);
    assert_eq!(on(&all, TOPIC_SIGNALS).len(), 51, "1 s at 50 Hz");
    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    let md = mcap::read::metadata(&bytes, &summary.metadata_indexes[0]).unwrap();
    assert_eq!(md.metadata["scene_toml"], SHORT_LOG, "the file's own text");
    assert_eq!(md.metadata["record_hz"], "50");
    assert_eq!(
        files_in(dir.path()),
        ["log.mcap", "log.toml"],
        "no temp file left"
    );

    // Same scene again through the CLI: the same bytes.
    let again = dir.path().join("again.mcap");
    ok(&halfcar(&[
        "run",
        scene_file.to_str().unwrap(),
        "--record",
        again.to_str().unwrap(),
        "--record-hz",
        "50",
    ]));
    assert!(std::fs::read(&again).unwrap() == bytes);

    let bad = halfcar(&[
        "run",
        scene_file.to_str().unwrap(),
        "--record",
        out_file.to_str().unwrap(),
        "--record-hz",
        "0",
    ]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn cli_diverging_run_leaves_no_recording() {
    let (dir, scene_file) = temp_scene("diverge.toml", diverging_log());
    let target = dir.path().join("out.mcap");
    let out = halfcar(&[
        "run",
        scene_file.to_str().unwrap(),
        "--record",
        target.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    assert!(stderr(&out).contains("diverged"));
    assert!(!target.exists());
    assert_eq!(
        files_in(dir.path()),
        ["diverge.toml"],
        "only the scene file: no target, no temporary file"
    );
}

#[test]
fn the_layout_shows_the_recorded_topics_and_fields() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/foxglove/halfcar-layout.json");
    let layout: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let panels = layout["configById"].as_object().unwrap();
    let three_d: Vec<&Value> = panels
        .iter()
        .filter(|(k, _)| k.starts_with("3D!"))
        .map(|(_, v)| v)
        .collect();
    assert_eq!(three_d.len(), 1);
    assert_eq!(three_d[0]["followTf"], FRAME_CHASSIS);
    for topic in three_d[0]["topics"].as_object().unwrap().keys() {
        assert!([TOPIC_ROAD, TOPIC_CAR].contains(&topic.as_str()), "{topic}");
    }
    // Every plotted path exists in a recorded (compare-style) signals message.
    let (bytes, _) = record(SHORT_LOG, 100.0, true);
    let all = messages(&bytes);
    let signal = &on(&all, TOPIC_SIGNALS)[1].2;
    let mut plotted = Vec::new();
    for (_, panel) in panels.iter().filter(|(k, _)| k.starts_with("Plot!")) {
        for p in panel["paths"].as_array().unwrap() {
            let value = p["value"].as_str().unwrap();
            let field = value.strip_prefix("/signals.").expect("a /signals path");
            let v = field.split('.').fold(signal, |v, key| &v[key]);
            assert!(v.is_number(), "{value} is not a number in {signal}");
            plotted.push(field.to_string());
        }
    }
    assert!(plotted.contains(&"heave_m".to_string()));
    assert!(plotted.contains(&"pitch_rad".to_string()));
    // Keys where Foxglove reads them: the frames' look under `scene.transforms` (the
    // top-level `transforms` is per frame id), a plot's title as `foxglovePanelTitle`.
    let scene_tf = &three_d[0]["scene"]["transforms"];
    assert_eq!(scene_tf["showLabel"], false);
    assert!(
        scene_tf["axisScale"].as_f64().unwrap() < 1.0,
        "axes shorter than the car"
    );
    for frame in three_d[0]["transforms"].as_object().unwrap().keys() {
        assert!(
            [FRAME_WORLD, FRAME_CHASSIS, "front_wheel", "rear_wheel"].contains(&frame.as_str()),
            "{frame} is not a frame"
        );
    }
    for (id, panel) in panels.iter().filter(|(k, _)| k.starts_with("Plot!")) {
        assert!(panel["foxglovePanelTitle"].is_string(), "{id}");
        assert!(
            panel.get("title").is_none(),
            "{id}: Foxglove ignores `title`"
        );
    }
    // The layout's panels are all placed.
    let placed = layout["layout"].to_string();
    for id in panels.keys() {
        assert!(
            placed.contains(id.as_str()),
            "{id} is not in the layout tree"
        );
    }
}

#[test]
fn compare_style_recording_carries_the_real_linear_response() {
    let s = scene(SHORT_LOG);
    let linear = halfcar::linear::response::respond(&s).unwrap();
    let dt_s = s.run().timestep_s;
    assert!(LinearPoint::at(&linear, -1.0, dt_s).is_none());
    assert!(LinearPoint::at(&linear, 1e6, dt_s).is_none());
    let mut rec = Recorder::new(Cursor::new(Vec::new()), &s, &options(100.0, SHORT_LOG)).unwrap();
    engine::run_observed(&s, &mut |x| {
        rec.observe(x, LinearPoint::at(&linear, x.t_s, dt_s))
    })
    .unwrap();
    let bytes = rec.finish().unwrap().0.into_inner();
    let texts = messages_text(&bytes);
    let mut n = 0;
    for (k, (_, _, text)) in texts.iter().filter(|m| m.0 == TOPIC_SIGNALS).enumerate() {
        let i = 10 * k;
        assert_eq!(exact(text, &["linear", "heave_m"]), linear.heave_m[i]);
        assert_eq!(exact(text, &["linear", "pitch_rad"]), linear.pitch_rad[i]);
        n += 1;
    }
    assert_eq!(n, 101);
}
