#!/usr/bin/python3
"""Case.stiffness over 1,000 poses against the C++ per-pose rate of the same model, in one run.

Description: the Zhang 2018 2RPU-2SPR case over a 40 x 25 grid of alpha, beta in [-40, 40] deg
at z = 853 mm (1,000 poses). For each of the analytic and beam models:
  1. C++: the case's sweep over that grid by run_sweep on one thread (stiffx_bench_sweep's path:
     the sweep stage, the solver workspace kept from pose to pose), timed by run_sweep itself;
  2. Python: a loop of case.stiffness(pose, model) over the same poses (dicts of alpha, beta, z; the
     same per-pose path, crossval/stages/sweep.hpp evaluate_sweep_pose, and its kept workspace),
     timed around the loop;
and checks that both give the same K at every pose, bit for bit. Then two Python threads, each
with its own case, run the beam loop at once against the two loops one after the other (the GIL
is released during each solve).
Sample run:   PYTHONPATH=build/release/python /usr/bin/python3 bench/python/bench_stiffness.py
              [REPEATS=3] [MESH=default]
Expected result: poses/s of each and the ratio Python / C++; the best of REPEATS runs is taken.
Take figures only on a quiet machine: the load average is printed before and after.
"""
import os
import pathlib
import sys
import threading
import time

import numpy as np

import stiffx

ROOT = pathlib.Path(__file__).resolve().parents[2]
CASE = ROOT / "cases" / "zhang2018_2rpu2spr_home.yaml"


def loadavg():
    return " ".join(open("/proc/loadavg").read().split()[:3])


def grid_case():
    text = CASE.read_text()
    text = text[: text.find("\nsweep:")]
    text += ("\nsweep:\n  - name: bench\n    grid:\n      alpha: [-40, 40, 40]\n"
             "      beta: [-40, 40, 25]\n")
    return stiffx.load_case(text)


def python_loop(case, poses, model, mesh):
    t = time.perf_counter()
    K = [case.stiffness(pose, model=model, mesh=mesh) for pose in poses]
    return time.perf_counter() - t, np.array(K)


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    mesh = sys.argv[2] if len(sys.argv) > 2 else "default"
    print(f"load average before: {loadavg()}  (nproc {os.cpu_count()})")
    case = grid_case()
    print(f"case {case.name}, sweep 'bench', mesh {mesh}, best of {repeats}")
    print(f"{'model':10} {'poses':>6} {'C++ poses/s':>12} {'Python poses/s':>15} {'ratio':>6}  same K")
    for model in ["analytic", "beam"]:
        best_cpp, best_py = 0.0, 0.0
        for _ in range(repeats):
            s = case.sweep("bench", models=[model], mesh=mesh, threads=1)
            n = len(s["status"])
            best_cpp = max(best_cpp, n / s["seconds"])
            poses = s["poses"]  # each point's given coordinates (dicts), as the sweep has them
            seconds, K = python_loop(case, poses, model, mesh)
            best_py = max(best_py, n / seconds)
            same = np.array_equal(K, s[model]["K"])
        print(f"{model:10} {n:6d} {best_cpp:12.0f} {best_py:15.0f} {best_py / best_cpp:6.3f}  {same}")
    # Two threads, two cases: the GIL is released in each solve, so the loops overlap.
    cases = [grid_case(), grid_case()]
    poses = case.sweep("bench", models=["analytic"], mesh=mesh, threads=1)["poses"]
    best_serial, best_par = float("inf"), float("inf")
    for _ in range(repeats):
        t = time.perf_counter()
        for c in cases:
            python_loop(c, poses, "beam", mesh)
        best_serial = min(best_serial, time.perf_counter() - t)
        threads = [threading.Thread(target=python_loop, args=(c, poses, "beam", mesh)) for c in cases]
        t = time.perf_counter()
        for th in threads:
            th.start()
        for th in threads:
            th.join()
        best_par = min(best_par, time.perf_counter() - t)
    print(f"beam, 2 x {len(poses)} poses: serial {best_serial:.3f} s, 2 threads {best_par:.3f} s, "
          f"ratio {best_par / best_serial:.3f}")
    print(f"load average after: {loadavg()}")


if __name__ == "__main__":
    main()
