"""A small fleet study run through Dask with the Python package.

Every wheel profile of a small fleet (the design S1002 and the measured
``data/profiles/avg_wheel.whl``) against both rails (the design UIC60 and
the measured ``data/profiles/avg_HR.BAN``), over a list of curve radii: one
steady-curving case per (wheel, rail, radius), each a dict given to
``wheelrail.curve``, run on a ``dask.distributed.LocalCluster`` with two
worker processes. The result is one row per operating point with the inputs
that made it; a point that fails is kept, with its reason.

    pip install ./crates/wheelrail-py "dask[distributed]"
    python examples/dask_study.py            # prints the rows as CSV
    python examples/dask_study.py --out rows.csv --workers 2

``crates/wheelrail-py/tests/test_dask.py`` runs it and checks its rows
against the same cases run one by one through the package and through the
command-line program (docs/python.md, "Dask").
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path
from typing import Any, Dict, Iterator, List, Tuple

import wheelrail

DATA = Path(__file__).resolve().parent.parent / "data" / "profiles"

#: the wheel profiles: name → the [wheelset] keys that say the profile
WHEELS: Dict[str, Dict[str, Any]] = {
    "S1002": {"profile": "S1002"},
    "avg_wheel": {"profile": str(DATA / "avg_wheel.whl"), "smoothing": "1 mm"},
}

#: the rail profiles: name → the [track] keys that say the profile
RAILS: Dict[str, Dict[str, Any]] = {
    # the benchmark's rail file already carries the 1:40 cant
    "UIC60": {"profile": "UIC60", "profile_is_canted": True},
    "avg_HR": {"profile": str(DATA / "avg_HR.BAN"), "smoothing": "0.5 mm"},
}

#: the curve radii [m]
RADII = [3000.0, 1000.0, 500.0, 300.0]

#: what every case shares: the Manchester benchmark's wheelset and track
#: (examples/mbench_curving.toml) at 12 m/s with 100 mm cant
BASE: Dict[str, Any] = {
    "wheelset": {"flange_back_distance": "1360 mm", "nominal_radius": "460 mm"},
    "track": {"gauge": "1435 mm", "rail_inclination": "1:40"},
    "geometry": {"shift_min": "-8 mm", "shift_max": "8 mm", "shift_step": "0.1 mm"},
    "curving": {
        "axle_load": "160 kN",
        "friction": 0.4,
        "model": "heuristic",
        "speed": "12 m/s",
        "direction": "right",
        "cant": "100 mm",
        "cant_base": "1500 mm",
    },
}

#: the point quantities a row carries (the rest of `wheelrail curve --json`'s
#: point is per contact); per wheel: the `wheels` entries with _left/_right
POINT_KEYS = [
    "speed",
    "radius",
    "cant_deficiency",
    "x",
    "yaw",
    "spin_change",
    "angle_of_attack",
    "roll",
    "regime",
    "two_point",
    "converged",
    "iterations",
    "residual_max",
    "reason",
]
WHEEL_KEYS = ["l_over_v", "nadal_limit", "max_delta", "wear_number"]
COLUMNS = ["wheel_profile", "rail_profile", "radius_in"] + POINT_KEYS + [
    f"{k}_{side}" for side in ("left", "right") for k in WHEEL_KEYS
] + ["error"]


def cases(
    wheels: Dict[str, Dict[str, Any]] = WHEELS,
    rails: Dict[str, Dict[str, Any]] = RAILS,
    radii: List[float] = RADII,
) -> Iterator[Tuple[Dict[str, Any], Dict[str, Any]]]:
    """The study's cases, in a fixed order: (inputs, case dict) for every
    wheel × rail × radius."""
    for wname, wkeys in wheels.items():
        for rname, rkeys in rails.items():
            for radius in radii:
                case = {
                    "title": f"{wname} on {rname}, R = {radius:g} m",
                    "wheelset": {**wkeys, **BASE["wheelset"]},
                    "track": {**rkeys, **BASE["track"]},
                    "geometry": dict(BASE["geometry"]),
                    "curving": {**BASE["curving"], "radius": f"{radius!r} m"},
                }
                inputs = {"wheel_profile": wname, "rail_profile": rname, "radius_in": radius}
                yield inputs, case


def rows_of(inputs: Dict[str, Any], points: List[Dict[str, Any]]) -> List[Dict[str, Any]]:
    """One row per point of a `wheelrail curve` result (the raw form)."""
    rows = []
    for p in points:
        row: Dict[str, Any] = dict(inputs)
        row.update({k: p[k] for k in POINT_KEYS})
        for w in p["wheels"]:
            row.update({f"{k}_{w['wheel']}": w[k] for k in WHEEL_KEYS})
        row["error"] = None
        rows.append(row)
    return rows


def failed_row(inputs: Dict[str, Any], message: str) -> Dict[str, Any]:
    """The row of a case that failed: its inputs, the reason, no numbers."""
    row = {c: None for c in COLUMNS}
    row.update(inputs)
    row["converged"] = False
    row["error"] = message
    return row


def run_case(job: Tuple[Dict[str, Any], Dict[str, Any]]) -> List[Dict[str, Any]]:
    """Runs one case through the package (on a Dask worker or here): its
    rows, or one failed row carrying the error's message."""
    inputs, case = job
    try:
        points = wheelrail.curve(case, columns=False)
    except wheelrail.WheelrailError as e:
        return [failed_row(inputs, str(e))]
    return rows_of(inputs, points)


def run_serial(jobs) -> List[Dict[str, Any]]:
    """The rows of the jobs, one after the other in this process."""
    return [row for job in jobs for row in run_case(job)]


def run_dask(client, jobs) -> List[Dict[str, Any]]:
    """The rows of the jobs, one Dask task per case, in the jobs' order."""
    if __name__ != "__main__":
        # imported as a module (by a test): the workers import it by name,
        # from this file's folder (as __main__, its functions travel by value)
        here = str(Path(__file__).resolve().parent)
        client.run(exec, f"import sys\nif {here!r} not in sys.path: sys.path.insert(0, {here!r})")
    jobs = list(jobs)
    futures = client.map(run_case, jobs, pure=False)
    return [row for rows in client.gather(futures) for row in rows]


def write_csv(rows: List[Dict[str, Any]], out) -> None:
    """The rows as CSV (empty cells for None; floats in full precision)."""
    w = csv.writer(out)
    w.writerow(COLUMNS)
    for r in rows:
        w.writerow(["" if r[c] is None else (repr(r[c]) if isinstance(r[c], float) else r[c]) for c in COLUMNS])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--workers", type=int, default=2, help="Dask worker processes (default 2)")
    ap.add_argument("--out", type=Path, help="CSV file to write (default: stdout)")
    args = ap.parse_args(argv)
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=args.workers, threads_per_worker=1, dashboard_address=":0") as cluster:
        with Client(cluster) as client:
            rows = run_dask(client, cases())
    if args.out:
        with open(args.out, "w", newline="", encoding="utf-8") as f:
            write_csv(rows, f)
        print(f"{len(rows)} rows to {args.out}", file=sys.stderr)
    else:
        write_csv(rows, sys.stdout)
    failed = sum(1 for r in rows if r["error"] or not r["converged"])
    print(f"{len(rows)} points, {failed} failed", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
