#!/usr/bin/python3
"""safepath beside scikit-learn, in one run on one machine, as ratios:

  * one NLML + gradient evaluation (bench/gp_fit --time-repeats against
    GaussianProcessRegressor.log_marginal_likelihood(theta, eval_gradient=True)),
    checked to agree (NLML to 1e-8, gradient to 1e-6 relative), at --n-grad for
    every kernel and at --n-grad-large (default 4000, the goals' other size) for
    --kernels-large (default matern_add only, to keep the run short);
  * beside each NLML + gradient row its physical limit: the evaluation is n^3
    flops (Cholesky n^3/3 + the inverse from it 2n^3/3), timed at the machine's
    dense matrix-multiply rate, measured here with the fastest library on it:
    NumPy's np.dot of two --gemm-n square float64 matrices on the BLAS NumPy
    loaded (OpenBLAS), its own threads, fastest of --repeats (2 n^3 flops each);
  * one full hyperparameter fit from the same start (ell = 10 m, sf = 1,
    sn = 0.1) inside the same box (each hyperparameter within a factor 3 of
    the start, docs/design.md §4.3), both by L-BFGS-B: gp_fit --optimize --max-factor 3
    against GaussianProcessRegressor.fit with scipy's L-BFGS-B; both times,
    both evaluation counts and both final NLMLs;
  * optionally (--timing) the blocked Cholesky's achieved GFLOP/s beside
    safepath's own dense matrix-multiply rate (Eigen GEMM), from
    build/bench/timing, fastest of --repeats.

for the kernels both have: those gp_fit lists (gp_fit --list-kernels) that are
built of se, matern1, matern3, matern5 by scale, sum and prod (expressions
too: --kernels 'prod(scale(se),matern1)'), each mapped by its structure. The
data are generated here (NumPy PCG64, --seed: uniform points on the 256 m
field, a step plus a wave plus noise) and handed to gp_fit as a CSV, so both
sides see identical doubles. Each time is the fastest of --repeats (the
machine may be shared). Writes <tables>/compare.csv and compare.md atomically.

The peer is only as fast as the BLAS under NumPy, so the BLAS is found with
threadpoolctl (library, version, file, threads, threading layer, OpenBLAS
kernel) and written, with every OPENBLAS_* environment variable, on the first
line of compare.md and in compare.csv (peer_blas, peer_blas_threads,
peer_blas_kernel, openblas_env). That line starts "NOT A FAIR COMPARISON" (and
stderr gets a warning) when NumPy runs on the reference BLAS (then no limit is
measured: its GEMM is not the machine's), or when the peer's BLAS runs on
fewer or more threads than gp_fit. safepath links the same OpenBLAS, so an
OPENBLAS_CORETYPE that forces a kernel forces it on both sides: fair, but not
the peak; the line then says which kernel OpenBLAS would pick by itself.

    /usr/bin/python3 scripts/compare_sklearn.py --binary build/bench/gp_fit --timing build/bench/timing
"""
import argparse
import csv
import io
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

# scikit-learn's counterparts of the unit-variance leaves; every other kernel is
# built of these by gp_fit's structure (scale, sum, prod), read from the tool.
NU = {"matern1": 0.5, "matern3": 1.5, "matern5": 2.5}
LEAVES = ["se"] + sorted(NU)
ARITY = {"scale": 1, "sum": 2, "prod": 2}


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


def tool_kernels(binary, specs=None):
    """gp_fit --list-kernels: the registered kernels, or each of `specs` (expressions too), as
    dicts with name (file-safe), label, structure (prefix order, '-'-joined) and hyper (names)."""
    out = []
    for spec in specs if specs is not None else [None]:
        cmd = [binary, "--list-kernels"] + (["--kernel", spec] if spec is not None else [])
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            fail("--kernels", "kernels gp_fit knows: " + (r.stderr.strip() or "%s failed" % " ".join(cmd)))
        for row in list(csv.DictReader(io.StringIO(r.stdout))):
            out.append(dict(name=row["name"], label=row["label"], structure=row["structure"].split("-"),
                            hyper=row["hyperparameters"].split(";")))
    return out


def translatable(kernel):
    return all(t in LEAVES or t in ARITY for t in kernel["structure"])


