//! The Rapier engine model against its references: static equilibrium, free vibration
//! against the linear model, energy, the log, torque drive, determinism.
//!
//! Every tolerance states where its reference comes from and what error budget it allows.
//! The measured values are in docs/models.md; the tests print theirs
//! (`cargo test --test engine -- --nocapture`).

#[macro_use]
mod common;

use common::{rel, scene_path};
use halfcar::engine::{self, EngineError, EngineRun, Simulation};
use halfcar::linear::{modes, Matrices};
use halfcar::scene::spec::{ObstacleSpec, RunSpec};
use halfcar::series::nrmse;
use halfcar::vehicle::{AxleId, GRAVITY_M_S2};
use halfcar::Scene;
use nalgebra::Vector4;
use std::path::Path;

/// The paper's car (Table 1, ζ = 0.4 on both axles).
const PAPER_CAR: &str = paper_car!("test", "");

/// The damping line of both axles: the paper's, or none at all.
const DAMPED: &str = "damping_ratio = 0.4";
const UNDAMPED: &str = "damping_ns_per_m = 0.0";

/// The paper's car with `damping` on both axles and `extra_vehicle` in `[vehicle]`, followed
/// by `rest` (`[run]`, obstacles, `[engine]`).
fn scene(damping: &str, extra_vehicle: &str, rest: &str) -> Scene {
    let vehicle = "pitch_inertia_kg_m2 = 64.35\n";
    assert!(PAPER_CAR.contains(vehicle) && PAPER_CAR.contains(DAMPED));
    let text = PAPER_CAR
        .replacen(vehicle, &format!("{vehicle}{extra_vehicle}\n"), 1)
        .replace(DAMPED, damping)
        + rest;
    Scene::from_toml_str(&text, Path::new("test.toml")).expect("test scene is valid")
}

/// Free vibration on a flat road at rest speed: the kick of `[initial]`.
fn free_scene(damping: &str, extra_vehicle: &str, duration_s: f64, engine: &str) -> Scene {
    scene(
        damping,
        extra_vehicle,
        &format!(
            "[run]\nspeed_kmh = 0.0\nduration_s = {duration_s}\ntimestep_s = 0.001\n\
             [initial]\nheave_m = 0.02\npitch_rad = 0.02\n{engine}"
        ),
    )
}

/// The linear model's free response x(t) = exp(A t) x0 at the engine's sample times.
fn linear_free(scene: &Scene, t: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let a = Matrices::new(scene.vehicle()).state_matrix();
    let i = scene.initial();
    let x0 = Vector4::new(
        i.heave_m,
        i.pitch_rad,
        i.heave_velocity_m_s,
        i.pitch_velocity_rad_s,
    );
    t.iter()
        .map(|&t| {
            let x = (a * t).exp() * x0;
            (x[0], x[1])
        })
        .unzip()
}

fn free_nrmse(scene: &Scene) -> (f64, f64, EngineRun) {
    let run = engine::run(scene).expect("runs");
    let (y, th) = linear_free(scene, &run.t_s);
    (nrmse(&run.heave_m, &y), nrmse(&run.pitch_rad, &th), run)
}

/// Contact settings of these tests, set here so that they do not move with the scene default
/// (which is the same, docs/models.md): contact natural frequency 300 Hz (600 Hz against the
/// fixed road), damping ratio 10 (Rapier's). Why: Rapier's soft contact is a spring of the
/// wheel's mass times ω², in series with the suspension. At Rapier's own 30 Hz (60 Hz
/// against the road) a 2 kg wheel under ~500 N sinks F / (m (2π·60)²) = 1.75 mm, which alone
/// is 6 % of a 3 cm free-vibration swing. At 600 Hz the sink is 0.018 mm (see
/// `default_contacts_sink_the_wheels_as_predicted`) and the series compliance 0.3 % of k_f.
const STIFF: &str = "[engine]\ncontact_natural_frequency_hz = 300.0";

/// Largest relative deviation of the suspension energy from its initial value over a run:
/// E = ½Mẏ² + ½J θ̇² + Σ (½ k d² + F₀ d) + M g y (d the deflection from equilibrium, F₀ the
/// static load; the linear terms are the preload's and gravity's, which cancel to first
/// order).
fn energy_drift(run: &EngineRun, v: &halfcar::Vehicle) -> f64 {
    let energy = |k: usize| {
        let mut e = 0.5 * v.mass_kg * run.heave_velocity_m_s[k].powi(2)
            + 0.5 * v.pitch_inertia_kg_m2 * run.pitch_velocity_rad_s[k].powi(2)
            + v.mass_kg * GRAVITY_M_S2 * run.heave_m[k];
        for axle in AxleId::BOTH {
            let d = run.wheel(axle).deflection_m[k];
            e += 0.5 * v.axle(axle).stiffness_n_per_m * d * d + v.static_load_n(axle) * d;
        }
        e
    };
    let e0 = energy(0);
    (0..=run.steps)
        .map(|k| (energy(k) - e0).abs() / e0)
        .fold(0.0, f64::max)
}

