#!/usr/bin/python3
"""safepath beside scikit-learn, in one run on one machine, as ratios:

  * one NLML + gradient evaluation (bench/gp_fit --time-repeats against
    GaussianProcessRegressor.log_marginal_likelihood(theta, eval_gradient=True)),
    checked to agree (NLML to 1e-8, gradient to 1e-6 relative);
  * one full hyperparameter fit from the same start (ell = 10 m, sf = 1,
    sn = 0.1) inside the same box (each hyperparameter within a factor 3 of
    the start, docs/design.md §4.3), both by L-BFGS-B: gp_fit --optimize --max-factor 3
    against GaussianProcessRegressor.fit with scipy's L-BFGS-B; both times,
    both evaluation counts and both final NLMLs;
  * optionally (--timing) the blocked Cholesky's achieved GFLOP/s beside the
    machine's measured dense matrix-multiply rate (Eigen GEMM), from
    build/bench/timing, fastest of --repeats.

for the kernels both have: se, matern1, matern3, matern5, matern_add. The
data are generated here (NumPy PCG64, --seed: uniform points on the 256 m
field, a step plus a wave plus noise) and handed to gp_fit as a CSV, so both
sides see identical doubles. Each time is the fastest of --repeats (the
machine may be shared). Writes <tables>/compare.csv and compare.md atomically.

    /usr/bin/python3 scripts/compare_sklearn.py --binary build/bench/gp_fit --timing build/bench/timing
"""
import argparse
import json
import math
import os
import platform
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_write import write_atomically  # noqa: E402
import tempfile
import time
import warnings

import numpy as np
import scipy.optimize
import sklearn
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.exceptions import ConvergenceWarning
from sklearn.gaussian_process.kernels import RBF, ConstantKernel as C, Matern, WhiteKernel

# Optima on the box's edge are expected (the design's box (docs/design.md §4.3) is narrow on purpose).
warnings.filterwarnings("ignore", category=ConvergenceWarning)

KERNELS = ["se", "matern1", "matern3", "matern5", "matern_add"]
NU = {"matern1": 0.5, "matern3": 1.5, "matern5": 2.5}


def fail(field, expected):
    print("compare_sklearn: %s: expected %s" % (field, expected), file=sys.stderr)
    sys.exit(2)


def make_data(n, seed):
    # Like the oracle's set A: a step in x plus a wave in y, 256 m square.
    rng = np.random.default_rng(seed)
    X = rng.uniform(0.0, 256.0, size=(n, 2))
    y = 0.6 * (X[:, 0] > 128.0) + 0.2 * (1.0 + np.sin(X[:, 1] / 15.0)) + rng.normal(0.0, 0.05, size=n)
    return X, y


# Start: the suite's initial hyperparameters (docs/design.md §4.3).
ELL, SF, SN = 10.0, 1.0, 0.1


def leaves(kernel):
    return ["matern3", "matern5"] if kernel == "matern_add" else [kernel]


def sklearn_kernel(kernel, factor):
    """sf^2 k(ell) (+ ...) + sn^2, each hyperparameter boxed within `factor` of the start (0 = loose)."""
    def box(v, squared):
        if factor <= 1:
            return (1e-5, 1e5)
        f = factor ** 2 if squared else factor
        return (v / f, v * f)

    total = None
    for leaf in leaves(kernel):
        base = RBF(ELL, length_scale_bounds=box(ELL, False)) if leaf == "se" else \
            Matern(ELL, nu=NU[leaf], length_scale_bounds=box(ELL, False))
        term = C(SF ** 2, constant_value_bounds=box(SF ** 2, True)) * base
        total = term if total is None else total + term
    return total + WhiteKernel(SN ** 2, noise_level_bounds=box(SN ** 2, True))


def to_gpml(kernel, sk_vec):
    """sklearn's theta-order vector [log sf^2, log ell]*leaves + [log sn^2] (or its LML gradient) to
    GPML's [log ell, log sf]*leaves + [log sn]: d/dlog s = 2 d/dlog s^2."""
    out = []
    for i in range(len(leaves(kernel))):
        out += [sk_vec[2 * i + 1], 2 * sk_vec[2 * i]]
    out.append(2 * sk_vec[-1])
    return np.array(out)


