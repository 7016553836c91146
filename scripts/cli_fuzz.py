#!/usr/bin/env python3
"""The command-line fuzzer (docs/design.md §5, The command-line fuzzer; issue 32).

Runs every driver in BUILD/bench with flags drawn from its own --help (names,
types, ranges, choices, lists) and with hostile values (signs, huge, zero,
NaN, empty, duplicates, unknown items, long strings), each run in a scratch
folder of its own with a time limit. A run passes if it
  - ends in exit 0, exit 2 with one error line ("<program>: error: ..." as the
    last line of stderr, the only one with ": error: "), or an exit 1 that
    the driver's --help documents (plan's "no path", --check, --check-units);
  - neither crashes (a signal) nor outlasts the time limit;
  - leaves no NaN or Inf in any CSV it wrote, except the cells the design
    documents as "no value" (a row whose status says why, a standard
    deviation of one seed, a regret mean over no safe plan: NAN_ALLOWED).
Anything else is a finding: printed with the command that reproduces it,
appended to OUT/findings.txt, and the exit status is 1.

  scripts/cli_fuzz.py --build build [--seconds 120] [--seed 1] [--timeout 60] [--out DIR]

Only the standard library. The figures (runs, drivers, flags covered, exit
statuses) are printed at the end and written to OUT/summary.json.
"""
import argparse
import csv
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

DRIVERS = ["follow", "gp_fit", "kernel_rmse", "make_scenarios", "manifest", "nn_sensitivity", "ompl_log",
           "path_study", "plan", "report", "survey", "survey_study", "turning_circle", "vecchia_convergence"]

# Flags every run of a driver gets first, to keep it cheap and inside its
# scratch folder ({f} = the fixtures, {o} = the run's own folder). A fuzzed
# flag given later overrides one of these only if not in PINNED.
BASE = {
    "follow": "--path {f}/path.csv --out {o}/t.csv --metrics {o}/m.csv",
    "gp_fit": "--train {f}/train.csv --query {f}/query.csv --out {o}/fit --kernel se",
    "kernel_rmse": "--scenarios {f}/ok.asc --kernels se --seeds 1 --turns 1 --no-regret --jobs 1 --gp-threads 1 "
                   "--out {o}/data --tables {o}/tables",
    "make_scenarios": "--out {o}/scen --scenarios a --size 16",
    "manifest": "--out {o}/m.json --scenarios {f}/ok.asc --seeds 1",
    "nn_sensitivity": "--main {f}/kernel_rmse.csv --variant v={f}/kernel_rmse.csv --tables {o}/tables",
    "ompl_log": "--data {f}/paths --out {o}/ompl",
    "path_study": "--scenarios {f}/ok.asc --planners astar --alphas 1 --seeds 1 --no-sensitivity --jobs 1 "
                  "--gp-threads 1 --bin 10 --out {o}/data --tables {o}/tables",
    "plan": "--field {f}/ok.asc --out {o}/p.csv",
    "report": "--out {o}/reports",
    "survey": "--scenarios {f}/ok.asc --out {o}/survey",
    "survey_study": "--scenarios {f}/ok.asc --seeds 1 --strategies lawnmower,path_aware --bin 10 --draws 8 "
                    "--budget-fraction 0.1 --jobs 1 --gp-threads 1 --out {o}/data --tables {o}/tables",
    "turning_circle": "--out {o}/tc.csv",
    "vecchia_convergence": "--scenario {f}/ok.asc --kernels se --neighbours 3 --threads 1 --bin 10 "
                           "--out {o}/data --tables {o}/tables",
}
# Never fuzzed: where a run writes or reads its fixtures (a hostile value
# could point outside the scratch folder), and nothing else.
PINNED = {"--out", "--tables", "--metrics", "--source", "--data", "--main", "--train", "--path", "--field",
          "--scenario-dir", "--units-record", "--manifest", "--real-sources", "--help", "-h", "--help-all"}
