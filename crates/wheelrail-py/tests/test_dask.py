"""Issue #16 item 4: a batch study's cases run through a dask.distributed
LocalCluster (2 worker processes) with the Python package give the same
rows as ``wheelrail batch`` on one machine.

The study is examples/fleet_study.toml's (the measured and design wheels on
both rails, a radius sweep), shortened to 4 points and with the friction
varied over two values, so it has 12 jobs. examples/dask_study.py expands it
with ``wheelrail.batch_jobs``, runs each job's case on the cluster through
``wheelrail.curve`` and writes its points in batch.csv's columns; the rows
must equal, to the last bit, those ``wheelrail batch`` writes, and those of
the same jobs run one after the other in this process.
"""

import importlib.util
import json
import sys

import pytest

import wheelrail
from conftest import REPO, run_cli

distributed = pytest.importorskip("distributed")


def load_example():
    spec = importlib.util.spec_from_file_location("dask_study", REPO / "examples" / "dask_study.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["dask_study"] = module
    spec.loader.exec_module(module)
    return module


def strict(rows):
    """Rows as text that tells every float by its repr."""
    return json.dumps(rows, allow_nan=True)


@pytest.fixture(scope="module")
def example():
    return load_example()


@pytest.fixture(scope="module")
def study_file(tmp_path_factory):
    text = (REPO / "examples" / "fleet_study.toml").read_text(encoding="utf-8")
    data = (REPO / "data" / "profiles").as_posix()
    assert text.count('"../data/profiles/') == 2 and "points = 20" in text
    text = text.replace('"../data/profiles/', f'"{data}/').replace("points = 20", "points = 4")
    text += '\n[batch.vary]\n"curving.friction" = [0.3, 0.4]\n'
    path = tmp_path_factory.mktemp("dask_study") / "fleet.toml"
    path.write_text(text, encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def study(study_file):
    s = wheelrail.batch_jobs(study_file)
    assert s["study"] == "curve" and s["vary"] == ["curving.friction"]
    assert len(s["wheels"]) >= 2 and len(s["rails"]) == 2
    assert len(s["jobs"]) == 2 * len(s["wheels"]) * len(s["rails"])
    return s


@pytest.fixture(scope="module")
def dask_rows(example, study):
    from distributed import Client, LocalCluster

    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0"
    ) as cluster, Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        rows = example.run_dask(client, study)
    return rows


def test_dask_rows_equal_wheelrail_batch(example, study, study_file, dask_rows, tmp_path):
    p = run_cli(["batch", study_file], tmp_path)
    assert p.returncode == 0, p.stderr
    batch = example.read_batch_csv(tmp_path / "cli_out" / "batch.csv", study)
    assert len(dask_rows) == len(batch) >= len(study["jobs"])
    for got, want in zip(dask_rows, batch):
        assert strict(got) == strict(want), (got[:4], want[:4])
    # a real study: most points converge
    converged = study["columns"].index("converged")
    assert sum(bool(r[converged]) for r in dask_rows) > len(dask_rows) // 2


def test_dask_rows_equal_serial_rows(example, study, dask_rows):
    assert strict(dask_rows) == strict(example.run_serial(study))


def test_batch_jobs_errors(tmp_path):
    with pytest.raises(wheelrail.CaseFileError):
        wheelrail.batch_jobs(tmp_path / "nothere.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text('[batch]\nstudy = "curve"\nwheels = []\n', encoding="utf-8")
    with pytest.raises(wheelrail.WheelrailError):
        wheelrail.batch_jobs(bad)
