#!/usr/bin/env python3
"""Step cost of the half car in MuJoCo, the peer of benches/step_cost.rs.

The equivalent models (MuJoCo is z-up; x forward), both read from the scene files
(scenes/baja-log.toml for the paper's 2-DOF car, scenes/baja-4dof.toml for the car with tyres):
  - chassis: mass M = 103.5 kg, pitch inertia J0 = 64.35 kg m^2, free to heave (slide z) and
    pitch (hinge y); its x is held, as by the engine's rig carriage;
  - 2-DOF car: two wheels at x = +0.708 m and -0.630 m, spheres of radius 0.29 m and mass
    2 kg on a slide joint along the chassis' vertical with the axle's stiffness k and damping
    c (springref preloads the static axle load) and a hinge for spin;
  - 4-DOF car: per axle a hub of the unsprung mass on the suspension slide joint with the
    wheel rate k_s = k_eq k_t / (k_t - k_eq) (halfcar's derivation from the equivalent
    stiffness) and the damper c (eq. 7 on k_eq); below it the tyre, a slide joint with k_t and
    c_t, preloaded by springref so that static equilibrium is exact, limited to deflections
    from 0 (the tyre only pushes) to the rim strike (a quarter of the radius); it carries a
    tread ring (10 % of the unsprung mass, spin inertia of a disc of 60 % of it) with a spin
    hinge and the sphere geom. MuJoCo's tyre joint needs a body below it; halfcar's tread
    ring is massless (src/engine/tread.rs), its spin that of the same disc. Body at the front hub's height,
    each hub its wheel radius less the static tyre deflection above the road;
  - road: a plane; the log is a cylinder on a slide-x joint (1e5 kg, so its speed stays at -V:
    the road moves under the held car, the rig's frame of reference); it collides with the
    wheels only, not with the plane it slides over;
  - timestep 1 ms, integrator implicitfast; contacts and the rim-strike stop with a time
    constant of 0.002 s (solref "0.002 1", the stiffest MuJoCo allows at 1 ms;
    `--contact-timeconst 0.02` gives its default).

Prints one JSON object per case: {"case", "dof", "steps", "step_cost_us", "max_heave_m",
"mujoco"}. Times mj_step(model, data, nstep) over a whole run, best of `--repeat` runs.
`--check` instead prints the models' checks: the 4-DOF car's static deflections, the
wheel-hop frequencies of a displaced hub with all dampers off, both cars' undamped modes
from MuJoCo's linearization, and the 4-DOF car's peak heave over the log.
"""

import argparse
import json
import math
import pathlib
import time
import tomllib
from dataclasses import dataclass
from typing import Optional

import mujoco
import numpy as np

G = 9.81
SCENES = pathlib.Path(__file__).resolve().parents[2] / "scenes"
# The tread ring under MuJoCo's tyre joint: its share of the unsprung mass (halfcar's ring
# has none), and the share that spins (wheel and tyre), taken as a disc (src/engine/car.rs).
TREAD_RING_SHARE = 0.1
SPINNING_SHARE = 0.6
# halfcar's defaults (src/vehicle.rs, docs/scene-format.md).
DEFAULT_RADIUS_M = 0.29
DEFAULT_WHEEL_MASS_KG = 2.0
DEFAULT_MAX_DEFLECTION_SHARE = 0.25
# The time constant of the contacts and of the rim-strike stop: MuJoCo's stiffest at a 1 ms
# step (it raises any shorter one to two steps). Its default, 0.02 s, sinks the car 4-5 mm
# into the road, lowers the body modes by 1.4-4 % and lets a tyre over the log go 1.6 times
# as deep as the rim strike (docs/performance.md); halfcar's contact and stop are stiff.
CONTACT_TIMECONST_S = 0.002


@dataclass
class Axle:
    x_m: float  # signed body coordinate: +l_f, -l_r
    load_n: float  # static load from the sprung mass
    k: float  # suspension spring between body and wheel centre (the wheel rate with a tyre)
    c: float
    radius_m: float
    wheel_mass_kg: float
    unsprung_kg: Optional[float] = None  # None: the paper's rigid wheel
    k_t: float = 0.0
    c_t: float = 0.0
    max_deflection_m: float = 0.0

    @property
    def tyre_load_n(self) -> float:
        return self.load_n + (self.unsprung_kg or 0.0) * G

    @property
    def tyre_static_m(self) -> float:
        return self.tyre_load_n / self.k_t if self.unsprung_kg else 0.0


@dataclass
class Car:
    mass_kg: float
    j0: float
    front: Axle
    rear: Axle
    speed_kmh: float
    duration_s: float
    log_at_m: float
    log_d_m: float
    contact_timeconst_s: float = CONTACT_TIMECONST_S

    @property
    def four_dof(self) -> bool:
        return self.front.unsprung_kg is not None