# Flags whose valid values cost time: only small valid values are drawn (a
# hostile value is still any of the ones the rules refuse).
SMALL = {
    "--turns": ["0", "1", "2"] , "--iterations": ["1", "50", "200"], "--regret-iterations": ["1", "50"],
    "--jobs": ["1", "2"], "--size": ["8", "16", "32"], "--realisations": ["1", "2", "1-2", "1,3"],
    "--neighbours": ["1", "3", "5", "3,5"], "--time-repeats": ["0", "1", "2"], "--time-limit": ["0", "5", "30"],
    "--dt": ["0.05", "0.02"], "--eval-every": ["1", "2"], "--seeds": ["1", "2", "1,2"], "--seed": ["1", "2", "7"],
    "--scenarios": None, "--scenario": None, "--kernels": ["se", "nn", "se,nn", "matern3"],
    "--kernel": ["se", "matern3", "scale(se)"], "--snapshot-kernels": ["se", "nn"], "--planners": ["astar", "rrtstar"],
    "--planner": ["astar", "rrtstar", "informed_rrtstar"], "--regret-planners": ["astar"],
    "--lane-spacing": ["5", "10", "20"], "--bin": ["5", "10", "20"], "--gp-threads": ["0", "1"], "--threads": ["0", "1"],
    "--sensitivity-lengths": ["12", "24"], "--sensitivity-switches": ["0", "5"], "--sensitivity-dilations": ["0", "5"],
    "--regret-turns": ["1", "1,2"], "--alphas": ["0", "1", "0,1"], "--regret-alphas": ["0", "1"],
    "--speed": ["0", "2", "5"], "--length": ["6", "24", "60"], "--vessel-length": ["12", "24"], "--snapshot-turn": ["1", "2"],
    "--min-range": ["0", "2"], "--max-range": ["20", "50"], "--range": ["10", "60"], "--goal-radius": ["2", "5"],
    "--sample-interval": ["0.5", "1"], "--max-factor": ["0", "3"], "--local-k": ["0", "3"],
}
SCENARIO_VALUES = ["{f}/ok.asc", "{f}/ok.json", "a", "b", "{f}/nope.asc"]
HOSTILE = ["-1", "-0", "+1", "0", "1.5", "010", "0x10", "18446744073709551615", "18446744073709551616",
           "99999999999999999999999", "1e400", "-1e400", "1e308", "nan", "NaN", "inf", "-inf", "", " ", "x",
           "bogus", "1,1", "a,a", ",", "1,,2", "1,", "é", "x" * 5000, "--", "-", "1e-400", "0.0", "1,2,1",
           "se,se", "astar,astar", "-5,3", "9-3"]
# Exit 1 is allowed where --help documents it: in the description (plan's
# "1 no path found"), or for one flag (--check, --check-units), then only
# when that flag was given.
DOCUMENTED_EXIT_1 = re.compile(r"exit 1|1 no path")


def documented_exit_1(text):
    """'*' if the driver's description documents exit 1, else the flags whose help does."""
    flags, current = set(), None
    for line in text.splitlines():
        m = re.match(r"^  (?:-\w,)?(--[\w-]+)", line)
        if m:
            current = m.group(1)
        elif not line.startswith("  "):
            current = None
        if DOCUMENTED_EXIT_1.search(line):
            flags.add(current or "*")
    return flags

# The cells the design documents as "no value" (docs/design.md §5): a NaN is
# allowed in a column when the row's own columns say why.
def nan_allowed(header, row, column, args):
    cells = dict(zip(header, row))
    if column.endswith("_truth") and "planner_cost" in header and "--truth" not in args:
        return True  # plan's metrics without --truth: nothing to score on
    status = cells.get("status")
    if status is not None and status not in ("solved", "reached", "captured"):
        return True  # plan's or a study's unsolved row: the status names the reason
    if column.endswith("_sd") and cells.get("n_seeds") == "1":
        return True  # a standard deviation of one seed
    if cells.get("safety") in ("unsolved", "no_oracle"):
        return True
    if cells.get("safety") in ("margin", "unsafe") and column in ("cost", "relative_regret", "regret"):
        return True  # safety first: a plan through the dilated truth's obstacles costs inf (design §4.8)
    holding = cells.get("seeds_holding", "")
    if column.startswith("margin_") and (holding.endswith(" of 0") or cells.get("n_seeds") == "0" or
                                         (column == "margin_sd" and holding.endswith(" of 1"))):
        return True  # a claim tested on no seed (nn_sensitivity.csv, path_sensitivity), or an sd of one
    if column.startswith("regret") and cells.get("n_plans_safe") == "0":
        return True
    if column == "median_safe_relative_regret" and cells.get("safe") == "0":
        return True  # the query tables and regret_risk.csv: no safe plan, no median of their regrets
    # survey_study.csv (study/schema/survey_study.hpp): the rule is not read
    # without data (leg 0), and the straight baseline has no model or survey.
    if column in ("crossing_probability", "path_crossing_probability", "relative_spread") and (
            cells.get("legs") == "0" or cells.get("strategy") == "straight"):
        return True
    if column in ("rmse", "corridor_sensed") and cells.get("strategy") == "straight" and "legs" in cells:
        return True
    return False


