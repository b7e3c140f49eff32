//! `halfcar linear` and `halfcar frf` end to end: JSON keys and order, CSV headers and
//! contents, exit codes (0 ok, 1 output failure, 2 bad input).

mod common;

use common::{
    files_in, halfcar, json, keys, ok, parse_csv, scene_arg, scene_text, stderr, temp_scene,
};

/// The paper's scene as a command-line argument.
fn paper() -> String {
    scene_arg("baja-paper.toml")
}

#[test]
fn linear_json_has_the_interface_keys_first_and_in_order() {
    let v = json(&halfcar(&["linear", &paper(), "--json"]));
    assert_eq!(
        &keys(&v)[..5],
        [
            "peak_heave_m",
            "peak_pitch_rad",
            "settle_time_s",
            "steps",
            "solve_us"
        ]
    );
    // Values: the paper's pulse at 1 ms; references in tests/linear_response.rs
    // (DOP853 at rtol 1e-12: 0.066597 m, −0.109070 rad, 0.7097 s), within the 1 % bound held
    // there.
    let close = |k: &str, expected: f64| {
        let got = v[k].as_f64().unwrap();
        assert!(((got - expected) / expected).abs() < 0.01, "{k}: {got}");
    };
    close("peak_heave_m", 0.066597);
    close("peak_pitch_rad", -0.109070);
    close("settle_time_s", 0.709704);
    assert_eq!(v["steps"], 4000);
    assert!(v["solve_us"].as_f64().unwrap() > 0.0);
    assert_eq!(v["rear_input_onset_s"], 0.78);
}

#[test]
fn linear_csv_has_unit_named_columns_and_every_step() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("paper.csv");
    ok(&halfcar(&[
        "linear",
        &paper(),
        "--csv",
        csv.to_str().unwrap(),
    ]));
    let (header, rows) = parse_csv(&std::fs::read_to_string(&csv).unwrap());
    assert_eq!(
        header.join(","),
        "t_s,heave_m,pitch_rad,heave_velocity_m_s,pitch_velocity_rad_s,\
         heave_acceleration_m_s2,pitch_acceleration_rad_s2,front_input_m,rear_input_m,\
         front_deflection_m,rear_deflection_m,front_force_n,rear_force_n,seat_acceleration_m_s2"
    );
    assert_eq!(rows.len(), 4001);
    assert_eq!(rows[4000][0], 4.0);
    // The CSV's peak heave is the JSON's: the same solve.
    let peak = rows.iter().map(|r| r[1]).fold(0.0f64, f64::max);
    assert!((peak - 0.066597).abs() / 0.066597 < 0.01);
    // Nothing but the file was left in the directory (atomic write, temp renamed).
    assert_eq!(files_in(dir.path()), ["paper.csv"]);
}

#[test]
fn frf_csv_and_json() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("frf.csv");
    let out = halfcar(&[
        "frf",
        &paper(),
        "--csv",
        csv.to_str().unwrap(),
        "--json",
        "--points",
        "50",
        "--min-hz",
        "0.5",
        "--max-hz",
        "20",
    ]);
    let v = json(&out);
    assert_eq!(v["points"], 50);
    // Wheelbase delay at 20 km/h: 1.338 m / 5.556 m/s.
    assert!((v["delay_s"].as_f64().unwrap() - 1.338 / (20.0 / 3.6)).abs() < 1e-12);
    let (header, rows) = parse_csv(&std::fs::read_to_string(&csv).unwrap());
    assert_eq!(
        header.join(","),
        "frequency_hz,heave_gain_m_per_m,heave_phase_deg,pitch_gain_rad_per_m,\
         pitch_phase_deg,seat_acceleration_gain_m_s2_per_m,seat_acceleration_phase_deg,\
         front_travel_gain_m_per_m,front_tyre_load_gain_n_per_m,\
         rear_travel_gain_m_per_m,rear_tyre_load_gain_n_per_m"
    );
    assert_eq!(rows.len(), 50);
    assert!((rows[0][0] - 0.5).abs() < 1e-12 && rows[49][0] == 20.0);
    // Log spacing: constant ratio.
    let r0 = rows[1][0] / rows[0][0];
    assert!((rows[30][0] / rows[29][0] - r0).abs() < 1e-12);
    // Default range 0.1–30 Hz, 200 points.
    let v = json(&halfcar(&["frf", &paper(), "--json"]));
    assert_eq!(v["points"], 200);
    assert_eq!(v["min_hz"], 0.1);
    assert_eq!(v["max_hz"], 30.0);
}

#[test]
fn exit_codes() {
    let scene = &paper();
    let code = |args: &[&str]| halfcar(args).status.code();
    // Bad input: 2.
    assert_eq!(code(&["linear", "/nonexistent/scene.toml"]), Some(2));
    assert_eq!(code(&["linear", scene, "--bogus"]), Some(2));
    assert_eq!(code(&["frf", scene, "--points", "1"]), Some(2));
    assert_eq!(code(&["frf", scene, "--min-hz", "0"]), Some(2));
    assert_eq!(
        code(&["frf", scene, "--min-hz", "5", "--max-hz", "1"]),
        Some(2)
    );
    assert_eq!(code(&["frf", scene, "--max-hz", "nan"]), Some(2));
    assert_eq!(code(&["frf", scene, "--points", "many"]), Some(2));
    // Zero speed: the wheelbase delay is undefined; a usage error, not a crash.
    let text = scene_text("baja-paper.toml").replace("speed_kmh = 20.0", "speed_kmh = 0.0");
    let (dir, still) = temp_scene("still.toml", text);
    let out = halfcar(&["frf", still.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("speed"));
    // The linear response at zero speed is fine (the pulse is prescribed in time).
    assert_eq!(
        code(&["linear", still.to_str().unwrap(), "--json"]),
        Some(0)
    );
    // Output failure: 1, and nothing is left behind.
    let bad = dir.path().join("no/such/dir/out.csv");
    assert_eq!(
        code(&["linear", scene, "--csv", bad.to_str().unwrap()]),
        Some(1)
    );
    assert_eq!(
        code(&["frf", scene, "--csv", bad.to_str().unwrap()]),
        Some(1)
    );
    // Success: 0, with and without JSON.
    assert_eq!(code(&["linear", scene]), Some(0));
    assert_eq!(code(&["frf", scene]), Some(0));
}

#[test]
fn log_scene_runs_and_reports_the_rear_onset_from_the_envelope() {
    let v = json(&halfcar(&["linear", &scene_arg("baja-log.toml"), "--json"]));
    // Rear wheel (r = 0.29) touches the 40 cm log (R = 0.2, near side at 2 m) at
    // s = 2.2 − 2·sqrt(0.29·0.2) from its start at −1.338 m, at 20 km/h.
    let expected = (2.2 - 2.0 * (0.29f64 * 0.2).sqrt() + 1.338) / (20.0 / 3.6);
    assert!((v["rear_input_onset_s"].as_f64().unwrap() - expected).abs() < 1e-9);
    assert_eq!(v["steps"], 3000);
    // The front wheel centre rises 2R = 0.4 m over the log: the body moves a lot (the
    // linear model is far outside its validity here, see docs/verdict.md) but finitely.
    assert!(v["peak_heave_m"].as_f64().unwrap().abs() > 0.05);
}
