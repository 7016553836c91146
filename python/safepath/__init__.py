"""safepath from Python: safe paths over Gaussian-process models of the seabed.

The suite's C++ library as a NumPy-friendly module, so a survey strategy or a
planner written in Python can be benchmarked against the suite's baselines on
the same fields, queries and truth scoring.

    import safepath
    s = safepath.load_scenario("c")                  # truth, start, goal
    r = safepath.plan(s.truth, s.start, s.goal)      # A*, alpha 0.75
    safepath.TruthScorer(s.truth, s.start, s.goal).score(r.path).safety

Fields are Field objects whose .values is a (rows, cols) NumPy view of the
library's own storage (row 0 south); GP results come back as NumPy arrays
without a copy. Bad values raise ValueError with the library's one-line
message (argument or file, the value, what was expected); other failures
RuntimeError (CholeskyError for a covariance the GP cannot factorise).
Long calls release the GIL.

The survey study: survey_study() runs the registered strategies through the
library's own study; run_strategy() flies one strategy (a registered name or
a Python callable strategy(view) -> next leg) under the study's stopping rule,
budget, scoring and seeds, its rows in survey_study.csv's schema.
docs/design.md, "Python module", describes the whole.
"""

import csv
import io
import math
import os
import tempfile

from ._safepath import *  # noqa: F401,F403  (the compiled core: Field, GP, plan, ...)
from ._safepath import (_run_survey_study, _survey_headers, _survey_unit, _write_survey_tables, format_number,
                        is_family, is_good, load_scenario)
from ._safepath import scenario_dir as _default_scenario_dir

# The survey_study driver's --quick preset (10 m bins, 64 draws, traces to a
# quarter of the full lawnmower) and the defaults without it.
QUICK = {"bin_size": 10.0, "draws": 64, "budget_fraction": 0.25}
_FULL = {"bin_size": 5.0, "draws": 256, "budget_fraction": 0.5}
RISK_KAPPA = 1.6448536269514722  # Phi^-1(0.95), plan/risk.hpp's kRiskKappa

_HEADERS = _survey_headers()
SURVEY_COLUMNS = tuple(_HEADERS["survey_study"].split(","))
_INT_COLUMNS = {"seed", "legs", "planned", "rule_met"}
_TEXT_COLUMNS = {"scenario", "field", "kernel", "strategy", "safety"}


def real_fields(scenario_dir=None):
    """The real fields' names (scenarios/real/<name>.json), each loadable by
    load_scenario(name): fields made from public elevation data."""
    folder = os.path.join(scenario_dir or _default_scenario_dir(), "real")
    return sorted(n[:-5] for n in os.listdir(folder) if n.endswith(".json") and not n.endswith(".queries.json"))


def _typed(row):
    out = {}
    for k, v in row.items():
        out[k] = v if k in _TEXT_COLUMNS else int(v) if k in _INT_COLUMNS else float(v)
    return out


def _parse(header, text):
    return [_typed(r) for r in csv.DictReader(io.StringIO(header + "\n" + text))]


def _settings(quick, bin_size, draws, budget_fraction):
    preset = QUICK if quick else _FULL
    return (preset["bin_size"] if bin_size is None else bin_size,
            preset["draws"] if draws is None else draws,
            preset["budget_fraction"] if budget_fraction is None else budget_fraction)


class SurveyRun:
    """One strategy's trace on one field: rows (dicts in survey_study.csv's
    schema, numbers typed) and lines (each of the study's five CSVs as the
    driver writes them, without headers: survey_study, survey_tracks,
    survey_plans, survey_risk, survey_study_timing)."""

    def __init__(self, lines):
        self.lines = lines
        self.rows = _parse(_HEADERS["survey_study"], lines["survey_study"])
        self.tracks = list(csv.DictReader(io.StringIO(_HEADERS["survey_tracks"] + "\n" + lines["survey_tracks"])))

    def __repr__(self):
        return "SurveyRun(%d rows)" % len(self.rows)


