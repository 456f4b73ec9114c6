"""wheelrail: wheel/rail contact geometry, contact mechanics and wheelset
steady curving, from Python.

Every study of the command-line program ``wheelrail`` runs on a case given
as

* a :class:`pathlib.Path` (or any ``os.PathLike``) to a TOML case file;
* a ``str``: TOML text when it contains a newline or an ``=``, otherwise a
  path to a case file;
* a ``dict`` with the keys of a case file (``{"hertz": {"normal_load":
  "80 kN", ...}}``), which is written as TOML and read like a file.

The case is read by the same code as the command-line program's (same
units, defaults and messages; docs/case-files.md). Relative profile paths of
a file case are relative to the file's folder; of a text or dict case, to
``base_dir`` (default: the working directory).

Each study returns, with ``columns=True`` (the default), the study's JSON
document (what ``wheelrail STUDY CASE --json`` prints) as dicts of floats
and numpy arrays:

* a JSON object is a ``dict``;
* an array of numbers is a ``numpy.float64`` array (``int64`` when every
  entry is an integer), an array of booleans a ``bool`` array, and a
  ``null`` in a numeric array is ``NaN``;
* an array of objects that all have the same keys (a geometry table's rows,
  a sweep's points) is a dict of columns, one per key, each converted by
  these rules;
* an array of arrays (a point's contacts, a row's residuals) is a 2-D
  column, one row per entry, padded with ``NaN`` (``None`` in lists) where
  an entry is shorter than the longest; a padded ``int`` or ``bool`` column
  becomes ``float64``;
* anything else (strings, mixed entries, all-``null`` arrays) stays a
  ``list``.

``columns=False`` returns the JSON document itself as Python objects,
exactly ``json.loads`` of the command-line program's output.

Errors raise :class:`CaseFileError` (a file that cannot be read, malformed
TOML), :class:`ValidationError` (a ``[section] key`` missing or out of
range) or :class:`SolveError` (a numerical failure), subclasses of
:class:`WheelrailError` (a ``ValueError``), with the command-line program's
message. A study's warnings are issued as :class:`WheelrailWarning`.

The GIL is released while a case is read and solved, so threads (and Dask
workers with several threads) run studies in parallel.
"""

from __future__ import annotations

import math
import os
import warnings
from typing import Any, Mapping, Union

import numpy as np

from . import _native
from ._native import (
    CaseFileError,
    SolveError,
    ValidationError,
    WheelrailError,
    WheelrailWarning,
)

__all__ = [
    "STUDIES",
    "CaseFileError",
    "SolveError",
    "ValidationError",
    "WheelrailError",
    "WheelrailWarning",
    "batch_jobs",
    "columns",
    "contact",
    "creep",
    "curve",
    "geometry",
    "hertz",
    "is_toml_text",
    "profile",
    "run",
    "to_toml",
]

#: The studies :func:`run` knows, by their command names (the case
#: library's ``Study::ALL``): ``("hertz", "geometry", "creep", "contact", "curve")``.
STUDIES = tuple(_native.STUDIES)

Case = Union[str, "os.PathLike[str]", Mapping[str, Any]]


def run(
    study: str,
    case: Case,
    *,
    base_dir: Union[str, "os.PathLike[str]", None] = None,
    columns: bool = True,
    name: Union[str, "os.PathLike[str]", None] = None,
) -> Any:
    """Run one study on a case.

    ``study`` is a command name (``"hertz"``, ``"geometry"``, ``"creep"``,
    ``"contact"``, ``"curve"``: :data:`STUDIES`); ``case`` a path, TOML text or a
    dict (see the module's docstring); ``base_dir`` the folder relative
    profile paths of a text or dict case are taken from (default: the
    working directory; a file case uses its own folder); ``name`` names a
    text or dict case in messages instead of ``<string>``/``<dict>``, and
    its folder then anchors relative profile paths (a batch job's
    ``STUDY.toml#k``, :func:`batch_jobs`).

    Returns the study's result as columns of numpy arrays (``columns=True``,
    the rules in the module's docstring) or, with ``columns=False``, exactly
    the JSON document ``wheelrail STUDY CASE --json`` prints, as Python
    objects. Raises :class:`CaseFileError`, :class:`ValidationError` or
    :class:`SolveError`; warns with :class:`WheelrailWarning`.
    """
    if base_dir is not None:
        base_dir = os.fspath(base_dir)
    if name is not None:
        name = os.fspath(name)
    result, notes = _native.run(study, case, base_dir, name)
    for note in notes:
        warnings.warn(note, WheelrailWarning, stacklevel=_caller_level())
    return to_columns(result) if columns else result


