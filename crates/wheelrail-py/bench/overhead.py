"""Python call overhead per study against the same study in Rust.

For each case, times (best of N after a warm-up run, wall clock):

* ``rust``: ``Study::run`` on the case file in Rust alone, looped inside the
  extension module (``wheelrail._native.time_study``: read, validate, solve;
  no Python objects);
* ``raw``: ``wheelrail.run(study, path, columns=False)`` from Python (the
  case read from the path, the solve with the GIL released, the JSON result
  turned into Python objects);
* ``columns``: ``wheelrail.run(study, path)`` (the same, then numpy columns);
* ``dict``: the case as a dict (``tomllib``), turned into TOML in Rust;
* ``cli``: ``wheelrail STUDY PATH --json`` as a process (start, output
  files, JSON printing included), for scale.

The methods run interleaved, ``--repeats`` times each, and the best time of
each is kept. The overhead is (python - rust) / rust. Run from the repository's root:

    python crates/wheelrail-py/bench/overhead.py [--repeats 10]
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time
import tomllib
from pathlib import Path

import wheelrail
from wheelrail import _native

CASES = [
    ("curve", "examples/mbench_curving.toml"),
    ("curve", "examples/thesis_curving_radius.toml"),
    ("geometry", "examples/mbench_s1002_uic60.toml"),
    ("creep", "examples/thesis_ex1_creep.toml"),
    ("hertz", "examples/thesis_ex1_hertz.toml"),
    ("contact", "examples/thesis_ex1_exact.toml"),
]


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


def best(f, repeats):
    f()  # warm-up (page cache, lazily built tables)
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=30)
    ap.add_argument("--cli", default="target/release/wheelrail")
    args = ap.parse_args()
    n = args.repeats
    print(f"{os.cpu_count()} cores, best of {n}; times in ms; overhead = (python - rust) / rust")
    print(f"{'case':40s} {'rust':>9s} {'raw':>9s} {'columns':>9s} {'dict':>9s} {'cli':>9s}  raw%  col%  dict%")
    for study, path in CASES:
        with open(path, "rb") as f:
            as_dict = tomllib.load(f)
        base = str(Path(path).parent)
        # interleaved, so that a load from elsewhere on the machine hits
        # every method alike; the best of each
        runs = {
            "rust": lambda: _native.time_study(study, path, 1)[0],
            "raw": lambda: timed(lambda: wheelrail.run(study, path, columns=False)),
            "col": lambda: timed(lambda: wheelrail.run(study, path)),
            "dct": lambda: timed(lambda: wheelrail.run(study, as_dict, base_dir=base)),
        }
        for f in runs.values():
            f()  # warm-up
        times = {k: [] for k in runs}
        for _ in range(n):
            for k, f in runs.items():
                times[k].append(f())
        rust, raw, col, dct = (min(times[k]) for k in ("rust", "raw", "col", "dct"))
        with tempfile.TemporaryDirectory() as out:
            cli = best(
                lambda: subprocess.run(
                    [args.cli, study, path, "--json", "--out", out], capture_output=True, check=True
                ),
                max(3, n // 3),
            )
        pct = lambda t: 100 * (t - rust) / rust
        print(
            f"{study + ' ' + Path(path).stem:40s} {1e3 * rust:9.3f} {1e3 * raw:9.3f} {1e3 * col:9.3f} "
            f"{1e3 * dct:9.3f} {1e3 * cli:9.3f} {pct(raw):5.1f} {pct(col):5.1f} {pct(dct):5.1f}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
