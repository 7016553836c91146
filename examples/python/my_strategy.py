#!/usr/bin/python3
"""A survey strategy written in Python, flown against the suite's path_aware,
variance and straight on the quick fields (c and jacksboro, seed 1, the
survey_study driver's --quick preset but flown to half the full lawnmower, as
the full study flies), under the same stopping rule, budget, truth scoring and
seeds. Prints where each strategy stops and how good its
plan is there, and draws regret against survey distance into one PNG.

    /usr/bin/python3 examples/python/my_strategy.py [figure.png]

It finds the module installed, else the build tree's (SAFEPATH_BUILD, default
build/): the module is built for Debian's /usr/bin/python3.
"""
import os
import sys
import tempfile

try:
    import safepath
except ImportError:
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    sys.path.insert(0, os.path.join(os.environ.get("SAFEPATH_BUILD", os.path.join(root, "build")), "python"))
    try:
        import safepath
    except ImportError as e:
        sys.exit("my_strategy: safepath not found (%s): build it with `make`, run with /usr/bin/python3" % e)
import numpy as np


# ---- the strategy: about 30 lines ----------------------------------------
def corridor_scout(view):
    """Survey the belief's doubt where it matters: bins near the current plan
    weigh by their posterior variance times how close the mean is to the
    obstacle threshold; elsewhere a tenth of their variance. Greedy per metre."""
    centres = view.bin_centres
    var = view.bin_variance  # each bin's posterior variance (view.variance: the same on the grid)
    mean = np.array([view.mean.sample(x, y) for x, y in centres])
    # Closeness to the threshold 0.9: 1 there, falling off over 0.3 of complexity.
    doubt = np.exp(-((mean - 0.9) / 0.3) ** 2)
    weight = np.full(len(centres), 0.1)
    if view.plan is not None:
        plan = view.plan[:: max(1, len(view.plan) // 200)]  # about 200 points of the plan
        d = np.min(np.hypot(centres[:, None, 0] - plan[None, :, 0], centres[:, None, 1] - plan[None, :, 1]), axis=1)
        weight = np.where(d < 15.0, 1.0, weight)  # within a sonar swath of the plan
    leg = view.best_gain_per_metre(list(var * (0.2 + doubt) * weight))
    return leg if leg is not None else view.best_gain_per_metre(list(view.bin_variance))
# ----------------------------------------------------------------------------


def main():
    figure = sys.argv[1] if len(sys.argv) > 1 else os.path.join(tempfile.gettempdir(), "safepath_my_strategy.png")
    study = safepath.survey_study(["c", "jacksboro"], ["path_aware", "variance", ("corridor_scout", corridor_scout)],
                                  seeds=[1], quick=True, budget_fraction=0.5, jobs=2)
    print("%-10s %-15s %-8s %5s %9s %-8s %8s %5s" % ("field", "strategy", "stopped", "legs", "distance", "safety",
                                                     "regret", "good"))
    for s in sorted(safepath.survey_stops(study.rows), key=lambda s: (s["field"], s["strategy"])):
        print("%-10s %-15s %-8s %5d %8.1f%% %-8s %8.4f %5s" % (s["field"], s["strategy"], s["stopped"], s["legs"],
                                                             100 * s["fraction_of_lawnmower"], s["safety"],
                                                             s["relative_regret"], s["good"]))
    print("(distance: share of the full lawnmower; the suite's tables: %s/survey_study.md)" % study.tables_dir)
    draw(study.rows, figure)
    print("figure: " + figure)


def draw(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fields = sorted({r["field"] for r in rows})
    fig, axes = plt.subplots(1, len(fields), figsize=(5 * len(fields), 3.6), squeeze=False)
    for ax, field in zip(axes[0], fields):
        for strategy in sorted({r["strategy"] for r in rows if r["field"] == field} - {"straight"}):
            trace = sorted((r for r in rows if r["field"] == field and r["strategy"] == strategy),
                           key=lambda r: r["legs"])
            # A plan through the truth's obstacles has no finite regret: drawn at the top.
            regret = [min(r["relative_regret"], 0.5) if r["safety"] == "safe" else 0.5 for r in trace]
            ax.step([100 * r["fraction_of_lawnmower"] for r in trace], regret, where="post", label=strategy)
        straight = [r for r in rows if r["field"] == field and r["strategy"] == "straight"][0]
        ax.axhline(min(straight["relative_regret"], 0.5) if straight["safety"] == "safe" else 0.5, color="grey",
                   linestyle=":", label="straight")
        ax.set(title=field, xlabel="survey distance, % of the full lawnmower", ylabel="relative regret (0.5: unsafe)",
               ylim=(-0.02, 0.52))
        ax.legend(fontsize=8)
    fig.tight_layout()
    tmp = path + ".tmp.png"  # written under a temporary name, then renamed
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)


if __name__ == "__main__":
    main()
