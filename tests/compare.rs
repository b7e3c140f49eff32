//! Engine vs linear model, scene by scene, through the library and through the real CLI.
//!
//! The NRMSE bounds (1 % free vibration, 3 % gentle bump) are well under the verdict's 5 % and
//! an order of magnitude over what `halfcar compare SCENE --json` reports for these scenes
//! (docs/verdict.md: 0.08 % / 0.02 % free vibration, 0.18 % / 0.06 % on the gentle bump).

mod common;

use common::{
    files_in, halfcar, json, keys, ok, parse_csv, scene_arg, scene_path, scene_text, stderr,
    temp_scene,
};
use halfcar::compare::{compare, CompareOptions};
use halfcar::series::nrmse;
use halfcar::Scene;

/// A shipped scene by its name, `scenes/NAME.toml`.
fn scene(name: &str) -> Scene {
    Scene::load(scene_path(&format!("{name}.toml"))).unwrap()
}

/// Free vibration on a flat road, wheel centres at CG height: the engine is the linear
/// model's exact system (docs/verdict.md: 0.08 % / 0.02 % NRMSE), so 1 % NRMSE leaves room
/// for the contact softness and the motor's discretization, and nothing else.
#[test]
fn free_vibration_agrees() {
    let c = compare(&scene("free-vibration"), &CompareOptions::default()).unwrap();
    let m = &c.metrics;
    eprintln!(
        "free vibration: NRMSE heave {:.4} %, pitch {:.4} %",
        m.nrmse_heave * 100.0,
        m.nrmse_pitch * 100.0
    );
    assert!(m.nrmse_heave <= 0.01 && m.nrmse_pitch <= 0.01, "{m:?}");
    assert!(m.linear_valid, "{:?}", m.reasons);
    assert!(m.reasons.is_empty() && m.lift_off.is_empty());
}

/// A gentle bump (5 cm over 2 m at 10 km/h): no lift-off, NRMSE at most 3 %, valid. The
/// prediction driven by the engine's measured wheel paths must be tighter than the envelope
/// prediction: it removes the contact effects (the wheel sinking into the soft contact and
/// the ball touching the road off the line below its centre), leaving only chassis dynamics.
#[test]
fn gentle_bump_agrees_and_measured_paths_are_tighter() {
    let c = compare(&scene("gentle-bump"), &CompareOptions::default()).unwrap();
    let m = &c.metrics;
    eprintln!(
        "gentle bump: envelope {:.3} % / {:.3} %, measured {:.3} % / {:.3} %",
        m.nrmse_heave * 100.0,
        m.nrmse_pitch * 100.0,
        m.nrmse_heave_measured * 100.0,
        m.nrmse_pitch_measured * 100.0
    );
    assert!(m.lift_off.is_empty(), "{:?}", m.lift_off);
    assert!(m.nrmse_heave <= 0.03 && m.nrmse_pitch <= 0.03, "{m:?}");
    assert!(m.linear_valid, "{:?}", m.reasons);
    assert!(m.nrmse_heave_measured < m.nrmse_heave);
    assert!(m.nrmse_pitch_measured < m.nrmse_pitch);
}

/// The paper's 40 cm log at 20 km/h: both wheels leave the ground, the engine's heave peak
/// is several times the linear one (docs/verdict.md: the car is thrown 1.09 m; the linear
/// envelope prediction peaks at 22 cm), and the verdict is false with reasons.
#[test]
fn log_at_20_kmh_is_outside_the_linear_model() {
    let c = compare(&scene("baja-log"), &CompareOptions::default()).unwrap();
    let m = &c.metrics;
    for wheel in ["front", "rear"] {
        assert!(
            m.lift_off
                .iter()
                .any(|l| l.wheel == wheel && l.max_gap_m > 0.1),
            "{wheel} wheel should fly: {:?}",
            m.lift_off
        );
    }
    let ratio = m.engine.peak_heave_m.abs() / m.linear.peak_heave_m.abs();
    eprintln!("log: engine/linear heave peak = {ratio:.2}");
    assert!(ratio >= 3.0, "{ratio}");
    assert!(!m.linear_valid);
    assert!(m.reasons.iter().any(|r| r.contains("front wheel airborne")));
    assert!(m.reasons.iter().any(|r| r.contains("rear wheel airborne")));
    assert!(m.reasons.iter().any(|r| r.contains("NRMSE of heave")));
    assert!(m
        .reasons
        .iter()
        .any(|r| r.contains("pitch") && r.contains('°')));
}

