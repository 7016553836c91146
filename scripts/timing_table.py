#!/usr/bin/python3
"""Turns a Google Benchmark JSON from build/bench/timing into the report's
timing table (markdown) and the data files the gnuplot timing figures read.

    /usr/bin/python3 scripts/timing_table.py --json reports/data/timing.json \
        --table reports/tables/timing.md --data reports/data/timing

Repeated runs of a case (--benchmark_repetitions) are reduced to the
fastest: the machine may be shared, and the minimum is the least disturbed
estimate. Exponents are least-squares slopes of log t against log n over
n >= --fit-from. Only the standard library is used. Files are written to a
temporary name and renamed.
"""
import argparse
import collections
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_write import write_atomically  # noqa: E402

UNIT = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}  # to milliseconds


def fail(where, field, expected):
    print("timing_table: %s: %s: expected %s" % (where, field, expected), file=sys.stderr)
    sys.exit(2)


def load(path):
    try:
        with open(path) as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        fail(path, "file", "a readable Google Benchmark JSON (%s)" % e)
    if "benchmarks" not in doc or "context" not in doc:
        fail(path, "benchmarks/context", "a Google Benchmark JSON (--benchmark_format=json or --benchmark_out)")
    best = {}
    for b in doc["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration" or "real_time" not in b:
            continue
        if b.get("error_occurred"):
            continue
        name = b.get("run_name", b["name"])
        ms = b["real_time"] * UNIT.get(b.get("time_unit", "ns"), 1e-6)
        if name not in best or ms < best[name]["ms"]:
            best[name] = dict(b, ms=ms)
    return doc["context"], best


def split(name):
    """'gp/nlml_gradient/se/1000/min_time:0.200/real_time' -> ('gp/nlml_gradient', 'se', 1000)."""
    parts = [p for p in name.split("/") if ":" not in p and p != "real_time"]
    n = None
    if parts and parts[-1].isdigit():
        n = int(parts.pop())
    family = "/".join(parts[:2])
    label = "/".join(parts[2:])
    return family, label, n


def slope(points, fit_from):
    pts = [(math.log(n), math.log(t)) for n, t in points if n >= fit_from and t > 0]
    if len(pts) < 2:
        return float("nan")
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx > 0 else float("nan")


def fmt_ms(ms):
    if ms != ms:
        return "–"
    if ms >= 1000:
        return "%.2f s" % (ms / 1000)
    if ms >= 10:
        return "%.0f ms" % ms
    if ms >= 0.1:
        return "%.2f ms" % ms
    return "%.1f µs" % (ms * 1000)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json", required=True, help="Google Benchmark JSON from build/bench/timing")
    ap.add_argument("--table", required=True, help="markdown table to write (e.g. reports/tables/timing.md)")
    ap.add_argument("--data", required=True, help="folder for the gnuplot data files (timing_*.dat)")
    ap.add_argument("--compare", default="", help="compare.csv from scripts/compare_sklearn.py, for the goals (optional)")
    ap.add_argument("--fit-from", type=int, default=500, help="smallest n in the exponent fits (default: %(default)s)")
    args = ap.parse_args()

    context, best = load(args.json)
    series = collections.defaultdict(dict)  # (family, label) -> {n: ms}
    for name, b in best.items():
        family, label, n = split(name)
        series[(family, label)][n] = b

    def ms(family, label, n):
        b = series.get((family, label), {}).get(n)
        return b["ms"] if b else float("nan")

    def gflops(family, label, n):
        b = series.get((family, label), {}).get(n)
        return b["flop"] / (b["ms"] * 1e-3) / 1e9 if b and b.get("flop") else float("nan")

    def labels(family):
        return sorted({l for f, l in series if f == family})

    def ns(family):
        return sorted({n for (f, _), pts in series.items() if f == family for n in pts if n is not None})

    out = []
    w = out.append
    w("Google Benchmark (`build/bench/timing`), %s build, commit `%s`%s, %s threads for the GP, %s × %s MHz CPUs, run %s. "
      "Each time is the fastest of the repetitions run (the machine may be shared); exponents are least-squares "
      "slopes of log t vs log n for n ≥ %d.\n"
      % (context.get("safepath_build_type", "?"), context.get("safepath_git_commit", "?")[:12],
         " (dirty tree)" if context.get("safepath_git_dirty") == "true" else "", context.get("safepath_gp_threads", "?"),
         context.get("num_cpus", "?"), context.get("mhz_per_cpu", "?"), context.get("date", "?"), args.fit_from))

    # GP scaling per kernel.
    gp_families = [("gp/kernel_matrix", "covariance matrix K"), ("gp/nlml_gradient", "NLML + gradient"),
                   ("gp/nlml_gradient_bins", "NLML + gradient on 5 m bins (K and contraction by offset table)"),
                   ("gp/grad_contract", "gradient contraction alone"), ("gp/predict_exact_mean", "grid mean, exact"),
                   ("gp/predict_lattice_mean", "grid mean, lattice fast path"),
                   ("gp/predict_local_mean", "grid mean, local (k = 10)"),
                   ("gp/predict_exact_mean_var", "grid mean + variance, exact")]
    exponents = {}
    for family, title in gp_families:
        if not labels(family):
            continue
        sizes = ns(family)
        w("\n**%s** (`%s`; grid = the 256 × 256 study grid)\n" % (title, family) if "predict" in family
          else "\n**%s** (`%s`)\n" % (title, family))
        w("| kernel | " + " | ".join("n = %d" % n for n in sizes) + " | exponent |")
        w("|---|" + "---:|" * (len(sizes) + 1))
        for l in labels(family):
            e = slope([(n, ms(family, l, n)) for n in sizes], args.fit_from)
            exponents[(family, l)] = e
            w("| %s | %s | %s |" % (l, " | ".join(fmt_ms(ms(family, l, n)) for n in sizes),
                                    "%.2f" % e if e == e else "–"))

    # Dense linear algebra: achieved rates.
    if labels("gp/cholesky") or any(f == "gp/cholesky" for f, _ in series):
        sizes = ns("gp/cholesky")
        w("\n**Dense linear algebra** (GFLOP/s from the real time; Cholesky n³/3, inverse 2n³/3, GEMM 2n³ flops)\n")
        w("| operation | " + " | ".join("n = %d" % n for n in sizes) + " |")
        w("|---|" + "---:|" * len(sizes))
        for fam, title in [("gp/cholesky", "Cholesky (gp::CholeskyFactor: LAPACK dpotrf)"),
                           ("gp/cholesky_eigen", "Eigen LLT (1 thread)"),
                           ("gp/inverse_from_factor", "Ky⁻¹ from the factor (LAPACK dpotri)"),
                           ("gp/gemm_blas", "OpenBLAS GEMM, all GP threads (the machine's limit)"),
                           ("gp/gemm_1thread", "Eigen GEMM, 1 thread (this build)"),
                           ("gp/gemm_threads", "Eigen GEMM, all GP threads (this build)")]:
            if (fam, "") in series:
                w("| %s | %s |" % (title, " | ".join("%s (%.1f)" % (fmt_ms(ms(fam, "", n)), gflops(fam, "", n))
                                                     if ms(fam, "", n) == ms(fam, "", n) else "–"
                                                     for n in sizes)))

    # Re-estimation and survey turns.
    if labels("gp/hyper_fit"):
        w("\n**One hyperparameter re-estimation** (`gp/hyper_fit`: L-BFGS-B from ell = 10, sf = 1, sn = 0.1 in the "
          "±200 % box, on the random half of scenario b's complete 5 m-binned survey)\n")
        w("| kernel | n | time | evaluations | time per evaluation | start NLML | final NLML |")
        w("|---|---:|---:|---:|---:|---:|---:|")
        for l in labels("gp/hyper_fit"):
            b = next(iter(series[("gp/hyper_fit", l)].values()))
            ev = b.get("evaluations", float("nan"))
            w("| %s | %d | %s | %d | %s | %.2f | %.2f |" % (l, b.get("n", 0), fmt_ms(b["ms"]), ev, fmt_ms(b["ms"] / ev),
                                                          b.get("start_nlml", float("nan")), b.get("nlml", float("nan"))))
    turns = labels("study/survey_turn")
    if turns:
        w("\n**One survey turn end to end** (`study/survey_turn`: next leg of scenario b, binning, GP update, "
          "grid mean; turn 36 re-estimates the hyperparameters, turn 35 only conditions)\n")
        w("| kernel | turn 35 | turn 36 (refit) | bins | evaluations |")
        w("|---|---:|---:|---:|---:|")
        for k in sorted({l.split("/")[0] for l in turns}):
            b35 = series.get(("study/survey_turn", k + "/turn35"), {}).get(None)
            b36 = series.get(("study/survey_turn", k + "/turn36"), {}).get(None)
            w("| %s | %s | %s | %s | %s |" % (k, fmt_ms(b35["ms"]) if b35 else "–", fmt_ms(b36["ms"]) if b36 else "–",
                                              "%d" % b36["n"] if b36 else "–", "%d" % b36["evaluations"] if b36 else "–"))

    post = series.get(("online/path_posterior", ""), {})
    best_leg = series.get(("online/best_leg", ""), {}).get(None)
    if post or best_leg:
        w("\n**The online survey's work per leg** (`online/*`: scenario b after 24 lawnmower turns, exact GP; "
          "docs/design.md §4.11)\n")
        w("| case | time | detail |")
        w("|---|---:|---|")
        for draws, b in sorted(post.items()):
            w("| joint posterior along the plan's corridor, %d draws | %s | %d bins, %d points |"
              % (draws, fmt_ms(b["ms"]), b.get("n", 0), b.get("points", 0)))
        if best_leg:
            w("| the next leg: best gain per metre | %s | %d candidates |" % (fmt_ms(best_leg["ms"]), best_leg.get("candidates", 0)))

    # Planners and vessel.
    def plan_order(item):  # cost field first, then A* by connectivity and numeric alpha
        (f, l), _ = item
        if f != "plan/astar":
            return (0, 0, 0.0)
        conn, alpha = l.split("/")
        return (1, int(conn[4:]), float(alpha[5:]))

    plan_rows = []
    for (f, l), pts in sorted((i for i in series.items() if i[0][0] in ("plan/astar", "plan/cost_field")), key=plan_order):
        if f in ("plan/astar", "plan/cost_field"):
            b = pts[None]
            plan_rows.append(("A* " + l.replace("/", ", ").replace("alpha", "α = ") if f == "plan/astar" else
                              "cost field (dilation)", b["ms"], b.get("cost", float("nan"))))
    rrt = {}
    for f in ("plan/rrtstar_complexity", "plan/rrtstar_path_length"):
        for n, b in series.get((f, ""), {}).items():
            rrt[(f, n)] = b
    if plan_rows or rrt:
        w("\n**Planners** (256 × 256 synthetic cost field; start (10, 10), goal (246, 246))\n")
        w("| case | time | path cost |")
        w("|---|---:|---:|")
        for label, t, cost in plan_rows:
            w("| %s | %s | %s |" % (label, fmt_ms(t), "%.1f" % cost if cost == cost else "–"))
        for (f, n), b in sorted(rrt.items()):
            w("| RRT* %s objective, %d iterations (α = 0.75) | %s (%s per 1k) | %.1f |"
              % (f.split("_", 1)[1].replace("_", " "), n, fmt_ms(b["ms"]), fmt_ms(b["ms"] * 1000.0 / n),
                 b.get("cost", float("nan"))))
    vessel = [(name, b) for name, b in best.items() if name.startswith("vessel/")]
    if vessel:
        w("\n**Vessel simulator**\n")
        w("| case | time | note |")
        w("|---|---:|---|")
        for name, b in sorted(vessel):
            note = ("%.0f simulated s per wall s" % b["sim_s_per_wall_s"]) if "sim_s_per_wall_s" in b else ""
            w("| %s | %s | %s |" % (name.split("/")[1].replace("_", " "), fmt_ms(b["ms"]), note))

    # The Vecchia GP on raw survey samples (bench/timing/vecchia.cpp).
    vecchia = sorted((l, n, b) for (f, l), pts in series.items() if f == "gp/vecchia" for n, b in pts.items())
    if vecchia:
        w("\n**Vecchia GP on every sonar sample** (m = 30, max-min ordering; 256 m scenario b unless marked scaling: "
          "a 1024 m field generated like b, the first n samples in survey order, \"all\" the whole survey)\n")
        w("| case | n | time | per sample | note |")
        w("|---|---:|---:|---:|---|")
        for l, n, b in vecchia:
            size = b.get("n", n or float("nan"))
            note = "%d evaluations, NLML %.6g → %.6g" % (b["evaluations"], b["start_nlml"], b["nlml"]) if "evaluations" in b else (
                "%d cells" % b["queries"] if "queries" in b else "")
            w("| %s | %d | %s | %.3g µs | %s |" % (l, size, fmt_ms(b["ms"]), 1e3 * b["ms"] / size, note))
    # The speed goals of issue 8.
    goals = []
    chol = gflops("gp/cholesky", "", 4000)
    gemm = gflops("gp/gemm_blas", "", 4000)
    if chol == chol and gemm == gemm:
        goals.append(("Cholesky at n = 4000 ≥ 50 % of the machine's GEMM rate (OpenBLAS)", "%.1f of %.1f GFLOP/s = %.0f %%"
                      % (chol, gemm, 100 * chol / gemm), chol >= 0.5 * gemm))
        # NLML + gradient is n^3 flops of linear algebra (Cholesky n^3/3, inverse 2n^3/3).
        t = ms("gp/nlml_gradient", "matern_add", 4000)
        if t == t:
            limit = 4000.0 ** 3 / (gemm * 1e9) * 1e3
            goals.append(("NLML + gradient, matern_add, n = 4000 ≤ 2 × (n³ at the GEMM rate)",
                          "%s against a limit of %s (%.2f ×)" % (fmt_ms(t), fmt_ms(limit), t / limit), t <= 2 * limit))
    hb = series.get(("gp/hyper_fit", "matern_add"), {})
    if hb:
        b = next(iter(hb.values()))
        goals.append(("re-estimation at n ≈ 1300 (half a 5 m survey) < 2 s, matern_add", "%s at n = %d (%d evaluations)"
                      % (fmt_ms(b["ms"]), b["n"], b["evaluations"]), b["ms"] < 2000))
    for l, n, b in vecchia:
        kind, _, kernel = l.partition("/")
        if kind == "nlml_gradient":
            t = ms("gp/nlml_gradient", kernel, 4000)
            if t == t:
                goals.append(("Vecchia NLML + gradient on the whole 256 m survey (n = %d, m = 30) faster than the exact GP's "
                              "at n = 4000, %s" % (b["n"], kernel), "%s vs %s" % (fmt_ms(b["ms"]), fmt_ms(t)), b["ms"] < t))
        elif kind == "hyper_fit":
            goals.append(("Vecchia re-estimation on the whole 256 m survey < 60 s, %s" % kernel,
                          "%s (%d evaluations)" % (fmt_ms(b["ms"]), b["evaluations"]), b["ms"] < 60000))
        elif kind == "predict_grid":
            goals.append(("Vecchia mean over the 65 536-cell grid < 10 s, %s" % kernel, fmt_ms(b["ms"]), b["ms"] < 10000))
    per_sample = [1e3 * b["ms"] / b["n"] for l, n, b in vecchia
                  if l.startswith("scaling/nlml_gradient/")]
    if len(per_sample) >= 2:
        spread = max(per_sample) / min(per_sample)
        goals.append(("Vecchia NLML + gradient time per sample flat from 10 k to all samples of the 1024 m survey, within 1.5×",
                      "%.3g to %.3g µs per sample (%.2f×)" % (min(per_sample), max(per_sample), spread), spread <= 1.5))
    if args.compare and os.path.exists(args.compare):
        with open(args.compare) as f:
            head = f.readline().rstrip("\n").split(",")
            for line in f:
                row = dict(zip(head, line.rstrip("\n").split(",")))
                if row.get("kernel") == "matern_add" and row.get("task") == "nlml_gradient" and row.get("n") == "2000":
                    r = float(row["ratio_sklearn_over_safepath"])
                    goals.append(("NLML + gradient, matern_add, n = 2000, ≥ 3× faster than scikit-learn",
                                  "%.1f× (%s vs %s)" % (r, fmt_ms(1000 * float(row["safepath_s"])),
                                                        fmt_ms(1000 * float(row["sklearn_s"]))), r >= 3))
    if goals:
        w("\n**Speed goals**\n")
        w("| goal | measured | met |")
        w("|---|---|---|")
        for g, m, ok in goals:
            w("| %s | %s | %s |" % (g, m, "yes" if ok else "**no**"))
    write_atomically(args.table, "\n".join(out) + "\n")

    # Data for gnuplot: one block per series (two blank lines apart), its first
    # line a column header that names it, so `title columnheader(1)` works.
    def blocks(family, with_slope):
        text = []
        for l in labels(family):
            pts = sorted((n, b["ms"]) for n, b in series[(family, l)].items() if n is not None)
            e = exponents.get((family, l), slope(pts, args.fit_from))
            title = "%s (n^{%.2f})" % (l, e) if with_slope and e == e else l
            text.append('"%s" "ms"\n' % title.replace("_", "\\\\_") + "".join("%d %.6g\n" % p for p in pts))
        return "\n\n".join(text)

    d = args.data
    write_atomically(os.path.join(d, "timing_nlml.dat"), blocks("gp/nlml_gradient", True))
    write_atomically(os.path.join(d, "timing_kmatrix.dat"), blocks("gp/kernel_matrix", True))
    rates = []
    for fam, title in [("gp/cholesky", "Cholesky (LAPACK)"), ("gp/cholesky_eigen", "Eigen LLT (1 thread)"),
                       ("gp/gemm_blas", "OpenBLAS GEMM (limit)"), ("gp/gemm_threads", "Eigen GEMM all threads")]:
        pts = [(n, gflops(fam, "", n)) for n in ns(fam)]
        rates.append('"%s" "GFLOPs"\n' % title + "".join("%d %.6g\n" % p for p in pts if p[1] == p[1]))
    write_atomically(os.path.join(d, "timing_rates.dat"), "\n\n".join(rates))
    pred = []
    for fam, k, title in [("gp/predict_exact_mean", "matern_add", "exact mean"),
                          ("gp/predict_lattice_mean", "matern_add", "lattice mean"),
                          ("gp/predict_local_mean", "nn", "local mean (nn, k=10)"),
                          ("gp/predict_exact_mean_var", "matern_add", "exact mean + variance")]:
        pts = sorted((n, b["ms"]) for n, b in series.get((fam, k), {}).items() if n is not None)
        e = slope(pts, args.fit_from)
        pred.append('"%s%s" "ms"\n' % (title, " (n^{%.2f})" % e if e == e else "") + "".join("%d %.6g\n" % p for p in pts))
    write_atomically(os.path.join(d, "timing_predict.dat"), "\n\n".join(pred))
    bars = ['label ms']
    for label, t, _ in plan_rows:
        if label.startswith("A* conn8"):
            bars.append('"A* %s" %.6g' % (label.split(", ")[1], t))
    for (f, n), b in sorted(rrt.items()):
        if n == 1000:
            bars.append('"RRT* 1k it, %s" %.6g' % ("complexity" if "complexity" in f else "length", b["ms"]))
    for name, b in sorted(vessel):
        if name.startswith("vessel/follow_300m"):
            bars.append('"vessel 300 m" %.6g' % b["ms"])
    write_atomically(os.path.join(d, "timing_planners.dat"), "\n".join(bars) + "\n")
    # The Vecchia scaling runs: one block per operation, n and ms per sample.
    scaling = []
    for op, title in (("nlml_gradient", "NLML + gradient"), ("structure", "ordering, neighbours and NLML (fit)")):
        pts = sorted((b["n"], b["ms"]) for l, n, b in vecchia if l.startswith("scaling/%s/" % op))
        if pts:
            scaling.append('"%s" "us_per_sample"\n' % title + "".join("%d %.6g\n" % (m, 1e3 * t / m) for m, t in pts))
    vecchia_dat = os.path.join(d, "timing_vecchia.dat")
    if scaling:
        write_atomically(vecchia_dat, "\n\n".join(scaling))
    elif os.path.exists(vecchia_dat):
        os.remove(vecchia_dat)  # a run without the scaling cases leaves no stale figure data
    return 0


if __name__ == "__main__":
    sys.exit(main())
