"""Every shipped example through the package equals the command-line
program's ``--json`` of it, to the last bit (issue #16: same code path)."""

import json
from pathlib import Path

import pytest

import wheelrail
from conftest import REPO, cli_json, command_of

EXAMPLES = sorted((REPO / "examples").glob("*.toml"))


def strict(value) -> str:
    """A text that tells every float by its shortest round-trip repr (so
    0.0 and -0.0, 1 and 1.0 differ), with keys in a fixed order."""
    return json.dumps(value, sort_keys=True, allow_nan=False)


def without_timings(value):
    """The FE result without its wall-clock ``time_s`` entries (they are
    measured, not computed, and differ from run to run)."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k != "time_s"}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def test_every_example_is_here():
    assert len(EXAMPLES) >= 15
    assert {command_of(p) for p in EXAMPLES} == set(wheelrail.STUDIES)


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_example_equals_cli_json(path: Path, tmp_path):
    study = command_of(path)
    rel = path.relative_to(REPO)
    expected = cli_json(study, rel, tmp_path)
    got = wheelrail.run(study, rel, columns=False)
    if study == "fem":
        expected, got = without_timings(expected), without_timings(got)
    assert got == expected
    assert strict(got) == strict(expected)