/// Over the gentle bump, faster means harsher: the envelope's rate grows with speed and the
/// wheel cannot follow the crest once the road drops faster than the unloaded wheel can
/// fall. The error must grow with speed and lift-off, once it starts, must persist at every
/// higher speed. A trend, not one number: docs/verdict.md gives lift-off by 20 km/h (the
/// test prints none up to 15 km/h, 11 mm at 20 km/h, 26 mm at 30 km/h).
#[test]
fn error_grows_with_speed_and_lift_off_starts() {
    let base = scene_text("gentle-bump.toml");
    let speeds = [5.0, 10.0, 15.0, 20.0, 25.0, 30.0];
    let mut rows = Vec::new();
    for v in speeds {
        // Long enough for the rear wheel to cross the bump (at 1–3 m, wheelbase 1.338 m) and
        // the body to settle for 1.5 s.
        let duration_s = (3.0 + 1.338) / (v / 3.6) + 1.5;
        let text = base
            .replace("speed_kmh = 10.0", &format!("speed_kmh = {v:.1}"))
            .replace("duration_s = 3.0", &format!("duration_s = {duration_s:.3}"));
        assert!(text.contains(&format!("speed_kmh = {v:.1}")) && text.contains("duration_s = "));
        let s = Scene::from_toml_str(&text, std::path::Path::new("gentle-bump.toml")).unwrap();
        let m = compare(&s, &CompareOptions::default()).unwrap().metrics;
        let err = m.nrmse_heave.max(m.nrmse_pitch);
        eprintln!(
            "{v:>4} km/h: NRMSE max {:.3} %, lift-off {} ({:.1} mm)",
            err * 100.0,
            m.lift_off.len(),
            m.max_lift_off_gap_m * 1000.0
        );
        rows.push((v, err, !m.lift_off.is_empty()));
    }
    // Below lift-off the error sits at a floor of about 0.18–0.19 % (contact softness and
    // the motor's discretization, measured): there the trend may wobble by up to 0.05 % NRMSE.
    // Beyond it, the error must never fall as the speed rises, and it must grow tenfold.
    const FLOOR_WOBBLE: f64 = 0.0005;
    for w in rows.windows(2) {
        assert!(
            w[1].1 > w[0].1 - FLOOR_WOBBLE,
            "error should grow with speed: {rows:?}"
        );
    }
    assert!(rows[rows.len() - 1].1 > 10.0 * rows[0].1, "{rows:?}");
    let onset = rows
        .iter()
        .position(|r| r.2)
        .expect("lift-off within 30 km/h");
    assert!(
        rows[onset..].iter().all(|r| r.2),
        "lift-off persists: {rows:?}"
    );
    assert!(onset > 0, "no lift-off at walking pace: {rows:?}");
    eprintln!("lift-off begins at {} km/h", rows[onset].0);
    assert!(rows[onset].0 <= 20.0, "docs/verdict.md: lifts by 20 km/h");
}

