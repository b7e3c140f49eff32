//! Step cost with the work: per scene (flat road, a 40 cm log, a washboard, a road of
//! heightfield bumps), and with the number of cars in one Rapier world against as many
//! separate one-car worlds, two ways:
//!
//! - `cars`: 1, 10, 100, 1000 cars in lanes 2 m apart across the track (z), on one shared
//!   ground and one shared log, built here with rapier directly the way the engine builds a
//!   car (scenes/baja-log.toml's car: the paper's mass and pitch inertia, two ball wheels
//!   (roll and yaw locked) on joints that lock the chassis' local x and z, with a force-based
//!   spring-damper motor
//!   ([`halfcar::engine::motor_damping`]) on the travel, planar locks, sleeping off, the rig
//!   as a locked chassis x at 20 km/h, 1 ms step, 4 solver iterations, 300 Hz contacts, no
//!   CCD). No probes. The one-car world is the same builder with N = 1.
//! - `engine_cars`: the engine's own many-car world, the path sweeps take
//!   ([`halfcar::engine::Simulation::new_many`]: every car on its own road, in collision
//!   groups, at most 32), probes included, 1 to 32 cars, against as many one-car
//!   `Simulation`s. Lanes side by side are not what the engine does: a heightfield's contacts
//!   round differently away from z = 0, so a car in a lane would not move bit for bit as it
//!   does alone.
//!
//! Solver iterations are benched on the log in benches/step_cost.rs, not here.
//!
//! Criterion reports throughput in car-steps per second (elements = cars).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use halfcar::engine::{motor_damping, Simulation};
use halfcar::scene::spec::{ObstacleSpec, RunSpec};
use halfcar::scene::{Scene, SceneDocument};
use halfcar::vehicle::{AxleId, GRAVITY_M_S2};
use rapier3d::prelude::*;
use std::time::{Duration, Instant};

const BASE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/baja-log.toml");

fn base_scene() -> Scene {
    Scene::load(BASE).expect("scenes/baja-log.toml loads")
}

/// The four roads of the per-scene bench, 3 s at 20 km/h, 1 ms step.
fn scenes() -> Vec<(&'static str, Scene)> {
    let base = base_scene();
    let run = RunSpec {
        speed_kmh: base.run().speed_kmh,
        duration_s: base.run().duration_s,
        timestep_s: base.run().timestep_s,
    };
    let with = |obstacles: Vec<ObstacleSpec>| {
        base.on_road(base.name(), run.clone(), obstacles)
            .expect("the bench roads are valid")
    };
    // 12 haversine bumps of varied height and length, back to back: a rough road of
    // heightfield colliders.
    let mut at_m = 1.0;
    let mut bumps = Vec::new();
    for k in 0..12 {
        let length_m = 0.4 + 0.15 * ((k * 7) % 5) as f64;
        let height_m = 0.01 + 0.01 * ((k * 3) % 4) as f64;
        bumps.push(ObstacleSpec::bump(at_m, height_m, length_m));
        at_m += length_m;
    }
    vec![
        ("flat", with(Vec::new())),
        ("log_40cm", base.clone()),
        (
            "washboard_40_waves",
            with(vec![ObstacleSpec {
                at_m: Some(1.0),
                amplitude_m: Some(0.01),
                wavelength_m: Some(0.4),
                count: Some(40),
                ..ObstacleSpec::new("washboard")
            }]),
        ),
        ("heightfield_bumps_12", with(bumps)),
    ]
}

/// Times `iters` steps of fresh simulations of `scene` (the world rebuilt, untimed, when a
/// run ends).
fn time_scene_steps(scene: &Scene, iters: u64) -> Duration {
    let mut total = Duration::ZERO;
    let mut left = iters;
    while left > 0 {
        let mut sim = Simulation::new(scene).expect("the scene builds");
        let n = (sim.steps() as u64).min(left);
        let t0 = Instant::now();
        for _ in 0..n {
            std::hint::black_box(sim.step().expect("the run does not diverge"));
        }
        total += t0.elapsed();
        left -= n;
    }
    total
}

