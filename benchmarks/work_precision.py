"""Work-precision diagram of the Finger's integrator (issue 10): CPU time against the largest joint-angle error.

    python benchmarks/work_precision.py [--out results/work_precision.png] [--workers 2] [--quick]

Every run is a case of tests/models/test_accuracy.py (the paper scenario with one change over the envelope; the
eqs 7-9 torques held over each 1 ms communication step) stepped communication step by communication step,
as a co-simulation master does.  Its error is the largest joint-angle difference from a reference, the
project's integrator at atol 1e-11 (rtol 1e-9); its cost is the CPU time of the stepping loop alone.

Part 1, 0-5 s, the whole envelope: the project's integrator (models/finger/c/sdirk4.c) at atol 1e-6 .. 1e-10 (rtol
100 atol, the defaults' ratio) over every non-chaotic case; per case the default's error and energy-balance
residual, the reference's own convergence (atol 1e-10 against 1e-11) and how much the case's physics
amplifies a 1e-9 rad change of theta0_P[3] within 5 s (what makes a case chaotic).

Part 2, 0-1 s, four cases: the project's integrator next to scipy's BDF and Radau (solve_ivp, restarted at
every communication step since the inputs change there and a master cannot know them ahead) on the same
compiled right-hand side (FingerPair.rhs) and Jacobian (FingerPair.jacobian), with the project's absolute
tolerance per kind of state (atol rad for angles and rotation entries, atol x 1 cm for positions, atol x
1000 1/s for angular velocities, atol x 10 m/s for velocities) and rtol = 100 atol.  scipy's runs take
minutes, hence the shorter horizon and fewer cases.

Prints the figures and draws both parts into one PNG (matplotlib).
"""

import argparse
import multiprocessing
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from test_accuracy import CASES  # noqa: E402  (the envelope of the accuracy tests, one table)

H = 1e-3
REFERENCE = 1e-11
PROJECT_ATOLS = (1e-6, 1e-7, 1e-8, 1e-9, 1e-10)
SCIPY_ATOLS = (1e-6, 1e-7, 1e-8, 1e-9)
PART2_CASES = ("paper", "gravity in-plane", "10x torques", "K_t 1e6")
DEFAULT_ATOL = 1e-8


def _setup(name, atol=None, perturb=0.0):
    from finger_fmu.models.finger.pair import FingerPair
    from finger_fmu.models.finger.tables import FingerParams

    over, scale, tip, _ = CASES[name]
    tol = {} if atol is None else {"atol": atol, "rtol": 100 * atol}
    p = FingerParams(**over, **tol)
    if perturb:
        p["theta0_P"] = p["theta0_P"] + np.array([0.0, 0.0, perturb])
    f = FingerPair(p)
    f.u[3:6] = tip
    return f, scale


def project(name, atol, T, perturb=0.0):
    """The project's integrator: (theta (n+1, 6), CPU s, energy residual / E_diss, steps)."""
    from conftest import paper_torques

    from finger_fmu.models.finger.binding import X_THETA

    f, scale = _setup(name, atol, perturb)
    n = int(round(T / H))
    tau = scale * paper_torques(np.arange(n) * H)
    theta = np.empty((n + 1, 6))
    theta[0] = f.x[X_THETA]
    gap = 0.0
    e0 = f.output("E_stored")
    cpu = 0.0
    for k in range(n):
        f.u[:3] = tau[k]
        t0 = time.process_time()
        f.advance(H)
        cpu += time.process_time() - t0
        theta[k + 1] = f.x[X_THETA]
        o = f.output
        gap = max(gap, abs(o("W_in") - o("E_kin") - (o("E_stored") - e0) - o("E_diss")))
    return theta, cpu, gap / max(float(f.output("E_diss")), 1e-300), f.stats()["steps"]