def _caller_level() -> int:
    """The stack level of the first frame outside this module (so a warning
    names the user's line, whether it came through :func:`run` or a study
    function)."""
    import sys

    level = 1
    frame = sys._getframe(1)
    while frame is not None and frame.f_globals.get("__name__") == __name__:
        frame = frame.f_back
        level += 1
    return level


def hertz(case: Case, *, base_dir=None, columns: bool = True, name=None) -> Any:
    """Exact Hertz contact of a case's ``[hertz]`` (or ``[patch]``) section:
    semi-axes, pressure, approach, subsurface stresses, Kalker's
    coefficients (``wheelrail hertz``). See :func:`run`."""
    return run("hertz", case, base_dir=base_dir, columns=columns, name=name)


def geometry(case: Case, *, base_dir=None, columns: bool = True, name=None) -> Any:
    """Rigid wheelset/track contact table over lateral shifts (``wheelrail
    geometry``): ``rows`` as columns (``rows["y"]``, ``rows["roll"]``, ...,
    each contact side as 2-D columns), jumps, conicity, fit. See
    :func:`run`."""
    return run("geometry", case, base_dir=base_dir, columns=columns, name=name)


def creep(case: Case, *, base_dir=None, columns: bool = True, name=None) -> Any:
    """Creep forces of one contact patch by the case's models, at one
    creepage or along a sweep (``wheelrail creep``): columns ``model``,
    ``xi``, ``eta``, ``phi``, ``fx``, ``fy``, ``mz``, ``mu_n``. See
    :func:`run`."""
    return run("creep", case, base_dir=base_dir, columns=columns, name=name)


def contact(case: Case, *, base_dir=None, columns: bool = True, name=None) -> Any:
    """One contact problem by Kalker's exact half-space theory (``wheelrail
    contact``): forces, area, pressure, stick/slip counts. See :func:`run`."""
    return run("contact", case, base_dir=base_dir, columns=columns, name=name)


def curve(case: Case, *, base_dir=None, columns: bool = True, name=None) -> Any:
    """Steady curving of a free wheelset at one point or along a sweep
    (``wheelrail curve``): one column per point quantity (``radius``,
    ``x``, ``yaw``, ``converged``, ...), and ``contacts`` and ``wheels`` as
    2-D columns, one row per point and one column per contact (in the order
    the command-line program lists them; ``contacts["wheel"][i][k]`` says
    which wheel contact ``k`` of point ``i`` is on, padded slots are NaN).
    See :func:`run`."""
    return run("curve", case, base_dir=base_dir, columns=columns, name=name)


def profile(spec: Union[str, "os.PathLike[str]"], *, base_dir=None) -> dict:
    """The points of a profile: a file (SIMPACK ``.prr``/``.prw``, MiniProf
    ``.whl``/``.ban``, CSV; relative to ``base_dir``, default the working
    directory) or a built-in name (``"S1002"``, ``"UIC60"``), as read,
    before smoothing, in the canonical frame (docs/profiles.md).

    Returns a dict: ``name`` (the file or built-in name), ``source`` (the
    ``spec`` given), ``kind`` (``"wheel"``, ``"rail"``, or ``None`` when the
    file declares none), ``s`` and ``z`` (``float64`` arrays, metres: lateral
    toward the field side, vertical up) and ``lines`` (``int64``: each
    point's 1-based line in the file, 0 for built-in points). Raises
    :class:`CaseFileError` with the command-line program's message.
    """
    spec = os.fspath(spec)
    if base_dir is not None:
        base_dir = os.fspath(base_dir)
    d = _native.profile_points(spec, base_dir)
    return {
        "name": d["name"],
        "source": spec,
        "kind": d["kind"],
        "s": np.asarray(d["s"], dtype=np.float64),
        "z": np.asarray(d["z"], dtype=np.float64),
        "lines": np.asarray(d["lines"], dtype=np.int64),
    }


