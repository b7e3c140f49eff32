//! Building the Rapier world from a scene, stepping it and probing it.

use super::{ground, EngineError, Sample, WheelSample, DIVERGENCE_DISTANCE_M};
use crate::road::Road;
use crate::scene::{Drive, Scene, WheelShape};
use crate::vehicle::{AxleId, GRAVITY_M_S2};
use rapier3d::prelude::*;

/// Wheel-speed error that asks for the full drive torque, m/s (torque drive's proportional
/// gain is `max_drive_torque_nm` over this).
const DRIVE_FULL_TORQUE_ERROR_M_S: f64 = 0.5;
/// The torque drive's gain, N·m per m/s of rim-speed error: the full torque at
/// [`DRIVE_FULL_TORQUE_ERROR_M_S`], or less where that would make the governor unstable. A
/// wheel that slips spins on its own inertia I = ½·m·r², and a gain K changes its rim speed by
/// K·r·dt/I per step per m/s of error: above 1 the governor overshoots, above 2 it swings
/// (measured: a stuck car's wheel flipped between 2.2 and 6.9 rad/s every step). The gain is
/// held to half of the deadbeat value, I/(2·r·dt). Rolling on the road, the wheel carries the
/// car's inertia, a hundred times the wheel's, and the governor settles in tenths of a second.
fn drive_gain(max_torque_nm: f64, wheel_mass_kg: f64, wheel_radius_m: f64, dt_s: f64) -> f64 {
    let spin_inertia = 0.5 * wheel_mass_kg * wheel_radius_m * wheel_radius_m;
    let stable = 0.5 * spin_inertia / (wheel_radius_m * dt_s);
    (max_torque_nm / DRIVE_FULL_TORQUE_ERROR_M_S).min(stable)
}

/// Smallest share of k·h kept as numerical damping when c is (nearly) zero, so the motor's
/// coefficients stay finite. Measured on the undamped car over 10 s at 1 ms
/// (`tests/engine.rs`): at 1 % this damping alone drained 2.9 % of the energy (3.3 % drift in
/// all at 1 iteration, over the 2 % bound); at 0.1 % the drift is 1.5 % and the ring-down
/// frequencies are unchanged; at 0.001 % and below the f32 motor row loses the velocity term
/// to rounding (ring-down off by 0.2 %, at 0.0001 % by 1.2 %).
const MIN_NUMERICAL_DAMPING_SHARE: f64 = 1e-3;

/// The damping to give Rapier's force-based motor so that the *discrete* spring-damper is the
/// axle's k and c, N·s/m.
///
/// Rapier solves the motor implicitly at the substep h: its force is
/// F = −k (x + h v') − c v' with v' the end-of-substep velocity, i.e. backward Euler, which is
/// the spring plus an extra damping k·h. Measured, that extra damping alone drains 39 % of an
/// undamped car's energy in 10 s at 1 ms and 4 iterations. Handing the motor c − k·h instead
/// gives F = −k x − c v': symplectic Euler, which keeps the energy. When c < 1 % of k·h the
/// motor keeps that 0.1 % (its coefficients divide by c' + k·h).
pub fn motor_damping(stiffness_n_per_m: f64, damping_ns_per_m: f64, substep_s: f64) -> f64 {
    let kh = stiffness_n_per_m * substep_s;
    damping_ns_per_m.max(MIN_NUMERICAL_DAMPING_SHARE * kh) - kh
}

/// One wheel's bodies, joint and constants.
#[derive(Debug, Clone)]
struct Wheel {
    body: RigidBodyHandle,
    collider: ColliderHandle,
    joint: ImpulseJointHandle,
    /// Joint anchor on the chassis (the wheel centre at equilibrium), chassis frame, m.
    anchor: Vector,
    radius_m: f64,
    /// Unwrapped spin angle, rad.
    spin_rad: f64,
    /// Last raw spin angle, rad, in (−π, π].
    last_raw_spin: f64,
}