/// Each mode's ring-down frequency in an undamped run, from the zero crossings of its modal
/// coordinate η = vᵀ M q: (mode, engine frequency Hz, relative error against `modes`).
fn ring_down(run: &EngineRun, v: &halfcar::Vehicle) -> Vec<(halfcar::linear::Mode, f64, f64)> {
    modes(v)
        .unwrap()
        .into_iter()
        .map(|mode| {
            let eta: Vec<f64> = run
                .heave_m
                .iter()
                .zip(&run.pitch_rad)
                .map(|(y, th)| {
                    mode.shape[0] * v.mass_kg * y + mode.shape[1] * v.pitch_inertia_kg_m2 * th
                })
                .collect();
            let crossings: Vec<f64> = (1..eta.len())
                .filter(|&k| (eta[k - 1] < 0.0) != (eta[k] < 0.0))
                .map(|k| {
                    let f = eta[k - 1] / (eta[k - 1] - eta[k]);
                    run.t_s[k - 1] + f * (run.t_s[k] - run.t_s[k - 1])
                })
                .collect();
            assert!(crossings.len() > 10, "{} crossings", crossings.len());
            let span = crossings.last().unwrap() - crossings[0];
            let f = (crossings.len() - 1) as f64 / (2.0 * span);
            {
                let e = (f - mode.frequency_hz) / mode.frequency_hz;
                (mode, f, e)
            }
        })
        .collect()
}

/// Sample times are k·timestep for k = 0..=steps; streaming `Simulation::step` gives the
/// same samples as `run`, and stepping past the end is an error.
#[test]
fn stepping_streams_the_same_samples_as_run() {
    let s = free_scene(DAMPED, "", 0.05, STIFF);
    let run = engine::run(&s).unwrap();
    assert_eq!(run.steps, 50);
    assert_eq!(run.t_s.len(), 51);
    assert_eq!(run.t_s[0], 0.0);
    assert_eq!(run.t_s[50], 50.0 * 0.001);
    let mut sim = Simulation::new(&s).unwrap();
    assert_eq!(sim.sample().heave_m, run.heave_m[0]);
    for k in 1..=50 {
        let sample = sim.step().unwrap();
        assert_eq!(sample.t_s, run.t_s[k]);
        assert_eq!(sample.heave_m, run.heave_m[k]);
        assert_eq!(sample.wheels[1].force_n, run.wheels[1].force_n[k]);
    }
    assert!(matches!(
        sim.step(),
        Err(EngineError::Finished { steps: 50 })
    ));
    let mut seen = 0;
    engine::run_observed(&s, &mut |_| seen += 1).unwrap();
    assert_eq!(seen, 51);
}

/// Static equilibrium, found by construction and verified by settling for 2 s: the spring
/// forces are M·g split by the axle loads (`Vehicle::static_load_n`, M·g·l_other/L), the sag
/// is that over k, the CG stands at `cg_height_m` and the wheel centres at the wheel radius,
/// the road carries the whole weight. Tolerance 0.1 %, ten times the error budget: contact
/// sink 0.018 mm at 600 Hz (0.006 % of 0.29 m), f32 positions ~3e-8 m, f32 forces ~1e-5
/// relative.
#[test]
fn static_equilibrium_matches_axle_loads() {
    let s = scene(
        DAMPED,
        "",
        &format!("[run]\nspeed_kmh = 0.0\nduration_s = 2.0\ntimestep_s = 0.001\n{STIFF}"),
    );
    let v = s.vehicle();
    let run = engine::run(&s).unwrap();
    let last = run.steps;
    let cg_y = v.cg_height_m + run.heave_m[last];
    assert!(rel(cg_y, v.cg_height_m) < 1e-3, "CG at {cg_y} m");
    for axle in AxleId::BOTH {
        let w = run.wheel(axle);
        let a = v.axle(axle);
        let load = v.static_load_n(axle);
        let expected =
            v.mass_kg * GRAVITY_M_S2 * v.axle(other(axle)).cg_distance_m / v.wheelbase_m();
        assert!((load - expected).abs() < 1e-9);
        let force = w.force_n[last];
        assert!(
            rel(force, load) < 1e-3,
            "{axle:?}: spring force {force} N, load {load} N"
        );
        let sag = force / a.stiffness_n_per_m;
        assert!(
            rel(sag, v.static_sag_m(axle)) < 1e-3,
            "{axle:?}: sag {sag} m"
        );
        assert!(w.deflection_m[last].abs() < 1e-3 * v.static_sag_m(axle));
        let centre = a.wheel_radius_m + w.rise_m[last];
        assert!(
            rel(centre, a.wheel_radius_m) < 1e-3,
            "{axle:?}: wheel centre at {centre} m"
        );
        assert_eq!(w.contact[last], 1.0);
    }
    let weight = (v.mass_kg + v.front.wheel_mass_kg + v.rear.wheel_mass_kg) * GRAVITY_M_S2;
    let carried = run.wheels[0].normal_force_n[last] + run.wheels[1].normal_force_n[last];
    assert!(
        rel(carried, weight) < 1e-3,
        "road carries {carried} N of {weight} N"
    );
}

fn other(axle: AxleId) -> AxleId {
    match axle {
        AxleId::Front => AxleId::Rear,
        AxleId::Rear => AxleId::Front,
    }
}

