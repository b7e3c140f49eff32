#!/usr/bin/env python3
"""Step cost of the half car in MuJoCo, the peer of benches/step_cost.rs.

The equivalent model (MuJoCo is z-up; x forward):
  - chassis: mass M = 103.5 kg, pitch inertia J0 = 64.35 kg m^2, free to heave (slide z) and
    pitch (hinge y); its x is held, as by the engine's rig carriage;
  - two wheels at x = +0.708 m and -0.630 m: spheres of radius 0.29 m and mass 2 kg on a slide
    joint along the chassis' vertical with the axle's stiffness k and damping c (springref
    preloads the static axle load) and a hinge for spin;
  - road: a plane; the 40 cm log is a cylinder on a slide-x joint (1e5 kg, so its speed stays
    at -V = -20 km/h: the road moves under the held car, the rig's frame of reference); it
    collides with the wheels only, not with the plane it slides over;
  - timestep 1 ms, integrator implicitfast, default contacts.

Prints one JSON object per case: {"case", "steps", "step_cost_us", "mujoco"}. Times
mj_step(model, data, nstep) over a whole 3 s run, best of `--repeat` runs.
"""

import argparse
import json
import time

import mujoco

M, J0 = 103.5, 64.35
LF, LR = 0.708, 0.630
KF, KR = 9859.46, 18402.70
CF, CR = 571.44, 780.70
R, MW = 0.29, 2.0
G = 9.81
V = 20.0 / 3.6


def model_xml(log: bool) -> str:
    load_f = M * G * LR / (LF + LR)
    load_r = M * G * LF / (LF + LR)
    # springref: the spring's rest position; force on the wheel -k (q - springref) = -load at q = 0.
    ref_f = -load_f / KF
    ref_r = -load_r / KR
    log_body = (
        f"""
    <body name="log" pos="{2.0 + 0.2 + LF} 0 0.2">
      <joint name="log_x" type="slide" axis="1 0 0"/>
      <geom type="cylinder" size="0.2 1.0" euler="90 0 0" mass="100000" contype="2" conaffinity="2"/>
    </body>"""
        if log
        else ""
    )
    return f"""
<mujoco model="halfcar">
  <option timestep="0.001" integrator="implicitfast" gravity="0 0 -{G}"/>
  <worldbody>
    <geom name="ground" type="plane" size="200 2 0.1" contype="1" conaffinity="1"/>
    <body name="chassis" pos="0 0 {R}">
      <joint name="heave" type="slide" axis="0 0 1"/>
      <joint name="pitch" type="hinge" axis="0 -1 0"/>
      <inertial pos="0 0 0" mass="{M}" diaginertia="{J0} {J0} {J0}"/>
      <body name="front" pos="{LF} 0 0">
        <joint name="front_travel" type="slide" axis="0 0 1" stiffness="{KF}" damping="{CF}" springref="{ref_f}"/>
        <joint name="front_spin" type="hinge" axis="0 1 0"/>
        <geom type="sphere" size="{R}" mass="{MW}" contype="3" conaffinity="3"/>
      </body>
      <body name="rear" pos="{-LR} 0 0">
        <joint name="rear_travel" type="slide" axis="0 0 1" stiffness="{KR}" damping="{CR}" springref="{ref_r}"/>
        <joint name="rear_spin" type="hinge" axis="0 1 0"/>
        <geom type="sphere" size="{R}" mass="{MW}" contype="3" conaffinity="3"/>
      </body>
    </body>{log_body}
  </worldbody>
</mujoco>
"""


def run_case(name: str, log: bool, steps: int, repeat: int) -> dict:
    model = mujoco.MjModel.from_xml_string(model_xml(log))
    best = float("inf")
    peak = 0.0
    for _ in range(repeat):
        data = mujoco.MjData(model)
        if log:
            data.qvel[model.joint("log_x").dofadr[0]] = -V
        mujoco.mj_forward(model, data)
        t0 = time.perf_counter()
        mujoco.mj_step(model, data, nstep=steps)
        best = min(best, time.perf_counter() - t0)
    # Untimed check that the log really throws the car: the peak heave, stepping one by one.
    data = mujoco.MjData(model)
    if log:
        data.qvel[model.joint("log_x").dofadr[0]] = -V
    for _ in range(steps):
        mujoco.mj_step(model, data)
        peak = max(peak, float(data.qpos[0]))
    return {
        "case": name,
        "steps": steps,
        "step_cost_us": best / steps * 1e6,
        "max_heave_m": peak,
        "mujoco": mujoco.__version__,
    }


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=3000)
    p.add_argument("--repeat", type=int, default=20)
    a = p.parse_args()
    for name, log in [("log_20kmh", True), ("flat", False)]:
        print(json.dumps(run_case(name, log, a.steps, a.repeat)))


if __name__ == "__main__":
    main()
