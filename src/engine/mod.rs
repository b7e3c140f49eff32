//! The half car in Rapier (rapier3d 0.36, f32): a chassis, two wheels on spring-damper
//! joints, rolling over the road's colliders.
//!
//! ## The model
//!
//! - **Chassis**: a dynamic body of mass M and pitch inertia J0 about its CG (explicit mass
//!   properties, no collider), starting with its CG at `cg_height_m` (plus `[initial]`).
//!   Lateral translation (z), roll and yaw are locked: the car is planar.
//! - **Wheels**: dynamic bodies of the axle's `wheel_mass_kg` (spin inertia m r²/2, a disc)
//!   with a ball or a cylinder collider of `wheel_radius_m` (`[engine] wheel_shape`).
//! - **Suspension**: one joint per wheel, free along the chassis' local y (travel) and about
//!   the axle (z), every other axis locked. The travel carries a `MotorModel::ForceBased`
//!   position motor of the axle's k and c, whose target is preloaded so that static
//!   equilibrium is the scene's ride height: CG at `cg_height_m`, wheel centres at the wheel
//!   radius above the ground. Optional travel limits come from `bump_travel_m` and
//!   `rebound_travel_m`. The spring's k is the axle's *equivalent* (tyre + spring) stiffness,
//!   so the rigid wheel on a stiff contact stands in for the tyre.
//! - **Road**: see [`ground`]. The road coordinate s is world x plus the car's floating
//!   origin: the front tyre's contact point is at s = 0 at t = 0 and the car moves toward
//!   +x; every [`REBASE_AT_M`] of travel the car and its road move back by as much, so f32
//!   positions stay fine-grained on long runs. Samples are in road coordinates.
//! - **Driving** ([`crate::scene::Drive`]): `rig` holds the chassis' x to the scene speed,
//!   leaving heave and pitch free — a kinematic carriage, made by locking the chassis' x
//!   translation (infinite mass along x) while it moves at the scene speed, snapped to its
//!   f64 path every 64 steps; `torque` drives the rear wheel with a torque, capped at
//!   `max_drive_torque_nm`, its reaction on the chassis, that governs the wheel's rim speed
//!   to the scene speed.
//! - Sleeping is off on every body; solver iterations and contact softness come from
//!   `[engine]`, the step from `[run]`.
//!
//! ## Use
//!
//! [`Simulation`] steps one sample at a time ([`Simulation::step`]); [`run`] collects a whole
//! run into an [`EngineRun`]; [`run_observed`] also hands every sample to an observer (the
//! MCAP recorder). The stepping loop does no I/O. [`run_many`] runs many scenes as cars in
//! one world, each on its own road: the same results, at less cost per car (sweeps use it).

pub mod ground;
mod sim;

pub use sim::{motor_damping, share_a_world, Simulation, MAX_CARS_PER_WORLD, REBASE_AT_M};

use crate::output::Table;
use crate::road::envelope::EnvelopeError;
use crate::scene::Scene;
use crate::series::{peak_signed, settle_time_s};
use crate::vehicle::AxleId;

/// Distance from its nominal position beyond which a body is taken to have diverged, m.
pub const DIVERGENCE_DISTANCE_M: f64 = 100.0;

/// The engine run could not go on.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EngineError {
    /// A body's state became NaN or infinite, or the body flew off beyond
    /// [`DIVERGENCE_DISTANCE_M`] from where the car should be.
    #[error("the engine diverged at t = {t_s} s: the {body} {what}")]
    Diverged {
        /// Simulated time of the step that diverged, s.
        t_s: f64,
        /// `chassis`, `front wheel` or `rear wheel`.
        body: &'static str,
        /// What happened, in words.
        what: String,
    },
    /// The scenes given to [`Simulation::new_many`] cannot share one world.
    #[error("the scenes cannot share one world: {what}")]
    SharedWorld {
        /// Why, in words (the key that differs and its values).
        what: String,
    },
    /// The road's envelope, which dates the rear wheel's input, could not be built.
    #[error(transparent)]
    Road(#[from] EnvelopeError),
    /// [`Simulation::step`] was called after the last step of the scene's duration.
    #[error("the run is finished ({steps} steps)")]
    Finished {
        /// Steps of the run.
        steps: usize,
    },
}

