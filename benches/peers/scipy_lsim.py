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
beforehand, as the Rust bench times `simulate` on prepared inputs).

    pip install scipy   # dev tool only, never a dependency of halfcar
    python3 benches/peers/scipy_lsim.py
"""
import time

import numpy as np
from scipy import signal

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


if __name__ == "__main__":
    _, y, _ = run()
    heave, pitch = y[:, 0], y[:, 1]
    ph = heave[np.argmax(np.abs(heave))]
    pp = pitch[np.argmax(np.abs(pitch))]
    print(f"lsim peak heave {ph:.6f} m ({100 * (ph / REF_PEAK_HEAVE_M - 1):+.2f} % vs reference)")
    print(f"lsim peak pitch {pp:.6f} rad ({100 * (pp / REF_PEAK_PITCH_RAD - 1):+.2f} % vs reference)")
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
    times.sort()
    print(f"lsim 4000 steps: median {1e3 * times[3]:.3f} ms, min {1e3 * times[0]:.3f} ms over 7 x 0.5 s")
