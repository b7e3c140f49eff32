//! Step cost with the work: per scene (flat road, a 40 cm log, a washboard, a road of
//! heightfield bumps), and with the number of cars in one Rapier world (1, 10, 100, 1000 in
//! separate lanes that never touch) against as many separate one-car worlds.
//!
//! Solver iterations are benched on the log in benches/step_cost.rs, not here.
//!
//! The engine module builds one car per world ([`halfcar::engine::Simulation`]), so the
//! many-car world is built here with rapier directly, the same way: a chassis of the paper's
//! mass and pitch inertia, two 2 kg ball wheels (r = 0.29 m) on joints free along the
//! chassis' y with a force-based spring-damper motor, planar locks, sleeping off, a kinematic
//! rig carriage holding the chassis' x at 20 km/h, 1 ms step, 4 solver iterations, 300 Hz
//! contacts. Lanes are 2 m apart across the track (z) on one shared ground and one shared log.
//! The one-car world of the comparison is the same builder with N = 1, so only the number
//! of cars per world differs.
//!
//! Criterion reports throughput in car-steps per second (elements = cars).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use halfcar::engine::Simulation;
use halfcar::scene::{Obstacle, Scene};
use rapier3d::prelude::*;
use std::time::{Duration, Instant};

fn base_scene() -> Scene {
    Scene::load(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/baja-log.toml"))
        .expect("scenes/baja-log.toml loads")
}

/// The four roads of the per-scene bench, 3 s at 20 km/h, 1 ms step.
fn scenes() -> Vec<(&'static str, Scene)> {
    let base = base_scene();
    let with = |obstacles: Vec<Obstacle>| {
        let mut s = base.clone();
        s.obstacles = obstacles;
        s
    };
    // 12 haversine bumps of varied height and length, back to back: a rough road of
    // heightfield colliders.
    let mut at_m = 1.0;
    let mut bumps = Vec::new();
    for k in 0..12 {
        let length_m = 0.4 + 0.15 * ((k * 7) % 5) as f64;
        let height_m = 0.01 + 0.01 * ((k * 3) % 4) as f64;
        bumps.push(Obstacle::Bump {
            at_m,
            height_m,
            length_m,
        });
        at_m += length_m;
    }
    vec![
        ("flat", with(Vec::new())),
        ("log_40cm", base.clone()),
        (
            "washboard_40_waves",
            with(vec![Obstacle::Washboard {
                at_m: 1.0,
                amplitude_m: 0.01,
                wavelength_m: 0.4,
                count: 40,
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

const MASS_KG: f32 = 103.5;
const PITCH_INERTIA_KG_M2: f32 = 64.35;
const L_F_M: f32 = 0.708;
const L_R_M: f32 = 0.630;
const K_F_N_PER_M: f32 = 9859.46;
const K_R_N_PER_M: f32 = 18402.70;
const C_F_NS_PER_M: f32 = 571.44;
const C_R_NS_PER_M: f32 = 780.70;
const WHEEL_RADIUS_M: f32 = 0.29;
const WHEEL_MASS_KG: f32 = 2.0;
const CG_HEIGHT_M: f32 = 0.29;
const SPEED_M_S: f32 = 20.0 / 3.6;
const DT_S: f32 = 0.001;
const ITERATIONS: usize = 4;
const LANE_M: f32 = 2.0;
/// Steps of one run (3 s: over the log at 2 m and settled), then the world is rebuilt.
const RUN_STEPS: u64 = 3000;
const G_M_S2: f32 = 9.81;

/// A world of `cars` half cars in lanes `LANE_M` apart, over one ground and one log.
fn many_car_world(cars: usize) -> PhysicsWorld {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::new(0.0, -G_M_S2, 0.0);
    let ip = &mut world.integration_parameters;
    ip.dt = DT_S;
    ip.num_solver_iterations = ITERATIONS;
    ip.contact_softness = SpringCoefficients::new(300.0, 10.0);
    ip.static_contact_softness = SpringCoefficients::new(600.0, 10.0);
    let half_width = 0.5 * LANE_M * cars as f32 + 1.0;
    let z_mid = 0.5 * LANE_M * (cars as f32 - 1.0);
    world.insert_collider(
        ColliderBuilder::cuboid(20.0, 0.5, half_width)
            .translation(Vector::new(15.0, -0.5, z_mid))
            .build(),
        None,
    );
    world.insert_collider(
        ColliderBuilder::cylinder(half_width, 0.2)
            .rotation(Vector::new(std::f32::consts::FRAC_PI_2, 0.0, 0.0))
            .translation(Vector::new(2.2, 0.2, z_mid))
            .build(),
        None,
    );
    let substep = DT_S / ITERATIONS as f32;
    for lane in 0..cars {
        let z = LANE_M * lane as f32;
        let chassis_x = -L_F_M;
        let chassis = world.insert_body(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(chassis_x, CG_HEIGHT_M, z))
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    MASS_KG,
                    Vector::splat(PITCH_INERTIA_KG_M2),
                ))
                .enabled_translations(true, true, false)
                .enabled_rotations(false, false, true)
                .linvel(Vector::new(SPEED_M_S, 0.0, 0.0))
                .can_sleep(false),
        );
        let wheelbase = L_F_M + L_R_M;
        for (x, k, c, load) in [
            (
                L_F_M,
                K_F_N_PER_M,
                C_F_NS_PER_M,
                MASS_KG * G_M_S2 * L_R_M / wheelbase,
            ),
            (
                -L_R_M,
                K_R_N_PER_M,
                C_R_NS_PER_M,
                MASS_KG * G_M_S2 * L_F_M / wheelbase,
            ),
        ] {
            let spin = 0.5 * WHEEL_MASS_KG * WHEEL_RADIUS_M * WHEEL_RADIUS_M;
            let wheel = world.insert_body(
                RigidBodyBuilder::dynamic()
                    .translation(Vector::new(chassis_x + x, WHEEL_RADIUS_M, z))
                    .additional_mass_properties(MassProperties::new(
                        Vector::ZERO,
                        WHEEL_MASS_KG,
                        Vector::new(0.5 * spin, 0.5 * spin, spin),
                    ))
                    .enabled_translations(true, true, false)
                    .enabled_rotations(false, false, true)
                    .linvel(Vector::new(SPEED_M_S, 0.0, 0.0))
                    .angvel(Vector::new(0.0, 0.0, -SPEED_M_S / WHEEL_RADIUS_M))
                    .can_sleep(false),
            );
            world.colliders.insert_with_parent(
                ColliderBuilder::ball(WHEEL_RADIUS_M).density(0.0),
                wheel,
                &mut world.bodies,
            );
            let damping = halfcar::engine::motor_damping(k as f64, c as f64, substep as f64);
            let joint = GenericJointBuilder::new(
                JointAxesMask::LIN_X
                    | JointAxesMask::LIN_Z
                    | JointAxesMask::ANG_X
                    | JointAxesMask::ANG_Y,
            )
            .local_anchor1(Vector::new(x, WHEEL_RADIUS_M - CG_HEIGHT_M, 0.0))
            .local_anchor2(Vector::ZERO)
            .motor_model(JointAxis::LinY, MotorModel::ForceBased)
            .motor_position(JointAxis::LinY, -load / k, k, damping as f32)
            .contacts_enabled(false)
            .build();
            world.impulse_joints.insert(chassis, wheel, joint, true);
        }
        let carriage = world.insert_body(
            RigidBodyBuilder::kinematic_velocity_based()
                .translation(Vector::new(chassis_x, CG_HEIGHT_M, z))
                .linvel(Vector::new(SPEED_M_S, 0.0, 0.0))
                .can_sleep(false),
        );
        let hold_x = GenericJointBuilder::new(JointAxesMask::LIN_X)
            .contacts_enabled(false)
            .build();
        world.impulse_joints.insert(carriage, chassis, hold_x, true);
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
    let mut group = c.benchmark_group("cars");
    group.sample_size(10);
    for cars in [1usize, 10, 100, 1000] {
        group.throughput(Throughput::Elements(cars as u64));
        group.bench_with_input(BenchmarkId::new("one_world", cars), &cars, |b, &n| {
            b.iter_custom(|iters| time_worlds(&|| vec![many_car_world(n)], iters))
        });
        group.bench_with_input(BenchmarkId::new("separate_worlds", cars), &cars, |b, &n| {
            b.iter_custom(|iters| {
                time_worlds(&|| (0..n).map(|_| many_car_world(1)).collect(), iters)
            })
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = per_scene, cars_per_world
}
criterion_main!(benches);