/// One wheel's state at a sample.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WheelSample {
    /// Wheel-centre world x, m.
    pub x_m: f64,
    /// Wheel-centre world y (height above the flat ground), m.
    pub y_m: f64,
    /// Spin angle about +z since t = 0, rad (negative when rolling forward), unwrapped.
    pub spin_rad: f64,
    /// Wheel-centre rise from rest, m: `y_m` minus the wheel radius.
    pub rise_m: f64,
    /// Suspension deflection from static equilibrium along the chassis' local y, m,
    /// positive in compression (wheel toward the body).
    pub deflection_m: f64,
    /// Spring-damper force of the suspension, N, positive pushing body and wheel apart; the
    /// static load at equilibrium. From the force-based motor's impulse over the substep;
    /// bump-stop forces are not included.
    pub force_n: f64,
    /// Whether the wheel touches anything: a contact impulse > 0 in the last step.
    pub in_contact: bool,
    /// Normal contact force on the wheel, N: the step's normal impulses over the step.
    pub normal_force_n: f64,
}

/// The state of the car at one sample time. Index 0 of `wheels` is the front, 1 the rear.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Sample {
    /// Time, s: k × timestep.
    pub t_s: f64,
    /// Heave: CG height above its static equilibrium, m, positive up.
    pub heave_m: f64,
    /// Pitch from static equilibrium (level), rad, positive nose up.
    pub pitch_rad: f64,
    /// Heave rate, m/s.
    pub heave_velocity_m_s: f64,
    /// Pitch rate, rad/s.
    pub pitch_velocity_rad_s: f64,
    /// Chassis CG world x, m.
    pub chassis_x_m: f64,
    /// Chassis CG world y, m.
    pub chassis_y_m: f64,
    /// Chassis pitch angle in the world, rad (= `pitch_rad`: equilibrium is level).
    pub chassis_pitch_rad: f64,
    /// Front and rear wheels.
    pub wheels: [WheelSample; 2],
    /// Chassis forward (x) speed, m/s.
    pub forward_speed_m_s: f64,
    /// Drive torque on the rear wheel about −z (forward), N·m; 0 for the rig drive.
    pub drive_torque_nm: f64,
}

impl Sample {
    /// The wheel of an axle.
    pub fn wheel(&self, axle: AxleId) -> &WheelSample {
        &self.wheels[axle as usize]
    }
}

/// An interval in which a wheel touches nothing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiftOff {
    /// Which wheel.
    pub wheel: AxleId,
    /// Time of the first sample without contact, s.
    pub start_s: f64,
    /// Time of the first sample back in contact (or the end of the run), s.
    pub end_s: f64,
    /// Largest distance between the wheel and the road surface in the interval, m.
    pub max_gap_m: f64,
}

/// One wheel's time series; every column has `steps + 1` values.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WheelSeries {
    /// Wheel-centre world x, m.
    pub x_m: Vec<f64>,
    /// Wheel-centre rise from rest, m.
    pub rise_m: Vec<f64>,
    /// Suspension deflection, m, positive in compression.
    pub deflection_m: Vec<f64>,
    /// Suspension spring-damper force, N.
    pub force_n: Vec<f64>,
    /// Contact (1) or not (0).
    pub contact: Vec<f64>,
    /// Normal contact force, N.
    pub normal_force_n: Vec<f64>,
}

