"""Planners, baselines, scoring and the vessel from Python against the plan
and follow drivers: the same path bits for A* and for RRT* at one seed."""
import math

import numpy as np
import pytest

import safepath
from conftest import read_csv


def driver_path(path):
    return np.array([[float(r["x_m"]), float(r["y_m"])] for r in read_csv(path)])


def test_astar_matches_the_plan_driver(tmp_path, driver, scenarios):
    driver("plan", "--field", scenarios + "/c.asc", "--planner", "astar", "--alpha", 0.75, "--out", tmp_path / "p.csv")
    s = safepath.load_scenario("c")
    r = safepath.plan(s.truth, (10, 10), (246, 246), "astar", 0.75)
    assert r.status == "solved"
    assert np.array_equal(r.path, driver_path(tmp_path / "p.csv"))
    m = read_csv(tmp_path / "p.metrics.csv")[0]
    assert r.cost == float(m["planner_cost"]) and r.iterations == int(m["iterations"])
    assert safepath.path_metrics(r.path, s.truth, 0.75)["cost"] == float(m["cost"])


@pytest.mark.parametrize("planner", ["rrtstar", "informed_rrtstar"])
def test_rrtstar_matches_the_plan_driver_at_one_seed(tmp_path, driver, scenarios, planner):
    args = ["--field", scenarios + "/a.asc", "--planner", planner, "--seed", 7, "--iterations", 1500,
            "--out", tmp_path / "p.csv"]
    driver("plan", *args)
    s = safepath.load_scenario("a")
    radius = safepath.dubins_turning_radius()  # the driver's default (--turning-radius 0)
    r = safepath.plan(s.truth, (10, 10), (246, 246), planner, seed=7, iterations=1500, turning_radius=radius)
    assert r.solved
    assert np.array_equal(r.path, driver_path(tmp_path / "p.csv"))
    assert r.cost == float(read_csv(tmp_path / "p.metrics.csv")[0]["planner_cost"])
    other = safepath.plan(s.truth, (10, 10), (246, 246), planner, seed=8, iterations=1500, turning_radius=radius)
    assert not np.array_equal(other.path, r.path)  # the seed matters, so the equality above says something


def test_cost_field_reuse_and_its_views():
    s = safepath.load_scenario("g")
    cost = safepath.CostField(s.truth)
    ob = cost.obstacles
    assert ob.dtype == np.uint8 and ob.shape == (256, 256) and not ob.flags.writeable and ob.any()
    assert np.array_equal(ob == 1, cost.dilated.values > 0.9)
    a = safepath.plan(cost, s.start, s.goal)
    b = safepath.plan(s.truth, s.start, s.goal)
    assert np.array_equal(a.path, b.path) and a.cost == b.cost
    with pytest.raises(ValueError, match="dilation, threshold"):
        safepath.plan(cost, s.start, s.goal, dilation=3.0)


def test_baselines_and_scoring_on_the_truth():
    s = safepath.load_scenario("g")
    scorer = safepath.TruthScorer(s.truth, s.start, s.goal)
    oracle = scorer.score(scorer.oracle_path)
    assert oracle.safety == "safe" and oracle.relative_regret == 0 and oracle.good
    prior = safepath.prior_plan(s.truth, s.start, s.goal)
    # Before any data every cell is free: the shortest grid path, the diagonal here.
    assert prior.solved and prior.path[0].tolist() == [10, 10] and prior.path[-1].tolist() == [246, 246]
    line = safepath.straight_plan(s.start, s.goal)
    assert line.shape == (2, 2)
    d = safepath.rate_query(s, s.start, s.goal)
    polyline = scorer.score_polyline(line)
    assert polyline.safety == d.straight_safety and polyline.cost == d.straight_cost
    assert polyline.oracle_cost == d.oracle_cost
    assert scorer.score(None).safety == "unsolved"
    bad = safepath.plan(safepath.Field(np.zeros((256, 256))), s.start, s.goal)  # blind to g's rocks
    sc = scorer.score(bad.path)
    assert sc.safety in ("unsafe", "margin") and math.isinf(sc.cost) and not sc.good


def test_follow_matches_the_follow_driver(tmp_path, driver, scenarios):
    s = safepath.load_scenario("c")
    r = safepath.plan(s.truth, s.start, s.goal)
    np.savetxt(tmp_path / "p.csv", r.path, delimiter=",", header="x_m,y_m", comments="", fmt="%.17g")
    out = driver("follow", "--path", tmp_path / "p.csv", "--out", tmp_path / "track.csv")
    run = safepath.follow(r.path)
    assert run.arrived
    track = np.array([[float(v) for v in row.values()] for row in read_csv(tmp_path / "track.csv")])
    assert np.array_equal(track, run.trajectory)  # t, x, y, psi, u, v, r, delta, thrust: every bit
    printed = dict(zip(*[line.split(",") for line in out.stdout.split()]))
    assert printed["status"] == run.status
    assert float(printed["length_m"]) == run.length_m
