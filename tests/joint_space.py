"""An independent exact-constraint (joint-space) model of the planar finger pair, for the tests.

Each finger is a planar serial chain with rigid joints, generalized coordinates
the joint angles theta (Denavit-Hartenberg, relative).  Lagrange's equations
M(theta) theta_dd = Q + c(theta, theta_d) with Q the joint torques (input and
string-tube) and the generalized forces of in-plane gravity and of an in-plane
fingertip force are integrated with scipy.  It shares no code with the model.
"""

import numpy as np
from scipy.integrate import solve_ivp


def _chain_terms(theta, theta_d, l, m, izz):
    """Mass matrix and velocity-product forces of one planar 3-link chain."""
    phi = np.cumsum(theta)
    phi_d = np.cumsum(theta_d)
    e = np.stack([np.cos(phi), np.sin(phi)], axis=1)
    e_perp = np.stack([-np.sin(phi), np.cos(phi)], axis=1)
    M = np.zeros((3, 3))
    c = np.zeros(3)
    for k in range(3):
        coef = np.array([l[n] if n < k else (0.5 * l[k] if n == k else 0.0) for n in range(3)])
        J = np.zeros((2, 3))  # d p_k / d theta_j = sum_{n >= j} coef_n e_perp(phi_n)
        for j in range(3):
            J[:, j] = sum(coef[n] * e_perp[n] for n in range(j, 3))
        a = np.array([1.0 if j <= k else 0.0 for j in range(3)])
        M += m[k] * J.T @ J + izz[k] * np.outer(a, a)
        centripetal = sum(coef[n] * phi_d[n] ** 2 * e[n] for n in range(3))
        c += m[k] * J.T @ centripetal
    return M, c


def _generalized_forces(theta, l, m, g_xy, F_tip_xy=None):
    """Joint torques of gravity on the links' centres of mass and of a force on the distal end of link 3."""
    phi = np.cumsum(theta)
    e_perp = np.stack([-np.sin(phi), np.cos(phi)], axis=1)
    Q = np.zeros(3)
    for k in range(3):
        coef = [l[n] if n < k else (0.5 * l[k] if n == k else 0.0) for n in range(3)]
        J = np.stack([sum(coef[n] * e_perp[n] for n in range(j, 3)) for j in range(3)], axis=1)
        Q += m[k] * J.T @ g_xy
    if F_tip_xy is not None:
        J_tip = np.stack([sum(l[n] * e_perp[n] for n in range(j, 3)) for j in range(3)], axis=1)
        Q += J_tip.T @ F_tip_xy
    return Q


def string_torques(p, th_A, th_P, th_dA, th_dP):
    """Joint torques of the string-tubes on the active and passive joints (paper Fig. 4)."""
    tau_A, tau_P = np.zeros(3), np.zeros(3)
    for i in range(3):
        c = 1.0 if p["like"][i] else -1.0
        for s, sigma in enumerate((1.0, -1.0)):
            rA, rP = p["r_pulley_A"][i, s], c * p["r_pulley_P"][i, s]
            e = sigma * (rA * (th_A[i] - p["theta0_A"][i]) - rP * (th_P[i] - p["theta0_P"][i]))
            e_d = sigma * (rA * th_dA[i] - rP * th_dP[i])
            F = p["K_S"][i, s] * e + p["R_S"][i, s] * e_d
            tau_A[i] -= sigma * rA * F
            tau_P[i] += sigma * rP * F
    return tau_A, tau_P


def simulate(p, times, torques, rtol=1e-10, atol=1e-13, F_tip=(0.0, 0.0, 0.0)):
    """Joint angles (len(times), 6) with tau_A held at torques[k] over [times[k], times[k+1]), gravity p["g"]
    and the constant fingertip force F_tip on the passive finger (both in the fingers' plane: planar model)."""
    izz = {s: p.inertia(s)[:, 2] for s in "AP"}
    g_xy, F_xy = np.asarray(p["g"], dtype=float), np.asarray(F_tip, dtype=float)
    assert g_xy[2] == 0.0 and F_xy[2] == 0.0, "the joint-space model is planar"
    g_xy, F_xy = g_xy[:2], F_xy[:2]

    def rhs(_t, y, tau_in):
        th_A, th_P, th_dA, th_dP = y[0:3], y[3:6], y[6:9], y[9:12]
        tsA, tsP = string_torques(p, th_A, th_P, th_dA, th_dP)
        MA, cA = _chain_terms(th_A, th_dA, p["l_x_A"], p["M_A"], izz["A"])
        MP, cP = _chain_terms(th_P, th_dP, p["l_x_P"], p["M_P"], izz["P"])
        QA = _generalized_forces(th_A, p["l_x_A"], p["M_A"], g_xy)
        QP = _generalized_forces(th_P, p["l_x_P"], p["M_P"], g_xy, F_xy)
        return np.concatenate(
            [th_dA, th_dP, np.linalg.solve(MA, tau_in + tsA + cA + QA), np.linalg.solve(MP, tsP + cP + QP)]
        )

    y = np.concatenate([p["theta0_A"], p["theta0_P"], np.zeros(6)])
    out = [y[:6].copy()]
    for k in range(len(times) - 1):
        sol = solve_ivp(
            rhs,
            (times[k], times[k + 1]),
            y,
            method="DOP853",
            rtol=rtol,
            atol=atol,
            args=(np.asarray(torques[k], dtype=float),),
        )
        y = sol.y[:, -1]
        out.append(y[:6].copy())
    return np.array(out)
