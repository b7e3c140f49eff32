//! `halfcar modes` end to end, and every shipped scene loads.

mod common;

use common::{halfcar, json, keys, ok, scene_arg, scenes_dir};

#[test]
fn every_scene_in_scenes_loads() {
    let mut n = 0;
    for entry in std::fs::read_dir(scenes_dir()).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            halfcar::Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
            n += 1;
        }
    }
    assert!(n >= 2, "found {n} scenes");
}

/// The JSON interface: keys first and in the order docs/json.md gives them, and the paper's
/// numbers.
#[test]
fn modes_json_keys_and_values() {
    let v = json(&halfcar(&[
        "modes",
        &scene_arg("baja-paper.toml"),
        "--json",
    ]));
    assert_eq!(&keys(&v)[..3], ["modes", "axles", "criteria"]);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 2);
    assert_eq!(
        &keys(&modes[0])[..6],
        [
            "kind",
            "frequency_hz",
            "damped_frequency_hz",
            "damping_ratio",
            "amplitude_ratio_m",
            "node_x_m"
        ]
    );
    assert_eq!(modes[0]["kind"], "pitch");
    assert!((modes[0]["frequency_hz"].as_f64().unwrap() - 2.023).abs() < 5e-4);
    assert!((modes[1]["node_x_m"].as_f64().unwrap() - 1.554).abs() < 5e-4);
    for axle in ["front", "rear"] {
        for key in [
            "stiffness_n_per_m",
            "damping_ns_per_m",
            "damping_ratio",
            "static_load_n",
        ] {
            assert!(v["axles"][axle][key].is_number(), "{axle}.{key}");
        }
    }
    // M·g split by the axle distances: 103.5·9.81·0.630/1.338 N at the front.
    let front = v["axles"]["front"]["static_load_n"].as_f64().unwrap();
    assert!((front - 103.5 * 9.81 * 0.630 / 1.338).abs() < 1e-9);
    for c in v["criteria"].as_array().unwrap() {
        assert_eq!(
            &keys(c)[..6],
            ["name", "value", "min", "max", "pass", "source"]
        );
    }
    let merling = v["criteria"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"].as_str().unwrap().contains("1.2"))
        .unwrap();
    // 2.765 / 2.023 = 1.37 > 1.2: the paper's car misses Merling's ratio.
    assert_eq!(merling["pass"], false);
}

#[test]
fn modes_table_and_usage_errors() {
    let text = ok(&halfcar(&["modes", &scene_arg("baja-paper.toml")]));
    assert!(text.contains("pitch") && text.contains("2.023") && text.contains("behind"));
    assert_eq!(
        halfcar(&["modes"]).status.code(),
        Some(2),
        "missing argument"
    );
    assert_eq!(
        halfcar(&["nonsense"]).status.code(),
        Some(2),
        "unknown subcommand"
    );
    assert_eq!(halfcar(&["--help"]).status.code(), Some(0));
}

/// The paper's ride classes (comfort 1–1.5, race 1.67–2.1, high-performance 2.1–2.9 Hz) are
/// shown, not graded one by one: the paper's car (pitch 2.023 Hz, bounce 2.765 Hz) is race in
/// pitch and high-performance race in bounce, and passes every frequency check it is graded on.
#[test]
fn ride_classes_are_shown_beside_the_graded_frequency_checks() {
    let out = halfcar(&["modes", "scenes/baja-paper.toml", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let criteria = v["criteria"].as_array().unwrap();
    let hz: Vec<&serde_json::Value> = criteria.iter().filter(|c| c["unit"] == "Hz").collect();
    assert_eq!(
        hz.len(),
        4,
        "span and overturn limit for each body mode: {hz:?}"
    );
    assert!(hz.iter().all(|c| c["pass"] == true), "{hz:?}");
    let classes: Vec<&str> = hz.iter().filter_map(|c| c["class"].as_str()).collect();
    assert_eq!(classes, ["race", "high-performance race"]);
    let table: Vec<(&str, Vec<&str>)> = v["ride_classes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|k| {
            let modes = k["modes"].as_array().unwrap();
            (
                k["class"].as_str().unwrap(),
                modes.iter().map(|m| m.as_str().unwrap()).collect(),
            )
        })
        .collect();
    assert_eq!(
        table,
        [
            ("comfort", vec![]),
            ("race", vec!["pitch"]),
            ("high-performance race", vec!["bounce"])
        ]
    );
    let text = String::from_utf8(halfcar(&["modes", "scenes/baja-paper.toml"]).stdout).unwrap();
    assert!(text.contains("ride class: race") && text.contains("ride classes (informative"));
    assert!(!text.contains("comfort band 1–1.5 Hz"), "{text}");
}
