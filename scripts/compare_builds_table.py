#!/usr/bin/python3
"""Turns Google Benchmark's compare.py difference report (its -d JSON) of two
timing runs into the build comparison table: per benchmark the median real
time of each side, the change of B against A, and compare.py's two-sided
Mann-Whitney U p-values (real and CPU time).

    /usr/bin/python3 scripts/compare_builds_table.py --diff diff.json \
        --a a.json --b b.json --table reports/tables/compare_builds.md \
        --csv reports/tables/compare_builds.csv

    /usr/bin/python3 scripts/compare_builds_table.py --merge OUT.json RUN1.json RUN2.json ...

--merge joins single-repetition runs of one build (scripts/compare-builds runs
the two builds in turns) into one JSON whose repetitions compare.py tests.
--a and --b are the two Google Benchmark JSONs compare.py read (for their
context: build type, commit, flags). A difference counts as significant when
the real-time p-value is below --alpha and both sides ran at least
--min-repetitions times (compare.py's own threshold, 9); otherwise the verdict
says why not. Files are written to a temporary name and renamed.
"""
import argparse
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_write import write_atomically  # noqa: E402
from timing_table import UNIT, fmt_ms  # noqa: E402

CSV_HEADER = ("benchmark,a_median_ms,b_median_ms,change_pct,p_real,p_cpu,repetitions_a,repetitions_b,verdict")


def fail(where, field, expected):
    print("compare_builds_table: %s: %s: expected %s" % (where, field, expected), file=sys.stderr)
    sys.exit(2)


def read_json(path, what):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(path, "file", "a readable %s (%s)" % (what, e))


def context_of(path):
    doc = read_json(path, "Google Benchmark JSON")
    if not isinstance(doc, dict) or "context" not in doc or "benchmarks" not in doc:
        fail(path, "benchmarks/context", "a Google Benchmark JSON (--benchmark_out)")
    return doc["context"]


def merge(out, runs):
    """One build's runs, each with one repetition per case, as one JSON of
    len(runs) repetitions; the context is the first run's."""
    if not runs:
        fail("--merge", "runs", "at least one Google Benchmark JSON to merge")
    context, benchmarks = None, []
    for i, path in enumerate(runs):
        doc = read_json(path, "Google Benchmark JSON")
        if not isinstance(doc, dict) or "context" not in doc or "benchmarks" not in doc:
            fail(path, "benchmarks/context", "a Google Benchmark JSON (--benchmark_out)")
        context = context or doc["context"]
        for b in doc["benchmarks"]:
            if b.get("run_type", "iteration") == "iteration":
                benchmarks.append(dict(b, repetitions=len(runs), repetition_index=i))
    write_atomically(out, json.dumps({"context": context, "benchmarks": benchmarks}, indent=1) + "\n")
    return 0


def describe(label, path, c):
    commit = c.get("safepath_git_commit", "?")[:12] + (" (dirty tree)" if c.get("safepath_git_dirty") == "true" else "")
    return "**%s** = `%s`: %s build, commit `%s`, flags `%s`, run %s" % (
        label, path, c.get("safepath_build_type", "?"), commit, c.get("safepath_cxx_flags", "?").strip(),
        c.get("date", "?"))


def rows_of(diff, path, alpha, min_reps):
    if not isinstance(diff, list):
        fail(path, "top level", "compare.py's difference report (a list; compare.py -d FILE)")
    rows, geomean = [], None
    for i, entry in enumerate(diff):
        if not isinstance(entry, dict) or "name" not in entry or "measurements" not in entry:
            fail(path, "entry %d" % (i + 1), "name and measurements (compare.py -d FILE)")
        if entry["name"] == "OVERALL_GEOMEAN":
            geomean = entry
            continue
        if entry.get("run_type", "iteration") != "iteration" or not entry["measurements"]:
            continue  # mean/median/stddev aggregates: the medians are taken here from the repetitions
        scale = UNIT.get(entry.get("time_unit", "ns"))
        if scale is None:
            fail(path, "entry '%s' time_unit" % entry["name"], "one of %s" % ", ".join(UNIT))
        try:
            a = statistics.median(m["real_time"] for m in entry["measurements"]) * scale
            b = statistics.median(m["real_time_other"] for m in entry["measurements"]) * scale
        except (KeyError, TypeError):
            fail(path, "entry '%s' measurements" % entry["name"], "real_time and real_time_other numbers")
        u = entry.get("utest") or {}
        p_real, p_cpu = u.get("time_pvalue"), u.get("cpu_pvalue")
        reps = (u.get("nr_of_repetitions", len(entry["measurements"])),
                u.get("nr_of_repetitions_other", len(entry["measurements"])))
        if p_real is None:
            verdict = "no U test (fewer than 2 repetitions)"
        elif min(reps) < min_reps:
            verdict = "too few repetitions (< %d)" % min_reps
        elif p_real >= alpha:
            verdict = "no significant difference"
        else:
            verdict = "B faster" if b < a else "B slower"
        name = entry["name"][:-len("/real_time")] if entry["name"].endswith("/real_time") else entry["name"]
        rows.append((name, a, b, (b / a - 1) * 100 if a > 0 else float("nan"), p_real, p_cpu, reps, verdict))
    return rows, geomean


