"""Type stubs of the Python package ``wheelrail`` (docs/python.md)."""

import os
from typing import Any, Mapping, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

_Path = Union[str, "os.PathLike[str]"]
Case = Union[str, "os.PathLike[str]", Mapping[str, Any]]

#: The studies :func:`run` knows, by their command names.
STUDIES: Tuple[str, ...]

class WheelrailError(ValueError):
    """Base class of the errors of wheelrail; the message is the command-line program's."""

class CaseFileError(WheelrailError):
    """A case or profile could not be read: missing or unreadable file, malformed TOML."""

class ValidationError(WheelrailError):
    """A case's ``[section] key`` is missing, unknown or out of range."""

class SolveError(WheelrailError):
    """A study failed numerically."""

class WheelrailWarning(UserWarning):
    """A warning of a study (the command-line program's ``warning: ...`` lines)."""

def run(
    study: str, case: Case, *, base_dir: Optional[_Path] = None, columns: bool = True, name: Optional[_Path] = None
) -> Any:
    """Run one study (``"hertz"``, ``"geometry"``, ``"creep"``, ``"contact"``,
    ``"curve"``) on a case; columns of numpy arrays, or with
    ``columns=False`` exactly the JSON document of ``wheelrail STUDY CASE --json``."""

def hertz(
    case: Case, *, base_dir: Optional[_Path] = None, columns: bool = True, name: Optional[_Path] = None
) -> dict[str, Any]:
    """Exact Hertz contact (``wheelrail hertz``)."""

def geometry(
    case: Case, *, base_dir: Optional[_Path] = None, columns: bool = True, name: Optional[_Path] = None
) -> dict[str, Any]:
    """Rigid wheelset/track contact table (``wheelrail geometry``); ``rows`` as columns."""

def creep(
    case: Case, *, base_dir: Optional[_Path] = None, columns: bool = True, name: Optional[_Path] = None
) -> Any:
    """Creep forces of one contact patch (``wheelrail creep``); one column per quantity."""

def contact(
    case: Case, *, base_dir: Optional[_Path] = None, columns: bool = True, name: Optional[_Path] = None
) -> Any:
    """One contact problem by Kalker's exact theory (``wheelrail contact``)."""

def curve(
    case: Case, *, base_dir: Optional[_Path] = None, columns: bool = True, name: Optional[_Path] = None
) -> Any:
    """Steady curving, one point or a sweep (``wheelrail curve``); contacts as 2-D columns."""

def profile(spec: _Path, *, base_dir: Optional[_Path] = None) -> dict[str, Any]:
    """A profile's points: ``name``, ``source``, ``kind``, ``s``, ``z`` (float64
    arrays, m), ``lines`` (int64)."""

def batch_jobs(path: _Path) -> dict[str, Any]:
    """The jobs of a batch study file as the case library expands them (``jobs``: ``index``,
    ``wheel``, ``rail``, ``values``, ``group``, ``case``, ``name``), and the batch's ``columns``."""

def is_toml_text(case: Any) -> bool:
    """Whether a case is read as TOML text (a str with a newline or an ``=``)."""

def to_toml(case: Mapping[str, Any]) -> str:
    """The TOML text a dict case is turned into."""

def to_columns(value: Any) -> Any:
    """A JSON document as dicts of columns of numpy arrays."""

columns = to_columns