def run_strategy(strategy, scenario, seed=1, kernel="matern3", *, name=None, quick=False,
                 bin_size=None, draws=None, budget_fraction=None, epsilon=0.05, delta=0.02, sensed=0.95,
                 kappas=(RISK_KAPPA, 1.0, 3.0), fields="realisations", scenario_dir=None):
    """Flies one survey strategy on one field as one unit of the survey study.

    strategy  a registered name (strategy_names(), or 'straight' for the
              baseline row), or a callable strategy(view) -> next leg: it gets
              a SurveyView (the belief: view.mean and view.variance grids, the
              current plan view.plan, the flown track view.track, ...) and
              returns a Leg, four numbers (from_x, from_y, to_x, to_y), or None
              when it has nothing left to fly. It is called with the GIL held;
              the rest of the run releases it.
    scenario  a spec as the drivers take it ('c', 'jacksboro', a .json or
              .asc path; loaded as the study loads seed `seed`'s field) or a
              Scenario.
    name      the strategy column for a callable (default: its __name__).
              Every trace flies past its stop to the budget, as the study's
              do: the stop is read off the rows (rule_met; survey_stops), and
              the suite's tables read a strategy they do not know as one that
              obeys the rule.
    quick     the driver's --quick preset (QUICK); bin_size, draws and
              budget_fraction override either preset; epsilon, delta, sensed
              are the stopping rule, kappas the risk-aware plans.

    The same stopping rule, budget (budget_fraction of the full lawnmower;
    the lawnmower flies all its legs), scoring on the truth against the
    oracle and seeds as build/bench/survey_study, so a registered strategy
    gives the driver's rows byte for byte. Returns a SurveyRun.
    """
    b, d, f = _settings(quick, bin_size, draws, budget_fraction)
    if name is None:
        name = strategy if isinstance(strategy, str) else getattr(strategy, "__name__", "python")
    lines = _survey_unit(scenario, seed, kernel, strategy, name, b, d, f, epsilon, delta, sensed,
                         list(kappas), fields, scenario_dir or _default_scenario_dir())
    return SurveyRun(lines)


class SurveyStudy:
    """A survey study's results: rows (survey_study.csv, typed), out_dir (its
    five CSVs) and tables_dir (the suite's survey_study.md and friends)."""

    def __init__(self, out_dir, tables_dir):
        self.out_dir, self.tables_dir = out_dir, tables_dir
        with open(os.path.join(out_dir, "survey_study.csv")) as f:
            self.rows = [_typed(r) for r in csv.DictReader(f)]

    def markdown(self):
        """The suite's survey_study.md for these rows."""
        with open(os.path.join(self.tables_dir, "survey_study.md")) as f:
            return f.read()


def _append(path, text):
    # Rows are added under a temporary name, then renamed, so no CSV is ever
    # half-written under its final name (the suite's rule for every output).
    with open(path) as f:
        old = f.read()
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(old + text)
    os.replace(tmp, path)


