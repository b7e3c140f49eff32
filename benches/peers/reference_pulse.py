#!/usr/bin/env python3
"""Converged reference for the paper's pulse scene (scenes/baja-paper.toml), dev tool only.

Integrates M q'' + C q' + K q = Bk u + Bc u' (project axes: y up, theta nose up; see
src/linear/model.rs) with scipy's solve_ivp DOP853 (adaptive, 8th order), rtol 1e-12,
atol 1e-14, max_step 0.1 ms, piecewise between the input's kinks (pulse starts and ends) so
the discontinuous rate u' never falls inside a step. The input is the exact half-sine pulse.

Prints peak heave, peak pitch (signed values of largest magnitude), the 2 % settling time
after the rear pulse begins, and the response at the 1 ms grid points used by the tests.

    benches/peers/run.sh venv   # the pinned environment; dev tool only, never a dependency
    target/peers-venv/bin/python benches/peers/reference_pulse.py
"""
import numpy as np
from scipy.integrate import solve_ivp

# Table 1 of the paper (c_r from eq. 7 with zeta = 0.4, as the scene file gives it).
M, J = 103.5, 64.35
kf, kr = 9859.46, 18402.70
cf = 571.44
cr = 0.4 * np.sqrt(4 * kr * M / 2)
lf, lr = 0.708, 0.630
A, W, T0, LAG = 0.4, 87.26, 0.5, 0.28
DURATION = 4.0

Mm = np.diag([M, J])
K = np.array([[kf + kr, kf * lf - kr * lr], [kf * lf - kr * lr, kf * lf**2 + kr * lr**2]])
C = np.array([[cf + cr, cf * lf - cr * lr], [cf * lf - cr * lr, cf * lf**2 + cr * lr**2]])
Bk = np.array([[kf, kr], [kf * lf, -kr * lr]])
Bc = np.array([[cf, cr], [cf * lf, -cr * lr]])
Minv = np.linalg.inv(Mm)
WIDTH = np.pi / W


def pulse(t, start):
    tau = t - start
    if 0.0 <= tau <= WIDTH:
        return A * np.sin(W * tau), A * W * np.cos(W * tau)
    return 0.0, 0.0


def rhs(t, x, mid):
    # `mid` is a time inside the current smooth piece: it decides which side of a kink a
    # boundary time belongs to.
    q, qd = x[:2], x[2:]
    u = np.zeros(2)
    ud = np.zeros(2)
    for i, start in enumerate((T0, T0 + LAG)):
        inside = 0.0 <= mid - start <= WIDTH
        if inside:
            tau = t - start
            u[i], ud[i] = A * np.sin(W * tau), A * W * np.cos(W * tau)
    return np.concatenate([qd, Minv @ (Bk @ u + Bc @ ud - C @ qd - K @ q)])


def solve(t_eval):
    kinks = sorted({0.0, T0, T0 + WIDTH, T0 + LAG, T0 + LAG + WIDTH, DURATION})
    x = np.zeros(4)
    out = np.zeros((len(t_eval), 4))
    for a, b in zip(kinks[:-1], kinks[1:]):
        mid = 0.5 * (a + b)
        sol = solve_ivp(rhs, (a, b), x, method="DOP853", rtol=1e-12, atol=1e-14,
                        max_step=1e-4, dense_output=True, args=(mid,))
        sel = (t_eval >= a) & (t_eval <= b)
        out[sel] = sol.sol(t_eval[sel]).T
        x = sol.y[:, -1]
    return out


def settle(t, y, th, from_s, band=0.02):
    """Time from `from_s` until |y| and |th| stay within band x their peak magnitudes;
    the last exit from the band is interpolated linearly between samples."""
    def last_exit(z):
        lim = band * np.max(np.abs(z))
        out = np.nonzero(np.abs(z) > lim)[0]
        if len(out) == 0:
            return t[0]
        k = out[-1]
        if k + 1 >= len(t):
            return np.inf
        a, b = abs(z[k]) - lim, abs(z[k + 1]) - lim
        return t[k] + (t[k + 1] - t[k]) * a / (a - b)
    return max(last_exit(y), last_exit(th), from_s) - from_s


def peak(z):
    return z[np.argmax(np.abs(z))]


if __name__ == "__main__":
    t = np.round(np.arange(0, 40001) * 1e-4, 10)  # 0.1 ms
    x = solve(t)
    y, th = x[:, 0], x[:, 1]
    print(f"c_r = {cr:.6f} N s/m")
    print(f"peak_heave_m   {peak(y):.9f}  at t = {t[np.argmax(np.abs(y))]:.4f} s")
    print(f"peak_pitch_rad {peak(th):.9f}  at t = {t[np.argmax(np.abs(th))]:.4f} s")
    print(f"settle_time_s  {settle(t, y, th, T0 + LAG):.6f}  (after the rear pulse begins)")
    first = np.nonzero(np.abs(y) > 1e-6)[0][0]
    print(f"first motion: heave {y[first + 50]:+.3e} m, pitch {th[first + 50]:+.3e} rad at t = {t[first + 50]:.4f} s")
    # samples on the 1 ms grid for a pointwise test
    for tk in (0.52, 0.55, 0.60, 0.80, 1.00, 1.50):
        k = int(round(tk / 1e-4))
        print(f"t = {tk:.2f} s  heave {y[k]:+.12e}  pitch {th[k]:+.12e}")