/// One car of a world: its bodies, joints, road and last sample.
struct Car {
    chassis: RigidBodyHandle,
    wheels: [Wheel; 2],
    drive: Drive,
    speed_m_s: f64,
    cg_height_m: f64,
    chassis_x0_m: f64,
    substep_s: f64,
    max_drive_torque_nm: f64,
    drive_gain: f64,
    road: Road,
    /// End of the last obstacle along the track, m (for `climbed`).
    road_end_s_m: f64,
    /// The torque drive's torque in the step being taken, N·m (0 for the rig).
    drive_torque_nm: f64,
    /// Road coordinate of the world's x = 0 for this car, m: s = world x + this. Grows by
    /// [`REBASE_AT_M`] each time the car is moved back ([`Car::rebase`]).
    origin_x_m: f64,
    /// The car's road colliders (moved with it).
    road_colliders: Vec<ColliderHandle>,
    sample: Sample,
}

/// The half car in a Rapier world, stepped one sample at a time; or several cars in one
/// world, each on its own road ([`Simulation::new_many`]).
pub struct Simulation {
    world: PhysicsWorld,
    cars: Vec<Car>,
    dt_s: f64,
    steps: usize,
    done: usize,
}

/// How far a car may get from the world's origin along x before it and its road are moved
/// back by as much, m (a floating origin). f32 positions far down the road round coarsely
/// (at 3.3 km an ulp is 0.24 mm, 4 % of a 1 ms step at 20 km/h): without it a 20 km/h run
/// drifted 100 m off the scene speed's path by t = 590 s. A power of two, so that moving a
/// body from [64, 128) m back by 64 m is exact.
pub const REBASE_AT_M: f64 = 64.0;

/// Steps between the rig's corrections of the chassis' x ([`Car::hold_rig`]).
const RIG_SNAP_STEPS: usize = 64;

/// Most cars in one world: each car's colliders are in a collision group of their own, and
/// Rapier has 32.
pub const MAX_CARS_PER_WORLD: usize = 32;

