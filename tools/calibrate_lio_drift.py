#!/usr/bin/python3
"""Calibrate the lio_only drift model (estimator/methods/lio_drift_model.h) from `winta run` outputs.

Usage: tools/calibrate_lio_drift.py RUN_DIR... [--kappa K] [--fixed Q_PSI,Q_H,Q_V] [--distortion]
(--fixed: evaluate given densities instead of fitting them, e.g. to choose kappa on degenerate worlds;
--distortion: fit the degenerate LIO's distortion sigma_b instead: e_h = B D, D the summed horizontal
displacement of the degenerate outputs, B's entries iid N(0, sigma_b^2), so E|e_h|^2 = 2 sigma_b^2 |D|^2
and sigma_b^2 = sum |e_h|^2 / (2 sum |D|^2) over every output with |D| > 1 m; prints the per-run NEES)
Each RUN_DIR holds truth.tum, lio.tum (the LIO in its own frame l) and lio.csv (degenerate flags).
The LIO frame is tied to the truth once, at the first LIO output (yaw + position, as
evaluation/odometry_drift.h does), and never again. With W0(s) = effective distance (a degenerate
output's piece counts kappa times), the model says (math.md, "lio_only drift model"):
  E[dpsi^2] = q_psi W0,  E[e_h^2] = 2 q_h W0 + q_psi Y,  E[e_v^2] = q_v W0,
Y = trace of the yaw-walk lever integral. Moment estimates over every output of every run:
  q_psi = sum dpsi^2 / sum W0,  q_h = sum e_h^2 / sum 2 W0,  q_v = sum e_v^2 / sum W0
(q_h is fitted as if all horizontal error were translation walk: the yaw walk's share is not
subtracted, because on the loops of the analogs the yaw error oscillates instead of walking, and
subtracting q_psi Y left a negative remainder; so the yaw term of the model is extra margin).
Prints them, and the NEES the fitted model gives per run (the check that one set of densities fits).
"""
import argparse
import numpy as np


def yaw_of(q):  # TUM order x y z w, rotation b -> frame
    x, y, z, w = q.T
    return np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def load_run(d, kappa):
    T = np.loadtxt(d + "/truth.tum")
    L = np.loadtxt(d + "/lio.tum")
    C = np.genfromtxt(d + "/lio.csv", delimiter=",", names=True)
    deg = C["degenerate"].astype(bool)
    keep = (L[:, 0] >= T[0, 0]) & (L[:, 0] <= T[-1, 0])
    L, deg = L[keep], deg[keep]
    pt = np.column_stack([np.interp(L[:, 0], T[:, 0], T[:, k]) for k in (1, 2, 3)])
    yt = np.interp(L[:, 0], T[:, 0], np.unwrap(yaw_of(T[:, 4:8])))
    yl = np.unwrap(yaw_of(L[:, 4:8]))
    d0 = yt[0] - yl[0]
    R = np.array([[np.cos(d0), -np.sin(d0), 0], [np.sin(d0), np.cos(d0), 0], [0, 0, 1]])
    pe = (R @ L[:, 1:4].T).T
    pe += pt[0] - pe[0]
    e = pe - pt
    dpsi = np.angle(np.exp(1j * (yl + d0 - yt)))
    # effective distance and the yaw-walk lever integral along the estimated path (as the C++ does)
    dpe = np.diff(pe[:, :2], axis=0)
    D2 = np.concatenate([[0.0], (np.cumsum(dpe * deg[1:, None], axis=0) ** 2).sum(1)])
    W0 = np.zeros(len(L))
    Y = np.zeros(len(L))
    w0, w1, w2 = 0.0, np.zeros(2), np.zeros((2, 2))
    rel = pe[:, :2] - pe[0, :2]
    for i in range(1, len(L)):
        a, b = rel[i - 1], rel[i]
        du = np.linalg.norm(pe[i] - pe[i - 1]) * (kappa if deg[i] else 1.0)
        w0 += du
        w1 += du * 0.5 * (a + b)
        w2 += du * ((np.outer(a, a) + np.outer(b, b)) / 3 + (np.outer(a, b) + np.outer(b, a)) / 6)
        p = b
        M = np.outer(p, p) * w0 - np.outer(p, w1) - np.outer(w1, p) + w2
        W0[i] = w0
        Y[i] = np.trace(M)  # K M K^T has the same trace for the horizontal 2x2 block
    return dict(name=d, e_h2=(e[:, :2] ** 2).sum(1), e_v2=e[:, 2] ** 2, dpsi2=dpsi ** 2, W0=W0, Y=Y,
                deg=deg.mean(), dist=W0[-1], D2=D2)


def fit_distortion(R):
    m = [r["D2"] > 1.0 for r in R]
    s2 = sum(r["e_h2"][k].sum() for r, k in zip(R, m)) / (2 * sum(r["D2"][k].sum() for r, k in zip(R, m)))
    print("degenerate distortion sigma_b %.3f" % np.sqrt(s2))
    for r, k in zip(R, m):
        print("  %-40s degenerate %.2f  |D| %6.1f m  horizontal NEES (2 dof) %.2f"
              % (r["name"], r["deg"], np.sqrt(r["D2"][-1]), (r["e_h2"][k] / (s2 * r["D2"][k])).mean()))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--kappa", type=float, default=1.0)
    ap.add_argument("--fixed", default="")
    ap.add_argument("--distortion", action="store_true")
    a = ap.parse_args()
    R = [load_run(d, a.kappa) for d in a.runs]
    if a.distortion:
        return fit_distortion(R)
    W = np.concatenate([r["W0"] for r in R])
    q_psi = np.concatenate([r["dpsi2"] for r in R]).sum() / W.sum()
    q_h = np.concatenate([r["e_h2"] for r in R]).sum() / (2 * W.sum())
    q_v = np.concatenate([r["e_v2"] for r in R]).sum() / W.sum()
    if a.fixed:
        q_psi, q_h, q_v = (float(x) for x in a.fixed.split(","))
    print("kappa %g: q_psi %.3g rad^2/m, q_h %.3g m^2/m, q_v %.3g m^2/m" % (a.kappa, q_psi, q_h, q_v))
    for r in R:
        m = r["W0"] > 1.0
        nh = (r["e_h2"][m] / (2 * q_h * r["W0"][m] + q_psi * r["Y"][m])).mean() * 2  # ~2 dof (radial+lateral)
        nv = (r["e_v2"][m] / (q_v * r["W0"][m])).mean()
        ny = (r["dpsi2"][m] / (q_psi * r["W0"][m])).mean()
        print("  %-40s W0 %7.1f m  degenerate %.2f  NEES yaw %.2f  horiz(2) %.2f  vert %.2f" % (r["name"], r["dist"], r["deg"], ny, nh, nv))


if __name__ == "__main__":
    main()
