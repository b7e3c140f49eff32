#!/usr/bin/env python3
"""The validity map's grid in MuJoCo's own batch runner, the peer of `halfcar sweep`.

One MuJoCo model per point: the paper's 2-DOF car of scenes/validity-map.toml as
mujoco_step.py builds it (the car held in x, the log sliding under it at -V), with the
point's log diameter and speed. All points are rolled out by
`mujoco.rollout.Rollout(nthread=2)` from their static equilibria, in chunks of `--chunk`
points (the rollout returns every step's full state; a chunk bounds that memory), and each
point's peak heave and pitch are taken from the states, as a sweep's row gives them.

Grids:
  validity (default): speeds 2,3,4,5,6,8,10,12,15,20,25,30 km/h x log diameters
    0.025:0.40:0.025 m (16), 192 points of 5.5 s at 1 ms (scenes/validity-map.toml);
  --points 1000: speeds 6:30:1 km/h (25) x diameters 0.01:0.40:0.01 m (40), 1000 points of
    4 s at 1 ms (`halfcar sweep scenes/validity-map.toml --set run.duration_s=4
    --set run.speed_kmh=6:30:1 --set obstacle.0.diameter_m=0.01:0.40:0.01`).

The time covers building the models (MJCF text, compiling, initial states), the rollouts and
the peaks; the interpreter's start and the imports are reported apart (`import_s`). Prints
one JSON object: grid, points, steps, import_s, build_s, rollout_s, total_s, points_per_s,
nthread, mujoco, numpy; with `--verify`, also the last point's peak heave from the rollout and
from mj_step run one by one (untimed), which must be equal.
"""

import time

T_START = time.perf_counter()

import argparse  # noqa: E402
import json  # noqa: E402
import pathlib  # noqa: E402
import sys  # noqa: E402

import mujoco  # noqa: E402
import mujoco.rollout  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import mujoco_step as ms  # noqa: E402

IMPORT_S = time.perf_counter() - T_START

VALIDITY_SPEEDS_KMH = [2, 3, 4, 5, 6, 8, 10, 12, 15, 20, 25, 30]


def grid(points: int) -> tuple[str, list[tuple[float, float]], float]:
    """(name, [(speed_kmh, diameter_m)] with speed outermost, duration_s)."""
    if points == 192:
        diameters = [0.025 * i for i in range(1, 17)]
        return "validity", [(v, d) for v in VALIDITY_SPEEDS_KMH for d in diameters], 5.5
    if points == 1000:
        speeds = range(6, 31)
        diameters = [0.01 * i for i in range(1, 41)]
        return "1000", [(float(v), d) for v in speeds for d in diameters], 4.0
    raise SystemExit(f"--points: 192 (the validity map) or 1000, not {points}")


def build(car: ms.Car, pts: list[tuple[float, float]]):
    """One compiled model per point, and each point's initial full-physics state."""
    models, states = [], []
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    for speed, d in pts:
        m = mujoco.MjModel.from_xml_string(ms.model_xml(car, d))
        data = ms.start(m, speed)
        s = np.empty(mujoco.mj_stateSize(m, spec))
        mujoco.mj_getState(m, data, s, spec)
        models.append(m)
        states.append(s)
    return models, np.array(states)


def roll(models, states, nstep: int, nthread: int, chunk: int) -> np.ndarray:
    """Peak heave (m) and peak |pitch| (rad) of every point, rolled out `chunk` at a time."""
    qpos0 = mujoco.mj_stateSize(models[0], mujoco.mjtState.mjSTATE_TIME)  # time comes first
    peaks = np.empty((len(models), 2))
    datas = [mujoco.MjData(models[0]) for _ in range(max(nthread, 1))]
    out = np.empty((min(chunk, len(models)), nstep, states.shape[1]))
    with mujoco.rollout.Rollout(nthread=nthread) as r:
        for a in range(0, len(models), chunk):
            b = min(a + chunk, len(models))
            st, _ = r.rollout(models[a:b], datas, states[a:b], nstep=nstep, state=out[: b - a])
            peaks[a:b, 0] = st[:, :, qpos0].max(axis=1)
            peaks[a:b, 1] = np.abs(st[:, :, qpos0 + 1]).max(axis=1)
    return peaks


def one_by_one(car: ms.Car, speed: float, d: float, nstep: int) -> float:
    """Untimed: the point's peak heave stepping with mj_step, to check the rollout."""
    model = mujoco.MjModel.from_xml_string(ms.model_xml(car, d))
    return ms.peak_heave(model, car, speed, nstep)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--points", type=int, default=192, help="192 (validity map) or 1000")
    p.add_argument("--nthread", type=int, default=2)
    p.add_argument("--chunk", type=int, default=64, help="points per rollout call")
    p.add_argument("--verify", action="store_true",
                   help="check the last point against mj_step one by one (untimed)")
    a = p.parse_args()
    name, pts, duration_s = grid(a.points)
    car = ms.car_from_scene(ms.SCENES / "validity-map.toml")
    nstep = round(duration_s / 0.001)
    t0 = time.perf_counter()
    models, states = build(car, pts)
    t1 = time.perf_counter()
    peaks = roll(models, states, nstep, a.nthread, a.chunk)
    t2 = time.perf_counter()
    out = {
        "grid": name, "points": len(pts), "steps": nstep,
        "import_s": IMPORT_S, "build_s": t1 - t0, "rollout_s": t2 - t1, "total_s": t2 - t0,
        "points_per_s": len(pts) / (t2 - t0), "nthread": a.nthread,
        "mujoco": mujoco.__version__, "numpy": np.__version__,
    }
    if a.verify:
        out["last_point"] = {"speed_kmh": pts[-1][0], "diameter_m": pts[-1][1],
                             "peak_heave_m": peaks[-1, 0],
                             "mj_step_peak_heave_m": one_by_one(car, *pts[-1], nstep)}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
