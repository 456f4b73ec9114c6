"""A batch study's cases run through Dask with the Python package.

The study file is one ``wheelrail batch`` reads (default
``examples/fleet_study.toml``: the measured and design wheels against both
rails over a radius sweep; docs/batch.md). ``wheelrail.batch_jobs`` expands
it into its jobs, as ``wheelrail batch`` does; each job's case runs as one
task on a ``dask.distributed.LocalCluster`` (two worker processes, one
thread each) through ``wheelrail.curve``; the result is one row per
operating point in the columns of ``wheelrail batch``'s ``batch.csv`` (job,
point, wheel, rail, the varied keys, then ``curve.csv``'s columns), as
Python values (``float``, ``int``, ``bool``, ``str``, ``None`` for an empty
cell). A job whose case fails as a whole is one row with its reason.

    pip install ./crates/wheelrail-py "dask[distributed]"
    python examples/dask_study.py                       # the rows as CSV on stdout
    python examples/dask_study.py STUDY.toml --out rows.csv --workers 2

``crates/wheelrail-py/tests/test_dask.py`` checks that these rows equal the
rows of ``wheelrail batch STUDY.toml`` (docs/python.md, "Dask").
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from pathlib import Path
from typing import Any, Dict, List, Optional

import wheelrail

HERE = Path(__file__).resolve().parent

#: the quantities of a contact in curve.csv, in order: (column suffix, JSON key)
CONTACT = [
    ("n_n", "n"),
    ("fx_n", "fx"),
    ("fy_n", "fy"),
    ("mz_nm", "mz"),
    ("delta_rad", "delta"),
    ("r_m", "r"),
    ("xi", "xi"),
    ("eta", "eta"),
    ("phi_1_m", "phi"),
    ("area_m2", "area"),
    ("p_max_pa", "p_max"),
    ("wear_n", "wear_number"),
]

#: curve.csv's point quantities: (column, JSON key)
POINT = [
    ("speed_m_s", "speed"),
    ("radius_m", "radius"),
    ("cant_deficiency_rad", "cant_deficiency"),
    ("x_m", "x"),
    ("yaw_rad", "yaw"),
    ("spin_change_rad_s", "spin_change"),
    ("angle_of_attack_rad", "angle_of_attack"),
    ("roll_rad", "roll"),
    ("regime", "regime"),
    ("two_point", "two_point"),
    ("converged", "converged"),
    ("iterations", "iterations"),
    ("residual_max", "residual_max"),
]


def point_row(p: Dict[str, Any]) -> Dict[str, Any]:
    """One point of ``wheelrail.curve(..., columns=False)`` in curve.csv's
    columns: up to two contacts per wheel (in the point's order), the
    wheel's L/V, Nadal limit and wear number, the reason."""
    row = {col: p[key] for col, key in POINT}
    if row["radius_m"] is None:  # tangent track (curve.csv writes inf)
        row["radius_m"] = math.inf
    for wheel in ("left", "right"):
        contacts = [c for c in p["contacts"] if c["wheel"] == wheel]
        for slot in range(2):
            c = contacts[slot] if slot < len(contacts) else None
            row[f"{wheel}{slot + 1}_kind"] = c["kind"] if c else None
            for col, key in CONTACT:
                row[f"{wheel}{slot + 1}_{col}"] = c[key] if c else None
        w = next((w for w in p["wheels"] if w["wheel"] == wheel), None)
        row[f"{wheel}_l_over_v"] = w["l_over_v"] if w else None
        row[f"{wheel}_nadal_limit"] = w["nadal_limit"] if w else None
        row[f"{wheel}_wear_n"] = w["wear_number"] if w else None
    row["reason"] = p["reason"]
    return row


def job_rows(job: Dict[str, Any], vary: List[str], columns: List[str]) -> List[List[Any]]:
    """Runs one job's case through the package (on a Dask worker or here):
    its rows in ``columns``, or one failed row carrying the message."""
    inputs = {"job": job["index"], "wheel": job["wheel"], "rail": job["rail"]}
    inputs.update(zip(vary, job["values"]))
    try:
        points = wheelrail.curve(job["case"], name=job["name"], columns=False)
    except wheelrail.WheelrailError as e:
        row = {c: None for c in columns}
        row.update(inputs, point=0, converged=False, two_point=False, reason=str(e))
        return [[row[c] for c in columns]]
    rows = []
    for k, p in enumerate(points):
        row = dict(inputs, point=k)
        row.update(point_row(p))
        rows.append([row[c] for c in columns])
    return rows


def run_dask(client, study: Dict[str, Any]) -> List[List[Any]]:
    """The rows of every job of ``study`` (:func:`wheelrail.batch_jobs`),
    one Dask task per job, in the jobs' order."""
    if __name__ != "__main__":
        # imported as a module (by a test): the workers import it by name,
        # from this file's folder (as __main__, its functions travel by value)
        client.run(exec, f"import sys\nif {str(HERE)!r} not in sys.path: sys.path.insert(0, {str(HERE)!r})")
    futures = client.map(
        job_rows, study["jobs"], vary=study["vary"], columns=study["columns"], pure=False
    )
    return [row for rows in client.gather(futures) for row in rows]


def run_serial(study: Dict[str, Any]) -> List[List[Any]]:
    """The same rows, one job after the other in this process."""
    return [row for job in study["jobs"] for row in job_rows(job, study["vary"], study["columns"])]


def read_batch_csv(path: Path, study: Dict[str, Any]) -> List[List[Any]]:
    """``wheelrail batch``'s ``batch.csv`` as Python values by the batch's
    column kinds (an empty cell is None; numbers are written in shortest
    round-trip form, so they read back to the same float)."""
    kinds = study["kinds"]
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.reader(f)
        header = next(reader)
        assert header == study["columns"], (header, study["columns"])
        out = []
        for cells in reader:
            row = []
            for cell, kind in zip(cells, kinds):
                if cell == "":
                    row.append(None)
                elif kind == "float":
                    row.append(float(cell))
                elif kind == "int":
                    row.append(int(cell))
                elif kind == "bool":
                    row.append({"true": True, "false": False}[cell])
                else:
                    row.append(cell)
            out.append(row)
    return out


def write_csv(study: Dict[str, Any], rows: List[List[Any]], out) -> None:
    """The rows as CSV (empty cells for None; floats in full precision)."""
    w = csv.writer(out)
    w.writerow(study["columns"])
    for r in rows:
        w.writerow(["" if v is None else (repr(v) if isinstance(v, float) else v) for v in r])


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("study", nargs="?", type=Path, default=HERE / "fleet_study.toml", help="batch study file")
    ap.add_argument("--workers", type=int, default=2, help="Dask worker processes (default 2)")
    ap.add_argument("--out", type=Path, help="CSV file to write (default: stdout)")
    args = ap.parse_args(argv)
    from dask.distributed import Client, LocalCluster

    study = wheelrail.batch_jobs(args.study)
    with LocalCluster(n_workers=args.workers, threads_per_worker=1, dashboard_address=":0") as cluster:
        with Client(cluster) as client:
            rows = run_dask(client, study)
    if args.out:
        with open(args.out, "w", newline="", encoding="utf-8") as f:
            write_csv(study, rows, f)
    else:
        write_csv(study, rows, sys.stdout)
    converged = study["columns"].index("converged")
    failed = sum(1 for r in rows if not r[converged])
    print(f"{len(study['jobs'])} jobs, {len(rows)} rows, {failed} not converged", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