def run_gp_fit(binary, train, kernel, extra, tmp):
    out = os.path.join(tmp, "out_" + kernel)
    hyp = []
    for _ in leaves(kernel):
        hyp += [math.log(ELL), math.log(SF)]
    hyp.append(math.log(SN))
    cmd = [binary, "--train", train, "--kernel", kernel, "--hyp", ",".join("%.17g" % h for h in hyp),
           "--out", out] + extra
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        fail(" ".join(cmd), "gp_fit to succeed, got: " + r.stderr.strip())
    fit = {}
    with open(os.path.join(out, "fit.csv")) as f:
        next(f)
        for line in f:
            k, v = line.rstrip("\n").split(",", 1)
            fit[k] = v
    return fit


def nlml_gradient(args, kernel, X, y, train, tmp):
    fit = run_gp_fit(args.binary, train, kernel, ["--time-repeats", str(args.repeats), "--threads", str(args.threads)], tmp)
    names = [k[len("dnlml_"):] for k in fit if k.startswith("dnlml_")]
    ours_grad = np.array([float(fit["dnlml_" + k]) for k in names])
    gpr = GaussianProcessRegressor(kernel=sklearn_kernel(kernel, 0), alpha=0.0, optimizer=None).fit(X, y)
    theta = gpr.kernel_.theta
    best = math.inf
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        lml, grad = gpr.log_marginal_likelihood(theta, eval_gradient=True)
        best = min(best, time.perf_counter() - t0)
    ours_nlml = float(fit["nlml"])
    sk_grad = -to_gpml(kernel, grad)
    rel_nlml = abs(ours_nlml + lml) / abs(lml)
    rel_grad = float(np.max(np.abs(ours_grad - sk_grad) / np.maximum(np.abs(sk_grad), 1e-12)))
    agree = rel_nlml <= 1e-8 and rel_grad <= 1e-6
    return dict(task="nlml_gradient", kernel=kernel, n=len(y), safepath_s=float(fit["nlml_grad_seconds"]), sklearn_s=best,
                safepath_nlml=ours_nlml, sklearn_nlml=-lml, safepath_evaluations=1, sklearn_evaluations=1,
                agreement="NLML %.1e, gradient %.1e" % (rel_nlml, rel_grad), ok=agree)


def full_fit(args, kernel, X, y, train, tmp):
    best_ours, fit = math.inf, None
    for _ in range(args.fit_repeats):
        f = run_gp_fit(args.binary, train, kernel, ["--optimize", "--max-factor", str(args.max_factor),
                                                   "--threads", str(args.threads)], tmp)
        if float(f["fit_seconds"]) < best_ours:
            best_ours, fit = float(f["fit_seconds"]), f
    counts = []

    def optimizer(obj_func, initial_theta, bounds):
        # scikit-learn's own default ("fmin_l_bfgs_b"), with the evaluation count kept.
        res = scipy.optimize.minimize(obj_func, initial_theta, method="L-BFGS-B", jac=True, bounds=bounds)
        counts.append(res.nfev)
        return res.x, res.fun

    best_sk, gpr = math.inf, None
    for _ in range(args.fit_repeats):
        g = GaussianProcessRegressor(kernel=sklearn_kernel(kernel, args.max_factor), alpha=0.0, optimizer=optimizer,
                                     n_restarts_optimizer=0, normalize_y=False, copy_X_train=False)
        t0 = time.perf_counter()
        g.fit(X, y)
        dt = time.perf_counter() - t0
        if dt < best_sk:
            best_sk, gpr = dt, g
    return dict(task="hyper_fit", kernel=kernel, n=len(y), safepath_s=best_ours, sklearn_s=best_sk,
                safepath_nlml=float(fit["nlml"]), sklearn_nlml=-gpr.log_marginal_likelihood_value_,
                safepath_evaluations=int(fit["evaluations"]), sklearn_evaluations=counts[-1],
                agreement="final NLML difference %.2e (safepath - sklearn)"
                          % (float(fit["nlml"]) + gpr.log_marginal_likelihood_value_), ok=True)


