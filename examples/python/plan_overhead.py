#!/usr/bin/python3
"""The Python call's overhead on one A* plan of a 256 x 256 field, against the
C++ call: Google Benchmark's plan/astar/conn8/alpha0.75 (bench/timing/plan.cpp,
plan_astar on a precomputed cost field) beside safepath.plan on the same
field, cost field, poses and alpha, in one run. The two take turns, `rounds`
times, so a drift of the machine's speed falls on both; the figure is the
ratio of the medians.

    /usr/bin/python3 examples/python/plan_overhead.py [--build build] [--rounds 5] [--calls 40]

The field is rebuilt here by bench/timing's formula (libm's exp, through
math.exp, in the same order), and the script checks that both plans agree on
the cost and the nodes expanded before it reports a time.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CASE = "plan/astar/conn8/alpha0.75"


def synthetic_field(np, safepath):
    # bench/timing/plan.cpp's synthetic_field: three Gaussian blobs on a 0.1
    # plain and a sharp-edged 0.95 block with a gap to its north.
    v = np.empty((256, 256))
    for r in range(256):
        y = r + 0.5
        for c in range(256):
            x = c + 0.5

            def blob(bx, by, s, h):
                return h * math.exp(-((x - bx) * (x - bx) + (y - by) * (y - by)) / (2 * s * s))
            value = 0.1 + blob(70, 90, 25, 0.6) + blob(170, 165, 30, 0.5) + blob(200, 60, 15, 0.7)
            if 110 < x < 150 and 30 < y < 200:
                value = 0.95
            v[r, c] = min(1.0, value)
    return safepath.Field(v)


def cpp_round(binary, repetitions):
    out = subprocess.run([binary, "--benchmark_filter=^%s/" % CASE, "--benchmark_format=json",
                          "--benchmark_repetitions=%d" % repetitions, "--benchmark_report_aggregates_only=false"],
                         capture_output=True, text=True, check=True)
    runs = [b for b in json.loads(out.stdout)["benchmarks"] if b.get("run_type") == "iteration"]
    assert runs, "no %s case in %s" % (CASE, binary)
    scale = {"ms": 1e-3, "us": 1e-6, "ns": 1e-9, "s": 1.0}[runs[0]["time_unit"]]
    return [(b["real_time"] * scale, b["cpu_time"] * scale) for b in runs], runs[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--calls", type=int, default=40, help="Python calls per round")
    ap.add_argument("--repetitions", type=int, default=5, help="Google Benchmark repetitions per round")
    a = ap.parse_args()
    sys.path.insert(0, os.path.join(a.build, "python"))
    import numpy as np
    import safepath

    cost = safepath.CostField(synthetic_field(np, safepath))
    start, goal = safepath.Pose(10, 10, math.pi / 4), safepath.Pose(246, 246, math.pi / 4)
    binary = os.path.join(a.build, "bench", "timing")
    first = safepath.plan(cost, start, goal, "astar", 0.75)
    _, info = cpp_round(binary, 1)
    if info["cost"] != first.cost or info["expanded"] != first.iterations:
        sys.exit("plan_overhead: the fields differ: C++ cost %r expanded %r, Python %r %r"
                 % (info["cost"], info["expanded"], first.cost, first.iterations))
    cpp, py = [], []
    for _ in range(a.rounds):
        cpp += cpp_round(binary, a.repetitions)[0]
        for _ in range(a.calls):
            # The plan runs in this thread (the GIL released), so its CPU time is this thread's.
            t0, c0 = time.perf_counter(), time.thread_time()
            r = safepath.plan(cost, start, goal, "astar", 0.75)
            py.append((time.perf_counter() - t0, time.thread_time() - c0, r.plan_s))
    cpu = next((l.split(":", 1)[1].strip() for l in subprocess.run(["lscpu"], capture_output=True, text=True).stdout
                .splitlines() if l.startswith("Model name")), "unknown CPU")
    print("A* on 256 x 256 (%s, %d nodes expanded), %s" % (CASE, first.iterations, cpu))
    # Wall time counts what other processes take from a shared machine; CPU
    # time does not, so on a loaded machine it is the steadier of the two.
    for k, what in ((0, "wall"), (1, "CPU ")):
        c, p = statistics.median(x[k] for x in cpp), statistics.median(x[k] for x in py)
        print("  %s C++ (Google Benchmark) %.3f ms, Python safepath.plan %.3f ms: overhead %+.2f %% (goal <= 5 %%)"
              % (what, 1e3 * c, 1e3 * p, 100 * (p / c - 1)))
    inner = statistics.median(x[2] for x in py)
    print("  in the Python call, the library's own A* timing (PlanResult.plan_s) %.3f ms: the binding adds %.1f us"
          % (1e3 * inner, 1e6 * (statistics.median(x[0] for x in py) - inner)))
    print("  (%d C++ runs, %d Python calls, interleaved in %d rounds)" % (len(cpp), len(py), a.rounds))


if __name__ == "__main__":
    main()