/// A whole engine run. Sample k is at t = k × timestep for k = 0..=steps (the initial state
/// included), the same times as the linear model's response.
#[derive(Debug, Clone, PartialEq)]
pub struct EngineRun {
    /// Time, s.
    pub t_s: Vec<f64>,
    /// Heave from static equilibrium, m.
    pub heave_m: Vec<f64>,
    /// Pitch from static equilibrium, rad.
    pub pitch_rad: Vec<f64>,
    /// Heave rate, m/s.
    pub heave_velocity_m_s: Vec<f64>,
    /// Pitch rate, rad/s.
    pub pitch_velocity_rad_s: Vec<f64>,
    /// Front (0) and rear (1) wheels.
    pub wheels: [WheelSeries; 2],
    /// Chassis forward speed, m/s.
    pub forward_speed_m_s: Vec<f64>,
    /// Lift-off intervals, in time order per wheel, front first.
    pub lift_off: Vec<LiftOff>,
    /// Steps taken.
    pub steps: usize,
    /// Wall time of the stepping loop per step, µs.
    pub step_cost_us: f64,
    /// For `drive = "torque"`: whether both wheels got past every obstacle; `None` for the rig.
    pub climbed: Option<bool>,
    /// When the rear wheel's input begins, s (0 without obstacles): the origin of
    /// [`EngineRun::settle_time_s`], from [`Scene::rear_input_onset_s`] so both models
    /// measure settling from the same moment.
    pub rear_input_start_s: f64,
}

impl EngineRun {
    /// The series of an axle's wheel.
    pub fn wheel(&self, axle: AxleId) -> &WheelSeries {
        &self.wheels[axle as usize]
    }

    /// The heave of largest magnitude, signed, m (as the linear model reports it).
    pub fn peak_heave_m(&self) -> f64 {
        peak_signed(&self.heave_m)
    }

    /// The pitch of largest magnitude, signed, rad.
    pub fn peak_pitch_rad(&self) -> f64 {
        peak_signed(&self.pitch_rad)
    }

    /// Settling time after the rear wheel's input, s ([`settle_time_s`]); `None` if the run
    /// ends unsettled.
    pub fn settle_time_s(&self) -> Option<f64> {
        settle_time_s(
            &self.t_s,
            &self.heave_m,
            &self.pitch_rad,
            self.rear_input_start_s,
        )
    }

    /// Lowest forward speed, km/h.
    pub fn min_speed_kmh(&self) -> f64 {
        self.forward_speed_m_s
            .iter()
            .fold(f64::INFINITY, |m, v| m.min(*v))
            * 3.6
    }

    /// The run as a table with units in the column names, for CSV.
    pub fn to_table(&self) -> Table {
        let mut t = Table::default();
        t.push("t_s", self.t_s.clone());
        t.push("heave_m", self.heave_m.clone());
        t.push("pitch_rad", self.pitch_rad.clone());
        t.push("heave_velocity_m_s", self.heave_velocity_m_s.clone());
        t.push("pitch_velocity_rad_s", self.pitch_velocity_rad_s.clone());
        for axle in AxleId::BOTH {
            let w = self.wheel(axle);
            let n = axle.name();
            t.push(format!("{n}_x_m"), w.x_m.clone());
            t.push(format!("{n}_rise_m"), w.rise_m.clone());
            t.push(format!("{n}_deflection_m"), w.deflection_m.clone());
            t.push(format!("{n}_force_n"), w.force_n.clone());
            t.push(format!("{n}_contact"), w.contact.clone());
            t.push(format!("{n}_normal_force_n"), w.normal_force_n.clone());
        }
        t.push("forward_speed_m_s", self.forward_speed_m_s.clone());
        t
    }
}

/// Runs a scene in the engine and collects every sample.
pub fn run(scene: &Scene) -> Result<EngineRun, EngineError> {
    run_observed(scene, &mut |_: &Sample| {})
}

