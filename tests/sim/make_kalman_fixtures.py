#!/usr/bin/python3
"""Writes tests/sim/fixtures/kalman.txt for tests/sim/leader_estimator_test.cpp (Debian's
python3-scipy and numpy).

`cv dt q_a sd K_11 .. K_42`: the steady-state gain (row-major, 4 x 2) of the constant-velocity
filter: P = scipy.linalg.solve_discrete_are(F', H', Q, R) (the predicted covariance),
K = P H' (H P H' + R)^-1, with F and Q from the continuous model by Van Loan's matrix
exponential (not the closed forms the C++ uses).

`ct dt phi v q_a q_alpha sd_pos sd_phi sd_v sd_omega K_11 .. K_55`: the same for the
coordinated-turn model linearized about straight flight at heading phi and speed v (5 x 5, H = I).

`nees runs dim alpha lower upper`: the two-sided 1 - alpha bounds of the NEES averaged over
`runs` runs of a `dim`-dimensional state: chi2(runs dim) quantiles / runs.

Numbers printed round-trip exact (repr)."""
import sys

import numpy as np
from scipy import linalg, stats


def van_loan(a, g, qc, h):
    """F = e^{A h}, Q = integral_0^h e^{A t} G Qc G' e^{A' t} dt (Van Loan, 1978)."""
    n = a.shape[0]
    m = np.zeros((2 * n, 2 * n))
    m[:n, :n] = -a
    m[:n, n:] = g @ qc @ g.T
    m[n:, n:] = a.T
    e = linalg.expm(m * h)
    f = e[n:, n:].T
    return f, f @ e[:n, n:]


def steady_gain(f, h, q, r):
    p = linalg.solve_discrete_are(f.T, h.T, q, r)
    return p @ h.T @ np.linalg.inv(h @ p @ h.T + r)


def cv_case(dt, q_a, sd):
    a = np.zeros((4, 4))
    a[0, 2] = a[1, 3] = 1.0
    g = np.zeros((4, 2))
    g[2, 0] = g[3, 1] = 1.0
    f, q = van_loan(a, g, q_a * np.eye(2), dt)
    h = np.hstack([np.eye(2), np.zeros((2, 2))])
    return steady_gain(f, h, q, sd * sd * np.eye(2))


def ct_case(dt, phi, v, q_a, q_alpha, sds):
    # x' = v cos(phi), y' = v sin(phi), phi' = omega, v' = w_a, omega' = w_alpha, linearized at
    # omega = 0 (straight flight, constant phi: A is constant along it).
    a = np.zeros((5, 5))
    a[0, 2], a[1, 2] = -v * np.sin(phi), v * np.cos(phi)
    a[0, 3], a[1, 3] = np.cos(phi), np.sin(phi)
    a[2, 4] = 1.0
    g = np.zeros((5, 2))
    g[3, 0] = g[4, 1] = 1.0
    f, q = van_loan(a, g, np.diag([q_a, q_alpha]), dt)
    return steady_gain(f, np.eye(5), q, np.diag(np.square(sds)))


def numbers(values):
    return " ".join(repr(float(x)) for x in values)


lines = []
for dt, q_a, sd in ((0.1, 1.0, 0.5 / np.sqrt(3.0)), (0.2, 0.5, 0.5 / np.sqrt(3.0)),
                    (0.5, 4.0, 1.0), (0.2, 0.01, 2.0)):
    lines.append("cv " + numbers([dt, q_a, sd]) + " " + numbers(cv_case(dt, q_a, sd).ravel()))
for dt, phi, v, q_a, q_alpha, sds in (
        (0.2, 0.3, 40.0, 1.0, 1e-3, (0.5 / np.sqrt(3.0), 0.01, 0.1, 0.005)),
        (0.1, -2.0, 35.0, 0.5, 1e-2, (0.5, 0.02, 0.2, 0.01)),
        (0.5, 3.0, 45.0, 2.0, 1e-4, (1.0, 0.05, 0.5, 0.002))):
    sd_pos, sd_phi, sd_v, sd_omega = sds
    k = ct_case(dt, phi, v, q_a, q_alpha, (sd_pos, sd_pos, sd_phi, sd_v, sd_omega))
    lines.append("ct " + numbers([dt, phi, v, q_a, q_alpha, sd_pos, sd_phi, sd_v, sd_omega]) +
                 " " + numbers(k.ravel()))
for runs, dim in ((400, 4), (400, 5)):
    alpha = 1e-3
    lo = stats.chi2.ppf(alpha / 2, runs * dim) / runs
    hi = stats.chi2.ppf(1 - alpha / 2, runs * dim) / runs
    lines.append(f"nees {runs} {dim} {alpha!r} {lo!r} {hi!r}")

out = sys.argv[1] if len(sys.argv) > 1 else "tests/sim/fixtures/kalman.txt"
with open(out, "w") as fh:
    fh.write("\n".join(lines) + "\n")