/// The settings one world shares: a many-car world needs every scene to agree on them.
fn world_settings(scene: &Scene) -> [(&'static str, f64); 6] {
    let e = &scene.engine;
    [
        ("run.timestep_s", scene.run.timestep_s),
        ("run.duration_s", scene.run.duration_s),
        ("engine.solver_iterations", e.solver_iterations as f64),
        (
            "engine.stabilization_iterations",
            e.stabilization_iterations as f64,
        ),
        (
            "engine.contact_natural_frequency_hz",
            e.contact_natural_frequency_hz,
        ),
        ("engine.contact_damping_ratio", e.contact_damping_ratio),
    ]
}

/// Whether two scenes can share one world ([`Simulation::new_many`]).
pub fn share_a_world(a: &Scene, b: &Scene) -> bool {
    world_settings(a)
        .iter()
        .zip(world_settings(b).iter())
        .all(|(x, y)| x.1.to_bits() == y.1.to_bits())
}

fn pose_xy(x: f64, y: f64, pitch: f64) -> Pose {
    Pose::from_parts(
        Vector::new(x as f32, y as f32, 0.0),
        Rotation::from_rotation_z(pitch as f32),
    )
}

/// Angle of a rotation about z, rad (the rotation is about z only: roll and yaw are locked).
fn angle_z(q: &Rotation) -> f64 {
    2.0 * (q.z as f64).atan2(q.w as f64)
}

fn wrap_pi(a: f64) -> f64 {
    let mut a = a % std::f64::consts::TAU;
    if a > std::f64::consts::PI {
        a -= std::f64::consts::TAU;
    } else if a <= -std::f64::consts::PI {
        a += std::f64::consts::TAU;
    }
    a
}

impl Simulation {
    /// Builds the world of a scene at its initial state.
    pub fn new(scene: &Scene) -> Result<Simulation, EngineError> {
        Self::new_many(std::slice::from_ref(scene))
    }

    /// Builds one world with a car and its road for each scene (at most
    /// [`MAX_CARS_PER_WORLD`]). Every car is where it would be alone, and car `i`'s wheels
    /// and road are in collision group `i` only, so a car touches nothing but its own road:
    /// each car moves as it would alone, bit for bit (`tests/engine.rs`), and one world step
    /// costs less than a step of each car's own world (`cargo bench --bench scaling`). (Lanes
    /// side by side across the track would not do: a heightfield's contacts round
    /// differently away from z = 0, by an f32 ulp.) The scenes must agree on the world's
    /// settings ([`share_a_world`]); the error names the first key that differs.
    pub fn new_many(scenes: &[Scene]) -> Result<Simulation, EngineError> {
        let first = scenes.first().ok_or(EngineError::SharedWorld {
            what: "no scene was given".into(),
        })?;
        if scenes.len() > MAX_CARS_PER_WORLD {
            return Err(EngineError::SharedWorld {
                what: format!(
                    "{} scenes, and one world holds at most {MAX_CARS_PER_WORLD} cars",
                    scenes.len()
                ),
            });
        }
        for (i, scene) in scenes.iter().enumerate().skip(1) {
            let ours = world_settings(first);
            let theirs = world_settings(scene);
            if let Some(k) = (0..ours.len()).find(|&k| ours[k].1.to_bits() != theirs[k].1.to_bits())
            {
                return Err(EngineError::SharedWorld {
                    what: format!(
                        "scene {i} has {} = {}, scene 0 has {}: one world has one value",
                        ours[k].0, theirs[k].1, ours[k].1
                    ),
                });
            }
        }
        let scene = first;
        let e = &scene.engine;
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::new(0.0, -(GRAVITY_M_S2 as f32), 0.0);
        let ip = &mut world.integration_parameters;
        ip.dt = scene.run.timestep_s as f32;
        ip.num_solver_iterations = e.solver_iterations;
        ip.num_internal_stabilization_iterations = e.stabilization_iterations;
        // No CCD: a wheel moves a few millimetres per step against a radius of tenths of a
        // metre, so nothing can tunnel; the fast-motion test was 1.8 % of a step's profile (perf).
        ip.max_ccd_substeps = 0;
        ip.contact_softness = SpringCoefficients::new(
            e.contact_natural_frequency_hz as f32,
            e.contact_damping_ratio as f32,
        );
        // Rapier's own rule: contacts against fixed bodies (the road) twice as stiff.
        ip.static_contact_softness = SpringCoefficients::new(
            2.0 * e.contact_natural_frequency_hz as f32,
            e.contact_damping_ratio as f32,
        );

        let mut cars = Vec::with_capacity(scenes.len());
        for (i, scene) in scenes.iter().enumerate() {
            let group = Group::from(1u32 << i);
            let groups = InteractionGroups::new(group, group, InteractionTestMode::And);
            cars.push(Car::build(&mut world, scene, groups)?);
        }
        Ok(Simulation {
            world,
            cars,
            dt_s: scene.run.timestep_s,
            steps: scene.run.steps(),
            done: 0,
        })
    }

    /// Steps of the scene's duration.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Number of cars in the world.
    pub fn cars(&self) -> usize {
        self.cars.len()
    }

    /// The current sample of the first car (t = 0 before the first step).
    pub fn sample(&self) -> &Sample {
        &self.cars[0].sample
    }

    /// The current sample of car `car` (t = 0 before the first step). Panics if there is no
    /// such car.
    pub fn car_sample(&self, car: usize) -> &Sample {
        &self.cars[car].sample
    }

    /// The road the first car's world was built from.
    pub fn road(&self) -> &Road {
        &self.cars[0].road
    }

    /// The road of car `car`. Panics if there is no such car.
    pub fn car_road(&self, car: usize) -> &Road {
        &self.cars[car].road
    }

    /// The Rapier world, read-only (for recorders that draw the colliders).
    pub fn world(&self) -> &PhysicsWorld {
        &self.world
    }

    /// For `drive = "torque"`: whether both of the first car's wheel centres are past the end
    /// of the last obstacle; `None` for the rig drive.
    pub fn climbed(&self) -> Option<bool> {
        self.cars[0].climbed()
    }

    /// [`Simulation::climbed`] for car `car`. Panics if there is no such car.
    pub fn car_climbed(&self, car: usize) -> Option<bool> {
        self.cars[car].climbed()
    }

    /// Advances one timestep and returns the first car's new sample. Errors when a body
    /// diverges or the run's steps are done.
    pub fn step(&mut self) -> Result<&Sample, EngineError> {
        self.step_all().map_err(|(_, e)| e)?;
        Ok(&self.cars[0].sample)
    }

    /// Advances every car one timestep. Errors with the car's index when one of its bodies
    /// diverges (the others are stepped and probed all the same), or when the run's steps are
    /// done.
    pub fn step_all(&mut self) -> Result<(), (usize, EngineError)> {
        if self.done >= self.steps {
            return Err((0, EngineError::Finished { steps: self.steps }));
        }
        let now_s = self.done as f64 * self.dt_s;
        for car in self.cars.iter_mut() {
            car.rebase(&mut self.world);
            car.hold_rig(&mut self.world, now_s, self.done);
            car.drive_torque_nm = car.apply_drive(&mut self.world);
        }
        self.world.step();
        self.done += 1;
        let t = self.done as f64 * self.dt_s;
        let mut first_error = None;
        for (i, car) in self.cars.iter_mut().enumerate() {
            car.sample = car.probe(&self.world, t, self.dt_s);
            car.sample.drive_torque_nm = car.drive_torque_nm;
            if first_error.is_none() {
                if let Err(e) = car.check(&self.world, t) {
                    first_error = Some((i, e));
                }
            }
        }
        first_error.map_or(Ok(()), Err)
    }
}

impl Car {
    /// Builds a scene's car and road in `world`, their colliders in `groups`.
    fn build(
        world: &mut PhysicsWorld,
        scene: &Scene,
        groups: InteractionGroups,
    ) -> Result<Car, EngineError> {
        let v = &scene.vehicle;
        let e = &scene.engine;
        let speed = scene.run.speed_m_s();
        let substep = scene.run.timestep_s / e.solver_iterations as f64;

        // The road, long enough for the run.
        let road = scene.road();
        let road_end_s_m = ground::road_end_s_m(&road);
        let mut road_colliders = Vec::new();
        for mut c in ground::scene_colliders(scene, &road) {
            c.set_collision_groups(groups);
            road_colliders.push(world.insert_collider(c, None));
        }

        // The chassis, CG at rest height plus the initial displacement; front contact at x = 0.
        let init = scene.initial;
        let chassis_x0 = -v.front.cg_distance_m;
        let j0 = v.pitch_inertia_kg_m2 as f32;
        let chassis = world.insert_body(
            RigidBodyBuilder::dynamic()
                .pose(pose_xy(
                    chassis_x0,
                    v.cg_height_m + init.heave_m,
                    init.pitch_rad,
                ))
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    v.mass_kg as f32,
                    Vector::new(j0, j0, j0),
                ))
                // The rig holds the chassis' x: its x translation is locked, which gives the
                // body infinite mass along x, so it keeps the scene speed it starts with
                // exactly (Rapier integrates a locked axis' velocity but no impulse changes
                // it). This is a kinematic carriage holding the CG's x, without the carriage
                // body and its joint: one joint fewer to solve every substep.
                .enabled_translations(e.drive != Drive::Rig, true, false)
                .enabled_rotations(false, false, true)
                .linvel(Vector::new(
                    speed as f32,
                    init.heave_velocity_m_s as f32,
                    0.0,
                ))
                .angvel(Vector::new(0.0, 0.0, init.pitch_velocity_rad_s as f32))
                .can_sleep(false),
        );

        let wheels = AxleId::BOTH.map(|axle| {
            let a = v.axle(axle);
            let r = a.wheel_radius_m;
            let m = a.wheel_mass_kg;
            // Anchor: the wheel centre at equilibrium, in the chassis frame.
            let anchor = (v.axle_x_m(axle), r - v.cg_height_m);
            // Place the wheel on the chassis' (possibly pitched) local vertical, at y = r.
            let (s, c) = init.pitch_rad.sin_cos();
            let px = chassis_x0 + c * anchor.0 - s * anchor.1;
            let py = v.cg_height_m + init.heave_m + s * anchor.0 + c * anchor.1;
            let lambda = (r - py) / c;
            let (wx, wy) = (px - s * lambda, py + c * lambda);
            let spin_inertia = (0.5 * m * r * r) as f32;
            let body = world.insert_body(
                RigidBodyBuilder::dynamic()
                    .translation(Vector::new(wx as f32, wy as f32, 0.0))
                    .additional_mass_properties(MassProperties::new(
                        Vector::ZERO,
                        m as f32,
                        Vector::new(0.5 * spin_inertia, 0.5 * spin_inertia, spin_inertia),
                    ))
                    // Roll and yaw locked; the track-wise z is left to the joint. A body whose
                    // z translation *and* roll and yaw are all locked gets no friction at all
                    // in Rapier 0.36 (measured, `tests/engine.rs`): its contacts' z tangent
                    // cannot move, and the friction block that holds it is dropped whole.
                    .enabled_rotations(false, false, true)
                    .linvel(Vector::new(speed as f32, 0.0, 0.0))
                    .angvel(Vector::new(0.0, 0.0, -(speed / r) as f32))
                    .can_sleep(false),
            );
            let shape = match e.wheel_shape {
                WheelShape::Ball => ColliderBuilder::ball(r as f32),
                WheelShape::Cylinder => {
                    ColliderBuilder::cylinder((0.5 * e.wheel_width_m) as f32, r as f32)
                        .rotation(Vector::new(std::f32::consts::FRAC_PI_2, 0.0, 0.0))
                }
            };
            let collider = world.colliders.insert_with_parent(
                shape
                    .density(0.0)
                    .friction(e.friction as f32)
                    .collision_groups(groups),
                body,
                &mut world.bodies,
            );
            // Travel: the motor's target is below the equilibrium by the static sag, so the
            // spring carries the axle's static load there.
            let k = a.stiffness_n_per_m;
            let preload_target = -v.static_load_n(axle) / k;
            let damping = motor_damping(k, a.damping_ns_per_m, substep);
            // The joint locks the chassis' local x (the travel's other planar axis) and z (the
            // wheel's track-wise position, free on the body, see above). Roll and yaw are
            // locked on both bodies already (infinite inertia there), so locking them in the
            // joint too would solve two rows that can never move.
            let mut joint = GenericJointBuilder::new(JointAxesMask::LIN_X | JointAxesMask::LIN_Z)
                .local_anchor1(Vector::new(anchor.0 as f32, anchor.1 as f32, 0.0))
                .local_anchor2(Vector::ZERO)
                .motor_model(JointAxis::LinY, MotorModel::ForceBased)
                .motor_position(
                    JointAxis::LinY,
                    preload_target as f32,
                    k as f32,
                    damping as f32,
                )
                .contacts_enabled(false);
            if a.bump_travel_m.is_some() || a.rebound_travel_m.is_some() {
                let lo = a.rebound_travel_m.map_or(f32::MAX, |t| t as f32);
                let hi = a.bump_travel_m.map_or(f32::MAX, |t| t as f32);
                joint = joint.limits(JointAxis::LinY, [-lo, hi]);
            }
            let joint = world
                .impulse_joints
                .insert(chassis, body, joint.build(), true);
            Wheel {
                body,
                collider,
                joint,
                anchor: Vector::new(anchor.0 as f32, anchor.1 as f32, 0.0),
                radius_m: r,
                spin_rad: 0.0,
                last_raw_spin: 0.0,
            }
        });

        let mut car = Car {
            chassis,
            wheels,
            drive: e.drive,
            speed_m_s: speed,
            cg_height_m: v.cg_height_m,
            chassis_x0_m: chassis_x0,
            substep_s: substep,
            max_drive_torque_nm: e.max_drive_torque_nm,
            drive_gain: drive_gain(
                e.max_drive_torque_nm,
                v.rear.wheel_mass_kg,
                v.rear.wheel_radius_m,
                scene.run.timestep_s,
            ),
            road,
            road_end_s_m,
            drive_torque_nm: 0.0,
            origin_x_m: 0.0,
            road_colliders,
            sample: Sample::default(),
        };
        car.sample = car.probe(world, 0.0, scene.run.timestep_s);
        // At t = 0 no step has been solved yet: the wheels rest on the road by construction,
        // carrying the static axle load plus their own weight.
        for axle in AxleId::BOTH {
            let w = &mut car.sample.wheels[axle as usize];
            w.in_contact = true;
            w.normal_force_n = v.static_load_n(axle) + v.axle(axle).wheel_mass_kg * GRAVITY_M_S2;
            w.force_n = v.static_load_n(axle) + v.axle(axle).stiffness_n_per_m * w.deflection_m;
        }
        car.check(world, 0.0)?;
        Ok(car)
    }
}