/// Halving the step changes the engine's result by much less than the comparison's
/// tolerance (3 % for the bump): the engine is converged at the default 1 ms.
#[test]
fn engine_is_converged_in_the_step() {
    let base = scene_text("gentle-bump.toml");
    let half = base.replace("timestep_s = 0.001", "timestep_s = 0.0005");
    assert_ne!(half, base);
    let p = std::path::Path::new("gentle-bump.toml");
    let coarse = halfcar::engine::run(&Scene::from_toml_str(&base, p).unwrap()).unwrap();
    let fine = halfcar::engine::run(&Scene::from_toml_str(&half, p).unwrap()).unwrap();
    let every_other = |x: &[f64]| x.iter().step_by(2).copied().collect::<Vec<_>>();
    let dh = nrmse(&every_other(&fine.heave_m), &coarse.heave_m);
    let dp = nrmse(&every_other(&fine.pitch_rad), &coarse.pitch_rad);
    eprintln!(
        "1 ms vs 0.5 ms: heave {:.4} %, pitch {:.4} %",
        dh * 100.0,
        dp * 100.0
    );
    assert!(dh < 0.03 / 10.0 && dp < 0.03 / 10.0, "{dh} {dp}");
}

#[test]
fn cli_json_plot_and_csv() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("bump.png");
    let svg = dir.path().join("bump.svg");
    let csv = dir.path().join("bump.csv");
    let v = json(&halfcar(&[
        "compare",
        &scene_arg("gentle-bump.toml"),
        "--json",
        "--plot",
        png.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
    ]));
    assert_eq!(
        &keys(&v)[..7],
        [
            "nrmse_heave",
            "nrmse_pitch",
            "engine",
            "linear",
            "lift_off",
            "linear_valid",
            "reasons"
        ]
    );
    for model in ["engine", "linear"] {
        assert!(v[model]["peak_heave_m"].is_number() && v[model]["peak_pitch_rad"].is_number());
    }
    assert_eq!(v["linear_valid"], true);
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let header = std::fs::read_to_string(&csv).unwrap();
    let first = header.lines().next().unwrap();
    assert!(first.starts_with("t_s,engine_heave_m,linear_heave_m,linear_measured_heave_m"));
    assert_eq!(header.lines().count(), 3002, "header + 3001 samples");

    let text = ok(&halfcar(&[
        "compare",
        &scene_arg("free-vibration.toml"),
        "--plot",
        svg.to_str().unwrap(),
    ]));
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    assert!(text.contains("linear model valid: yes"));

    let text = ok(&halfcar(&["compare", &scene_arg("baja-log.toml")]));
    assert!(
        text.contains("linear model valid: no") && text.contains("airborne"),
        "{text}"
    );
    assert!(text.contains("linear (env.)") && text.contains("NRMSE vs road envelope prediction"));

    // The paper's scene feeds the linear model a prescribed pulse, not a road envelope.
    let text = ok(&halfcar(&["compare", &scene_arg("baja-paper.toml")]));
    assert!(
        text.contains("linear (pulse)")
            && text.contains("NRMSE vs prescribed pulse prediction")
            && !text.contains("envelope"),
        "{text}"
    );
}

