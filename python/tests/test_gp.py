"""The GP from Python against the gp_fit driver on the same data: the same
bits for the fit's hyperparameters, NLML, gradient and predictions."""
import math

import numpy as np
import pytest

import safepath
from conftest import read_csv


@pytest.fixture(scope="module")
def survey_data():
    # A quick field's survey: scenario c, 10 m bins, the first 12 legs.
    s = safepath.load_scenario("c")
    lawnmower = safepath.Lawnmower(s.truth, safepath.SurveyConfig(bin_size_m=10.0))
    lawnmower.advance_to(12)
    X, y, count = lawnmower.observations()
    return X, y


def write_xy(path, X, y=None):
    with open(path, "w") as f:
        for i in range(len(X)):
            cells = [X[i, 0], X[i, 1]] + ([] if y is None else [y[i]])
            f.write(",".join(safepath.format_number(v) for v in cells) + "\n")


def fit_csv(path):
    return {r["key"]: r["value"] for r in read_csv(path)}


@pytest.mark.parametrize("kernel", ["matern3", "sum(scale(matern3),scale(se))"])
def test_fit_matches_gp_fit_bit_for_bit(tmp_path, driver, survey_data, kernel):
    X, y = survey_data
    write_xy(tmp_path / "train.csv", X, y)
    Xs = np.array([[12.5, 40.0], [100.0, 100.0], [250.0, 3.0]])
    write_xy(tmp_path / "query.csv", Xs)
    driver("gp_fit", "--train", tmp_path / "train.csv", "--kernel", kernel, "--optimize", "--max-factor", 3,
           "--query", tmp_path / "query.csv", "--out", tmp_path / "out")
    fit = fit_csv(tmp_path / "out" / "fit.csv")

    gp = safepath.GP(kernel)
    result = gp.optimize(X, y, max_factor=3)
    assert result["evaluations"] == int(fit["evaluations"])
    assert result["start_nlml"] == float(fit["start_nlml"])
    for name, value in zip(gp.hyper_names, gp.hyper):
        assert value == float(fit[name]), name
    assert gp.nlml() == float(fit["nlml"])
    for name, g in zip(gp.hyper_names, gp.nlml_gradient()):
        assert g == float(fit["dnlml_" + name]), name
    p = gp.predict(Xs)
    rows = read_csv(tmp_path / "out" / "predictions.csv")
    assert [float(r["mean"]) for r in rows] == list(p["mean"])
    assert [float(r["var_latent"]) for r in rows] == list(p["var_latent"])


def test_vecchia_matches_gp_fit(tmp_path, driver, survey_data):
    X, y = survey_data
    write_xy(tmp_path / "train.csv", X, y)
    driver("gp_fit", "--train", tmp_path / "train.csv", "--kernel", "matern5", "--inference", "vecchia",
           "--neighbours", 10, "--out", tmp_path / "out")
    fit = fit_csv(tmp_path / "out" / "fit.csv")
    gp = safepath.GP("matern5", inference="vecchia", neighbours=10)
    gp.fit(X, y)
    assert gp.inference == fit["inference"].replace(";", ",")
    assert gp.nlml() == float(fit["nlml"])
    assert list(gp.nlml_gradient()) == [float(fit["dnlml_" + n]) for n in gp.hyper_names]


def test_gradient_agrees_with_finite_differences(survey_data):
    X, y = survey_data
    gp = safepath.GP("matern3")
    gp.fit(X, y)
    g, h0 = gp.nlml_gradient(), gp.hyper.copy()
    for k in range(len(h0)):
        step = np.zeros_like(h0)
        step[k] = 1e-5
        gp.hyper = h0 + step
        up = gp.nlml()
        gp.hyper = h0 - step
        down = gp.nlml()
        assert (up - down) / 2e-5 == pytest.approx(g[k], rel=1e-4, abs=1e-6)
    gp.hyper = h0


def test_predictions_come_back_without_a_copy(survey_data):
    X, y = survey_data
    gp = safepath.GP("se")
    gp.fit(X, y)
    p = gp.predict(X[:5])
    for a in p.values():
        # moved out of the C++ result into a capsule-owned array: not a copy NumPy owns
        assert not a.flags.owndata and a.base is not None
    assert np.all(p["var_noisy"] - p["var_latent"] == pytest.approx(math.exp(2 * gp.hyper[-1])))


def test_grid_prediction_matches_points(survey_data):
    X, y = survey_data
    gp = safepath.GP("matern3")
    gp.fit(X, y)
    grid = safepath.Field(np.zeros((8, 8)), cell_size=32.0)
    mean, var = gp.predict_grid(grid, with_variance=True)
    p = gp.predict(grid.cell_centers())
    assert mean.values.ravel() == pytest.approx(p["mean"], abs=1e-12)
    assert np.array_equal(var.values.ravel(), p["var_latent"])


def test_kernels_by_name_and_expression():
    assert {"se", "matern3", "matern5", "nn", "matern_add"} <= set(safepath.kernel_names())
    k = safepath.make_kernel("sum-scale-matern3-scale-matern5")
    assert k.expression == "sum(scale(matern3),scale(matern5))"
    assert k.hyper_names == ["k1.log_ell", "k1.log_sf", "k2.log_ell", "k2.log_sf"]
    X = np.array([[0.0, 0.0], [3.0, 4.0]])
    K = k.K(X)
    assert K[0, 1] == K[1, 0] and K[0, 0] == pytest.approx(2.0)
    assert safepath.kernel_info("sum(scale(matern3),scale(matern5))")["name"] == "sum-scale-matern3-scale-matern5"