/// The scene-default contact (300 Hz, 600 Hz against the road, docs/models.md) is a spring of
/// the wheel's mass times (2π·600 Hz)² under the wheel: it sinks by (axle load + wheel
/// weight) / (m ω²), 0.0175 mm front. Checked to 2 %. The steady state of Rapier's soft
/// constraint falls short of the ideal spring by more as the contact stiffens (ω against a
/// 0.25 ms substep): measured −0.2 % at Rapier's own 30 Hz, −0.5 % at 100 Hz, −1.9 % front
/// and −1.8 % rear at this 300 Hz (printed), −6.8 % at 1 kHz. At 300 Hz the 2 % bound has
/// little room left.
#[test]
fn default_contacts_sink_the_wheels_as_predicted() {
    let s = scene(
        DAMPED,
        "",
        "[run]\nspeed_kmh = 0.0\nduration_s = 2.0\ntimestep_s = 0.001",
    );
    let v = s.vehicle();
    let run = engine::run(&s).unwrap();
    for axle in AxleId::BOTH {
        let a = v.axle(axle);
        let load = v.static_load_n(axle) + a.wheel_mass_kg * GRAVITY_M_S2;
        let omega = std::f64::consts::TAU * 2.0 * s.engine().contact_natural_frequency_hz;
        let predicted = load / (a.wheel_mass_kg * omega * omega);
        let sink = -run.wheel(axle).rise_m[run.steps];
        eprintln!(
            "{axle:?}: sink {:.5} mm, predicted {:.5} mm ({:+.2} %)",
            1e3 * sink,
            1e3 * predicted,
            100.0 * (sink / predicted - 1.0)
        );
        assert!(
            ((sink - predicted) / predicted).abs() < 0.02,
            "{axle:?}: sink {sink} m, predicted {predicted} m"
        );
    }
}

/// Free vibration, hub at CG height (the default `cg_height_m`): a 2 cm / 0.02 rad kick on a
/// flat road against the linear free response exp(A t) x0 over 3 s. Tolerance 1 % NRMSE,
/// with room over the error budget: contact compliance 0.3 % of k_f, the motor's implicit
/// integration at the substep (~1e-4 m against the continuous solution), f32. Measured
/// (docs/models.md, 1 ms): 4 iterations heave 0.075 %, pitch 0.019 %; 1 iteration 0.087 % /
/// 0.058 %.
#[test]
fn free_vibration_matches_linear_model() {
    for iterations in [1, 4] {
        let engine = format!("{STIFF}\nsolver_iterations = {iterations}");
        let s = free_scene(DAMPED, "", 3.0, &engine);
        let (heave, pitch, _) = free_nrmse(&s);
        eprintln!(
            "free vibration, {iterations} iterations: NRMSE heave {heave:.5}, pitch {pitch:.5}"
        );
        assert!(heave < 0.01, "{iterations} it: heave NRMSE {heave}");
        assert!(pitch < 0.01, "{iterations} it: pitch NRMSE {pitch}");
    }
}

/// Hub 0.3 m below the CG (`cg_height_m` = 0.59 m, wheel radius 0.29 m). The engine departs
/// from the 2-DOF model, mostly in pitch (printed NRMSE: pitch 0.45 %, heave 0.12 %), for a
/// physical reason: the suspension axis is fixed to the body, so when the body pitches by θ the
/// road's vertical reaction N on each wheel has a component N·θ across that axis, which the
/// joint carries into the body at the hub, h = 0.3 m below the CG. That is a moment h·N·θ in
/// the direction of θ: a negative (destabilizing) geometric pitch stiffness h·ΣN = h·M·g
/// ≈ 305 N·m/rad against K_θθ = k_f l_f² + k_r l_r² ≈ 12 246 N·m/rad (2.5 %). Adding it to the
/// linear model's K_θθ, together with the inertia of the rolling wheels that the hub drags
/// back and forth by h·θ (pitch inertia + Σ 1.5·m·h² = 0.54 kg·m², 0.8 % of J0), must remove
/// most of the difference; the test prints the pitch NRMSE dropping from 0.45 % to 0.04 %,
/// the level of the hub-at-CG case, which proves the cause. (Undamped, the pitch mode runs
/// 1.4 % slow and the bounce mode 0.3 % slow with the hub there.)
#[test]
fn hub_below_cg_adds_geometric_pitch_stiffness() {
    let s = free_scene(DAMPED, "cg_height_m = 0.59", 3.0, STIFF);
    let (heave, pitch, run) = free_nrmse(&s);
    eprintln!("hub 0.3 m below CG: NRMSE heave {heave:.5}, pitch {pitch:.5}");
    assert!(pitch > 0.002 && pitch < 0.01, "pitch NRMSE {pitch}");
    let v = s.vehicle();
    let h = v.cg_height_m - v.front.wheel_radius_m;
    let mut m = Matrices::new(v);
    m.stiffness[(1, 1)] -= h * v.mass_kg * GRAVITY_M_S2;
    // The rolling wheels (mass m, spin inertia m r²/2) at the hub, h below the CG, move
    // by h·θ when the body pitches about its x-held CG: pitch inertia + Σ 1.5 m h².
    m.mass[(1, 1)] += 1.5 * (v.front.wheel_mass_kg + v.rear.wheel_mass_kg) * h * h;
    let a = m.state_matrix();
    let x0 = Vector4::new(0.02, 0.02, 0.0, 0.0);
    let (y, th): (Vec<f64>, Vec<f64>) = run
        .t_s
        .iter()
        .map(|&t| {
            let x = (a * t).exp() * x0;
            (x[0], x[1])
        })
        .unzip();
    let corrected = nrmse(&run.pitch_rad, &th);
    eprintln!(
        "  with K_θθ − h·M·g and the wheels' inertia: heave {:.5}, pitch {corrected:.5}",
        nrmse(&run.heave_m, &y)
    );
    assert!(
        corrected < 0.5 * pitch,
        "corrected pitch NRMSE {corrected} vs {pitch}"
    );
}