impl Car {
    /// For `drive = "torque"`: whether both wheel centres are past the end of the last
    /// obstacle; `None` for the rig drive.
    fn climbed(&self) -> Option<bool> {
        (self.drive == Drive::Torque)
            .then(|| self.sample.wheels.iter().all(|w| w.x_m > self.road_end_s_m))
    }

    /// Moves the car, its road and the origin back by [`REBASE_AT_M`] once the chassis is
    /// that far down the world's x. Bodies move exactly (x in [64, 128) m less 64 m); so do
    /// the road pieces ahead, and a piece far behind may round by half an ulp of its new
    /// position (a few µm). Contacts and joints are kept in the bodies' frames, so nothing
    /// else changes.
    fn rebase(&mut self, world: &mut PhysicsWorld) {
        if (world.bodies[self.chassis].translation().x as f64) < REBASE_AT_M {
            return;
        }
        let shift = Vector::new(REBASE_AT_M as f32, 0.0, 0.0);
        let bodies = [self.chassis, self.wheels[0].body, self.wheels[1].body];
        for h in bodies {
            let b = &mut world.bodies[h];
            let t = b.translation() - shift;
            b.set_translation(t, false);
        }
        for &h in &self.road_colliders {
            let c = &mut world.colliders[h];
            let t = c.translation() - shift;
            c.set_translation(t);
        }
        self.origin_x_m += REBASE_AT_M;
    }

