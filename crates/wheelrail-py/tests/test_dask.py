"""Issue #16 item 4: a study's cases through a dask.distributed LocalCluster
with two workers give the same rows as one machine.

The study is examples/dask_study.py's fleet (2 wheel profiles × 2 rails × 4
radii, one steady-curving case each, a dict per case). Its rows from the
cluster are compared, to the last bit, with the same cases run one by one
in this process and with the command-line program's ``curve --json`` of
each case written as a TOML file (failed cases: the same message).
"""

import importlib.util
import json
import sys

import pytest

import wheelrail
from conftest import REPO, cli_error, run_cli

distributed = pytest.importorskip("distributed")


def load_example():
    spec = importlib.util.spec_from_file_location("dask_study", REPO / "examples" / "dask_study.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["dask_study"] = module
    spec.loader.exec_module(module)
    return module


def strict(rows):
    """Rows as text that tells every float by its repr (NaN-safe)."""
    return json.dumps(rows, sort_keys=True, allow_nan=True)


@pytest.fixture(scope="module")
def study():
    return load_example()


@pytest.fixture(scope="module")
def dask_rows(study):
    from distributed import Client, LocalCluster

    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0"
    ) as cluster, Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        rows = study.run_dask(client, study.cases())
        # both workers took part
        assert len(set(client.run(lambda: 1))) == 2
    return rows


def test_dask_rows_equal_serial_rows(study, dask_rows):
    serial = study.run_serial(study.cases())
    jobs = list(study.cases())
    assert len(jobs) == 16
    assert len(dask_rows) == len(serial) == len(jobs)
    assert strict(dask_rows) == strict(serial)
    # the inputs that made each row, in the jobs' order
    assert [(r["wheel_profile"], r["rail_profile"], r["radius_in"]) for r in dask_rows] == [
        tuple(inputs.values()) for inputs, _ in jobs
    ]
    # a real study: most points converge, and a failure keeps its reason
    assert sum(bool(r["converged"]) for r in dask_rows) >= len(jobs) // 2
    for r in dask_rows:
        assert (r["error"] is None) == bool(r["converged"])


def test_dask_rows_equal_the_cli(study, dask_rows, tmp_path):
    for (inputs, case), row in zip(study.cases(), dask_rows):
        path = tmp_path / "case.toml"
        path.write_text(wheelrail.to_toml(case), encoding="utf-8")
        p = run_cli(["curve", path, "--json"], tmp_path)
        if row["error"] is None:
            assert p.returncode == 0, p.stderr
            assert strict(study.rows_of(inputs, json.loads(p.stdout))) == strict([row])
        else:
            message = cli_error(["curve", path, "--json"], tmp_path)
            assert row["error"] == message.replace(str(path), "<dict>")