/// Undamped car (c = 0): the modal coordinates η = Φᵀ M q of the engine's ring-down oscillate
/// at the frequencies of `linear::modes` (from zero crossings over 5 s, about 10 to 14
/// periods, crossing times interpolated to ~1e-5 s, so the estimate is good to ~0.01 %).
/// Tolerance 1 %, over six times the contact compliance's share (0.3 % of k_f, at most
/// ~0.15 % in frequency); the test prints +0.024 % pitch and −0.015 % bounce.
#[test]
fn ring_down_frequencies_match_modes() {
    let s = free_scene(UNDAMPED, "", 5.0, STIFF);
    let run = engine::run(&s).unwrap();
    for (mode, f, err) in ring_down(&run, s.vehicle()) {
        eprintln!(
            "{:?} mode: engine {f:.4} Hz, linear {:.4} Hz ({:+.3} %)",
            mode.kind,
            mode.frequency_hz,
            100.0 * err
        );
        assert!(err.abs() < 0.01);
    }
}

/// Undamped, flat road, 10 s at 1 ms: the suspension energy
/// E = ½Mẏ² + ½J θ̇² + Σ (½ k d² + F₀ d) + M g y (d the deflection from equilibrium, F₀ the
/// static load; the linear terms are the preload's and gravity's, which cancel to first
/// order) stays within 2 % of its initial value: the bound for the engine's 1 ms symplectic
/// step, which wanders by itself (docs/models.md: 0.78 % at 4 iterations, 1.55 % at 1). The
/// wheels stand still on the road and carry no kinetic energy worth counting (their rise is
/// ~1e-5 m).
#[test]
fn undamped_energy_is_conserved() {
    let s = free_scene(UNDAMPED, "", 10.0, STIFF);
    let run = engine::run(&s).unwrap();
    let worst = energy_drift(&run, s.vehicle());
    eprintln!("undamped 10 s: worst energy drift {:.4} %", 100.0 * worst);
    assert!(worst < 0.02, "energy drift {worst}");
}

fn log_scene(speed_kmh: f64, duration_s: f64, engine: &str) -> Scene {
    scene(
        DAMPED,
        "",
        &format!(
            "[run]\nspeed_kmh = {speed_kmh}\nduration_s = {duration_s}\ntimestep_s = 0.001\n\
             [[obstacle]]\nkind = \"log\"\nat_m = 2.0\ndiameter_m = 0.4\n{engine}"
        ),
    )
}

/// The 40 cm log at 20 km/h, rig drive (scenes/baja-log.toml as shipped): both wheels leave
/// the ground for a long flight and the whole car is thrown several tenths of a metre
/// (docs/verdict.md: 1.09 m, the front wheel 0.9 s in the air). Bounds: each wheel is off
/// the ground for over 0.2 s with a gap over 0.2 m, and the CG rises over 0.3 m.
#[test]
fn log_at_20_kmh_throws_the_car() {
    let s = Scene::load(scene_path("baja-log.toml")).unwrap();
    let run = engine::run(&s).unwrap();
    eprintln!(
        "log: peak heave {:.3} m, peak pitch {:.3} rad",
        run.peak_heave_m(),
        run.peak_pitch_rad()
    );
    for axle in AxleId::BOTH {
        let longest = run
            .lift_off
            .iter()
            .filter(|l| l.wheel == axle)
            .max_by(|a, b| (a.end_s - a.start_s).total_cmp(&(b.end_s - b.start_s)))
            .unwrap_or_else(|| panic!("{axle:?} never leaves the ground"));
        eprintln!(
            "  {axle:?}: {:.3}..{:.3} s, gap {:.3} m",
            longest.start_s, longest.end_s, longest.max_gap_m
        );
        assert!(longest.end_s - longest.start_s > 0.2);
        assert!(longest.max_gap_m > 0.2);
    }
    let peak_rise = run.heave_m.iter().fold(f64::MIN, |m, v| m.max(*v));
    assert!(peak_rise > 0.3, "CG rose only {peak_rise} m");
    // Rig drive: the speed never changes.
    assert!((run.min_speed_kmh() - 20.0).abs() < 0.01);
    assert_eq!(run.climbed, None);
}

/// Torque drive at 5 km/h (6 s), rear wheel driven, 400 N·m cap. Over the 40 cm log the
/// car fails and rolls back: the log is taller than the 0.29 m wheel, so the front wheel meets
/// it almost head-on (contact normal 0.09 m below the wheel centre over a 0.48 m lever,
/// 2·sqrt(r·R)), and lifting the ~500 N front load needs a push of ~500·0.48/0.09 ≈ 2.7 kN,
/// five times what the rear tyre can transmit (μ·N_rear ≈ 560 N). Over a 10 cm log (below
/// the wheel centre) the same car climbs. The run says which (`climbed`), and the answer
/// agrees with where the rear wheel ended up.
#[test]
fn torque_drive_says_whether_it_climbed() {
    for (diameter, expect) in [(0.4, false), (0.1, true)] {
        let s = scene(
            DAMPED,
            "",
            &format!(
                "[run]\nspeed_kmh = 5.0\nduration_s = 6.0\ntimestep_s = 0.001\n\
                 [[obstacle]]\nkind = \"log\"\nat_m = 2.0\ndiameter_m = {diameter}\n\
                 [engine]\ndrive = \"torque\"\nmax_drive_torque_nm = 400.0"
            ),
        );
        let run = engine::run(&s).unwrap();
        let rear_x = *run.wheel(AxleId::Rear).x_m.last().unwrap();
        eprintln!(
            "torque drive over a {diameter} m log: climbed {:?}, rear wheel at {rear_x:.3} m, min speed {:.2} km/h",
            run.climbed,
            run.min_speed_kmh()
        );
        assert_eq!(run.climbed, Some(expect), "log {diameter} m");
        assert_eq!(rear_x > 2.0 + diameter, expect);
    }
}