    /// For the rig, every [`RIG_SNAP_STEPS`] steps: puts the chassis at the carriage's x at
    /// time `t_s`, computed in f64, so that the f32 position's rounding cannot accumulate:
    /// the car stays on the scene speed's path to within that many roundings of its x
    /// (under 0.12 mm, the origin kept within 128 m), however long the run. Every step
    /// would cost 14 % of a step (Rapier reworks a body whose pose the user sets).
    fn hold_rig(&self, world: &mut PhysicsWorld, t_s: f64, step: usize) {
        if self.drive != Drive::Rig || step % RIG_SNAP_STEPS != 0 || step == 0 {
            return;
        }
        let x = self.chassis_x0_m + self.speed_m_s * t_s - self.origin_x_m;
        let b = &mut world.bodies[self.chassis];
        let mut p = b.translation();
        p.x = x as f32;
        b.set_translation(p, false);
    }

    /// Sets the torque drive's torque for the coming step from the last sample; returns it,
    /// N·m (0 for the rig).
    fn apply_drive(&self, world: &mut PhysicsWorld) -> f64 {
        if self.drive != Drive::Torque {
            return 0.0;
        }
        // The drive governs the driven wheel's rim speed, as an engine governs its shaft
        // speed: a car that cannot climb spins its wheel at the scene speed instead of
        // spinning it up without end under the full torque. (Governed on the chassis' speed,
        // a stuck car's wheel reached 50 000 rad/s in 18 s and the solver gave way.) Rolling
        // without slip, rim speed and car speed agree.
        let rear = &self.wheels[AxleId::Rear as usize];
        let rim_speed_m_s = -(world.bodies[rear.body].angvel().z as f64) * rear.radius_m;
        let error = self.speed_m_s - rim_speed_m_s;
        let tau =
            (self.drive_gain * error).clamp(-self.max_drive_torque_nm, self.max_drive_torque_nm);
        let wheel = &mut world.bodies[rear.body];
        wheel.reset_torques(false);
        wheel.add_torque(Vector::new(0.0, 0.0, -tau as f32), false);
        let chassis = &mut world.bodies[self.chassis];
        chassis.reset_torques(false);
        chassis.add_torque(Vector::new(0.0, 0.0, tau as f32), false);
        tau
    }