/// Which columns an [`EngineRun`] keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Columns {
    /// Every column (for CSV and comparison).
    All,
    /// Only what the summary needs: t, heave, pitch, forward speed and the wheel rises
    /// (6 of 18 columns). The other columns are left empty; lift-off is still complete. For
    /// long runs whose samples stream to an observer (a recording) instead.
    Summary,
}

/// Runs a scene, calling `observer` with every sample (t = 0 first) as it is produced. The
/// observer's own time is not counted in `step_cost_us`.
pub fn run_observed(
    scene: &Scene,
    observer: &mut impl FnMut(&Sample),
) -> Result<EngineRun, EngineError> {
    run_observed_keeping(scene, Columns::All, observer)
}

/// [`run_observed`], keeping only the given [`Columns`] in the returned run.
pub fn run_observed_keeping(
    scene: &Scene,
    columns: Columns,
    observer: &mut impl FnMut(&Sample),
) -> Result<EngineRun, EngineError> {
    let mut sim = Simulation::new(scene)?;
    let steps = sim.steps();
    let mut collector = Collector::new(steps, sim.road().clone(), scene, columns);
    collector.push(sim.sample());
    observer(sim.sample());
    let mut stepping = std::time::Duration::ZERO;
    for _ in 0..steps {
        let t0 = std::time::Instant::now();
        let result = sim.step();
        stepping += t0.elapsed();
        let sample = result?;
        collector.push(sample);
        observer(sample);
    }
    let climbed = sim.climbed();
    Ok(collector.finish(
        steps,
        stepping.as_secs_f64() * 1e6 / steps.max(1) as f64,
        climbed,
        scene.rear_input_onset_s()?,
    ))
}

/// Runs the scenes as cars in one world ([`Simulation::new_many`]), every column kept. Each
/// run is the one [`run`] gives for its scene alone, bit for bit, except `step_cost_us`: the
/// world's step time divided by the cars. The scenes must share the world's settings
/// ([`share_a_world`]). When a car diverges, the error names it by index and no run is
/// returned.
pub fn run_many(scenes: &[Scene]) -> Result<Vec<EngineRun>, (usize, EngineError)> {
    let mut sim = Simulation::new_many(scenes).map_err(|e| (0, e))?;
    let steps = sim.steps();
    let mut collectors: Vec<Collector> = scenes
        .iter()
        .enumerate()
        .map(|(i, scene)| {
            let mut c = Collector::new(steps, sim.car_road(i).clone(), scene, Columns::All);
            c.push(sim.car_sample(i));
            c
        })
        .collect();
    let mut stepping = std::time::Duration::ZERO;
    for _ in 0..steps {
        let t0 = std::time::Instant::now();
        let result = sim.step_all();
        stepping += t0.elapsed();
        result?;
        for (i, c) in collectors.iter_mut().enumerate() {
            c.push(sim.car_sample(i));
        }
    }
    let per_car_us = stepping.as_secs_f64() * 1e6 / (steps.max(1) * scenes.len()) as f64;
    collectors
        .into_iter()
        .zip(scenes)
        .enumerate()
        .map(|(i, (c, scene))| {
            let onset = scene.rear_input_onset_s().map_err(|e| (i, e.into()))?;
            Ok(c.finish(steps, per_car_us, sim.car_climbed(i), onset))
        })
        .collect()
}

/// Smallest gap between a wheel and the road for an interval without contact impulse to
/// count as lift-off, m. The solver leaves a wheel that rides the road without impulse for a
/// step or two now and then (contact chatter at 0.0 mm); a real flight opens a gap. 1 mm is
/// 50 times the static sink of a wheel into the default contact (0.02 mm) and far below any
/// gap that matters to the linear model.
pub const LIFT_OFF_MIN_GAP_M: f64 = 1e-3;

/// Keeps a contact-free interval as lift-off if the wheel really left the road
/// ([`LIFT_OFF_MIN_GAP_M`]).
fn close(closed: &mut Vec<LiftOff>, l: LiftOff) {
    if l.max_gap_m >= LIFT_OFF_MIN_GAP_M {
        closed.push(l);
    }
}

