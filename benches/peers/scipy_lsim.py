#!/usr/bin/env python3
"""scipy.signal.lsim on the paper's pulse problem, the peer of benches/linear.rs.

Same problem as `halfcar linear scenes/baja-paper.toml`: 4 s at 1 ms (4001 samples), the
exact half-sine pulse (A = 0.4 m, omega = 87.26 rad/s, start 0.5 s, rear lag 0.28 s).

lsim cannot take the input rate term B_c u' of the model out of the input, so the usual
way is to feed u' as two more inputs, sampled: x = (q, q'), u_aug = (y_f, y_r, y_f', y_r'),
B = [0; M^-1 (B_k, B_c)]. lsim holds all inputs first-order; the pulse's rate jumps at its
start and end, which a sampled, linearly interpolated rate smears: this is the +4.2 % error
in peak heave of docs/models.md. We report it against the DOP853 reference
(benches/peers/reference_pulse.py), and time lsim (median of repeats, inputs prepared
beforehand, as the Rust bench times `simulate` on prepared inputs), with OpenBLAS's default
threads and with one (threadpoolctl): the spinning idle threads of the default cost lsim up to
3x on two busy cores. Prints the versions of scipy and numpy and the BLAS libraries in use
(threadpoolctl) beside the figures.

Run it through benches/peers/run.sh, which makes the pinned environment and unsets
OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE for the command (an old core type forced on a current
OpenBLAS slows numpy):

    benches/peers/run.sh lsim

`--halfcar BIN` then runs `BIN linear scenes/baja-paper.toml --json` 11 times (a process
each, the cold CLI figure) and prints the median `solve_us` and the ratio to lsim's median.
"""
import argparse
import json
import pathlib
import subprocess
import time

import numpy as np
import scipy
from scipy import signal
from threadpoolctl import threadpool_info, threadpool_limits

M, J = 103.5, 64.35
kf, kr = 9859.46, 18402.70
cf = 571.44
cr = 0.4 * np.sqrt(4 * kr * M / 2)
lf, lr = 0.708, 0.630
A, W, T0, LAG = 0.4, 87.26, 0.5, 0.28
REF_PEAK_HEAVE_M = 0.066597069  # reference_pulse.py
REF_PEAK_PITCH_RAD = -0.109069968

Mm = np.diag([M, J])
K = np.array([[kf + kr, kf * lf - kr * lr], [kf * lf - kr * lr, kf * lf**2 + kr * lr**2]])
C = np.array([[cf + cr, cf * lf - cr * lr], [cf * lf - cr * lr, cf * lf**2 + cr * lr**2]])
Bk = np.array([[kf, kr], [kf * lf, -kr * lr]])
Bc = np.array([[cf, cr], [cf * lf, -cr * lr]])
Minv = np.linalg.inv(Mm)

Asys = np.block([[np.zeros((2, 2)), np.eye(2)], [-Minv @ K, -Minv @ C]])
Bsys = np.block([[np.zeros((2, 4))], [Minv @ np.hstack([Bk, Bc])]])
Csys = np.eye(4)
Dsys = np.zeros((4, 4))
sys = signal.StateSpace(Asys, Bsys, Csys, Dsys)

t = np.arange(4001) * 1e-3


def pulse(t, start):
    tau = t - start
    inside = (tau >= 0) & (tau <= np.pi / W)
    return np.where(inside, A * np.sin(W * tau), 0.0), np.where(inside, A * W * np.cos(W * tau), 0.0)


yf, vf = pulse(t, T0)
yr, vr = pulse(t, T0 + LAG)
U = np.column_stack([yf, yr, vf, vr])


def run():
    return signal.lsim(sys, U, t)


def blas() -> str:
    """The BLAS libraries loaded (numpy's and scipy's), their versions and kernels."""
    return "; ".join(
        f"{i['internal_api']} {i['version']} {i.get('architecture')} kernel, "
        f"{i['num_threads']} threads ({i['prefix']})"
        for i in threadpool_info() if i["user_api"] == "blas")


def time_lsim() -> list[float]:
    """Seconds per lsim call in 7 rounds of at least 0.5 s each, sorted."""
    times = []
    for _ in range(7):
        t0 = time.perf_counter()
        n = 0
        while True:
            run()
            n += 1
            el = time.perf_counter() - t0
            if el > 0.5:
                break
        times.append(el / n)
    return sorted(times)


def halfcar_solve_us(binary: str, runs: int = 11) -> list[float]:
    """`solve_us` of `halfcar linear scenes/baja-paper.toml --json`, one process a run (the
    cold CLI figure), sorted."""
    scene = pathlib.Path(__file__).resolve().parents[2] / "scenes" / "baja-paper.toml"
    out = (subprocess.run([binary, "linear", str(scene), "--json"], check=True,
                          capture_output=True, text=True).stdout for _ in range(runs))
    return sorted(json.loads(o)["solve_us"] for o in out)


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--halfcar", metavar="BIN",
                   help="also time BIN's CLI solve (solve_us) right after, and give the ratio")
    a = p.parse_args()
    print(f"scipy {scipy.__version__}, numpy {np.__version__}; BLAS: {blas()}")
    _, y, _ = run()
    heave, pitch = y[:, 0], y[:, 1]
    ph = heave[np.argmax(np.abs(heave))]
    pp = pitch[np.argmax(np.abs(pitch))]
    print(f"lsim peak heave {ph:.6f} m ({100 * (ph / REF_PEAK_HEAVE_M - 1):+.2f} % vs reference)")
    print(f"lsim peak pitch {pp:.6f} rad ({100 * (pp / REF_PEAK_PITCH_RAD - 1):+.2f} % vs reference)")
    # OpenBLAS's idle threads spin for a while after each call; on two busy cores they take
    # time from the caller, so lsim is timed with the default threads and with one.
    times = time_lsim()
    with threadpool_limits(limits=1, user_api="blas"):
        one = time_lsim()
    for label, t in (("default BLAS threads", times), ("1 BLAS thread", one)):
        print(f"lsim 4000 steps, {label}: median {1e3 * t[3]:.3f} ms, min {1e3 * t[0]:.3f} ms "
              "over 7 x 0.5 s")
    best = min(times[3], one[3])
    if a.halfcar:
        us = halfcar_solve_us(a.halfcar)
        med = us[len(us) // 2]
        print(f"halfcar linear --json solve_us: median {med:.1f} us, min {us[0]:.1f} us over "
              f"{len(us)} processes; lsim's better median / solve_us median = {1e6 * best / med:.0f}x")