    /// Checks every body for NaN or flying off.
    ///
    /// Where the car should be: for the rig, at the carriage's x and the CG's height; for the
    /// torque drive, which may stop or roll back, the chassis no further than the distance
    /// limit behind its start or ahead of the scene speed's path, and every body at the CG's
    /// height about the chassis' own x.
    fn check(&self, world: &PhysicsWorld, t: f64) -> Result<(), EngineError> {
        let nominal_x = self.chassis_x0_m + self.speed_m_s * t;
        let chassis_x = world.bodies[self.chassis].translation().x as f64 + self.origin_x_m;
        let reference_x = match self.drive {
            Drive::Rig => nominal_x,
            Drive::Torque => chassis_x.clamp(
                self.chassis_x0_m - DIVERGENCE_DISTANCE_M,
                nominal_x + DIVERGENCE_DISTANCE_M,
            ),
        };
        let bodies = [
            ("chassis", self.chassis),
            ("front wheel", self.wheels[0].body),
            ("rear wheel", self.wheels[1].body),
        ];
        for (name, h) in bodies {
            let b = &world.bodies[h];
            let p = b.translation();
            let vel = b.linvel();
            let finite = p.is_finite() && vel.is_finite() && b.angvel().is_finite();
            if !finite {
                return Err(EngineError::Diverged {
                    t_s: t,
                    body: name,
                    what: "state is not finite (NaN or infinite)".into(),
                });
            }
            let x = p.x as f64 + self.origin_x_m;
            let d = ((x - reference_x).powi(2) + (p.y as f64 - self.cg_height_m).powi(2)).sqrt();
            if d > DIVERGENCE_DISTANCE_M {
                return Err(EngineError::Diverged {
                    t_s: t,
                    body: name,
                    what: format!(
                        "is {d:.3e} m from where the car should be (limit {DIVERGENCE_DISTANCE_M} m)"
                    ),
                });
            }
        }
        Ok(())
    }