/// Far down the road, f32 positions round coarsely (at 3.3 km an ulp is 0.24 mm, 4 % of a
/// 1 ms step at 20 km/h); before the floating origin (`engine::REBASE_AT_M`) and the rig's
/// f64 hold, a 20 km/h run drifted 100 m off the scene speed's path and stopped as diverged
/// at t = 590 s. Here the car covers 3.6 km (100 km/h for 130 s, the fast settings):
///
/// - the run finishes, and the chassis is on the rig's path to within 0.12 mm at every
///   sample: the rig snaps it to the path every 64 steps, and between snaps each step rounds
///   its x, kept under 64 m from the moving origin, by at most half an ulp, 1.9 µm
///   (64 × 1.9 µm = 0.12 mm; 56 µm printed, docs/models.md);
/// - the ride 3.5 km down the road is the ride at the start: heave and pitch averaged over
///   10–20 s and over 120–130 s agree to 1 µm and 1 µrad (f32 resolves a 0.5 m height to
///   0.06 µm; printed 0.2 µm and 0.06 µrad). Before, at this distance a position step of
///   27.8 mm was rounded to 0.24 mm.
///
/// (The car rides at its static height at 100 km/h only thanks to the spin correction:
/// without it, at 1 solver iteration, the springs settle 13 mm compressed;
/// `rolling_cars_keep_their_static_deflection_at_one_iteration`.)
#[test]
fn floating_origin_keeps_path_and_ride_3_6_km_down_the_road() {
    let s = scene(
        DAMPED,
        "",
        "[run]\nspeed_kmh = 100.0\nduration_s = 130.0\ntimestep_s = 0.001\n\
         [engine]\nsolver_iterations = 1",
    );
    let v = s.run().speed_m_s();
    let x0 = -s.vehicle().front.cg_distance_m;
    let mut sim = engine::Simulation::new(&s).unwrap();
    let (mut off_path, mut heaves, mut pitches) = (0.0f64, Vec::new(), Vec::new());
    for _ in 0..sim.steps() {
        let sample = sim.step().unwrap();
        off_path = off_path.max((sample.chassis_x_m - (x0 + v * sample.t_s)).abs());
        heaves.push(sample.heave_m);
        pitches.push(sample.pitch_rad);
    }
    let mean = |xs: &[f64], from_s: usize| {
        xs[from_s * 1000..(from_s + 10) * 1000].iter().sum::<f64>() / 10_000.0
    };
    let heave_change = mean(&heaves, 120) - mean(&heaves, 10);
    let pitch_change = mean(&pitches, 120) - mean(&pitches, 10);
    eprintln!(
        "3.6 km: chassis off the rig's path by {:.2} µm at most; 3.5 km on, mean heave changed {:.3} µm, pitch {:.3} µrad",
        1e6 * off_path,
        1e6 * heave_change,
        1e6 * pitch_change
    );
    assert!(off_path < 0.12e-3, "{off_path}");
    assert!(heave_change.abs() < 1e-6, "{heave_change}");
    assert!(pitch_change.abs() < 1e-6, "{pitch_change}");
}

/// A torque-driven car that cannot climb stays in front of the log while the rig's path runs
/// on: that is not divergence. At 5 km/h the path is 100 m ahead after 72 s; the stuck car
/// runs 80 s and finishes, `climbed` false. Its rear tyre keeps it pressed to the log (front
/// wheel centre within 12 cm of the 1.72 m where it touches): that takes friction. With the
/// wheels' z translation, roll and yaw all locked, Rapier 0.36 gave their contacts no
/// friction at all, and the car bounced off the log and rolled back at 0.09–0.16 m/s, its
/// front wheel 2.8 m behind its start by 30 s (its rear wheel spinning free at the governed
/// speed).
#[test]
fn stuck_torque_car_stays_against_the_log_without_diverging() {
    let s = scene(
        DAMPED,
        "",
        "[run]\nspeed_kmh = 5.0\nduration_s = 80.0\ntimestep_s = 0.001\n\
         [[obstacle]]\nkind = \"log\"\nat_m = 2.0\ndiameter_m = 0.4\n\
         [engine]\ndrive = \"torque\"\nsolver_iterations = 1",
    );
    let run = engine::run(&s).unwrap();
    assert_eq!(run.climbed, Some(false));
    let front_x = *run.wheel(AxleId::Front).x_m.last().unwrap();
    assert!(front_x > 1.6 && front_x < 2.0, "{front_x}");
}

