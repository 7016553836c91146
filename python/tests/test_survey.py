"""The survey study from Python against build/bench/survey_study on a quick
field (c, seed 1, the --quick preset): the library's study and this module's
runner give the driver's rows byte for byte; a Python strategy that returns
path_aware's own choice reproduces path_aware's rows; a Python strategy's run
is deterministic for a seed."""
import os

import numpy as np
import pytest

import safepath

FILES = ("survey_study", "survey_tracks", "survey_plans", "survey_risk")  # not the timing


@pytest.fixture(scope="module")
def driver_run(tmp_path_factory, driver):
    out = tmp_path_factory.mktemp("driver")
    driver("survey_study", "--quick", "--scenarios", "c", "--seeds", 1, "--strategies", "path_aware,variance",
           "--jobs", 1, "--out", out, "--tables", out / "tables")
    return out


def driver_lines(out, name, strategy=None):
    with open(os.path.join(out, name + ".csv")) as f:
        lines = f.read().splitlines()[1:]
    return [l for l in lines if strategy is None or l.split(",")[4] == strategy]


def test_the_library_study_from_python_writes_the_drivers_csvs(tmp_path, driver_run):
    study = safepath.survey_study(["c"], ["path_aware", "variance"], quick=True, out_dir=str(tmp_path))
    for name in FILES:
        assert driver_lines(tmp_path, name) == driver_lines(driver_run, name), name
    assert {r["strategy"] for r in study.rows} == {"path_aware", "variance", "straight"}
    assert "path_aware" in study.markdown()


@pytest.mark.parametrize("strategy", ["path_aware", "straight"])
def test_the_runner_gives_the_drivers_rows(driver_run, strategy):
    run = safepath.run_strategy(strategy, "c", 1, quick=True)
    for name in FILES:
        assert run.lines[name].splitlines() == driver_lines(driver_run, name, strategy), name


def test_a_python_strategy_returning_path_awares_choice_reproduces_its_rows(driver_run):
    own = safepath.Strategy("path_aware")
    calls = []
    def mine(view):
        calls.append(len(view.track))
        return own.next_leg(view)
    run = safepath.run_strategy(mine, "c", 1, quick=True, name="path_aware")
    for name in FILES:
        assert run.lines[name].splitlines() == driver_lines(driver_run, name, "path_aware"), name
    assert calls == list(range(len(calls)))  # called once per leg, the track one leg longer each time
    assert len(calls) >= 5


def widest_swath(view):
    """A strategy of its own: the candidate whose swath holds the most of the
    belief's variance grid, sampled at the bin centres, per metre flown."""
    var = view.variance
    per_bin = np.array([var.sample(x, y) for x, y in view.bin_centres])
    return view.best_gain_per_metre(per_bin)


def test_a_python_strategy_is_deterministic_for_a_seed():
    a = safepath.run_strategy(widest_swath, "c", 1, quick=True)
    b = safepath.run_strategy(widest_swath, "c", 1, quick=True)
    assert a.lines["survey_study"] == b.lines["survey_study"] and a.lines["survey_tracks"] == b.lines["survey_tracks"]
    assert len(a.rows) > 3 and all(r["strategy"] == "widest_swath" for r in a.rows)
    assert [r["legs"] for r in a.rows] == list(range(len(a.rows)))
    other = safepath.run_strategy(widest_swath, "c", 2, quick=True)  # realisation 2 of c, other noise
    assert other.lines["survey_study"] != a.lines["survey_study"]
    assert {r["field"] for r in other.rows} == {"c#2"}


def test_what_a_strategy_sees():
    seen = []
    def look(view):
        seen.append({"ready": view.ready, "mean": view.mean.values.copy(), "var": view.variance.values.min(),
                     "plan": view.plan, "track": view.track, "distance": view.distance_m})
        return None if len(seen) == 3 else safepath.Strategy("variance").next_leg(view)
    run = safepath.run_strategy(look, "c", 1, quick=True)
    assert [s["ready"] for s in seen] == [False, True, True]
    assert not seen[0]["mean"].any() and seen[1]["mean"].any()  # zeros before any data
    assert all(s["var"] >= 0 for s in seen)
    assert seen[0]["plan"].shape[1] == 2 and seen[0]["plan"][0].tolist() == [10, 10]
    assert [len(s["track"]) for s in seen] == [0, 1, 2]
    assert seen[2]["distance"] == run.rows[-1]["distance_m"]
    assert run.tracks[-1]["end"] == "exhausted"


def test_a_python_strategy_in_the_study_table(tmp_path):
    study = safepath.survey_study(["c"], [("mine", widest_swath)], quick=True, budget_fraction=0.1,
                                  out_dir=str(tmp_path))
    assert {r["strategy"] for r in study.rows} == {"mine", "straight"}
    assert "| mine |" in study.markdown() or " mine " in study.markdown()
    stops = safepath.survey_stops(study.rows)
    assert {s["strategy"] for s in stops} == {"mine", "straight"}
