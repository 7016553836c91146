# The reproduction pipeline as a Snakemake graph (docs/design.md §4.9):
# scenarios -> one job per shard of units -> merge per study -> figures, timing,
# manifest and REPORT.md (scripts/reproduce, whose studies then find every
# unit saved and only assemble). Build first (make build), then e.g.
#
#   snakemake --cores 2 --config preset=quick
#   snakemake --cores 2 --config seeds=1,2,3 kernel_args="--kernels matern_add,se"
#   snakemake --jobs 50 --cluster "sbatch --cpus-per-task=1 --time=120" --config preset=full
#
# config: preset (full|quick), seeds, out, build, kernel_args, path_args
# (extra flags of kernel_rmse / path_study), units_per_job (default 1). A job
# is one shard, --shard i/N with N = ceil(units / units_per_job): units i,
# i+N, ...; each runs with --jobs 1 --gp-threads 1, so the merged CSVs equal
# one process of the same settings byte for byte. A failed or killed job
# leaves no marker and is rerun; the units it finished are kept.
import shlex
import subprocess

PRESET = str(config.get("preset", "full"))
if PRESET not in ("full", "quick"):
    raise ValueError(f"config preset: full or quick, found '{PRESET}'")
OUT = str(config.get("out", "reports/quick" if PRESET == "quick" else "reports"))
SEEDS = str(config.get("seeds", "1,2" if PRESET == "quick" else "1,2,3,4,5"))
BUILD = str(config.get("build", "build"))
STUDIES = ("kernel_rmse", "path_study")
EXTRA = {"kernel_rmse": str(config.get("kernel_args", "")), "path_study": str(config.get("path_args", ""))}
MARK = f"{OUT}/sweep"


def study_args(study):
    preset = ["--quick"] if PRESET == "quick" else []
    return preset + ["--seeds", SEEDS, "--out", f"{OUT}/data", "--tables", f"{OUT}/tables"] + shlex.split(EXTRA[study])


def command(study, *flags):
    return " ".join(shlex.quote(a) for a in [f"{BUILD}/bench/{study}", *study_args(study), *flags])


def unit_count(study):
    listing = subprocess.run(shlex.split(command(study, "--list-units")), check=True, capture_output=True, text=True)
    return len(listing.stdout.splitlines())


UNITS_PER_JOB = int(config.get("units_per_job", 1))
if UNITS_PER_JOB < 1:
    raise ValueError(f"config units_per_job: a positive integer, found {UNITS_PER_JOB}")
JOBS = {s: -(-unit_count(s) // UNITS_PER_JOB) for s in STUDIES}

wildcard_constraints:
    study="|".join(STUDIES),
    i=r"\d+",
    n=r"\d+",


rule all:
    input: f"{OUT}/REPORT.md"


rule scenarios:
    output: touch(f"{MARK}/scenarios.ok")
    shell: f"{BUILD}/bench/make_scenarios --check"


# The command is a param, so a marker made under other settings is stale:
# Snakemake reruns a job whose params changed.
rule shard:
    input: f"{MARK}/scenarios.ok"
    output: touch(f"{MARK}/{{study}}/shard{{i}}of{{n}}.done")
    threads: 1
    params:
        cmd=lambda w: command(w.study, "--jobs", "1", "--gp-threads", "1", "--shard", f"{w.i}/{w.n}"),
    shell: "{params.cmd}"


rule merge:
    input: lambda w: [f"{MARK}/{w.study}/shard{i}of{JOBS[w.study]}.done" for i in range(JOBS[w.study])]
    output: touch(f"{MARK}/{{study}}.merged")
    params:
        cmd=lambda w: command(w.study, "--merge"),
    shell: "{params.cmd}"


rule report:
    input: [f"{MARK}/{s}.merged" for s in STUDIES]
    output: f"{OUT}/REPORT.md"
    run:
        preset = ["--quick"] if PRESET == "quick" else []
        extra = [f"--kernel-args={EXTRA['kernel_rmse']}", f"--path-args={EXTRA['path_study']}"]
        args = ["scripts/reproduce", *preset, "--out", OUT, "--build", BUILD, "--seeds", SEEDS,
                "--engine", "snakemake", "--workers", str(workflow.cores), *extra]
        shell(" ".join(shlex.quote(a) for a in args))
