"""C++ errors as Python exceptions: ValueError for a bad value with the
library's one-line message, one test per kind; other failures RuntimeError."""
import threading
import time

import numpy as np
import pytest

import safepath


def test_a_bad_file_gives_the_drivers_own_line(tmp_path, driver):
    bad = tmp_path / "bad.asc"
    bad.write_text("ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n0.1 0.2\n0.3 x\n")
    p = driver("plan", "--field", bad, check=False)
    assert p.returncode == 2
    with pytest.raises(ValueError) as e:
        safepath.read_asc(str(bad))
    assert p.stderr == "plan: error: " + str(e.value) + "\n"  # the same one line, word for word
    assert "\n" not in str(e.value) and str(bad) in str(e.value)


def test_unknown_planner():
    s = safepath.load_scenario("c")
    with pytest.raises(ValueError, match=r"^planner: 'nope': one of the registered planners: astar, rrtstar"):
        safepath.plan(s.truth, s.start, s.goal, "nope")


def test_negative_alpha():
    s = safepath.load_scenario("c")
    with pytest.raises(ValueError, match="alpha") as e:
        safepath.plan(s.truth, s.start, s.goal, alpha=-1)
    assert "-1" in str(e.value)


def test_start_outside_the_field():
    s = safepath.load_scenario("c")
    with pytest.raises(ValueError, match=r"^start: "):
        safepath.plan(s.truth, (-5, 10), s.goal)


def test_field_values_outside_the_unit_range():
    with pytest.raises(ValueError, match="1.5"):
        safepath.CostField(safepath.Field(np.full((4, 4), 1.5)))


def test_unknown_kernel_token():
    with pytest.raises(ValueError, match="matern9"):
        safepath.GP("sum(matern3,matern9)")


def test_wrong_hyperparameter_count():
    gp = safepath.GP("se")
    with pytest.raises(ValueError, match="se"):
        gp.hyper = np.zeros(5)


def test_bad_array_shape():
    gp = safepath.GP("se")
    with pytest.raises(ValueError, match=r"^X: shape: an \(n, 2\) array"):
        gp.fit(np.zeros((4, 3)), np.zeros(4))
    with pytest.raises(ValueError, match="^path: shape"):
        safepath.path_metrics(np.zeros(3), safepath.load_scenario("c").truth)


def test_unknown_strategy():
    with pytest.raises(ValueError, match=r"^strategy: 'nope': one of the survey strategies: lawnmower"):
        safepath.run_strategy("nope", "c", quick=True)


def test_a_strategy_returning_nonsense():
    with pytest.raises(ValueError, match="^the strategy's next leg: value 'north'"):
        safepath.run_strategy(lambda view: "north", "c", quick=True)


def test_a_python_error_in_a_strategy_comes_through_as_itself():
    def broken(view):
        raise ZeroDivisionError("mine")
    with pytest.raises(ZeroDivisionError, match="mine"):
        safepath.run_strategy(broken, "c", quick=True)


def test_a_view_kept_past_its_call_is_a_runtime_error():
    kept = []
    def keep(view):
        kept.append(view)
        return None  # nothing to fly: the run ends at once
    safepath.run_strategy(keep, "c", quick=True)
    with pytest.raises(RuntimeError, match="valid only during the call"):
        kept[0].mean


def test_long_calls_release_the_gil():
    s = safepath.load_scenario("c")
    cost = safepath.CostField(s.truth)
    window = []
    def long_call():
        t0 = time.perf_counter()
        safepath.plan(cost, s.start, s.goal, "rrtstar", iterations=6000)
        window.extend([t0, time.perf_counter()])
    t = threading.Thread(target=long_call)
    ticks = []
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    t.join()
    inside = [x for x in ticks if window[0] < x < window[1]]
    # Held, the GIL would stop this thread for the whole call: a tick or two at
    # its edges at most (between t0 and the release). Released, it ticks on
    # through the call, however loaded the machine.
    assert window[1] - window[0] > 0.05 and len(inside) >= 20