fn per_scene(c: &mut Criterion) {
    let mut group = c.benchmark_group("step_per_scene");
    for (name, scene) in scenes() {
        group.bench_function(name, |b| {
            b.iter_custom(|iters| time_scene_steps(&scene, iters))
        });
    }
    group.finish();
}

// The many-car world.

/// Lane spacing across the track, m.
const LANE_M: f32 = 2.0;
/// Steps of one run (3 s at 1 ms: over the log at 2 m and settled), then the world is rebuilt.
const RUN_STEPS: u64 = 3000;

/// A world of `cars` copies of the car of `scene` (scenes/baja-log.toml: its vehicle, speed,
/// step, solver iterations and contact softness) in lanes `LANE_M` apart, over one ground
/// and one 40 cm log 2 m ahead, shared by every lane.
fn many_car_world(scene: &Scene, cars: usize) -> PhysicsWorld {
    let v = &scene.vehicle();
    let e = &scene.engine();
    let speed = scene.run().speed_m_s() as f32;
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::new(0.0, -(GRAVITY_M_S2 as f32), 0.0);
    let ip = &mut world.integration_parameters;
    ip.dt = scene.run().timestep_s as f32;
    ip.num_solver_iterations = e.solver_iterations;
    ip.max_ccd_substeps = 0;
    let hz = e.contact_natural_frequency_hz as f32;
    ip.contact_softness = SpringCoefficients::new(hz, e.contact_damping_ratio as f32);
    ip.static_contact_softness = SpringCoefficients::new(2.0 * hz, e.contact_damping_ratio as f32);
    let half_width = 0.5 * LANE_M * cars as f32 + 1.0;
    let z_mid = 0.5 * LANE_M * (cars as f32 - 1.0);
    world.insert_collider(
        ColliderBuilder::cuboid(20.0, 0.5, half_width)
            .translation(Vector::new(15.0, -0.5, z_mid))
            .friction(e.friction as f32)
            .build(),
        None,
    );
    world.insert_collider(
        ColliderBuilder::cylinder(half_width, 0.2)
            .rotation(Vector::new(std::f32::consts::FRAC_PI_2, 0.0, 0.0))
            .translation(Vector::new(2.2, 0.2, z_mid))
            .friction(e.friction as f32)
            .build(),
        None,
    );
    let substep = scene.run().timestep_s / e.solver_iterations as f64;
    let cg = v.cg_height_m as f32;
    let chassis_x = -v.front.cg_distance_m as f32;
    let j0 = v.pitch_inertia_kg_m2 as f32;
    for lane in 0..cars {
        let z = LANE_M * lane as f32;
        let chassis = world.insert_body(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(chassis_x, cg, z))
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    v.mass_kg as f32,
                    Vector::splat(j0),
                ))
                .enabled_translations(false, true, false)
                .enabled_rotations(false, false, true)
                .linvel(Vector::new(speed, 0.0, 0.0))
                .can_sleep(false),
        );
        for axle in AxleId::BOTH {
            let a = v.axle(axle);
            let (r, m) = (a.wheel_radius_m as f32, a.wheel_mass_kg as f32);
            let x = v.axle_x_m(axle) as f32;
            let spin = 0.5 * m * r * r;
            let wheel = world.insert_body(
                RigidBodyBuilder::dynamic()
                    .translation(Vector::new(chassis_x + x, r, z))
                    .additional_mass_properties(MassProperties::new(
                        Vector::ZERO,
                        m,
                        Vector::new(0.5 * spin, 0.5 * spin, spin),
                    ))
                    .enabled_rotations(false, false, true)
                    .linvel(Vector::new(speed, 0.0, 0.0))
                    .angvel(Vector::new(0.0, 0.0, -speed / r))
                    .can_sleep(false),
            );
            world.colliders.insert_with_parent(
                ColliderBuilder::ball(r)
                    .density(0.0)
                    .friction(e.friction as f32),
                wheel,
                &mut world.bodies,
            );
            let k = a.stiffness_n_per_m;
            let damping = motor_damping(k, a.damping_ns_per_m, substep);
            let joint = GenericJointBuilder::new(JointAxesMask::LIN_X | JointAxesMask::LIN_Z)
                .local_anchor1(Vector::new(x, r - cg, 0.0))
                .local_anchor2(Vector::ZERO)
                .motor_model(JointAxis::LinY, MotorModel::ForceBased)
                .motor_position(
                    JointAxis::LinY,
                    (-v.static_load_n(axle) / k) as f32,
                    k as f32,
                    damping as f32,
                )
                .contacts_enabled(false)
                .build();
            world.impulse_joints.insert(chassis, wheel, joint, true);
        }
    }
    world
}