def _axle(spec: dict, x_m: float, load_n: float, mass_kg: float) -> Axle:
    k_t = spec.get("tyre_stiffness_n_per_m")
    if "spring_stiffness_n_per_m" in spec:
        k = spec["spring_stiffness_n_per_m"]
        k_eq = k * k_t / (k + k_t)
    else:
        k_eq = spec["stiffness_n_per_m"]
        # halfcar: the wheel rate that, in series with the tyre, gives the equivalent k.
        k = k_eq * k_t / (k_t - k_eq) if k_t else k_eq
    if "damping_ratio" in spec:
        c = spec["damping_ratio"] * math.sqrt(4 * k_eq * mass_kg / 2)  # eq. 7 on k_eq
    else:
        c = spec["damping_ns_per_m"]
    r = spec.get("wheel_radius_m", DEFAULT_RADIUS_M)
    a = Axle(x_m, load_n, k, c, r, spec.get("wheel_mass_kg", DEFAULT_WHEEL_MASS_KG))
    if "unsprung_mass_kg" in spec:
        a.unsprung_kg = spec["unsprung_mass_kg"]
        a.k_t = k_t
        a.c_t = spec.get("tyre_damping_ns_per_m", 0.0)
        a.max_deflection_m = spec.get("tyre_max_deflection_m", DEFAULT_MAX_DEFLECTION_SHARE * r)
    return a


def car_from_scene(path: pathlib.Path) -> Car:
    """The car, run and first (log) obstacle of a halfcar scene file."""
    s = tomllib.loads(path.read_text())
    v = s["vehicle"]
    m = v["mass_kg"]
    lf, lr = v["front"]["cg_distance_m"], v["rear"]["cg_distance_m"]
    front = _axle(v["front"], lf, m * G * lr / (lf + lr), m)
    rear = _axle(v["rear"], -lr, m * G * lf / (lf + lr), m)
    log = next(o for o in s["obstacle"] if o["kind"] == "log")
    r = s["run"]
    return Car(m, v["pitch_inertia_kg_m2"], front, rear, r["speed_kmh"], r["duration_s"],
               log["at_m"], log["diameter_m"])


def _rigid_wheel(name: str, a: Axle, z_m: float, damped: bool) -> str:
    # springref: the spring's rest position; force on the wheel -k (q - springref) = -load at q = 0.
    return f"""
      <body name="{name}" pos="{a.x_m} 0 {z_m}">
        <joint name="{name}_travel" type="slide" axis="0 0 1" stiffness="{a.k}" damping="{a.c if damped else 0.0}" springref="{-a.load_n / a.k}"/>
        <joint name="{name}_spin" type="hinge" axis="0 1 0"/>
        <geom type="sphere" size="{a.radius_m}" mass="{a.wheel_mass_kg}" contype="3" conaffinity="3"/>
      </body>"""


def _tyred_wheel(name: str, a: Axle, z_m: float, damped: bool) -> str:
    d = a.tyre_static_m
    ring = TREAD_RING_SHARE * a.unsprung_kg
    spin = 0.5 * SPINNING_SHARE * a.unsprung_kg * a.radius_m**2
    c, c_t = (a.c, a.c_t) if damped else (0.0, 0.0)
    # The hub carries the sprung load (suspension springref) and the tyre the hub's too; the
    # tyre joint's q is the deflection less the static one: 0 (free) .. rim strike.
    return f"""
      <body name="{name}_hub" pos="{a.x_m} 0 {z_m}">
        <joint name="{name}_travel" type="slide" axis="0 0 1" stiffness="{a.k}" damping="{c}" springref="{-a.load_n / a.k}"/>
        <inertial pos="0 0 0" mass="{a.unsprung_kg}" diaginertia="1e-3 1e-3 1e-3"/>
        <body name="{name}" pos="0 0 {d}">
          <joint name="{name}_tyre" type="slide" axis="0 0 1" stiffness="{a.k_t}" damping="{c_t}" springref="{-d}" limited="true" range="{-d} {a.max_deflection_m - d}"/>
          <joint name="{name}_spin" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 0" mass="{ring}" diaginertia="{spin / 2} {spin} {spin / 2}"/>
          <geom type="sphere" size="{a.radius_m}" mass="0" contype="3" conaffinity="3"/>
        </body>
      </body>"""


