"""Bad input raises the typed exception with the message the command-line
program prints after ``error: `` (issue #16)."""

import warnings
from pathlib import Path

import pytest

import wheelrail
from conftest import cli_error



def hertz_text() -> str:
    from conftest import REPO

    text = (REPO / "examples/thesis_ex1_hertz.toml").read_text(encoding="utf-8")
    assert 'normal_load = "3500 lbf"' in text
    return text


# (name, how the file is made from the Hertz example, the exception)
BAD = [
    ("missing_section", lambda t: "title = 'no hertz'\n", wheelrail.ValidationError),
    ("missing_key", lambda t: t.replace('normal_load = "3500 lbf"', ""), wheelrail.WheelrailError),
    ("out_of_range", lambda t: t.replace('normal_load = "3500 lbf"', "normal_load = -5"), wheelrail.ValidationError),
    ("wrong_dimension", lambda t: t.replace("3500 lbf", "3500 mm"), wheelrail.ValidationError),
    ("unknown_key", lambda t: t.replace("normal_load", "normal_lod"), wheelrail.WheelrailError),
    ("syntax", lambda t: t.replace('normal_load = "3500 lbf"', "normal_load = "), wheelrail.CaseFileError),
]


@pytest.mark.parametrize("name,make,exc", BAD, ids=[b[0] for b in BAD])
def test_bad_case_file_raises_the_cli_message(name, make, exc, tmp_path):
    path = tmp_path / f"{name}.toml"
    path.write_text(make(hertz_text()), encoding="utf-8")
    expected = cli_error(["hertz", path], tmp_path)
    with pytest.raises(exc) as info:
        wheelrail.hertz(path)
    assert str(info.value) == expected
    assert isinstance(info.value, ValueError)
    # the same case as text names itself <string> where the CLI names the file
    with pytest.raises(type(info.value)) as as_text:
        wheelrail.hertz(make(hertz_text()))
    assert str(as_text.value) == expected.replace(str(path), "<string>")


def test_unreadable_file(tmp_path):
    path = tmp_path / "nothere.toml"
    expected = cli_error(["hertz", path], tmp_path)
    with pytest.raises(wheelrail.CaseFileError) as info:
        wheelrail.hertz(path)
    assert str(info.value) == expected
    folder = tmp_path / "a_folder.toml"
    folder.mkdir()
    expected = cli_error(["hertz", folder], tmp_path)
    with pytest.raises(wheelrail.CaseFileError) as info:
        wheelrail.hertz(folder)
    assert str(info.value) == expected


def test_missing_profile_in_a_case(tmp_path):
    from conftest import REPO

    text = (REPO / "examples/mbench_s1002_uic60.toml").read_text(encoding="utf-8")
    text = text.replace('profile = "S1002"', 'profile = "nothere.prw"', 1)
    assert "nothere.prw" in text
    path = tmp_path / "missing_profile.toml"
    path.write_text(text, encoding="utf-8")
    expected = cli_error(["geometry", path], tmp_path)
    assert "[wheelset] profile" in expected
    with pytest.raises(wheelrail.WheelrailError) as info:
        wheelrail.geometry(path)
    assert str(info.value) == expected


def test_profile_errors(tmp_path):
    expected = cli_error(["profile", "nothere.prw"], tmp_path)
    with pytest.raises(wheelrail.CaseFileError) as info:
        wheelrail.profile("nothere.prw")
    assert str(info.value) == expected
    bad = tmp_path / "bad_rail.csv"
    bad.write_text("# kind = rail\n0, 0\n1, -0.2x\n", encoding="utf-8")
    expected = cli_error(["profile", bad], tmp_path)
    with pytest.raises(wheelrail.CaseFileError) as info:
        wheelrail.profile(bad)
    assert str(info.value) == expected


def test_warnings_are_python_warnings(tmp_path):
    text = hertz_text().replace('normal_load = "3500 lbf"', 'normal_load = "1e9 N"')
    path = tmp_path / "large.toml"
    path.write_text(text, encoding="utf-8")
    from conftest import run_cli

    p = run_cli(["hertz", path, "--json"], tmp_path)
    assert p.returncode == 0
    cli_warnings = [l[len("warning: ") :] for l in p.stderr.splitlines() if l.startswith("warning: ")]
    assert cli_warnings
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        wheelrail.hertz(path)
    got = [str(w.message) for w in caught if issubclass(w.category, wheelrail.WheelrailWarning)]
    assert got == cli_warnings
    # the warning points at the caller's line, not into the package
    assert all(w.filename == __file__ for w in caught)


def test_exception_hierarchy():
    for cls in (wheelrail.CaseFileError, wheelrail.ValidationError, wheelrail.SolveError):
        assert issubclass(cls, wheelrail.WheelrailError)
    assert issubclass(wheelrail.WheelrailError, ValueError)
    assert issubclass(wheelrail.WheelrailWarning, UserWarning)
    assert wheelrail.WheelrailError.__module__ == "wheelrail"


def test_a_point_that_fails_is_returned_with_its_reason(tmp_path):
    """A curving point that does not converge, alone in its case. The
    command-line program exits 1 (no point converged, nothing written: its
    exit rule, docs/errors.md "Curving points that fail"); the library, and
    so the package, returns the point with converged = False, its reason
    (the program's line about the point) and the warnings."""
    from conftest import REPO

    data = (REPO / "data" / "profiles").as_posix()
    text = f"""
[wheelset]
profile = "{data}/avg_wheel.whl"
smoothing = "1 mm"
flange_back_distance = "1360 mm"
nominal_radius = "460 mm"

[track]
profile = "{data}/avg_HR.BAN"
smoothing = "0.5 mm"
gauge = "1435 mm"
rail_inclination = "1:40"

[geometry]
shift_min = "-8 mm"
shift_max = "8 mm"
shift_step = "0.1 mm"

[curving]
axle_load = "160 kN"
friction = 0.4
model = "heuristic"
speed = "12 m/s"
radius = "500 m"
direction = "right"
cant = "100 mm"
cant_base = "1500 mm"
"""
    path = tmp_path / "no_steady_state.toml"
    path.write_text(text, encoding="utf-8")
    expected = cli_error(["curve", path], tmp_path)
    assert "no operating point converged" in expected
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        (point,) = wheelrail.curve(path, columns=False)
    assert point["converged"] is False and point["x"] is None
    assert "outside the contact table" in point["reason"]
    assert any(point["reason"] in str(w.message) for w in caught if w.category is wheelrail.WheelrailWarning)


def test_a_result_that_overflows_is_a_solve_error(tmp_path):
    path = tmp_path / "huge.toml"
    path.write_text(hertz_text().replace('normal_load = "3500 lbf"', "normal_load = 1e300"), encoding="utf-8")
    expected = cli_error(["hertz", path], tmp_path)
    with pytest.raises(wheelrail.SolveError) as info:
        wheelrail.hertz(path)
    assert str(info.value) == expected
    assert "overflows" in expected