def kind_atol(a):
    """The project's absolute tolerance of every state at atol a (models/finger/c/sdirk4.c, sd_weights)."""
    from finger_fmu.models.finger.binding import NQ, NX, X_R, X_ROT, X_THETA, X_V, X_W

    w = np.empty(NX)
    for b in range(6):
        w[X_R[b] : X_R[b] + 3] = 0.01 * a
        w[X_ROT[b] : X_ROT[b] + 9] = a
        w[X_V[b] : X_V[b] + 3] = 0.01 * a / 1e-3
        w[X_W[b] : X_W[b] + 3] = a / 1e-3
    w[X_THETA] = a
    assert NQ == X_V[0]
    return w


def scipy_run(name, method, atol, T):
    """scipy's solve_ivp restarted at every communication step: (theta, CPU s, rhs evaluations)."""
    from conftest import paper_torques
    from scipy.integrate import solve_ivp

    from finger_fmu.models.finger.binding import X_THETA

    f, scale = _setup(name)
    n = int(round(T / H))
    tau = scale * paper_torques(np.arange(n) * H)
    theta = np.empty((n + 1, 6))
    y = f.x.copy()
    theta[0] = y[X_THETA]
    w = kind_atol(atol)
    nfev = 0
    t0 = time.process_time()
    for k in range(n):
        f.u[:3] = tau[k]
        sol = solve_ivp(
            lambda t, x: f.rhs(x)[0],
            (k * H, (k + 1) * H),
            y,
            method=method,
            jac=lambda t, x: f.jacobian(x),
            rtol=100 * atol,
            atol=w,
        )
        if not sol.success:
            raise RuntimeError(f"{method} failed on {name}: {sol.message}")
        y = sol.y[:, -1]
        nfev += sol.nfev
        theta[k + 1] = y[X_THETA]
    return theta, time.process_time() - t0, nfev


def _job(job):
    kind, args = job[0], job[1:]
    return job, (project(*args) if kind == "project" else scipy_run(*args))