def model_xml(car: Car, log_d_m: Optional[float], damped: bool = True) -> str:
    """MJCF of `car` over a log of diameter `log_d_m` (None: the flat road) at car.log_at_m
    from the front tyre's contact point; `damped=False` takes the suspension's and the
    tyres' dampers out."""
    f, r = car.front, car.rear
    # Body at the front hub's height; each hub its radius less its static tyre deflection up.
    cg = f.radius_m - f.tyre_static_m
    if car.four_dof:
        wheels = (_tyred_wheel("front", f, 0.0, damped)
                  + _tyred_wheel("rear", r, r.radius_m - r.tyre_static_m - cg, damped))
    else:
        wheels = (_rigid_wheel("front", f, 0.0, damped)
                  + _rigid_wheel("rear", r, r.radius_m - cg, damped))
    log = ""
    if log_d_m is not None:
        rad = log_d_m / 2
        log = f"""
    <body name="log" pos="{car.log_at_m + rad + f.x_m} 0 {rad}">
      <joint name="log_x" type="slide" axis="1 0 0"/>
      <geom type="cylinder" size="{rad} 1.0" euler="90 0 0" mass="100000" contype="2" conaffinity="2"/>
    </body>"""
    return f"""
<mujoco model="halfcar">
  <option timestep="0.001" integrator="implicitfast" gravity="0 0 -{G}"/>
  <default>
    <geom solref="{car.contact_timeconst_s} 1"/>
    <joint solreflimit="{car.contact_timeconst_s} 1"/>
  </default>
  <worldbody>
    <geom name="ground" type="plane" size="200 2 0.1" contype="1" conaffinity="1"/>
    <body name="chassis" pos="0 0 {cg}">
      <joint name="heave" type="slide" axis="0 0 1"/>
      <joint name="pitch" type="hinge" axis="0 -1 0"/>
      <inertial pos="0 0 0" mass="{car.mass_kg}" diaginertia="{car.j0} {car.j0} {car.j0}"/>{wheels}
    </body>{log}
  </worldbody>
</mujoco>
"""


def start(model: mujoco.MjModel, speed_kmh: float) -> mujoco.MjData:
    """Data at rest in static equilibrium, the log (if any) moving at -V."""
    data = mujoco.MjData(model)
    if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "log_x") >= 0:
        data.qvel[model.joint("log_x").dofadr[0]] = -speed_kmh / 3.6
    mujoco.mj_forward(model, data)
    return data


def log_run(model: mujoco.MjModel, car: Car, speed_kmh: float, steps: int) -> dict:
    """Untimed, stepping one by one: the largest heave (does the log throw the car?), m, and
    for the car with tyres each tyre's largest deflection, m."""
    data = start(model, speed_kmh)
    peak = 0.0
    deflection = {"front": 0.0, "rear": 0.0} if car.four_dof else {}
    for _ in range(steps):
        mujoco.mj_step(model, data)
        peak = max(peak, float(data.qpos[0]))
        for name in deflection:
            q_t = data.qpos[model.joint(f"{name}_tyre").qposadr[0]]
            deflection[name] = max(deflection[name], getattr(car, name).tyre_static_m + q_t)
    return {"max_heave_m": peak,
            **{f"max_{n}_tyre_deflection_m": d for n, d in deflection.items()}}


def peak_heave(model: mujoco.MjModel, car: Car, speed_kmh: float, steps: int) -> float:
    """Untimed: the largest heave, m."""
    return log_run(model, car, speed_kmh, steps)["max_heave_m"]


def run_case(name: str, car: Car, log: bool, steps: int, repeat: int) -> dict:
    model = mujoco.MjModel.from_xml_string(model_xml(car, car.log_d_m if log else None))
    best = float("inf")
    for _ in range(repeat):
        data = start(model, car.speed_kmh)
        t0 = time.perf_counter()
        mujoco.mj_step(model, data, nstep=steps)
        best = min(best, time.perf_counter() - t0)
    return {
        "case": name,
        "dof": 4 if car.four_dof else 2,
        "steps": steps,
        "step_cost_us": best / steps * 1e6,
        "max_heave_m": peak_heave(model, car, car.speed_kmh, steps),
        "mujoco": mujoco.__version__,
    }


def static_check(car: Car) -> dict:
    """Settle the damped car on the flat for 3 s: how far each spring moved from the static
    equilibrium it was built in (0 if springref is exact, less the contact's own sag)."""
    model = mujoco.MjModel.from_xml_string(model_xml(car, None))
    data = start(model, 0.0)
    mujoco.mj_step(model, data, nstep=3000)
    out = {"check": "static", "mujoco": mujoco.__version__, "heave_mm": 1e3 * data.qpos[0]}
    for name in ("front", "rear"):
        a = getattr(car, name)
        q_t = data.qpos[model.joint(f"{name}_tyre").qposadr[0]]
        out[f"{name}_tyre_deflection_mm"] = 1e3 * (a.tyre_static_m + q_t)
        out[f"{name}_load_over_k_t_mm"] = 1e3 * a.tyre_static_m
        out[f"{name}_suspension_travel_mm"] = 1e3 * data.qpos[model.joint(f"{name}_travel").qposadr[0]]
        ring = data.xpos[model.body(name).id][2]
        out[f"{name}_contact_sag_mm"] = 1e3 * (a.radius_m - ring)
    return out