def fmt_p(p):
    return "–" if p is None else ("%.4f" % p if p >= 1e-4 else "%.1e" % p)


def main():
    if len(sys.argv) > 2 and sys.argv[1] == "--merge":
        return merge(sys.argv[2], sys.argv[3:])
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--diff", required=True, help="compare.py's difference report (compare.py -d FILE ...)")
    ap.add_argument("--a", required=True, help="baseline Google Benchmark JSON (A)")
    ap.add_argument("--b", required=True, help="contender Google Benchmark JSON (B)")
    ap.add_argument("--a-label", default="", help="what A is (default: the --a path)")
    ap.add_argument("--b-label", default="", help="what B is (default: the --b path)")
    ap.add_argument("--table", required=True, help="markdown table to write")
    ap.add_argument("--csv", required=True, help="CSV to write")
    ap.add_argument("--alpha", type=float, default=0.05, help="significance level (default: %(default)s)")
    ap.add_argument("--min-repetitions", type=int, default=9, help="repetitions each side needs (default: %(default)s)")
    args = ap.parse_args()
    if not 0 < args.alpha < 1:
        fail("--alpha", "'%s'" % args.alpha, "a level in (0, 1)")
    if args.min_repetitions < 2:
        fail("--min-repetitions", "'%d'" % args.min_repetitions, "a whole number >= 2")

    ca, cb = context_of(args.a), context_of(args.b)
    rows, geomean = rows_of(read_json(args.diff, "compare.py difference report"), args.diff, args.alpha,
                            args.min_repetitions)
    if not rows:
        fail(args.diff, "benchmarks", "at least one benchmark present in both JSONs")

    out = []
    w = out.append
    w("Build comparison with Google Benchmark's `compare.py` (Mann–Whitney U test, two-sided). "
      "A = baseline, B = contender:\n")
    w("- " + describe("A", args.a_label or args.a, ca))
    w("- " + describe("B", args.b_label or args.b, cb))
    w("\nTimes are the median real time of each side's repetitions; change = B / A − 1. A verdict needs "
      "p(real) < %g and at least %d repetitions a side (compare.py's own threshold).\n" % (args.alpha, args.min_repetitions))
    w("| benchmark | A | B | change | p (real) | p (CPU) | repetitions | verdict |")
    w("|---|---:|---:|---:|---:|---:|---:|---|")
    csv = [CSV_HEADER]
    for name, a, b, change, p_real, p_cpu, reps, verdict in rows:
        w("| `%s` | %s | %s | %+.1f %% | %s | %s | %d / %d | %s |"
          % (name, fmt_ms(a), fmt_ms(b), change, fmt_p(p_real), fmt_p(p_cpu), reps[0], reps[1], verdict))
        csv.append(",".join([name, repr(a), repr(b), repr(change), "" if p_real is None else repr(p_real),
                             "" if p_cpu is None else repr(p_cpu), str(reps[0]), str(reps[1]), verdict]))
    if geomean and geomean.get("measurements"):
        m = geomean["measurements"][0]
        if m.get("real_time"):
            w("\nGeometric mean over every benchmark (compare.py): B / A − 1 = %+.1f %% (real time)."
              % ((m["real_time_other"] / m["real_time"] - 1) * 100))
    write_atomically(args.table, "\n".join(out) + "\n")
    write_atomically(args.csv, "\n".join(csv) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