def err_deg(a, b):
    return float(np.degrees(np.abs(a - b).max()))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "results" / "work_precision.png"))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="part 2 with two cases and three tolerances")
    a = ap.parse_args()
    part2_cases = PART2_CASES[:2] if a.quick else PART2_CASES
    scipy_atols = SCIPY_ATOLS[:3] if a.quick else SCIPY_ATOLS
    names = list(CASES)
    jobs = [("project", n, at, 5.0) for n in names for at in (None, REFERENCE, 1e-10)]
    jobs += [("project", n, 1e-10, 5.0, 1e-9) for n in names]
    jobs += [
        ("project", n, at, 5.0)
        for n in names
        if not CASES[n][3]
        for at in PROJECT_ATOLS
        if at not in (1e-10, DEFAULT_ATOL)
    ]
    jobs += [("project", n, at, 1.0) for n in part2_cases for at in (REFERENCE,) + PROJECT_ATOLS]
    jobs += [("scipy", n, m, at, 1.0) for m in ("BDF", "Radau") for at in scipy_atols for n in part2_cases]
    t_start = time.perf_counter()
    with ProcessPoolExecutor(a.workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        done = dict(pool.map(_job, jobs))
    wall = time.perf_counter() - t_start

    def pr(n, at, T=5.0, perturb=None):
        if T == 5.0 and at == DEFAULT_ATOL:
            at = None  # the parameters' defaults: rtol 1e-6, atol 1e-8
        return done[("project", n, at, T) + ((perturb,) if perturb is not None else ())]

    print(f"Part 1: 0-5 s, 1 ms communication steps; reference: atol {REFERENCE:g}, rtol {100 * REFERENCE:g}")
    print(
        f"{'case':24s} {'default err':>11s} {'steps':>6s} {'E res/E_diss':>12s} {'ref 1e-10 vs 1e-11':>18s} "
        f"{'1e-9 rad grows to':>17s}"
    )
    for n in names:
        ref, d = pr(n, REFERENCE), pr(n, None)
        conv = err_deg(pr(n, 1e-10)[0], ref[0])
        amp = err_deg(pr(n, 1e-10, perturb=1e-9)[0], pr(n, 1e-10)[0])
        tag = "  (chaotic)" if CASES[n][3] else ""
        print(f"{n:24s} {err_deg(d[0], ref[0]):9.2e} ° {d[3]:6d} {d[2]:12.1e} {conv:16.1e} ° {amp:15.1e} °{tag}")
    calm = [n for n in names if not CASES[n][3]]
    part1 = []
    print("\nproject integrator over the non-chaotic cases (rtol = 100 atol):")
    for at in PROJECT_ATOLS:
        runs = [pr(n, at) for n in calm]
        e = max(err_deg(r[0], pr(n, REFERENCE)[0]) for r, n in zip(runs, calm))
        cpu = sum(r[1] for r in runs)
        part1.append((at, e, cpu))
        print(
            f"  atol {at:g}{' (default)' if at == DEFAULT_ATOL else '':10s}: max error {e:.2e} °, "
            f"CPU {cpu:.2f} s for {len(calm)} cases ({cpu / len(calm):.3f} s a case), "
            f"max energy residual {max(r[2] for r in runs):.1e} E_diss"
        )

    print(f"\nPart 2: 0-1 s, cases {', '.join(part2_cases)}; error = max over the cases, CPU summed")
    part2 = {}
    for method, ats in (("project", PROJECT_ATOLS), ("BDF", scipy_atols), ("Radau", scipy_atols)):
        part2[method] = []
        for at in ats:
            if method == "project":
                runs = [pr(n, at, 1.0) for n in part2_cases]
                extra = f"{sum(r[3] for r in runs)} steps"
            else:
                runs = [done[("scipy", n, method, at, 1.0)] for n in part2_cases]
                extra = f"{sum(r[2] for r in runs)} rhs evaluations"
            e = max(err_deg(r[0], pr(n, REFERENCE, 1.0)[0]) for r, n in zip(runs, part2_cases))
            cpu = sum(r[1] for r in runs)
            part2[method].append((at, e, cpu))
            print(f"  {method:8s} atol {at:g}: max error {e:.2e} °, CPU {cpu:.2f} s ({extra})")
    print(f"\n{len(jobs)} runs on {a.workers} workers in {wall:.0f} s")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 5))
    for ax, series, title in (
        (ax1, {"project (sdirk4)": part1}, f"0-5 s, {len(calm)} non-chaotic envelope cases"),
        (
            ax2,
            {"project (sdirk4)": part2["project"], "scipy BDF": part2["BDF"], "scipy Radau": part2["Radau"]},
            f"0-1 s, {len(part2_cases)} cases",
        ),
    ):
        for (label, pts), marker in zip(series.items(), "osD"):
            e = [p[1] for p in pts]
            c = [p[2] for p in pts]
            ax.loglog(e, c, marker=marker, label=label)
            for at, ei, ci in pts:
                ax.annotate(f"{at:g}", (ei, ci), textcoords="offset points", xytext=(4, 4), fontsize=7)
        ax.axvline(0.01, color="grey", ls="--", lw=1)
        ax.text(0.01, ax.get_ylim()[0], " 0.01°", color="grey", va="bottom", fontsize=8)
        ax.set(xlabel="max joint-angle error (deg)", ylabel="CPU time of the stepping loop (s)", title=title)
        ax.grid(True, which="both", alpha=0.3)
    d1 = [p for p in part1 if p[0] == DEFAULT_ATOL][0]
    ax1.plot(d1[1], d1[2], "*", ms=14, color="C3", label="default (rtol 1e-6, atol 1e-8)")
    ax1.legend()
    ax2.legend()
    fig.suptitle("Finger integrator: work-precision (1 ms communication steps, atol labels; rtol = 100 atol)")
    fig.tight_layout()
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