def batch_jobs(path: Union[str, "os.PathLike[str]"]) -> dict:
    """The jobs of a batch study file (``wheelrail batch STUDY.toml``,
    docs/batch.md) as the case library expands them, to run them elsewhere
    (a Dask cluster: examples/dask_study.py).

    Returns a dict: ``path``, ``study`` (``"curve"``), ``title``,
    ``columns`` and ``kinds`` (``"int"``, ``"float"``, ``"bool"``,
    ``"text"``) of the rows ``wheelrail batch`` writes, ``wheels`` and
    ``rails`` (the profile labels of the rows), ``vary`` (the varied keys)
    and ``jobs``: a list of dicts with ``index``, ``wheel``, ``rail``,
    ``values`` (of the varied keys, as written), ``group`` (jobs of one
    group share a contact table in ``wheelrail batch``), ``case`` (the
    job's case, TOML text) and ``name`` (``STUDY.toml#k``: pass it as
    ``run(..., name=job["name"])`` for the batch's messages and relative
    paths). Raises :class:`CaseFileError` or :class:`ValidationError`.
    """
    return _native.batch_jobs(os.fspath(path))


def is_toml_text(case: Any) -> bool:
    """Whether a case would be read as TOML text: a ``str`` holding a
    newline or an ``=``. Any other ``str`` is a path."""
    return _native.is_text(case)


def to_toml(case: Mapping[str, Any]) -> str:
    """The TOML text a dict case is turned into before it is read (values:
    bool, int, float, str, dict, list/tuple/numpy array, ``os.PathLike``)."""
    return _native.dict_to_toml(dict(case))


# ---- columns -------------------------------------------------------------

_NULL, _BOOL, _INT, _FLOAT, _STR, _LIST, _DICT, _OTHER = range(8)


def _kind(x: Any) -> int:
    if x is None:
        return _NULL
    if isinstance(x, bool):
        return _BOOL
    if isinstance(x, int):
        return _INT
    if isinstance(x, float):
        return _FLOAT
    if isinstance(x, str):
        return _STR
    if isinstance(x, list):
        return _LIST
    if isinstance(x, dict):
        return _DICT
    return _OTHER


def to_columns(value: Any) -> Any:
    """A JSON document (as :func:`run` with ``columns=False`` returns it) as
    dicts of columns of numpy arrays, by the rules in the module's
    docstring."""
    if isinstance(value, dict):
        return {k: to_columns(v) for k, v in value.items()}
    if isinstance(value, list):
        return _column(value)
    return value


columns = to_columns


def _column(items: list) -> Any:
    """One JSON array as a column."""
    if not items:
        return np.empty(0, dtype=np.float64)
    kinds = {_kind(x) for x in items}
    present = kinds - {_NULL}
    if not present:
        return list(items)
    if present <= {_INT, _FLOAT}:
        if kinds == {_INT}:
            return np.array(items, dtype=np.int64)
        return np.array([math.nan if x is None else x for x in items], dtype=np.float64)
    if kinds == {_BOOL}:
        return np.array(items, dtype=bool)
    if kinds == {_DICT}:
        keys = list(items[0])
        if all(list(x) == keys or set(x) == set(keys) for x in items):
            return {k: _column([x[k] for x in items]) for k in keys}
        return [to_columns(x) for x in items]
    if kinds == {_LIST}:
        lengths = [len(x) for x in items]
        flat = [y for x in items for y in x]
        if not flat:
            return [[] for _ in items]
        return _pad(_column(flat), lengths)
    return [to_columns(x) for x in items]


def _pad(col: Any, lengths: list) -> Any:
    """A column of the concatenated entries of ragged arrays, cut back into
    one row per array and padded to the longest."""
    n, width = len(lengths), max(lengths)
    starts = np.concatenate(([0], np.cumsum(lengths)))
    if isinstance(col, dict):
        return {k: _pad(v, lengths) for k, v in col.items()}
    if isinstance(col, np.ndarray):
        if all(m == width for m in lengths):
            return col.reshape((n, width) + col.shape[1:])
        out = np.full((n, width) + col.shape[1:], np.nan, dtype=np.float64)
        for i, m in enumerate(lengths):
            out[i, :m] = col[starts[i] : starts[i] + m]
        return out
    # a list column: one list per row, padded with None
    return [list(col[starts[i] : starts[i] + m]) + [None] * (width - m) for i, m in enumerate(lengths)]
