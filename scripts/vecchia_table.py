#!/usr/bin/env python3
"""The kernel study beyond the 5 m bins (docs/design.md §4.10): the paper's
exact GP on binned data beside Vecchia runs of the same survey (1 m bins,
every sample), per scenario and kernel.

  vecchia_table.py --exact reports/data --method "vecchia_bin1|Vecchia, 1 m bins|reports/data/vecchia_bin1" \
      --method "vecchia_raw|Vecchia, every sample|reports/data/vecchia_raw" \
      --rmse reports/data/vecchia_rmse.csv --cost reports/data/vecchia_cost.csv --table reports/tables/vecchia.md

A method is ID|LABEL|DIR: the CSVs name it by ID, the table by LABEL; the
verdicts compare the last --method with the exact GP. Each
DIR holds a kernel_rmse run (kernel_rmse.csv, kernel_rmse_timing.csv).
Only the seeds of the first --method enter, for every method alike.
A --sensitivity is ID|LABEL|DIR|OF: a rerun of method OF on some of its pairs
with one setting changed (LABEL says which); the table then shows, per pair it
holds, both runs' final and mean RMSE and GP seconds, and whether each verdict
against the exact GP comes out the same. Writes a
long CSV of RMSE vs turn (for scripts/plot_vecchia_rmse.gp), a CSV of final
RMSE against GP seconds per unit (scripts/plot_vecchia_cost.gp) and a
markdown table with the verdicts; each file under a temporary name, then
renamed.
"""
import argparse
import csv
import math
import os
import statistics
import sys

EXACT = "exact_bin5"


def fail(where, field, expected):
    sys.exit(f"vecchia_table: error: {where}: {field}: expected {expected}")


def read_rows(path):
    if not os.path.isfile(path):
        fail(path, "file", "a kernel_rmse output (run the study first)")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load(directory, seeds):
    """{(scenario, kernel): {turn: (mean rmse, n_obs)}}, seconds per unit and the seeds."""
    rmse, seconds, found = {}, {}, set()
    for r in read_rows(os.path.join(directory, "kernel_rmse.csv")):
        found.add(r["seed"])
        if seeds and r["seed"] not in seeds:
            continue
        rmse.setdefault((r["scenario"], r["kernel"]), {}).setdefault(int(r["turn"]), []).append(
            (float(r["rmse"]), int(r["n_obs"])))
    for r in read_rows(os.path.join(directory, "kernel_rmse_timing.csv")):
        if seeds and r["seed"] not in seeds:
            continue
        seconds.setdefault((r["scenario"], r["kernel"]), []).append(
            (int(r["turn"]), r["seed"], float(r["fit_s"]) + float(r["predict_s"])))
    means = {k: {t: (statistics.fmean(v[0] for v in vs), vs[0][1]) for t, vs in turns.items()} for k, turns in rmse.items()}
    return means, seconds, found


def gp_seconds(rows, last):
    """Mean over seeds of the GP seconds summed over the recorded turns up to `last`."""
    per_seed = {}
    for turn, seed, secs in rows:
        if turn <= last:
            per_seed[seed] = per_seed.get(seed, 0.0) + secs
    return statistics.fmean(per_seed.values()) if per_seed else math.nan


def atomic_write(path, text):
    tmp = f"{path}.tmp.{os.getpid()}"
    with open(tmp, "w", newline="") as f:
        f.write(text)
    os.replace(tmp, path)


def ranking(curves, kernels, scenario):
    """Kernels by mean RMSE over the turns every method recorded, best first."""
    return sorted(kernels, key=lambda k: curves[k])