/// Collects samples into columns and lift-off intervals.
struct Collector {
    run: EngineRun,
    road: crate::road::Road,
    radius_m: [f64; 2],
    open: [Option<LiftOff>; 2],
    closed: [Vec<LiftOff>; 2],
    /// Keep every column ([`Columns::All`]).
    all: bool,
}

impl Collector {
    fn new(steps: usize, road: crate::road::Road, scene: &Scene, columns: Columns) -> Collector {
        let all = columns == Columns::All;
        let col = || Vec::with_capacity(steps + 1);
        let opt = || Vec::with_capacity(if all { steps + 1 } else { 0 });
        let wheel = || WheelSeries {
            x_m: opt(),
            rise_m: col(),
            deflection_m: opt(),
            force_n: opt(),
            contact: opt(),
            normal_force_n: opt(),
        };
        Collector {
            run: EngineRun {
                t_s: col(),
                heave_m: col(),
                pitch_rad: col(),
                heave_velocity_m_s: opt(),
                pitch_velocity_rad_s: opt(),
                wheels: [wheel(), wheel()],
                forward_speed_m_s: col(),
                lift_off: Vec::new(),
                steps: 0,
                step_cost_us: 0.0,
                climbed: None,
                rear_input_start_s: 0.0,
            },
            road,
            radius_m: [
                scene.vehicle.front.wheel_radius_m,
                scene.vehicle.rear.wheel_radius_m,
            ],
            open: [None, None],
            closed: [Vec::new(), Vec::new()],
            all,
        }
    }

    fn push(&mut self, s: &Sample) {
        let r = &mut self.run;
        r.t_s.push(s.t_s);
        r.heave_m.push(s.heave_m);
        r.pitch_rad.push(s.pitch_rad);
        r.forward_speed_m_s.push(s.forward_speed_m_s);
        if self.all {
            r.heave_velocity_m_s.push(s.heave_velocity_m_s);
            r.pitch_velocity_rad_s.push(s.pitch_velocity_rad_s);
        }
        for (i, axle) in AxleId::BOTH.into_iter().enumerate() {
            let w = &s.wheels[i];
            let c = &mut r.wheels[i];
            c.rise_m.push(w.rise_m);
            if self.all {
                c.x_m.push(w.x_m);
                c.deflection_m.push(w.deflection_m);
                c.force_n.push(w.force_n);
                c.contact.push(if w.in_contact { 1.0 } else { 0.0 });
                c.normal_force_n.push(w.normal_force_n);
            }
            if w.in_contact {
                if let Some(mut l) = self.open[i].take() {
                    l.end_s = s.t_s;
                    close(&mut self.closed[i], l);
                }
            } else {
                let gap = ground::gap_m(&self.road, w.x_m, w.y_m, self.radius_m[i]).max(0.0);
                let l = self.open[i].get_or_insert(LiftOff {
                    wheel: axle,
                    start_s: s.t_s,
                    end_s: s.t_s,
                    max_gap_m: 0.0,
                });
                l.max_gap_m = l.max_gap_m.max(gap);
                l.end_s = s.t_s;
            }
        }
    }

    fn finish(
        mut self,
        steps: usize,
        step_cost_us: f64,
        climbed: Option<bool>,
        rear_input_start_s: f64,
    ) -> EngineRun {
        for i in 0..2 {
            if let Some(l) = self.open[i].take() {
                close(&mut self.closed[i], l);
            }
        }
        let [front, rear] = self.closed;
        self.run.lift_off = front.into_iter().chain(rear).collect();
        self.run.steps = steps;
        self.run.step_cost_us = step_cost_us;
        self.run.climbed = climbed;
        self.run.rear_input_start_s = rear_input_start_s;
        self.run
    }
}
