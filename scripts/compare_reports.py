#!/usr/bin/env python3
"""Every verdict, ranking and headline number of two reports folders, side by
side: what a change to the method moved (issue 31: a lever that changes
results comes with this table).

  compare_reports.py --before OLD --after NEW --out FILE.md [--label-before T] [--label-after T]

OLD and NEW are reports folders (REPORT.md's tables/ beside data/). Each table
below is read from both; a row is matched by its key columns, and each compared
column is printed with both values when any differs. A table or a row that
only one side has is listed as such, never skipped in silence. The summary
counts, per table, the verdicts (text columns) that stayed the same. Written
under a temporary name, then renamed.
"""
import argparse
import csv
import math
import os
import sys

# table (under tables/), key columns, compared columns. Text columns are
# verdicts or rankings (same or not); numeric ones are headline numbers.
TABLES = [
    ("kernel_claims.csv", ["claim"], ["verdict", "found", "seeds_holding", "exception", "margin", "sign_p"]),
    ("kernel_fields.csv", ["claim"], ["verdict", "k", "n", "verdict_strict", "verdict_resolvable", "clusters", "verdict_pooled", "verdict_windows"]),
    ("kernel_ranking.csv", ["scenario", "kernel"], ["rank_mean", "mean_rmse", "final_rmse"]),
    ("regret_claims.csv", ["claim"], ["verdict", "found", "seeds_holding", "margin", "sign_p"]),
    ("regret_fields.csv", ["claim"], ["verdict", "k", "n", "verdict_strict", "verdict_resolvable", "clusters", "verdict_pooled", "verdict_windows"]),
    ("path_claims.csv", ["claim"], ["verdict", "found", "seeds_holding", "exception", "margin", "sign_p"]),
    ("path_fields.csv", ["claim"], ["verdict", "k", "n", "verdict_strict", "verdict_resolvable", "clusters", "verdict_pooled", "verdict_windows"]),
    ("sensitivity_claims.csv", ["vessel_length_m", "switch_distance_m", "dilation_m", "claim"],
     ["verdict", "seeds_holding", "found"]),
    ("nn_sensitivity.csv", ["variant"], ["k3_verdict", "k3_found", "seeds_holding"]),
    ("kernel_fields_readings.csv", ["claim", "reading"], ["verdict", "found"]),
    ("nn_fields_readings.csv", ["claim", "reading"], ["verdict", "found"]),
    ("path_fields_readings.csv", ["claim", "reading"], ["verdict", "found"]),
    ("regret_fields_readings.csv", ["claim", "reading"], ["verdict", "found"]),
]
# Markdown tables whose bold lines and table rows are the headline verdicts
# and numbers (compared line by line, in order).
HEADLINES = ["vecchia.md", "survey_study.md", "kernel_regret.md", "paths.md"]


def fail(where, field, expected):
    sys.exit(f"compare_reports: error: {where}: {field}: expected {expected}")


def read_table(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def is_number(text):
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False


def same(a, b):
    """Equal text, or numbers equal to 4 significant digits (the tables' own precision)."""
    if a == b:
        return True
    if is_number(a) and is_number(b):
        x, y = float(a), float(b)
        return abs(x - y) <= 5e-5 * max(abs(x), abs(y))
    return False


def compare_table(name, keys, columns, before_dir, after_dir):
    paths = [os.path.join(d, "tables", name) for d in (before_dir, after_dir)]
    present = [os.path.isfile(p) for p in paths]
    if not any(present):
        return [f"- `{name}`: in neither folder"], 0, 0
    if not all(present):
        return [f"- `{name}`: only in the {'after' if present[1] else 'before'} folder"], 0, 0
    sides = []
    for p in paths:
        rows = read_table(p)
        if rows and any(c not in rows[0] for c in keys):
            fail(p, "columns", ", ".join(keys))
        sides.append({tuple(r[k] for k in keys): r for r in rows})
    lines, verdicts, kept = [], 0, 0
    changed = []
    for key in sorted(set(sides[0]) | set(sides[1])):
        if key not in sides[0] or key not in sides[1]:
            changed.append(f"| {' / '.join(key)} | (row) | {'–' if key not in sides[0] else 'present'} | "
                           f"{'–' if key not in sides[1] else 'present'} |")
            continue
        for c in columns:
            a, b = sides[0][key].get(c, ""), sides[1][key].get(c, "")
            if not is_number(a) or not is_number(b):
                verdicts += 1
                kept += a == b
            if not same(a, b):
                changed.append(f"| {' / '.join(key)} | {c} | {a} | {b} |")
    lines.append(f"**`{name}`**: {kept} of {verdicts} verdicts and texts the same; "
                 f"{len(changed)} cells differ.")
    if changed:
        lines += ["", f"| {' / '.join(keys)} | column | before | after |", "|---|---|---|---|"] + changed
    return lines, verdicts, kept


def headlines(name, before_dir, after_dir):
    texts = []
    for d in (before_dir, after_dir):
        p = os.path.join(d, "tables", name)
        if not os.path.isfile(p):
            return [f"- `{name}`: not in {d}"]
        with open(p) as f:
            texts.append([line.strip() for line in f if line.lstrip().startswith(("**", "|"))
                          and not line.lstrip().startswith("|---")])
    pairs = [(texts[0][i] if i < len(texts[0]) else "–", texts[1][i] if i < len(texts[1]) else "–")
             for i in range(max(len(texts[0]), len(texts[1])))]
    moved = [(a, b) for a, b in pairs if a != b]
    if not moved:
        return [f"**`{name}`**: its {len(pairs)} headline lines and table rows are the same."]
    out = [f"**`{name}`**: {len(moved)} of its {len(pairs)} headline lines and table rows differ, before then after:", ""]
    for a, b in moved:
        out += [f"- before: {a}", f"- after: {b}"]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--before", required=True, help="reports folder before the change")
    ap.add_argument("--after", required=True, help="reports folder after it")
    ap.add_argument("--label-before", help="what the before folder is (default: its path)")
    ap.add_argument("--label-after", help="what the after folder is (default: its path)")
    ap.add_argument("--out", required=True, help="markdown file to write")
    a = ap.parse_args()
    for d in (a.before, a.after):
        if not os.path.isdir(os.path.join(d, "tables")):
            fail(d, "tables/", "a reports folder (with tables/)")
    md = [f"Before: {a.label_before or a.before}. After: {a.label_after or a.after}. Numbers that agree to "
          "4 significant digits count as the same.", ""]
    total = total_kept = 0
    for name, keys, columns in TABLES:
        lines, n, k = compare_table(name, keys, columns, a.before, a.after)
        md += lines + [""]
        total += n
        total_kept += k
    for name in HEADLINES:
        md += headlines(name, a.before, a.after) + [""]
    md.insert(2, f"**{total_kept} of {total} verdicts, rankings and claim texts are the same.**")
    md.insert(3, "")
    tmp = f"{a.out}.tmp.{os.getpid()}"
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(tmp, "w") as f:
        f.write("\n".join(md).rstrip() + "\n")
    os.replace(tmp, a.out)
    print(f"compare_reports: {a.out}: {total_kept} of {total} the same", file=sys.stderr)


if __name__ == "__main__":
    main()
