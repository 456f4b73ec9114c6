"""Shared fixtures of the Python package's tests: the repository, the
command-line program they compare against, and a working directory at the
repository's root (case files name their profiles relative to themselves,
and results carry those names, so both sides read the same relative paths).
"""

import json
import os
import re
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]


def cli_path() -> Path:
    """The release binary (``$WHEELRAIL_CLI`` or ``target/release/wheelrail``)."""
    return Path(os.environ.get("WHEELRAIL_CLI", REPO / "target" / "release" / "wheelrail"))


def command_of(path: Path) -> str:
    """The command of an example, chosen as .ci/run's browser-test loop does."""
    text = path.read_text(encoding="utf-8")
    for section, command in (
        ("batch", "batch"),
        ("fem", "fem"),
        ("contact", "contact"),
        ("creep", "creep"),
        ("curving", "curve"),
        ("wheelset", "geometry"),
    ):
        if re.search(rf"^\[{section}\]", text, re.M):
            return command
    return "hertz"


def run_cli(args, tmp_path: Path):
    """Runs the command-line program from the repository's root."""
    exe = cli_path()
    if not exe.exists():
        pytest.fail(f"{exe} is missing: build it first (cargo build --release)")
    return subprocess.run(
        [str(exe), *map(str, args), "--out", str(tmp_path / "cli_out")],
        cwd=REPO,
        capture_output=True,
        text=True,
    )


def cli_error(args, tmp_path: Path) -> str:
    """The message after ``error: `` of a command that must fail."""
    p = run_cli(args, tmp_path)
    assert p.returncode == 1, (p.returncode, p.stderr)
    # the message runs from the last "error: " line to the end (a TOML
    # error quotes the line with a caret under the column; a curving case
    # whose points all fail tells each point's failure on its own line first)
    lines = p.stderr.splitlines()
    starts = [i for i, l in enumerate(lines) if l.startswith("error: ")]
    assert starts, p.stderr
    return "\n".join(lines[starts[-1] :])[len("error: ") :].rstrip("\n")


def cli_json(study: str, path: Path, tmp_path: Path):
    """``json.loads`` of ``wheelrail STUDY PATH --json``: from
    ``$WHEELRAIL_CLI_JSON_DIR/<stem>.json`` when .ci/run's example loop
    wrote it already (the same command on the same file), else run here."""
    saved = os.environ.get("WHEELRAIL_CLI_JSON_DIR")
    if saved and (Path(saved) / f"{path.stem}.json").exists():
        return json.loads((Path(saved) / f"{path.stem}.json").read_text(encoding="utf-8"))
    p = run_cli([study, path, "--json"], tmp_path)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


@pytest.fixture(autouse=True)
def at_repo_root(monkeypatch):
    monkeypatch.chdir(REPO)