#[test]
fn cli_bad_input_exits_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("plot.jpg");
    let bump = scene_arg("gentle-bump.toml");
    let out = halfcar(&["compare", &bump, "--plot", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains(".png or .svg"));
    let out = halfcar(&["compare", &bump, "--max-pitch-deg=-3"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--max-pitch-deg"));
    let out = halfcar(&["compare", "no-such.toml", "--json"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(files_in(dir.path()).is_empty());
}

/// A verdict threshold on the command line changes the verdict: the gentle bump, valid at
/// the default 5 %, fails a 0.01 % NRMSE threshold, and NRMSE is the reason given.
#[test]
fn threshold_flag_changes_the_reasons() {
    let strict = halfcar(&[
        "compare",
        &scene_arg("gentle-bump.toml"),
        "--json",
        "--nrmse-threshold-percent",
        "0.01",
    ]);
    let v = json(&strict);
    assert_eq!(v["linear_valid"], false);
    assert!(v["reasons"][0].as_str().unwrap().contains("NRMSE"));
}

/// `compare --record`: the recording carries the linear prediction beside the engine's, at
/// the recording rate, and equals what `compare --csv` reports at the same times.
#[test]
fn cli_compare_record_has_the_linear_prediction() {
    let dir = tempfile::tempdir().unwrap();
    let mcap_path = dir.path().join("bump.mcap");
    let csv = dir.path().join("bump.csv");
    ok(&halfcar(&[
        "compare",
        &scene_arg("gentle-bump.toml"),
        "--record",
        mcap_path.to_str().unwrap(),
        "--record-hz",
        "50",
        "--csv",
        csv.to_str().unwrap(),
    ]));
    let bytes = std::fs::read(&mcap_path).unwrap();
    let (_, rows) = parse_csv(&std::fs::read_to_string(&csv).unwrap());
    let mut signals = 0;
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        if m.channel.topic != "/signals" {
            continue;
        }
        let v: serde_json::Value = serde_json::from_slice(&m.data).unwrap();
        let k = (m.log_time as f64 / 1e6).round() as usize; // 1 ms step: the sample index
        let linear_heave = v["linear"]["heave_m"]
            .as_f64()
            .expect("linear beside engine");
        assert!((linear_heave - rows[k][2]).abs() < 1e-12, "t {k} ms");
        assert!((v["heave_m"].as_f64().unwrap() - rows[k][1]).abs() < 1e-12);
        signals += 1;
    }
    // 3 s at 50 Hz: ticks 0, 20 ms, …, 3000 ms.
    assert_eq!(signals, 151);
}

/// The front lift-offs of `halfcar compare --json` on the paper's pulse as a road
/// (`scenes/baja-paper.toml`) followed by `engine`, and the verdict's lines about them.
fn paper_front_flights(engine: &str) -> (Vec<serde_json::Value>, Vec<String>) {
    let text = format!("{}\n{engine}", scene_text("baja-paper.toml"));
    let (_dir, path) = temp_scene("paper.toml", text);
    let v = json(&halfcar(&["compare", path.to_str().unwrap(), "--json"]));
    let front = v["lift_off"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|l| l["wheel"] == "front")
        .cloned()
        .collect();
    let reasons = v["reasons"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_str().unwrap().to_string())
        .filter(|r| r.starts_with("front wheel airborne"))
        .collect();
    (front, reasons)
}

/// Leaving the paper's 0.4 m spike at 4 solver iterations, the uncorrected engine
/// (`spin_correction = false`: the
/// contact reads the rise of a point carried round by the spinning wheel as a gap,
/// docs/performance.md) breaks the front contact five times in 15 ms (0.507, 0.510, 0.513,
/// 0.516, then 0.522 s for the long flight), touching down for 1–4 steps in between. The merge
/// rule makes that one bounce: one lift-off with 4 brief touches, one line in the verdict,
/// beside the separate 7 mm hop at 0.46 s. With the correction (the default) the wheel leaves
/// once, at 0.519 s, with no touch: the chatter was the artefact.
#[test]
fn front_wheel_chatter_on_the_paper_pulse_is_one_bounce() {
    let span =
        |l: &serde_json::Value| (l["start_s"].as_f64().unwrap(), l["end_s"].as_f64().unwrap());
    let (front, lines) =
        paper_front_flights("[engine]\nspin_correction = false\nsolver_iterations = 4\n");
    assert_eq!(front.len(), 2, "{front:?}");
    let (hop, bounce) = (span(&front[0]), span(&front[1]));
    assert!(hop.0 > 0.45 && hop.1 < 0.47, "{hop:?}");
    assert!(
        (bounce.0 - 0.507).abs() < 1.5e-3 && bounce.1 > 1.3,
        "{bounce:?}"
    );
    assert_eq!(front[1]["touches"], 4);
    assert_eq!(front[0]["touches"], 0);
    assert_eq!(
        lines[1],
        "front wheel airborne 0.51–1.40 s, 102.5 cm, 4 brief touches"
    );
    let (front, _) = paper_front_flights("");
    assert_eq!(front.len(), 2, "{front:?}");
    assert!((span(&front[1]).0 - 0.519).abs() < 1.5e-3, "{front:?}");
    assert!(front.iter().all(|l| l["touches"] == 0), "{front:?}");
}