def linear_algebra(args):
    """Cholesky vs GEMM GFLOP/s from build/bench/timing, fastest of --repeats."""
    sizes = "|".join(str(n) for n in args.la_sizes)
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "la.json")
        cmd = [args.timing, "--benchmark_filter=^gp/(cholesky|cholesky_eigen|gemm_1thread|gemm_threads)/(%s)/" % sizes,
               "--benchmark_repetitions=%d" % args.repeats, "--benchmark_out=" + out, "--benchmark_out_format=json"]
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if r.returncode != 0:
            fail(" ".join(cmd), "the timing binary to succeed, got: " + r.stderr.strip())
        if not os.path.exists(out) or os.path.getsize(out) == 0:
            fail("--la-sizes " + ",".join(str(n) for n in args.la_sizes),
                 "sizes the timing binary runs (250, 500, 1000, 2000, 4000)")
        with open(out) as f:
            doc = json.load(f)
    best = {}
    for b in doc["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        fam, n = b["run_name"].split("/")[1], int(b["run_name"].split("/")[2])
        unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
        rate = b["flop"] / (b["real_time"] * unit) / 1e9
        best[(fam, n)] = max(best.get((fam, n), 0.0), rate)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default="build/bench/gp_fit", help="path to gp_fit (default: %(default)s)")
    ap.add_argument("--timing", default="", help="path to build/bench/timing for the Cholesky vs GEMM rows (default: skip)")
    ap.add_argument("--kernels", default=",".join(k for k in KERNELS if k != "matern1"),
                    help="comma-separated, from %s (default: %%(default)s)" % ",".join(KERNELS))
    ap.add_argument("--n-grad", type=int, default=2000, help="n for NLML + gradient (default: %(default)s)")
    ap.add_argument("--n-fit", type=int, default=1300, help="n for the full fit (default: %(default)s)")
    ap.add_argument("--la-sizes", default="1000,2000,4000", help="n for Cholesky vs GEMM (default: %(default)s)")
    ap.add_argument("--max-factor", type=float, default=3.0, help="fit box factor, both sides (default: %(default)s)")
    ap.add_argument("--seed", type=int, default=1, help="data seed (default: %(default)s)")
    ap.add_argument("--repeats", type=int, default=3, help="timed repeats of one evaluation, fastest kept (default: %(default)s)")
    ap.add_argument("--fit-repeats", type=int, default=1, help="timed repeats of a full fit, fastest kept (default: %(default)s)")
    ap.add_argument("--threads", type=int, default=0, help="gp_fit --threads (0 = all cores; default: %(default)s)")
    ap.add_argument("--tables", default="reports/tables", help="folder for compare.csv and compare.md (default: %(default)s)")
    ap.add_argument("--no-fit", action="store_true", help="skip the full fits (NLML + gradient only)")
    args = ap.parse_args()
    kernels = [k for k in args.kernels.split(",") if k]
    for k in kernels:
        if k not in KERNELS:
            fail("--kernels", "names from %s, got '%s'" % (",".join(KERNELS), k))
    try:
        args.la_sizes = [int(s) for s in args.la_sizes.split(",") if s]
    except ValueError:
        fail("--la-sizes", "comma-separated integers, got '%s'" % args.la_sizes)
    for flag in ("n_grad", "n_fit", "repeats", "fit_repeats"):
        if getattr(args, flag) < 1:
            fail("--" + flag.replace("_", "-"), "a positive integer")
    if not os.access(args.binary, os.X_OK):
        fail("--binary", "an executable gp_fit at '%s' (build first: make build)" % args.binary)

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for task, n in [("nlml_gradient", args.n_grad)] + ([] if args.no_fit else [("hyper_fit", args.n_fit)]):
            X, y = make_data(n, args.seed)
            train = os.path.join(tmp, "train_%d.csv" % n)
            np.savetxt(train, np.column_stack([X, y]), delimiter=",", fmt="%.17g", header="x,y,value", comments="")
            for k in kernels:
                r = (nlml_gradient if task == "nlml_gradient" else full_fit)(args, k, X, y, train, tmp)
                r["ratio"] = r["sklearn_s"] / r["safepath_s"]
                print("%-13s %-10s n=%d  safepath %.4f s  sklearn %.4f s  ratio %.1fx  NLML %.6f / %.6f  evals %d / %d  %s"
                      % (task, k, n, r["safepath_s"], r["sklearn_s"], r["ratio"], r["safepath_nlml"], r["sklearn_nlml"],
                         r["safepath_evaluations"], r["sklearn_evaluations"], r["agreement"]), flush=True)
                rows.append(r)
    la = linear_algebra(args) if args.timing else {}

    head = ["task", "kernel", "n", "safepath_s", "sklearn_s", "ratio_sklearn_over_safepath", "safepath_nlml",
            "sklearn_nlml", "safepath_evaluations", "sklearn_evaluations", "agreement"]
    csv = [",".join(head)]
    for r in rows:
        csv.append(",".join([r["task"], r["kernel"], str(r["n"]), "%.6g" % r["safepath_s"], "%.6g" % r["sklearn_s"],
                             "%.4g" % r["ratio"], "%.10g" % r["safepath_nlml"], "%.10g" % r["sklearn_nlml"],
                             str(r["safepath_evaluations"]), str(r["sklearn_evaluations"]), r["agreement"]]))
    for n in args.la_sizes:
        if ("cholesky", n) in la and ("gemm_threads", n) in la:
            csv.append(",".join(["cholesky_vs_gemm_gflops", "", str(n), "%.4g" % la[("cholesky", n)],
                                 "%.4g" % la[("gemm_threads", n)], "%.4g" % (la[("cholesky", n)] / la[("gemm_threads", n)]),
                                 "", "", "", "", "GFLOP/s: blocked Cholesky vs Eigen GEMM on all GP threads"]))
    write_atomically(os.path.join(args.tables, "compare.csv"), "\n".join(csv) + "\n")

    blas = "unknown"
    try:
        blas = os.path.realpath("/etc/alternatives/libblas.so.3-x86_64-linux-gnu")
    except OSError:
        pass
    md = ["safepath beside scikit-learn %s (NumPy %s, BLAS `%s`, Python %s), one run on one machine; times are the "
          "fastest of %d (one evaluation) or %d (a full fit) repeats; data: uniform points on the 256 m field, a step "
          "plus a wave plus noise (seed %d); start ell = 10 m, sf = 1, sn = 0.1; fits by L-BFGS-B on both sides inside "
          "the same box (each hyperparameter within a factor %g of the start)."
          % (sklearn.__version__, np.__version__, blas, platform.python_version(), args.repeats, args.fit_repeats,
             args.seed, args.max_factor), "",
          "| task | kernel | n | safepath | scikit-learn | speed-up | NLML safepath | NLML scikit-learn | evaluations | check |",
          "|---|---|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        md.append("| %s | %s | %d | %.3f s | %.3f s | %.1f× | %.4f | %.4f | %d / %d | %s |"
                  % (r["task"].replace("_", " "), r["kernel"], r["n"], r["safepath_s"], r["sklearn_s"], r["ratio"],
                     r["safepath_nlml"], r["sklearn_nlml"], r["safepath_evaluations"], r["sklearn_evaluations"],
                     r["agreement"]))
    if la:
        md += ["", "Dense linear algebra on this machine (GFLOP/s, fastest of %d; Eigen GEMM = the practical limit):" % args.repeats,
               "", "| n | blocked Cholesky | Eigen LLT (1 thread) | GEMM 1 thread | GEMM all threads | Cholesky / GEMM |",
               "|---:|---:|---:|---:|---:|---:|"]
        for n in args.la_sizes:
            g = lambda f: la.get((f, n), float("nan"))
            md.append("| %d | %.1f | %.1f | %.1f | %.1f | %.0f %% |" % (n, g("cholesky"), g("cholesky_eigen"), g("gemm_1thread"),
                                                                    g("gemm_threads"), 100 * g("cholesky") / g("gemm_threads")))
    write_atomically(os.path.join(args.tables, "compare.md"), "\n".join(md) + "\n")
    bad = [r for r in rows if not r["ok"]]
    for r in bad:
        print("compare_sklearn: %s %s: expected the two implementations to agree, got %s" % (r["task"], r["kernel"], r["agreement"]),
              file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