def sklearn_kernel(kernel, factor):
    """The kernel (+ sn^2 noise) in scikit-learn, each hyperparameter boxed within `factor` of the
    start (0 = loose), and how its theta maps to GPML order: a list, in GPML order, of (index in
    sklearn's theta, True for a variance, whose log sklearn takes of the square)."""
    def box(v, squared):
        if factor <= 1:
            return (1e-5, 1e5)
        f = factor ** 2 if squared else factor
        return (v / f, v * f)

    tokens = iter(kernel["structure"])
    params = []  # every parameter, (unique id, is variance)

    def build():
        # Returns the sklearn kernel, and its parameters in GPML order and in theta order.
        t = next(tokens)
        if t in LEAVES:
            p = (len(params), False)
            params.append(p)
            base = RBF(ELL, length_scale_bounds=box(ELL, False)) if t == "se" else \
                Matern(ELL, nu=NU[t], length_scale_bounds=box(ELL, False))
            return base, [p], [p]
        parts = [build() for _ in range(ARITY[t])]
        if t == "scale":
            k, ours, theirs = parts[0]
            p = (len(params), True)
            params.append(p)
            # C * k: theta is [log sf^2] + k's; GPML puts log sf after k's (covScale).
            return C(SF ** 2, constant_value_bounds=box(SF ** 2, True)) * k, ours + [p], [p] + theirs
        (ka, oa, ta), (kb, ob, tb) = parts
        return (ka + kb if t == "sum" else ka * kb), oa + ob, ta + tb

    k, ours, theirs = build()
    noise = (len(params), True)
    ours, theirs = ours + [noise], theirs + [noise]
    return k + WhiteKernel(SN ** 2, noise_level_bounds=box(SN ** 2, True)), \
        [(theirs.index(p), p[1]) for p in ours]


def start_hyper(kernel):
    """GPML-order start values: ell = 10 m, sf = 1 (by the tool's hyperparameter names), sn = 0.1."""
    return [math.log(ELL) if h.endswith("log_ell") else math.log(SF) for h in kernel["hyper"]] + [math.log(SN)]


def to_gpml(order, sk_vec):
    """sklearn's theta-order vector (or its LML gradient) to GPML order: a variance's
    d/dlog s = 2 d/dlog s^2."""
    return np.array([(2 if variance else 1) * sk_vec[i] for i, variance in order])