def sensitivity_section(spec, labels, seeds, data, final):
    """Markdown lines: method OF beside its rerun with one setting changed."""
    parts = spec.split("|")
    if len(parts) != 4 or not parts[0].isidentifier() or parts[3] not in labels or parts[3] == EXACT:
        fail("--sensitivity", spec, "ID|LABEL|DIR|OF (OF one of the --method IDs: " +
             ", ".join(m for m in labels if m != EXACT) + ")")
    sid, label, directory, of = parts
    curves, seconds, _ = load(directory, seeds)
    pairs = sorted(p for p in curves if (p[0], p[1], of) in final)
    if not pairs:
        fail(directory, "scenario, kernel pairs", f"some in common with {of}")
    md = [f"**Sensitivity: {labels[of]}, {label}** (seeds: {', '.join(sorted(seeds, key=int))}). The same runs "
          "with that one setting changed, on the pairs below; the verdicts are those of the table above against "
          f"{labels[EXACT]}.", "",
          f"| scenario | kernel | final RMSE, {labels[of]} | final RMSE, {label} | mean RMSE, {labels[of]} | "
          f"mean RMSE, {label} | GP s, {labels[of]} | GP s, {label} | beats exact at the end, both | "
          "lower over the survey, both |", "|---" * 10 + "|"]
    same_final = same_area = 0
    for s, k in pairs:
        runs = {m: data[m][0][(s, k)] for m in (EXACT, of)}
        runs[sid] = curves[(s, k)]
        common = sorted(set.intersection(*(set(c) for c in runs.values())))
        last = common[-1]
        fin = {m: c[last][0] for m, c in runs.items()}
        mean = {m: statistics.fmean(c[t][0] for t in common) for m, c in runs.items()}
        c1, c2 = gp_seconds(data[of][1].get((s, k), []), last), gp_seconds(seconds.get((s, k), []), last)
        sf = (fin[of] < fin[EXACT]) == (fin[sid] < fin[EXACT])
        sa = (mean[of] < mean[EXACT]) == (mean[sid] < mean[EXACT])
        same_final += sf
        same_area += sa
        md.append(f"| {s} | {k} | {fin[of]:.4g} | {fin[sid]:.4g} | {mean[of]:.4g} | {mean[sid]:.4g} | "
                  f"{c1:.1f} | {c2:.1f} | {'same' if sf else 'differs'} | {'same' if sa else 'differs'} |")
    md += ["", f"Of {len(pairs)} pairs, the final-turn verdict is the same in {same_final} and the whole-survey "
           f"verdict in {same_area}."]
    return md


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exact", required=True, help="folder of the paper's kernel study (exact GP on bins)")
    ap.add_argument("--exact-label", default="exact GP, 5 m bins", help="its name in the table")
    ap.add_argument("--method", action="append", required=True, help="ID|LABEL|DIR of a Vecchia kernel study")
    ap.add_argument("--sensitivity", action="append", default=[],
                    help="ID|LABEL|DIR|OF: method OF rerun with one setting changed, on some of its pairs")
    ap.add_argument("--rmse", required=True)
    ap.add_argument("--cost", required=True)
    ap.add_argument("--table", required=True)
    a = ap.parse_args()

    methods, labels = [], {EXACT: a.exact_label}
    for m in a.method:
        parts = m.split("|")
        if len(parts) != 3 or not parts[0].isidentifier():
            fail("--method", m, "ID|LABEL|DIR (ID a plain word)")
        if parts[0] in labels:
            fail("--method", m, "an ID other than " + ", ".join(labels))
        labels[parts[0]] = parts[1]
        methods.append((parts[0], parts[2]))
    _, _, seeds = load(methods[0][1], None)
    data = {EXACT: load(a.exact, seeds)[:2]}
    for label, directory in methods:
        data[label] = load(directory, seeds)[:2]
    order = [EXACT] + [m[0] for m in methods]
    pairs = sorted(set.intersection(*(set(data[m][0]) for m in order)))
    if not pairs:
        fail(a.exact, "scenario, kernel pairs", "some in common with every --method")

    rmse_lines = ["scenario,kernel,method,turn,n_obs,rmse"]
    cost_lines = ["scenario,kernel,method,final_turn,final_n_obs,final_rmse,gp_seconds"]
    final, area, cost = {}, {}, {}
    for s, k in pairs:
        common = sorted(set.intersection(*(set(data[m][0][(s, k)]) for m in order)))
        for m in order:
            curve = data[m][0][(s, k)]
            for t in sorted(curve):
                rmse_lines.append(f"{s},{k},{m},{t},{curve[t][1]},{curve[t][0]!r}")
            last = common[-1]  # the last turn every method recorded
            final[(s, k, m)] = curve[last][0]
            area[(s, k, m)] = statistics.fmean(curve[t][0] for t in common)
            cost[(s, k, m)] = gp_seconds(data[m][1].get((s, k), []), last)
            cost_lines.append(f"{s},{k},{m},{last},{curve[last][1]},{curve[last][0]!r},{cost[(s, k, m)]!r}")

    raw = order[-1]
    md = [f"Seeds: {', '.join(sorted(seeds, key=int))} (every method on the same survey). Final RMSE is at the last "
          "turn every method recorded; \"mean\" is the mean RMSE over the turns every method recorded, the ranking's measure (as the paper's "
          "area under the RMSE curve). GP seconds: hyperparameter estimation, conditioning and prediction summed over "
          "the turns each study updated its model on, up to that final turn, the mean over seeds.", ""]
    md.append("| scenario | kernel | " + " | ".join(f"final RMSE, {labels[m]}" for m in order) +
              f" | {labels[raw]} / exact | " + " | ".join(f"GP s, {labels[m]}" for m in order) + " |")
    md.append("|---" * (2 + 2 * len(order) + 1) + "|")
    wins, ratios = 0, []
    for s, k in pairs:
        ratio = final[(s, k, raw)] / final[(s, k, EXACT)]
        ratios.append(ratio)
        wins += ratio < 1
        md.append(f"| {s} | {k} | " + " | ".join(f"{final[(s, k, m)]:.4g}" for m in order) + f" | {ratio:.3g} | " +
                  " | ".join(f"{cost[(s, k, m)]:.1f}" for m in order) + " |")
    md += ["", f"**{labels[raw]} beats {labels[EXACT]} at the final turn in {wins} of {len(pairs)} scenario-kernel pairs** "
           f"(median ratio of final RMSEs {statistics.median(ratios):.3g}, seeds: {len(seeds)}). Over the whole survey "
           f"(mean RMSE over the common turns) it is lower in "
           f"{sum(area[(s, k, raw)] < area[(s, k, EXACT)] for s, k in pairs)} of {len(pairs)} pairs.", ""]

    md.append("| scenario | " + " | ".join(f"ranking, {labels[m]}" for m in order) + " | same ranking | same best |")
    md.append("|---" * (1 + len(order) + 2) + "|")
    same_best = same_rank = 0
    scenarios = sorted({s for s, _ in pairs})
    for s in scenarios:
        kernels = [k for ss, k in pairs if ss == s]
        ranks = {m: ranking({k: area[(s, k, m)] for k in kernels}, kernels, s) for m in order}
        sr, sb = ranks[raw] == ranks[EXACT], ranks[raw][0] == ranks[EXACT][0]
        same_rank += sr
        same_best += sb
        md.append(f"| {s} | " + " | ".join(" > ".join(ranks[m]) for m in order) +
                  f" | {'yes' if sr else 'no'} | {'yes' if sb else 'no'} |")
    md += ["", f"The kernel ranking by mean RMSE (best first) is the same for {labels[raw]} as for {labels[EXACT]} in "
           f"{same_rank} of {len(scenarios)} scenarios; the best kernel is the same in {same_best} of {len(scenarios)}."]

    for spec in a.sensitivity:
        md += [""] + sensitivity_section(spec, labels, seeds, data, final)

    for path, text in ((a.rmse, "\n".join(rmse_lines) + "\n"), (a.cost, "\n".join(cost_lines) + "\n"),
                       (a.table, "\n".join(md) + "\n")):
        os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
        atomic_write(path, text)
    print(f"vecchia_table: {a.rmse}, {a.cost}, {a.table}", file=sys.stderr)


if __name__ == "__main__":
    main()
