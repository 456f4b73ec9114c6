"""Results as columns: a geometry table's columns have the table's length,
a curving sweep has 2-D columns per contact, null is NaN; profiles as
arrays."""

import math
from pathlib import Path

import numpy as np
import pytest

import wheelrail

GEOMETRY = Path("examples/mbench_s1002_uic60.toml")
CURVING = Path("examples/mbench_curving.toml")


def test_geometry_table_as_columns():
    raw = wheelrail.geometry(GEOMETRY, columns=False)
    cols = wheelrail.geometry(GEOMETRY)
    n = len(raw["rows"])
    assert n > 100
    rows = cols["rows"]
    assert set(rows) == set(raw["rows"][0])
    for key, col in rows.items():
        if isinstance(col, dict):  # a side's contacts: 2-D, one row per table row
            for sub in col.values():
                assert len(sub) == n, key
        else:
            assert len(col) == n, key
    assert rows["y"].dtype == np.float64
    assert np.array_equal(rows["y"], [r["y"] for r in raw["rows"]])
    assert rows["two_point_left"].dtype == bool
    # each row's left contacts: as many columns as the most contacts in a row
    width = max(len(r["left"]) for r in raw["rows"])
    assert rows["left"]["delta"].shape == (n, width)
    for i, r in enumerate(raw["rows"]):
        for k, c in enumerate(r["left"]):
            assert rows["left"]["delta"][i, k] == c["delta"]
    # scalars and objects stay scalars and dicts
    assert isinstance(cols["equivalent_conicity"], float)
    assert isinstance(cols["fit"], dict) and isinstance(cols["fit"]["gauge"], float)
    assert len(cols["jumps"]["shift"]) == len(raw["jumps"])


def test_curving_sweep_columns_per_contact():
    raw = wheelrail.curve(CURVING, columns=False)
    cols = wheelrail.curve(CURVING)
    n = len(raw)
    assert n == 30
    assert cols["radius"].shape == (n,)
    assert cols["radius"][0] == raw[0]["radius"]
    assert cols["iterations"].dtype == np.int64
    assert cols["converged"].dtype == bool
    assert cols["residuals"].shape == (n, 5)
    width = max(len(p["contacts"]) for p in raw)
    contacts = cols["contacts"]
    assert contacts["fx"].shape == (n, width)
    assert len(contacts["wheel"]) == n and all(len(w) == width for w in contacts["wheel"])
    for i, p in enumerate(raw):
        m = len(p["contacts"])
        for k in range(width):
            if k < m:
                assert contacts["fx"][i, k] == p["contacts"][k]["fx"]
                assert contacts["wheel"][i][k] == p["contacts"][k]["wheel"]
            else:  # a padded slot
                assert math.isnan(contacts["fx"][i, k]) and contacts["wheel"][i][k] is None
    assert cols["wheels"]["l_over_v"].shape == (n, 2)
    # null in a numeric column is NaN: the regime's jump shift exists only
    # in two-point contact
    shifts = [p["regime_shift"] for p in raw]
    assert any(v is None for v in shifts) and any(v is not None for v in shifts)
    assert cols["regime_shift"].dtype == np.float64
    for v, got in zip(shifts, cols["regime_shift"]):
        assert math.isnan(got) if v is None else got == v
    # Nadal's limit exists only in flange contact: in thesis_curving_radius,
    # both ways in one 2-D column
    raw = wheelrail.curve(Path("examples/thesis_curving_radius.toml"), columns=False)
    nadal = [[w["nadal_limit"] for w in p["wheels"]] for p in raw]
    got = wheelrail.curve(Path("examples/thesis_curving_radius.toml"))["wheels"]["nadal_limit"]
    assert got.shape == (len(raw), 2)
    assert any(v is None for r in nadal for v in r) and any(v is not None for r in nadal for v in r)
    for i, r in enumerate(nadal):
        for k, v in enumerate(r):
            assert math.isnan(got[i, k]) if v is None else got[i, k] == v


def test_column_rules():
    c = wheelrail.to_columns(
        {
            "a": [1, 2, 3],
            "b": [1.5, None, 2],
            "c": [True, False],
            "d": ["x", None],
            "e": [None, None],
            "f": [{"p": 1.0, "q": "u"}, {"p": 2.0, "q": "v"}],
            "g": [[1.0, 2.0], [3.0]],
            "h": [],
            "i": [{"p": 1.0}, {"r": 2.0}],
        }
    )
    assert c["a"].dtype == np.int64 and list(c["a"]) == [1, 2, 3]
    assert c["b"].dtype == np.float64 and math.isnan(c["b"][1]) and c["b"][2] == 2.0
    assert c["c"].dtype == bool
    assert c["d"] == ["x", None] and c["e"] == [None, None]
    assert list(c["f"]["p"]) == [1.0, 2.0] and c["f"]["q"] == ["u", "v"]
    assert c["g"].shape == (2, 2) and math.isnan(c["g"][1, 1])
    assert c["h"].shape == (0,)
    assert c["i"] == [{"p": 1.0}, {"r": 2.0}]


def test_profile_points():
    p = wheelrail.profile("S1002")
    assert p["kind"] == "wheel" and p["source"] == "S1002"
    assert p["s"].dtype == np.float64 and p["s"].shape == p["z"].shape == p["lines"].shape
    assert len(p["s"]) > 100
    f = wheelrail.profile(Path("data/profiles/avg_HR.BAN"))
    assert f["kind"] == "rail" or f["kind"] is None
    assert f["name"].endswith("avg_HR.BAN")
    assert f["lines"].min() >= 1
    # relative to base_dir
    g = wheelrail.profile("avg_HR.BAN", base_dir="data/profiles")
    assert np.array_equal(g["s"], f["s"]) and np.array_equal(g["z"], f["z"])


def test_hertz_is_a_dict_of_floats():
    r = wheelrail.hertz(Path("examples/thesis_ex1_hertz.toml"))
    assert isinstance(r["a"], float) and isinstance(r["p0"], float)
    assert r["kalker"]["c11"] > 0