def run_gp_fit(binary, train, kernel, extra, tmp):
    out = os.path.join(tmp, "out_" + kernel["name"])
    hyp = start_hyper(kernel)
    cmd = [binary, "--train", train, "--kernel", kernel["name"], "--hyp", ",".join("%.17g" % h for h in hyp),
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
    sk_kernel, order = sklearn_kernel(kernel, 0)
    gpr = GaussianProcessRegressor(kernel=sk_kernel, alpha=0.0, optimizer=None).fit(X, y)
    theta = gpr.kernel_.theta
    best = math.inf
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        lml, grad = gpr.log_marginal_likelihood(theta, eval_gradient=True)
        best = min(best, time.perf_counter() - t0)
    ours_nlml = float(fit["nlml"])
    sk_grad = -to_gpml(order, grad)
    rel_nlml = abs(ours_nlml + lml) / abs(lml)
    rel_grad = float(np.max(np.abs(ours_grad - sk_grad) / np.maximum(np.abs(sk_grad), 1e-12)))
    agree = rel_nlml <= 1e-8 and rel_grad <= 1e-6
    return dict(task="nlml_gradient", kernel=kernel["name"], n=len(y), safepath_s=float(fit["nlml_grad_seconds"]), sklearn_s=best,
                safepath_nlml=ours_nlml, sklearn_nlml=-lml, safepath_evaluations=1, sklearn_evaluations=1,
                agreement="NLML %.1e; gradient %.1e" % (rel_nlml, rel_grad), ok=agree)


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
        g = GaussianProcessRegressor(kernel=sklearn_kernel(kernel, args.max_factor)[0], alpha=0.0, optimizer=optimizer,
                                     n_restarts_optimizer=0, normalize_y=False, copy_X_train=False)
        t0 = time.perf_counter()
        g.fit(X, y)
        dt = time.perf_counter() - t0
        if dt < best_sk:
            best_sk, gpr = dt, g
    return dict(task="hyper_fit", kernel=kernel["name"], n=len(y), safepath_s=best_ours, sklearn_s=best_sk,
                safepath_nlml=float(fit["nlml"]), sklearn_nlml=-gpr.log_marginal_likelihood_value_,
                safepath_evaluations=int(fit["evaluations"]), sklearn_evaluations=counts[-1],
                agreement="final NLML difference %.2e (safepath - sklearn)"
                          % (float(fit["nlml"]) + gpr.log_marginal_likelihood_value_), ok=True)


REFERENCE_BLAS_DIR = "/usr/lib/x86_64-linux-gnu/blas/"
OPTIMISED_BLAS = {"openblas": "OpenBLAS", "mkl": "MKL", "blis": "BLIS"}
# Printed by a fresh interpreter: the kernel OpenBLAS picks for this CPU when OPENBLAS_CORETYPE is unset.
KERNEL_PROBE = ("import json, numpy, threadpoolctl; print(json.dumps([m.get('architecture') for m in "
                "threadpoolctl.threadpool_info() if m.get('internal_api') == 'openblas']))")


def mapped_blas():
    """Shared libraries lib*blas*.so* mapped into this process (names the BLAS threadpoolctl cannot see)."""
    found = []
    try:
        with open("/proc/self/maps") as f:
            for line in f:
                path = line.split()[-1] if len(line.split()) >= 6 else ""
                name = os.path.basename(path)
                if name.startswith("lib") and "blas" in name and ".so" in name and path not in found:
                    found.append(path)
    except OSError:
        pass
    return found


def peer_blas(gp_threads):
    """The BLAS under NumPy (threadpoolctl), the OPENBLAS_* environment, and what makes the comparison unfair."""
    try:
        import threadpoolctl
    except ImportError:
        fail("import threadpoolctl", "python3-threadpoolctl installed (scripts/install-deps installs it)")
    mods = [m for m in threadpoolctl.threadpool_info() if m.get("user_api") == "blas"]
    env = " ".join("%s=%s" % (k, os.environ[k]) for k in sorted(os.environ) if k.startswith("OPENBLAS_"))
    p = dict(env=env, unfair=[])
    fast = [m for m in mods if m.get("internal_api") in OPTIMISED_BLAS
            and not os.path.realpath(m.get("filepath") or "").startswith(REFERENCE_BLAS_DIR)]
    if not fast:
        path = (mods[0].get("filepath") if mods else None) or \
            next(iter(mapped_blas()), os.path.realpath("/etc/alternatives/libblas.so.3-x86_64-linux-gnu"))
        p.update(reference=True, name="reference BLAS", version="", path=path, threads=1, layer="none", kernel="none")
        p["unfair"].append("NumPy runs on the reference BLAS (%s), about 40× slower than an optimised one; install "
                           "libopenblas0-pthread (scripts/install-deps does) and rerun" % path)
        return p
    m = fast[0]
    p.update(reference=False, name=OPTIMISED_BLAS[m["internal_api"]], version=m.get("version") or "?",
             path=m.get("filepath") or "?", threads=int(m.get("num_threads") or 0),
             layer=m.get("threading_layer") or "?", kernel=m.get("architecture") or "?")
    if len(fast) > 1:
        p["path"] += " (also loaded: %s)" % ", ".join(x.get("filepath") or "?" for x in fast[1:])
    if m["internal_api"] == "openblas" and os.environ.get("OPENBLAS_CORETYPE"):
        probe_env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_CORETYPE"}
        r = subprocess.run([sys.executable, "-c", KERNEL_PROBE], env=probe_env, capture_output=True, text=True)
        try:
            own = json.loads(r.stdout)[0]
        except (ValueError, IndexError):
            own = None
        # Not unfair: gp_fit links the same OpenBLAS and runs in the same
        # environment, so both sides get the forced kernel. It is no peak
        # figure either; the table says so (rerun with OPENBLAS_CORETYPE and
        # OPENBLAS_L2_SIZE unset for that).
        p["own_kernel"] = own
    if p["threads"] != gp_threads:
        p["unfair"].append("NumPy's %s runs on %d thread%s, gp_fit on %d"
                           % (p["name"], p["threads"], "" if p["threads"] == 1 else "s", gp_threads))
    return p


def gemm_rate(n, repeats):
    """GFLOP/s of np.dot of two n x n float64 matrices (2 n^3 flops), fastest of `repeats`, NumPy's own threads."""
    rng = np.random.default_rng(0)
    a, b = rng.standard_normal((n, n)), rng.standard_normal((n, n))
    np.dot(a[:256, :256], b[:256, :256])  # start the BLAS's threads outside the timing
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        np.dot(a, b)
        best = min(best, time.perf_counter() - t0)
    return 2.0 * n ** 3 / best / 1e9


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


def int_list(flag, text):
    try:
        out = [int(s) for s in text.split(",") if s]
    except ValueError:
        fail(flag, "comma-separated integers, got '%s'" % text)
    if any(v < 1 for v in out):
        fail(flag, "positive integers, got '%s'" % text)
    return out


def split_specs(text):
    """A comma-separated list of kernel specs; commas inside parentheses belong to an expression."""
    items, depth, cur = [], 0, ""
    for c in text:
        depth += (c == "(") - (c == ")")
        if c == "," and depth <= 0:
            items.append(cur.strip())
            cur = ""
        else:
            cur += c
    items.append(cur.strip())
    return [i for i in items if i]  # gp_fit reports a bad item, unclosed parentheses too


def kernel_list(binary, flag, text):
    out = tool_kernels(binary, split_specs(text))
    for k in out:
        if not translatable(k):
            fail(flag, "kernels built of %s (scikit-learn has no counterpart of '%s')"
                 % (", ".join(LEAVES), next(t for t in k["structure"] if t not in LEAVES and t not in ARITY)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default="build/bench/gp_fit", help="path to gp_fit (default: %(default)s)")
    ap.add_argument("--timing", default="", help="path to build/bench/timing for the Cholesky vs GEMM rows (default: skip)")
    ap.add_argument("--kernels", default="",
                    help="comma-separated kernel names or expressions gp_fit knows, built of %s "
                         "(default: every such registered kernel, from gp_fit --list-kernels)" % ", ".join(LEAVES))
    ap.add_argument("--n-grad", type=int, default=2000, help="n for NLML + gradient, every kernel (default: %(default)s)")
    ap.add_argument("--n-grad-large", default="4000",
                    help="comma-separated further n for NLML + gradient, --kernels-large only; '' = none (default: %(default)s)")
    ap.add_argument("--kernels-large", default="matern_add",
                    help="comma-separated kernels timed at --n-grad-large (default: %(default)s)")
    ap.add_argument("--gemm-n", type=int, default=4000,
                    help="n of the NumPy matrix multiply that measures the GEMM rate for the limit (default: %(default)s)")
    ap.add_argument("--n-fit", type=int, default=1300, help="n for the full fit (default: %(default)s)")
    ap.add_argument("--la-sizes", default="1000,2000,4000", help="n for Cholesky vs GEMM (default: %(default)s)")
    ap.add_argument("--max-factor", type=float, default=3.0, help="fit box factor, both sides (default: %(default)s)")
    ap.add_argument("--seed", type=int, default=1, help="data seed (default: %(default)s)")
    ap.add_argument("--repeats", type=int, default=3,
                    help="timed repeats of one evaluation and of the GEMM, fastest kept (default: %(default)s)")
    ap.add_argument("--fit-repeats", type=int, default=1, help="timed repeats of a full fit, fastest kept (default: %(default)s)")
    ap.add_argument("--threads", type=int, default=0, help="gp_fit --threads (0 = all cores; default: %(default)s)")
    ap.add_argument("--tables", default="reports/tables", help="folder for compare.csv and compare.md (default: %(default)s)")
    ap.add_argument("--no-fit", action="store_true", help="skip the full fits (NLML + gradient only)")
    args = ap.parse_args()
    n_large = int_list("--n-grad-large", args.n_grad_large)
    args.la_sizes = int_list("--la-sizes", args.la_sizes)
    for flag in ("n_grad", "n_fit", "gemm_n", "repeats", "fit_repeats"):
        if getattr(args, flag) < 1:
            fail("--" + flag.replace("_", "-"), "a positive integer")
    if args.threads < 0:
        fail("--threads", "a whole number >= 0")
    # The kernels are gp_fit's (its --list-kernels), so checking them needs it.
    if not os.access(args.binary, os.X_OK):
        fail("--binary", "an executable gp_fit at '%s', which also checks --kernels and --kernels-large "
             "(build first: make build)" % args.binary)
    kernels = kernel_list(args.binary, "--kernels", args.kernels) if args.kernels else \
        [k for k in tool_kernels(args.binary) if translatable(k)]
    kernels_large = kernel_list(args.binary, "--kernels-large", args.kernels_large)

    gp_threads = args.threads or len(os.sched_getaffinity(0))
    peer = peer_blas(gp_threads)
    blas_desc = "reference BLAS" if peer["reference"] else "%s %s" % (peer["name"], peer["version"])
    peer_line = ("Peer: scikit-learn %s on NumPy %s (Python %s) with %s (%s, %d thread%s, threading %s, kernel %s); "
                 "environment %s." % (sklearn.__version__, np.__version__, platform.python_version(), blas_desc,
                                      peer["path"], peer["threads"], "" if peer["threads"] == 1 else "s", peer["layer"],
                                      peer["kernel"], peer["env"] or "has no OPENBLAS_* variable"))
    if peer.get("own_kernel") and peer["own_kernel"] != peer["kernel"]:
        peer_line += (" Both sides run OpenBLAS's %s kernel, forced by OPENBLAS_CORETYPE; on its own OpenBLAS picks "
                      "%s here, so for peak figures rerun with OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE unset."
                      % (peer["kernel"], peer["own_kernel"]))
    if peer["unfair"]:
        peer_line = "NOT A FAIR COMPARISON: %s. %s" % ("; ".join(peer["unfair"]), peer_line)
        print("compare_sklearn: warning: not a fair comparison: %s" % "; ".join(peer["unfair"]), file=sys.stderr)
    print(peer_line, flush=True)
    gemm = None
    if not peer["reference"]:
        gemm = gemm_rate(args.gemm_n, args.repeats)
        print("GEMM rate: %.1f GFLOP/s (NumPy np.dot, n = %d, %s, kernel %s, %d threads)"
              % (gemm, args.gemm_n, blas_desc, peer["kernel"], peer["threads"]), flush=True)

    jobs = [("nlml_gradient", args.n_grad, kernels)]
    for n in n_large:
        jobs.append(("nlml_gradient", n, [k for k in kernels_large if n != args.n_grad or k not in kernels]))
    if not args.no_fit:
        jobs.append(("hyper_fit", args.n_fit, kernels))
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for task, n, ks in jobs:
            if not ks:
                continue
            X, y = make_data(n, args.seed)
            train = os.path.join(tmp, "train_%d.csv" % n)
            np.savetxt(train, np.column_stack([X, y]), delimiter=",", fmt="%.17g", header="x,y,value", comments="")
            for k in ks:
                r = (nlml_gradient if task == "nlml_gradient" else full_fit)(args, k, X, y, train, tmp)
                r["ratio"] = r["sklearn_s"] / r["safepath_s"]
                # The evaluation's n^3 flops at the measured GEMM rate.
                r["limit_s"] = n ** 3 / (gemm * 1e9) if gemm and task == "nlml_gradient" else None
                print("%-13s %-10s n=%d  safepath %.4f s  sklearn %.4f s  ratio %.1fx  NLML %.6f / %.6f  evals %d / %d  %s%s"
                      % (task, k["name"], n, r["safepath_s"], r["sklearn_s"], r["ratio"], r["safepath_nlml"], r["sklearn_nlml"],
                         r["safepath_evaluations"], r["sklearn_evaluations"], r["agreement"],
                         "  limit %.4f s (%.1fx)" % (r["limit_s"], r["safepath_s"] / r["limit_s"]) if r["limit_s"] else ""),
                      flush=True)
                rows.append(r)
    la = linear_algebra(args) if args.timing else {}

    head = ["task", "kernel", "n", "safepath_s", "sklearn_s", "ratio_sklearn_over_safepath", "safepath_nlml",
            "sklearn_nlml", "safepath_evaluations", "sklearn_evaluations", "agreement", "limit_s", "safepath_over_limit",
            "gemm_gflops", "peer_blas", "peer_blas_threads", "peer_blas_kernel", "openblas_env"]
    peer_cols = ["%s %s" % (blas_desc, peer["path"]), str(peer["threads"]), peer["kernel"], peer["env"]]
    table = [head]
    for r in rows:
        lim = r["limit_s"]
        table.append([r["task"], r["kernel"], str(r["n"]), "%.6g" % r["safepath_s"], "%.6g" % r["sklearn_s"],
                      "%.4g" % r["ratio"], "%.10g" % r["safepath_nlml"], "%.10g" % r["sklearn_nlml"],
                      str(r["safepath_evaluations"]), str(r["sklearn_evaluations"]), r["agreement"],
                      "%.6g" % lim if lim else "", "%.4g" % (r["safepath_s"] / lim) if lim else "",
                      "%.4g" % gemm if lim else ""] + peer_cols)
    for n in args.la_sizes:
        if ("cholesky", n) in la and ("gemm_threads", n) in la:
            table.append(["cholesky_vs_gemm_gflops", "", str(n), "%.4g" % la[("cholesky", n)],
                          "%.4g" % la[("gemm_threads", n)], "%.4g" % (la[("cholesky", n)] / la[("gemm_threads", n)]),
                          "", "", "", "", "GFLOP/s: blocked Cholesky vs Eigen GEMM on all GP threads", "", "", ""] + peer_cols)
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(table)
    write_atomically(os.path.join(args.tables, "compare.csv"), buf.getvalue())

    md = [peer_line, "",
          "safepath beside scikit-learn, one run on one machine; times are the fastest of %d (one evaluation) or %d "
          "(a full fit) repeats; gp_fit on %d threads; data: uniform points on the 256 m field, a step plus a wave plus "
          "noise (seed %d); start ell = 10 m, sf = 1, sn = 0.1; fits by L-BFGS-B on both sides inside the same box (each "
          "hyperparameter within a factor %g of the start)."
          % (args.repeats, args.fit_repeats, gp_threads, args.seed, args.max_factor), "",
          "| task | kernel | n | safepath | scikit-learn | speed-up | limit (n³ at GEMM rate) | safepath / limit "
          "| NLML safepath | NLML scikit-learn | evaluations | check |",
          "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        lim = r["limit_s"]
        md.append("| %s | %s | %d | %.3f s | %.3f s | %.1f× | %s | %s | %.4f | %.4f | %d / %d | %s |"
                  % (r["task"].replace("_", " "), r["kernel"], r["n"], r["safepath_s"], r["sklearn_s"], r["ratio"],
                     "%.3f s" % lim if lim else ("n/a" if r["task"] == "nlml_gradient" else "–"),
                     "%.1f×" % (r["safepath_s"] / lim) if lim else ("n/a" if r["task"] == "nlml_gradient" else "–"),
                     r["safepath_nlml"], r["sklearn_nlml"], r["safepath_evaluations"], r["sklearn_evaluations"],
                     r["agreement"]))
    md.append("")
    if gemm:
        forced = " (forced by OPENBLAS_CORETYPE; on its own it picks %s)" % peer["own_kernel"] \
            if peer.get("own_kernel") and peer["own_kernel"] != peer["kernel"] else ""
        md.append("Limit: one NLML + gradient is n³ flops (Cholesky n³/3 + the inverse from it 2n³/3), timed at this "
                  "machine's measured dense matrix-multiply rate, %.1f GFLOP/s: NumPy %s np.dot of two %d × %d float64 "
                  "matrices on %s, kernel %s%s, %d threads, fastest of %d."
                  % (gemm, np.__version__, args.gemm_n, args.gemm_n, blas_desc, peer["kernel"], forced, peer["threads"],
                     args.repeats))
    else:
        md.append("Limit: not meaningful in this run: NumPy runs on the reference BLAS, whose matrix multiply is not "
                  "this machine's dense matrix-multiply rate, so none was measured.")
    if la:
        md += ["", "Dense linear algebra in safepath on this machine (GFLOP/s, fastest of %d; Eigen GEMM = safepath's own "
               "matrix multiply, not the machine's limit above):" % args.repeats,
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