def survey_study(scenarios, strategies=("lawnmower", "variance", "path_aware"), kernels=("matern3",), seeds=(1,),
                 *, quick=False, bin_size=None, draws=None, budget_fraction=None, epsilon=0.05, delta=0.02,
                 sensed=0.95, kappas=(RISK_KAPPA, 1.0, 3.0), fields="realisations", scenario_dir=None,
                 out_dir=None, tables_dir=None, jobs=1, gp_threads=0):
    """The online survey study (docs/design.md §4.11) on `scenarios` (specs).

    strategies  registered names, run by the library's own study (as
                build/bench/survey_study, the straight baseline always beside
                them), and strategies written in Python as (name, callable)
                pairs or a dict {name: callable}, each run by run_strategy on
                the same fields, seeds and kernels, under the same rule and
                budget; a Python strategy obeys the stopping rule.
    out_dir     where the five CSVs go (default: a new temporary folder);
                tables_dir the suite's tables (default: out_dir/tables),
                written from all the rows, the Python strategies' included.

    Returns a SurveyStudy (rows, out_dir, tables_dir, markdown()).
    """
    if isinstance(strategies, dict):
        strategies = list(strategies.items())
    named = [s for s in strategies if isinstance(s, str)]
    custom = [s for s in strategies if not isinstance(s, str)]
    for s in custom:
        if not (isinstance(s, tuple) and len(s) == 2 and isinstance(s[0], str) and callable(s[1])):
            raise ValueError("strategies: %r: a registered name or a (name, callable) pair" % (s,))
    b, d, f = _settings(quick, bin_size, draws, budget_fraction)
    folder = scenario_dir or _default_scenario_dir()
    out_dir = out_dir or tempfile.mkdtemp(prefix="safepath_survey_")
    tables_dir = tables_dir or os.path.join(out_dir, "tables")
    os.makedirs(tables_dir, exist_ok=True)
    _run_survey_study(list(scenarios), named, list(kernels), list(seeds), b, d, f, epsilon, delta, sensed,
                      list(kappas), fields, folder, out_dir, jobs, gp_threads)
    extra = {k: "" for k in _HEADERS}
    for spec in scenarios:
        for seed in _seeds_run(spec, seeds, fields, folder):
            for kernel in kernels:
                for label, fn in custom:
                    lines = _survey_unit(spec, seed, kernel, fn, label, b, d, f, epsilon, delta, sensed,
                                         list(kappas), fields, folder)
                    for k in extra:
                        extra[k] += lines[k]
    for k, text in extra.items():
        if text:
            _append(os.path.join(out_dir, k + ".csv"), text)
    _write_survey_tables(out_dir, tables_dir, epsilon, delta, sensed)
    return SurveyStudy(out_dir, tables_dir)


def _seeds_run(spec, seeds, fields, folder):
    # A fixed field (a real field, a file) runs at the first seed only, as the
    # study does: its other seeds would change only the sensor noise. Whether
    # it is a family is read from its loaded id, however it was named.
    family = is_family(load_scenario(spec, folder).id)
    return list(seeds) if family and fields == "realisations" else list(seeds)[:1]


def survey_stops(rows, epsilon=0.05, delta=0.02, sensed=0.95):
    """Where each trace stops, one dict per (field, kernel, strategy): the
    first leg whose rule holds under (epsilon, delta, sensed) read from the
    rule's statistics, for the strategies that stop; the last row for the
    lawnmower and the straight line. Keys: field, kernel, strategy, stopped,
    legs, fraction_of_lawnmower, safety, relative_regret, good."""
    traces = {}
    for r in rows:
        traces.setdefault((r["field"], r["kernel"], r["strategy"]), []).append(r)
    out = []
    for (field, kernel, strategy), trace in traces.items():
        trace = sorted(trace, key=lambda r: r["legs"])
        stopping = strategy not in ("lawnmower", "straight")
        at, stopped = trace[-1], not stopping
        if stopping:
            for r in trace:
                if (r["legs"] > 0 and r["crossing_probability"] < epsilon and r["relative_spread"] < delta
                        and r["corridor_sensed"] >= sensed):
                    at, stopped = r, True
                    break
        out.append({"field": field, "kernel": kernel, "strategy": strategy, "stopped": stopped, "legs": at["legs"],
                    "fraction_of_lawnmower": at["fraction_of_lawnmower"], "safety": at["safety"],
                    "relative_regret": at["relative_regret"],
                    "good": is_good(at["safety"], at["relative_regret"])})
    return out


def write_survey_csv(path, rows):
    """Writes rows (dicts in survey_study.csv's schema) as the suite writes
    them (numbers through format_number), under a temporary name then renamed."""
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(_HEADERS["survey_study"] + "\n")
        for r in rows:
            f.write(",".join(v if isinstance(v, str) else str(v) if isinstance(v, int) else format_number(v)
                             for v in (r[c] for c in SURVEY_COLUMNS)) + "\n")
    os.replace(tmp, path)


# Everything public: the compiled core and the helpers above.
__all__ = sorted(n for n, v in globals().items() if not n.startswith("_") and type(v) is not type(os))