/// Same scene, same output, bit for bit.
#[test]
fn runs_are_bit_identical() {
    let s = log_scene(20.0, 1.5, "");
    let a = engine::run(&s).unwrap();
    let b = engine::run(&s).unwrap();
    assert_eq!(a.to_table(), b.to_table());
    assert_eq!(a.lift_off, b.lift_off);
}

/// Cars in one world, each on its own road (`engine::run_many`), move exactly as they do
/// alone: every column of every run equal bit for bit to the single-car run (only the step
/// cost differs), 3 s at 1 ms. The mix covers the log at three speeds (with lift-off and a
/// thrown car), a bump, a washboard (heightfields), a step, the torque drive climbing a 10 cm
/// log, a kicked free vibration, and a car at 120 km/h that meets a bump after its floating
/// origin has moved (100 m in 3 s: one move of car and road), so roads of heightfields,
/// cuboids and cylinders share the world and one of them moves under the others.
#[test]
fn cars_in_one_world_move_as_they_do_alone() {
    let obstacles = [
        "[run]\nspeed_kmh = 20.0\n[[obstacle]]\nkind = \"log\"\nat_m = 2.0\ndiameter_m = 0.4",
        "[run]\nspeed_kmh = 5.0\n[[obstacle]]\nkind = \"log\"\nat_m = 1.0\ndiameter_m = 0.4",
        "[run]\nspeed_kmh = 12.5\n[[obstacle]]\nkind = \"log\"\nat_m = 1.5\ndiameter_m = 0.2",
        "[run]\nspeed_kmh = 15.0\n[[obstacle]]\nkind = \"bump\"\nat_m = 1.0\nheight_m = 0.05\nlength_m = 1.0",
        "[run]\nspeed_kmh = 20.0\n[[obstacle]]\nkind = \"washboard\"\nat_m = 1.0\namplitude_m = 0.02\nwavelength_m = 0.5\ncount = 10",
        "[run]\nspeed_kmh = 10.0\n[[obstacle]]\nkind = \"step\"\nat_m = 1.0\nheight_m = 0.05",
        "[run]\nspeed_kmh = 5.0\n[[obstacle]]\nkind = \"log\"\nat_m = 0.3\ndiameter_m = 0.1\n[engine]\ndrive = \"torque\"",
        "[run]\nspeed_kmh = 0.0\n[initial]\nheave_m = 0.02\npitch_rad = 0.02",
        "[run]\nspeed_kmh = 120.0\n[[obstacle]]\nkind = \"bump\"\nat_m = 70.0\nheight_m = 0.05\nlength_m = 1.0",
    ];
    let scenes: Vec<Scene> = obstacles
        .iter()
        .map(|rest| {
            let rest = rest.replacen("[run]", "[run]\nduration_s = 3.0\ntimestep_s = 0.001", 1);
            scene(DAMPED, "", &rest)
        })
        .collect();
    let together = engine::run_many(&scenes).unwrap();
    assert_eq!(together.len(), scenes.len());
    // The mix is what it says: the 40 cm log at 20 km/h throws car 0, car 6 climbs its log.
    assert!(together[0].lift_off.iter().any(|l| l.max_gap_m > 0.2));
    assert_eq!(together[6].climbed, Some(true));
    // Car 8 met its bump 70 m down the road, after its origin moved.
    assert!(together[8].peak_heave_m().abs() > 0.01);
    each_as_alone(&scenes, together);
}

/// Every run of `together` (the scenes run as cars of one world) equals, bit for bit, the
/// scene's run alone, but for the step cost.
fn each_as_alone(scenes: &[Scene], together: Vec<engine::EngineRun>) {
    for (i, (scene, mut shared)) in scenes.iter().zip(together).enumerate() {
        let mut alone = engine::run(scene).unwrap();
        alone.step_cost_us = 0.0;
        shared.step_cost_us = 0.0;
        let bits = |r: &engine::EngineRun| -> Vec<u64> {
            r.heave_m
                .iter()
                .chain(&r.pitch_rad)
                .chain(&r.forward_speed_m_s)
                .chain(&r.wheels[0].force_n)
                .chain(&r.wheels[1].normal_force_n)
                .map(|v| v.to_bits())
                .collect()
        };
        let (a, b) = (bits(&alone), bits(&shared));
        if let Some(k) = (0..a.len()).find(|&k| a[k] != b[k]) {
            let n = alone.heave_m.len();
            panic!(
                "car {i}: column {} differs first at sample {} (alone {:e}, beside others {:e})",
                k / n,
                k % n,
                f64::from_bits(a[k]),
                f64::from_bits(b[k])
            );
        }
        assert_eq!(alone, shared, "car {i}: runs differ");
    }
}

