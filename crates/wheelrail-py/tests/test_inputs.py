"""A case given as a Path, a str path, TOML text or a dict gives the same
result; the rule that tells text from a path."""

import tomllib
from pathlib import Path

import pytest

import wheelrail

# relative profile paths (../data/profiles/...) and names in the result
# (inputs.left_wheel = "examples/../data/profiles/avg_wheel.whl")
MEASURED = Path("examples/measured_avg_wheel_avg_hr.toml")
CURVING = Path("examples/mbench_curving.toml")


@pytest.mark.parametrize("path,study", [(MEASURED, "geometry"), (CURVING, "curve")])
def test_path_str_text_and_dict_cases_agree(path, study):
    from_path = wheelrail.run(study, path, columns=False)
    from_str = wheelrail.run(study, str(path), columns=False)
    text = path.read_text(encoding="utf-8")
    from_text = wheelrail.run(study, text, base_dir=path.parent, columns=False)
    with open(path, "rb") as f:
        as_dict = tomllib.load(f)
    from_dict = wheelrail.run(study, as_dict, base_dir=path.parent, columns=False)
    assert from_str == from_path
    assert from_text == from_path
    assert from_dict == from_path


def test_study_functions_are_run():
    assert wheelrail.curve(CURVING, columns=False) == wheelrail.run("curve", CURVING, columns=False)
    assert wheelrail.geometry(MEASURED, columns=False) == wheelrail.run("geometry", MEASURED, columns=False)


def test_a_hand_written_dict():
    case = {
        "hertz": {
            "normal_load": "3500 lbf",
            "body1": {"radius_rolling": "16.5 in", "radius_lateral": "inf"},
            "body2": {"radius_rolling": "inf", "radius_lateral": "10 in"},
        }
    }
    text = wheelrail.to_toml(case)
    assert "[hertz]" in text and 'normal_load = "3500 lbf"' in text
    r = wheelrail.hertz(case)
    assert r == wheelrail.hertz(text) or _same(r, wheelrail.hertz(text))
    assert r["normal_load"] == pytest.approx(3500 * 4.4482216152605)
    assert isinstance(r["a"], float) and isinstance(r["kalker"], dict)


def _same(a, b):
    import numpy as np

    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, np.ndarray):
        return np.array_equal(a, b, equal_nan=True)
    return a == b


def test_dict_values_numpy_and_paths():
    import numpy as np

    case = {
        "hertz": {
            "normal_load": np.float64(15568.7),
            "body1": {"radius_rolling": 0.4191, "radius_lateral": float("inf")},
            "body2": {"radius_rolling": float("inf"), "radius_lateral": np.float64(0.254)},
        }
    }
    a = wheelrail.hertz(case, columns=False)
    case["hertz"]["normal_load"] = 15568.7
    assert wheelrail.hertz(case, columns=False) == a
    with pytest.raises(TypeError, match="hertz.normal_load"):
        wheelrail.hertz({"hertz": {"normal_load": None}})
    with pytest.raises(TypeError):
        wheelrail.hertz(3.5)


def test_text_or_path_rule():
    assert wheelrail.is_toml_text("[hertz]\nnormal_load = 1")
    assert wheelrail.is_toml_text("title = 'x'")
    assert not wheelrail.is_toml_text("examples/thesis_ex1_hertz.toml")
    assert not wheelrail.is_toml_text(Path("a=b.toml"))
    # a str without newline or '=' is a path: a missing file is a CaseFileError
    with pytest.raises(wheelrail.CaseFileError):
        wheelrail.hertz("[hertz]")


def test_unknown_study():
    with pytest.raises(ValueError, match="unknown study"):
        wheelrail.run("nonsense", CURVING)