def parse_help(text):
    """The options of a CLI11 --help: name -> {type, desc, default, list, choices}."""
    options = {}
    for line in text.splitlines():
        m = re.match(r"^  (?:-\w,)?(--[\w-]+)(.*)$", line)
        if not m:
            continue
        name, rest = m.group(1), m.group(2)
        spec = re.split(r"\s{2,}", rest.strip(), maxsplit=1)[0] if rest.startswith(" ") and not rest.startswith("  ") else ""
        opt = {"type": None, "desc": "", "default": None, "list": False, "choices": None, "required": False}
        if spec:
            if spec.endswith(" REQUIRED"):
                opt["required"], spec = True, spec[: -len(" REQUIRED")]
            if spec.endswith(" ..."):
                opt["list"], spec = True, spec[:-4]
            d = re.search(r"(?<![<>])=(?! )([^=]*)$", spec)
            if d:
                opt["default"], spec = d.group(1), spec[: d.start()]
            opt["type"], _, opt["desc"] = spec.partition(":")
            c = re.search(r"one of (.*)$", opt["desc"])
            if c:
                opt["choices"] = [x.strip() for x in c.group(1).split(",")]
        options[name] = opt
    return options


def number_range(desc):
    """(lo, lo_open, hi, hi_open) from 'a number > 0', 'a whole number in [8, 4096]'."""
    m = re.search(r"(>=|>) (-?[\d.e+]+)", desc)
    if m:
        return float(m.group(2)), m.group(1) == ">", math.inf, False
    m = re.search(r"in ([\[(])(-?[\d.e+]+), (-?[\d.e+]+)([\])])", desc)
    if m:
        return float(m.group(2)), m.group(1) == "(", float(m.group(3)), m.group(4) == ")"
    return None


def valid_value(rng, driver, name, opt):
    if name in SMALL and SMALL[name] is not None:
        return rng.choice(SMALL[name])
    if driver == "make_scenarios" and name == "--scenarios":
        return rng.choice(["a", "ab", "f", "abcdef"])
    if name in ("--scenarios", "--scenario"):
        return rng.choice(SCENARIO_VALUES)
    if opt["choices"]:
        return rng.choice(opt["choices"])
    t = opt["type"]
    r = number_range(opt["desc"]) if opt["desc"] else None
    if t in ("UINT", "INT"):
        lo = int(r[0]) + (1 if r and r[1] else 0) if r else 0
        hi = int(min(r[2], lo + 20)) if r else lo + 20
        return str(rng.randint(lo, max(lo, hi)))
    if t == "FLOAT":
        lo = r[0] if r else 0.0
        hi = r[2] if r and r[2] != math.inf else lo + 10
        v = rng.uniform(lo, hi)
        return repr(round(v, 3)) if v != lo or not (r and r[1]) else repr(hi)
    return opt["default"] if opt["default"] not in (None, "") else "x"


def hostile_value(rng, driver, name, opt):
    v = rng.choice(HOSTILE)
    if opt["list"] and rng.random() < 0.3:  # a duplicate or unknown item beside a valid one
        good = valid_value(rng, driver, name, opt)
        v = rng.choice([good + "," + good, good + ",bogus", good + ",,", good + "," + rng.choice(HOSTILE)])
    return v


