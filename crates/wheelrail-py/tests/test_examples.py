"""Every shipped example of the studies the package runs (all but the
``fem`` and ``batch`` ones: the case library has no such study) through the
package equals the command-line program's ``--json`` of it, to the last bit
(issue #16: same code path)."""

import json
from pathlib import Path

import pytest

import wheelrail
from conftest import REPO, cli_json, command_of

ALL_EXAMPLES = sorted((REPO / "examples").glob("*.toml"))
EXAMPLES = [p for p in ALL_EXAMPLES if command_of(p) in wheelrail.STUDIES]


def strict(value) -> str:
    """A text that tells every float by its shortest round-trip repr (so
    0.0 and -0.0, 1 and 1.0 differ), with keys in a fixed order."""
    return json.dumps(value, sort_keys=True, allow_nan=False)


def test_every_example_is_here():
    assert len(EXAMPLES) >= 12
    assert {command_of(p) for p in EXAMPLES} == set(wheelrail.STUDIES)
    assert {command_of(p) for p in ALL_EXAMPLES} - set(wheelrail.STUDIES) <= {"fem", "batch"}


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_example_equals_cli_json(path: Path, tmp_path):
    study = command_of(path)
    rel = path.relative_to(REPO)
    expected = cli_json(study, rel, tmp_path)
    got = wheelrail.run(study, rel, columns=False)
    assert got == expected
    assert strict(got) == strict(expected)