/// The same for cars with tyres (scenes/baja-4dof.toml's car): their tread rings find the
/// road by point projection onto their own car's colliders only (the car's collision group),
/// over the 40 cm log (the rim stop's contact), a bump, a washboard, a kicked hub and a bump
/// met after the floating origin has moved.
#[test]
fn cars_with_tyres_in_one_world_move_as_they_do_alone() {
    let text = common::scene_text("baja-4dof.toml");
    let car = &text[..text.find("\n[run]").expect("the scene has a [run] table")];
    let rests = [
        "speed_kmh = 10.0\n[[obstacle]]\nkind = \"log\"\nat_m = 1.0\ndiameter_m = 0.4",
        "speed_kmh = 15.0\n[[obstacle]]\nkind = \"bump\"\nat_m = 1.0\nheight_m = 0.05\nlength_m = 1.0",
        "speed_kmh = 20.0\n[[obstacle]]\nkind = \"washboard\"\nat_m = 1.0\namplitude_m = 0.02\nwavelength_m = 0.5\ncount = 10",
        "speed_kmh = 0.0\n[initial]\nfront_hub_m = 0.005",
        "speed_kmh = 120.0\n[[obstacle]]\nkind = \"bump\"\nat_m = 70.0\nheight_m = 0.05\nlength_m = 1.0",
    ];
    let scenes: Vec<Scene> = rests
        .iter()
        .map(|rest| {
            let t = format!("{car}\n[run]\nduration_s = 3.0\ntimestep_s = 0.001\n{rest}\n");
            Scene::from_toml_str(&t, &scene_path("baja-4dof.toml")).unwrap()
        })
        .collect();
    let together = engine::run_many(&scenes).unwrap();
    // Car 0 strikes its rims on the log and is thrown; car 4 met its bump after its origin
    // moved.
    let rim_m = scenes[0].vehicle().front.tyre.unwrap().max_deflection_m;
    assert!(together[0].max_tyre_deflection_m.unwrap()[0] > rim_m - 1e-3);
    assert!(together[0].lift_off.iter().any(|l| l.max_gap_m > 0.2));
    assert!(together[4].peak_heave_m().abs() > 0.01);
    each_as_alone(&scenes, together);
}

/// Scenes that disagree on a world setting cannot share a world: the error names the key.
#[test]
fn one_world_needs_one_timestep() {
    let a = log_scene(20.0, 1.0, "");
    let b = a
        .on_road(
            a.name(),
            RunSpec {
                speed_kmh: 20.0,
                duration_s: 1.0,
                timestep_s: 0.0005,
            },
            vec![ObstacleSpec::log(2.0, 0.4)],
        )
        .unwrap();
    match engine::run_many(&[a, b]) {
        Err((0, engine::EngineError::SharedWorld { what })) => {
            assert!(what.contains("run.timestep_s"), "{what}")
        }
        other => panic!(
            "expected a shared-world error, got {:?}",
            other.map(|r| r.len())
        ),
    }
}

/// An absurd initial heave rate (10⁶ m/s) flies the car off: the run stops with an error
/// naming the time and the body.
#[test]
fn divergence_names_time_and_body() {
    let s = scene(
        DAMPED,
        "",
        "[run]\nspeed_kmh = 0.0\nduration_s = 1.0\ntimestep_s = 0.001\n[initial]\nheave_velocity_m_s = 900.0",
    );
    match engine::run(&s) {
        Err(e @ EngineError::Diverged { t_s, body, .. }) => {
            eprintln!("{e}");
            // Rapier caps speeds at 400 m/s, so the car needs ~0.25-0.5 s to get 100 m away.
            assert!(["chassis", "front wheel", "rear wheel"].contains(&body));
            assert!(t_s > 0.0 && t_s < 1.0, "{t_s}");
        }
        other => panic!("expected divergence, got {other:?}"),
    }
}

/// The cheapest settings measured that keep the accuracy above: 1 solver iteration
/// (`[engine] solver_iterations = 1`, with Rapier's one stabilization pass), the
/// configuration whose step cost docs/performance.md compares with MuJoCo's. Measured
/// (docs/models.md, and printed here): free vibration 0.086 % / 0.059 % NRMSE, undamped
/// energy within 1.54 % over 10 s (the 1 ms symplectic step's own wander; the spring's 0.1 %
/// numerical damping share drains ~0.3 %), ring-down within 0.03 %. Without the
/// stabilization pass friction is solved on the position-correction velocities too: the
/// energy wandered 1.97 % before the spin correction (1.53 % with it), and the 4-DOF car's
/// front spring stands 3.3 mm compressed at rest (docs/performance.md). The same bounds as the default-settings tests: free vibration within
/// 1 % NRMSE of exp(A t) x0, ring-down frequencies within 1 % of `modes`, undamped energy
/// within 2 % over 10 s, and the log still throws the car (both wheels off the ground for
/// over 0.2 s, CG up over 0.3 m).
#[test]
fn fast_settings_keep_the_accuracy() {
    const FAST: &str = "[engine]\nsolver_iterations = 1";
    let s = free_scene(DAMPED, "", 3.0, FAST);
    let (heave, pitch, _) = free_nrmse(&s);
    eprintln!("fast: free vibration NRMSE heave {heave:.5}, pitch {pitch:.5}");
    assert!(heave < 0.01 && pitch < 0.01, "{heave} {pitch}");

    let s = free_scene(UNDAMPED, "", 10.0, FAST);
    let run = engine::run(&s).unwrap();
    let worst = energy_drift(&run, s.vehicle());
    eprintln!("fast: undamped energy drift {:.4} %", 100.0 * worst);
    assert!(worst < 0.02, "energy drift {worst}");
    for (mode, f, err) in ring_down(&run, s.vehicle()) {
        eprintln!(
            "fast: {:?} mode {f:.4} Hz ({:+.3} %)",
            mode.kind,
            100.0 * err
        );
        assert!(err.abs() < 0.01);
    }

    let run = engine::run(&log_scene(20.0, 3.0, FAST)).unwrap();
    for axle in AxleId::BOTH {
        assert!(run
            .lift_off
            .iter()
            .any(|l| l.wheel == axle && l.end_s - l.start_s > 0.2 && l.max_gap_m > 0.2));
    }
    let peak_rise = run.heave_m.iter().fold(f64::MIN, |m, v| m.max(*v));
    eprintln!("fast: log peak heave {peak_rise:.3} m");
    assert!(peak_rise > 0.3);
}