def write_fixtures(f, build):
    def grid(n, rows):
        return f"ncols {n}\nnrows {n}\nxllcorner 0\nyllcorner 0\ncellsize 1\n" + rows
    rows = "".join(" ".join("0.1" for _ in range(40)) + "\n" for _ in range(40))
    open(f"{f}/ok.asc", "w").write(grid(40, rows))
    open(f"{f}/ok.json", "w").write(json.dumps({"id": "okj", "grid": "ok.asc"}))
    open(f"{f}/train.csv", "w").write("x,y,value\n1,2,0.5\n3,4,0.25\n5,1,0.75\n7,7,0.1\n")
    open(f"{f}/query.csv", "w").write("x,y\n2,2\n6,6\n")
    open(f"{f}/path.csv", "w").write("x_m,y_m\n5,5\n35,35\n")
    os.makedirs(f"{f}/paths", exist_ok=True)
    open(f"{f}/paths/paths.csv", "w").write(
        "scenario,planner,alpha,seed,phase,length_m,complexity_gp,complexity_truth,cost,mean_c,max_c,status\n"
        "a,astar,0,1,planned,1,1,1,1,1,1,solved\na,astar,0,1,executed,1,1,1,1,1,1,reached\n")
    open(f"{f}/paths/paths_timing.csv", "w").write("scenario,planner,alpha,seed,plan_s,follow_s\na,astar,0,1,0.1,0.1\n")
    # A real (tiny) kernel_rmse.csv for nn_sensitivity, made by the driver itself.
    subprocess.run([f"{build}/bench/kernel_rmse", "--scenarios", f"{f}/ok.asc", "--kernels", "nn", "--turns", "1",
                    "--no-regret", "--jobs", "1", "--out", f"{f}/k", "--tables", f"{f}/k/tables"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=300)
    shutil.copy(f"{f}/k/kernel_rmse.csv", f"{f}/kernel_rmse.csv")


def non_finite_cells(folder, args):
    """(file, line, column, cell) of every NaN/Inf cell not documented as 'no value'."""
    found = []
    for root, dirs, files in os.walk(folder):
        # A unit file is rows of an assembled CSV without its header
        # (core/unit_store.hpp): the assembled CSV, header and all, is read instead.
        dirs[:] = [d for d in dirs if d != "units"]
        for name in files:
            if not name.endswith(".csv"):
                continue
            path = os.path.join(root, name)
            with open(path, newline="", errors="replace") as fh:
                rows = list(csv.reader(fh))
            if not rows:
                continue
            header = rows[0]
            for n, row in enumerate(rows[1:], start=2):
                for col, cell in zip(header, row):
                    if cell.strip().lower().lstrip("+-") in ("nan", "inf", "infinity") and not nan_allowed(header, row, col, args):
                        found.append((path, n, col, cell))
    return found


def judge(program, rc, err, documented_1):
    """What is wrong with a run's ending, or None."""
    if rc is None:
        return "hang (time limit)"
    if rc < 0:
        return f"crash (signal {-rc})"
    if "runtime error:" in err or "Sanitizer" in err:
        return "sanitizer report"
    if rc == 1 and documented_1:
        return None
    if rc == 0:
        return None
    if rc != 2:
        return f"exit {rc} (expected 0, 2 or a documented 1)"
    lines = [l for l in err.splitlines() if l.strip()]
    errors = [l for l in lines if ": error: " in l]
    if len(errors) != 1 or not lines or lines[-1] != errors[0] or not errors[0].startswith(program + ": error: "):
        return "exit 2 without exactly one final '" + program + ": error: ' line"
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--seconds", type=int, default=120)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=60.0, help="per run, s")
    ap.add_argument("--out", default=None, help="folder for findings.txt and summary.json (default BUILD/cli-fuzz)")
    ap.add_argument("--drivers", default=",".join(DRIVERS))
    a = ap.parse_args()
    build = os.path.abspath(a.build)
    out = os.path.abspath(a.out or os.path.join(build, "cli-fuzz"))
    os.makedirs(out, exist_ok=True)
    rng = random.Random(a.seed)
    drivers = a.drivers.split(",")

    helps, documented_1 = {}, {}
    for d in drivers:
        exe = f"{build}/bench/{d}"
        if not os.access(exe, os.X_OK):
            sys.exit(f"cli_fuzz: {exe}: not built (build the drivers first)")
        text = subprocess.run([exe, "--help"], capture_output=True, text=True, timeout=30).stdout
        helps[d] = parse_help(text)
        documented_1[d] = documented_exit_1(text)

    scratch = tempfile.mkdtemp(prefix="safepath-cli-fuzz-")
    fixtures = os.path.join(scratch, "fixtures")
    os.makedirs(fixtures)
    write_fixtures(fixtures, build)

    runs, by_driver, exits, covered, findings = 0, {}, {}, set(), []
    findings_file = open(os.path.join(out, "findings.txt"), "w")
    deadline = time.monotonic() + a.seconds
    try:
        while time.monotonic() < deadline:
            d = rng.choice(drivers)
            options = {n: o for n, o in helps[d].items() if n not in PINNED}
            run_dir = os.path.join(scratch, f"run{runs}")
            os.makedirs(run_dir)
            base = BASE[d].format(f=fixtures, o=run_dir).split()
            chosen = rng.sample(sorted(options), k=min(len(options), rng.randint(1, 4)))
            args = list(base)
            for name in chosen:  # a fuzzed flag replaces its base value (CLI11 refuses a flag given twice)
                if name in args:
                    at = args.index(name)
                    del args[at:at + (2 if at + 1 < len(args) and not args[at + 1].startswith("--") else 1)]
                opt = options[name]
                if opt["type"] is None:  # a switch
                    args.append(name)
                    if rng.random() < 0.1:
                        args.append(name)  # given twice
                    covered.add((d, name))
                    continue
                value = hostile_value(rng, d, name, opt) if rng.random() < 0.5 else valid_value(rng, d, name, opt)
                value = value.format(f=fixtures) if "{f}" in value else value
                args += [name, value]
                covered.add((d, name))
            if rng.random() < 0.05:
                args += ["--no-such-flag", "1"]
            cmd = [f"{build}/bench/{d}"] + args
            t0 = time.monotonic()
            try:
                p = subprocess.run(cmd, cwd=run_dir, capture_output=True, text=True, errors="replace",
                                   timeout=a.timeout, stdin=subprocess.DEVNULL)
                rc, err = p.returncode, p.stderr
            except subprocess.TimeoutExpired as e:
                rc, err = None, (e.stderr or b"").decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
            runs += 1
            by_driver[d] = by_driver.get(d, 0) + 1
            exits[str(rc)] = exits.get(str(rc), 0) + 1
            problem = judge(d, rc, err, "*" in documented_1[d] or any(f in args for f in documented_1[d]))
            if problem is None and rc == 0:
                bad = non_finite_cells(run_dir, args)
                if bad:
                    problem = "non-finite cell %s line %d column %s: %s" % bad[0]
            if problem:
                quoted = " ".join("'" + x.replace("'", "'\\''") + "'" if (not x or re.search(r"[^\w./=,:-]", x)) else x
                                  for x in cmd)
                entry = f"{d}: {problem}\n  command: {quoted}\n  stderr: {err.strip()[-800:]}\n"
                print("FINDING " + entry, file=sys.stderr)
                findings_file.write(entry + "\n")
                findings_file.flush()
                findings.append(entry)
            else:
                shutil.rmtree(run_dir, ignore_errors=True)
            _ = time.monotonic() - t0
    finally:
        findings_file.close()
        if not findings:
            shutil.rmtree(scratch, ignore_errors=True)

    flags_total = sum(len([n for n in helps[d] if n not in PINNED]) for d in drivers)
    summary = {"seconds": a.seconds, "seed": a.seed, "runs": runs, "drivers": len(by_driver), "runs_per_driver": by_driver,
               "flags_covered": len(covered), "flags_fuzzable": flags_total, "exit_statuses": exits,
               "findings": len(findings)}
    json.dump(summary, open(os.path.join(out, "summary.json"), "w"), indent=2)
    print(f"cli fuzz: {runs} runs of {len(by_driver)} drivers in {a.seconds} s (seed {a.seed}); "
          f"{len(covered)} of {flags_total} fuzzable flags covered; exit statuses {exits}; "
          f"{len(findings)} findings" + (f" (see {out}/findings.txt; scratch kept in {scratch})" if findings else ""))
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