def _peak_hz(x: np.ndarray, dt: float, lo: float, hi: float) -> float:
    """The strongest frequency in [lo, hi] Hz: zero-padded FFT of the Hann-windowed signal,
    refined by a parabola through the peak's bins."""
    x = (x - x.mean()) * np.hanning(len(x))
    n = 64 * len(x)
    spec = np.abs(np.fft.rfft(x, n))
    freq = np.fft.rfftfreq(n, dt)
    band = np.nonzero((freq >= lo) & (freq <= hi))[0]
    k = band[np.argmax(spec[band])]
    a, b, c = np.log(spec[k - 1 : k + 2])
    return float(freq[k] + 0.5 * (a - c) / (a - 2 * b + c) * (freq[1] - freq[0]))


def hop_check(car: Car, name: str, displacement_m: float = 0.005, seconds: float = 2.0) -> dict:
    """Ring-down of a hub displaced `displacement_m` up (the tyre unloaded by as much), all
    dampers off: the hub's frequency near wheel hop. The contact keeps its own damping."""
    model = mujoco.MjModel.from_xml_string(model_xml(car, None, damped=False))
    data = mujoco.MjData(model)
    # Hub up by d on the suspension (q_s = +d), ring left on the road (q_t = -d).
    data.qpos[model.joint(f"{name}_travel").qposadr[0]] = displacement_m
    data.qpos[model.joint(f"{name}_tyre").qposadr[0]] = -displacement_m
    mujoco.mj_forward(model, data)
    hub = model.body(f"{name}_hub").id
    z = np.empty(int(seconds / model.opt.timestep))
    for i in range(len(z)):
        mujoco.mj_step(model, data)
        z[i] = data.xpos[hub][2]
    return {"check": f"{name}_wheel_hop", "mujoco": mujoco.__version__,
            "frequency_hz": _peak_hz(z, model.opt.timestep, 8.0, 30.0)}


def modes_check(car: Car) -> dict:
    """The undamped car's modes, from MuJoCo's own linearization (mjd_transitionFD) at rest on
    the flat: damped frequencies, Hz, of the oscillatory eigenvalues, lowest first (the
    contacts keep their damping)."""
    model = mujoco.MjModel.from_xml_string(model_xml(car, None, damped=False))
    data = start(model, 0.0)
    mujoco.mj_step(model, data, nstep=2000)  # let the contacts take the load
    a = np.zeros((2 * model.nv, 2 * model.nv))
    mujoco.mjd_transitionFD(model, data, 1e-6, True, a, None, None, None)
    s = np.log(np.linalg.eigvals(a).astype(complex)) / model.opt.timestep
    # A negative real eigenvalue of the step map has an imaginary log of pi/dt (Nyquist): not a mode.
    nyquist = math.pi / model.opt.timestep
    hz = sorted({round(float(x.imag) / (2 * math.pi), 4) for x in s if 0.5 < x.imag < 0.99 * nyquist})
    return {"check": f"modes_{4 if car.four_dof else 2}dof", "mujoco": mujoco.__version__,
            "frequencies_hz": hz}


def checks(car2: Car, car4: Car, steps: int) -> None:
    print(json.dumps(static_check(car4)))
    for name in ("front", "rear"):
        print(json.dumps(hop_check(car4, name)))
    print(json.dumps(modes_check(car2)))
    print(json.dumps(modes_check(car4)))
    model = mujoco.MjModel.from_xml_string(model_xml(car4, car4.log_d_m))
    print(json.dumps({"check": "log_20kmh_4dof", "mujoco": mujoco.__version__,
                      **log_run(model, car4, car4.speed_kmh, steps)}))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=3000)
    p.add_argument("--repeat", type=int, default=20)
    p.add_argument("--check", action="store_true", help="print the models' checks instead")
    p.add_argument("--contact-timeconst", type=float, default=CONTACT_TIMECONST_S,
                   help="contact solref time constant, s (MuJoCo's default is 0.02)")
    a = p.parse_args()
    car2 = car_from_scene(SCENES / "baja-log.toml")
    car4 = car_from_scene(SCENES / "baja-4dof.toml")
    car2.contact_timeconst_s = car4.contact_timeconst_s = a.contact_timeconst
    if a.check:
        checks(car2, car4, a.steps)
        return
    cases = [("log_20kmh", car2, True), ("flat", car2, False),
             ("log_20kmh_4dof", car4, True), ("flat_4dof", car4, False)]
    for name, car, log in cases:
        print(json.dumps(run_case(name, car, log, a.steps, a.repeat)))


if __name__ == "__main__":
    main()
