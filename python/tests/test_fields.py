"""Fields, .asc files, scenarios and queries; the no-copy promise of Field.values."""
import numpy as np
import pytest

import safepath


def test_asc_round_trip_is_byte_identical(tmp_path, scenarios):
    f = safepath.read_asc(scenarios + "/c.asc")
    out = tmp_path / "c.asc"
    safepath.write_asc(str(out), f)
    assert out.read_bytes() == open(scenarios + "/c.asc", "rb").read()
    assert safepath.format_asc(f) == out.read_text()


def test_values_are_a_view_of_the_fields_storage():
    a = np.arange(12, dtype=float).reshape(3, 4) / 12
    f = safepath.Field(a, cell_size=2.0)
    v = f.values
    assert v.shape == (3, 4) and f.cols == 4 and f.rows == 3
    assert not v.flags.owndata and v.base is not None
    assert np.shares_memory(v, f.values)          # two views, one storage
    assert not np.shares_memory(v, a)             # made from an array: copied once
    v[0, 1] = 0.5                                 # row 0 is south: cell (col 1, row 0)
    assert f.sample(3.0, 1.0) == 0.5              # its centre, read by the library
    del f
    assert v[0, 1] == 0.5                         # the view keeps the field alive


def test_scenario_truth_is_a_view_too():
    s = safepath.load_scenario("c")
    t = s.truth.values
    assert np.shares_memory(t, s.truth.values)
    assert t.shape == (256, 256) and 0 <= t.min() and t.max() <= 1
    assert s.start.x == 10 and s.goal.y == 246


def test_field_from_non_contiguous_array_keeps_row_order():
    a = np.asfortranarray(np.linspace(0, 1, 20).reshape(4, 5))
    f = safepath.Field(a)
    assert np.array_equal(f.values, a)


def test_families_and_realisations():
    ids = [f["id"] for f in safepath.families()]
    assert ids == list("abcdefgh")
    r2 = safepath.generate_realisation("c", 2)
    assert np.array_equal(safepath.load_study_field("c", 2).truth.values, r2.values)
    assert not np.array_equal(safepath.load_study_field("c", 1).truth.values, r2.values)
    assert safepath.load_study_field("c", 1).label == "c#1"


def test_real_field_by_name():
    names = safepath.real_fields()
    assert "volcano" in names and "jacksboro" in names and len(names) == 14
    s = safepath.load_scenario("volcano")
    assert s.id == "volcano" and s.truth.shape == (256, 256)
    assert safepath.cluster_of("etopo_hawaii") == "etopo"


def test_queries_have_difficulty():
    qs = safepath.field_queries(safepath.load_scenario("c"))  # its committed queries file
    assert [q.query.index for q in qs] == list(range(16))
    assert sum(q.difficulty.hard for q in qs) >= 8
    d = qs[0].difficulty
    assert d.straight_safety in ("safe", "margin", "unsafe")
    assert d.hard == (not safepath.is_good(d.straight_safety, d.straight_relative_regret))
    again = safepath.rate_query(safepath.load_scenario("c"), qs[0].query.start, qs[0].query.goal)
    assert again.oracle_cost == d.oracle_cost