    /// Reads the car's sample at time `t` from the world (`dt_s`: the step, for forces from
    /// impulses).
    fn probe(&mut self, world: &PhysicsWorld, t: f64, dt_s: f64) -> Sample {
        let cb = &world.bodies[self.chassis];
        let c_pos = cb.translation();
        let c_rot = *cb.rotation();
        let c_vel = cb.linvel();
        let c_ang = cb.angvel();
        let pitch = angle_z(&c_rot);
        let mut wheels = [WheelSample::default(); 2];
        for (i, w) in self.wheels.iter_mut().enumerate() {
            let wb = &world.bodies[w.body];
            let p = wb.translation();
            let rel = c_rot.inverse() * (p - c_pos) - w.anchor;
            let raw = angle_z(wb.rotation());
            w.spin_rad += wrap_pi(raw - w.last_raw_spin);
            w.last_raw_spin = raw;
            let motor_impulse = world.impulse_joints.get(w.joint).map_or(0.0, |j| {
                j.data.motors[JointAxis::LinY as usize].impulse as f64
            });
            let impulse: f64 = world
                .narrow_phase
                .contact_pairs_with(w.collider)
                .map(|pair| pair.total_impulse_magnitude() as f64)
                .sum();
            wheels[i] = WheelSample {
                x_m: p.x as f64 + self.origin_x_m,
                y_m: p.y as f64,
                spin_rad: w.spin_rad,
                rise_m: p.y as f64 - w.radius_m,
                deflection_m: rel.y as f64,
                force_n: motor_impulse / self.substep_s,
                in_contact: impulse > 0.0,
                normal_force_n: impulse / dt_s,
            };
        }
        Sample {
            t_s: t,
            heave_m: c_pos.y as f64 - self.cg_height_m,
            pitch_rad: pitch,
            heave_velocity_m_s: c_vel.y as f64,
            pitch_velocity_rad_s: c_ang.z as f64,
            chassis_x_m: c_pos.x as f64 + self.origin_x_m,
            chassis_y_m: c_pos.y as f64,
            chassis_pitch_rad: pitch,
            wheels,
            forward_speed_m_s: c_vel.x as f64,
            drive_torque_nm: 0.0,
        }
    }
}