/// The divergence check's sink threshold against what the shipped scenes do: every scene runs
/// to its end (none diverges), and the deepest any wheel (with a tyre, its rim stop) goes
/// into the road is under a quarter
/// of the threshold (`SINK_FRACTION`), so a wheel past it has gone through the road and is
/// not merely pressed into it (docs/models.md, "Divergence"; measured 1.4 % of the radius).
#[test]
fn shipped_scenes_keep_their_wheels_on_the_road() {
    let mut scenes: Vec<_> = std::fs::read_dir(common::scenes_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    scenes.sort();
    for path in scenes {
        let s = Scene::load(&path).unwrap();
        let road = s.road();
        let radius_m = AxleId::BOTH.map(|a| s.vehicle().axle(a).wheel_radius_m);
        // With a tyre, the rim stop's ball: the hub raised by the rim-strike deflection.
        let rim_m = AxleId::BOTH.map(|a| s.vehicle().axle(a).tyre.map(|t| t.max_deflection_m));
        let mut deepest = [0.0f64; 2];
        engine::run_observed(&s, &mut |x: &engine::Sample| {
            for (i, w) in x.wheels.iter().enumerate() {
                let centre_m = rim_m[i].map_or(w.y_m, |d| w.y_m - w.tyre_deflection_m + d);
                let sunk_m = road.height_m(w.x_m) + radius_m[i] - centre_m;
                deepest[i] = deepest[i].max(sunk_m / radius_m[i]);
            }
        })
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        eprintln!(
            "{}: deepest wheel into the road {:.2} % / {:.2} % of its radius",
            path.display(),
            100.0 * deepest[0],
            100.0 * deepest[1]
        );
        assert!(deepest.iter().all(|&d| d < engine::SINK_FRACTION / 4.0));
    }
}

/// Mean suspension deflection, front and rear, m, over the last 0.5 s of 2 s on a flat road
/// at `speed_kmh`: the car of the shipped scene `name` with `engine` in `[engine]`.
fn rolling_deflection(name: &str, speed_kmh: f64, engine: &str) -> [f64; 2] {
    let text = common::scene_text(name);
    let car = &text[..text.find("\n[run]").expect("the scene has a [run] table")];
    let s = Scene::from_toml_str(
        &format!(
            "{car}\n[run]\nspeed_kmh = {speed_kmh}\nduration_s = 2.0\ntimestep_s = 0.001\n\
             [engine]\nsolver_iterations = 1\n{engine}"
        ),
        &scene_path(name),
    )
    .unwrap();
    let run = engine::run(&s).unwrap();
    AxleId::BOTH.map(|axle| {
        let d = &run.wheel(axle).deflection_m;
        d[d.len() - 500..].iter().sum::<f64>() / 500.0
    })
}

/// At 1 solver iteration a rolling car rides at its static deflection, the paper's rigid
/// wheels (scenes/baja-paper.toml) and the tyres' tread rings (scenes/baja-4dof.toml) alike.
/// Without the spin correction ([engine] spin_correction = false) Rapier reads the rise of a
/// contact point carried round by the spinning wheel, r·(ωh)²/2 a step, as a gap, and the
/// spring settled compressed by 13.4 / 11.9 mm at 100 km/h and 0.35 / 0.30 mm at 20 km/h
/// on the rigid wheels (docs/performance.md, `cargo run --release --example
/// spring_offset`). Bound: the deflection at 20 and 100 km/h is within 0.01 mm of the
/// deflection at rest, a sixth of what 4 iterations left at 20 km/h before the correction
/// (0.06 mm) and a fifteenth at 100 km/h (0.15 mm); measured within 1 µm. The uncorrected
/// rigid wheel must miss it by over ten times, or the bound proves nothing. A tread ring
/// rolls outside Rapier's contact solver (src/engine/tread.rs), so it needs no correction:
/// it keeps the bound with the correction off as well.
#[test]
fn rolling_cars_keep_their_static_deflection_at_one_iteration() {
    const BOUND_M: f64 = 1e-5;
    for name in ["baja-paper.toml", "baja-4dof.toml"] {
        let rest = rolling_deflection(name, 0.0, "");
        for speed in [20.0, 100.0] {
            let d = rolling_deflection(name, speed, "");
            let off = [d[0] - rest[0], d[1] - rest[1]];
            eprintln!(
                "{name} at {speed} km/h, 1 iteration: offset {:+.4} / {:+.4} mm",
                1e3 * off[0],
                1e3 * off[1]
            );
            assert!(
                off.iter().all(|o| o.abs() < BOUND_M),
                "{name} {speed}: {off:?}"
            );
        }
        let d = rolling_deflection(name, 100.0, "spin_correction = false");
        let worst = (d[0] - rest[0]).abs().max((d[1] - rest[1]).abs());
        eprintln!(
            "{name} at 100 km/h without the spin correction: offset {:.4} mm",
            1e3 * worst
        );
        if name == "baja-4dof.toml" {
            assert!(worst < BOUND_M, "{name}: {worst}");
        } else {
            assert!(worst > 10.0 * BOUND_M, "{name}: {worst}");
        }
    }
}