/// Times `iters` steps of every world in `worlds` (built fresh, untimed, every run).
fn time_worlds(build: &dyn Fn() -> Vec<PhysicsWorld>, iters: u64) -> Duration {
    let mut total = Duration::ZERO;
    let mut left = iters;
    while left > 0 {
        let mut worlds = build();
        let n = RUN_STEPS.min(left);
        let t0 = Instant::now();
        for _ in 0..n {
            for w in worlds.iter_mut() {
                w.step();
            }
        }
        total += t0.elapsed();
        std::hint::black_box(&worlds);
        left -= n;
    }
    total
}

fn cars_per_world(c: &mut Criterion) {
    let scene = base_scene();
    let mut group = c.benchmark_group("cars");
    group.sample_size(10);
    for cars in [1usize, 10, 100, 1000] {
        group.throughput(Throughput::Elements(cars as u64));
        group.bench_with_input(BenchmarkId::new("one_world", cars), &cars, |b, &n| {
            b.iter_custom(|iters| time_worlds(&|| vec![many_car_world(&scene, n)], iters))
        });
        group.bench_with_input(BenchmarkId::new("separate_worlds", cars), &cars, |b, &n| {
            b.iter_custom(|iters| {
                time_worlds(
                    &|| (0..n).map(|_| many_car_world(&scene, 1)).collect(),
                    iters,
                )
            })
        });
    }
    group.finish();
}

/// Times `iters` world steps of fresh simulations made by `build` (rebuilt, untimed, when a
/// run ends).
fn time_sims(build: &dyn Fn() -> Vec<Simulation>, iters: u64) -> Duration {
    let mut total = Duration::ZERO;
    let mut left = iters;
    while left > 0 {
        let mut sims = build();
        let n = (sims[0].steps() as u64).min(left);
        let t0 = Instant::now();
        for _ in 0..n {
            for sim in sims.iter_mut() {
                sim.step_all().expect("the log run does not diverge");
            }
        }
        total += t0.elapsed();
        std::hint::black_box(&sims);
        left -= n;
    }
    total
}

/// The engine's own many-car world, the path sweeps take: `Simulation::new_many` with N
/// cars on their own roads in one world (collision groups, up to 32), probes included,
/// against N one-car `Simulation`s. The cars are the log scene at speeds from 5 to 20 km/h.
fn engine_cars_per_world(c: &mut Criterion) {
    let mut group = c.benchmark_group("engine_cars");
    group.sample_size(10);
    for cars in [1usize, 4, 8, 16, 32] {
        let doc = SceneDocument::load(BASE).expect("scenes/baja-log.toml loads");
        let scenes: Vec<Scene> = (0..cars)
            .map(|i| {
                let kmh = 5.0 + 15.0 * i as f64 / cars.max(2) as f64;
                doc.edited(&[("run.speed_kmh", kmh)])
                    .expect("speeds from 5 to 20 km/h are valid")
            })
            .collect();
        group.throughput(Throughput::Elements(cars as u64));
        group.bench_with_input(BenchmarkId::new("one_world", cars), &scenes, |b, scenes| {
            b.iter_custom(|iters| {
                time_sims(
                    &|| vec![Simulation::new_many(scenes).expect("the scenes build")],
                    iters,
                )
            })
        });
        group.bench_with_input(
            BenchmarkId::new("separate_worlds", cars),
            &scenes,
            |b, scenes| {
                b.iter_custom(|iters| {
                    time_sims(
                        &|| {
                            scenes
                                .iter()
                                .map(|s| Simulation::new(s).expect("the scene builds"))
                                .collect()
                        },
                        iters,
                    )
                })
            },
        );
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = per_scene, cars_per_world, engine_cars_per_world
}
criterion_main!(benches);
