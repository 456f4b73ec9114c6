//! `wheelrail._native`: the compiled half of the Python package `wheelrail`.
//!
//! It binds the case library (`wheelrail-case`): a case given as a file
//! path, a TOML string or a Python dict becomes a [`CaseFile`] the same way
//! the command-line program reads one, a study runs on it with the GIL
//! released, and its result comes back as the JSON document that
//! `wheelrail STUDY CASE --json` prints, turned into Python objects
//! (`dict`, `list`, `float`, `int`, `bool`, `str`, `None`). The Python half
//! (`python/wheelrail/__init__.py`) turns that into columns of numpy
//! arrays, issues the study's warnings and documents the API
//! (docs/python.md).
//!
//! Errors are the library's [`CaseError`]s, raised as
//! `wheelrail.CaseFileError` (file unreadable, TOML syntax),
//! `wheelrail.ValidationError` (a `[section] key` missing or out of range)
//! or `wheelrail.SolveError` (a numerical failure), all subclasses of
//! `wheelrail.WheelrailError` (itself a `ValueError`), with the message the
//! command-line program prints after `error: `.

use pyo3::create_exception;
use pyo3::exceptions::{PyTypeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyList, PyString, PyTuple};
use std::path::{Path, PathBuf};
use wheelrail_case::error::error_text;
use wheelrail_case::{CaseError, CaseFile, ErrorKind, Study};

create_exception!(
    wheelrail,
    WheelrailError,
    PyValueError,
    "Base class of the errors of wheelrail (a ValueError); the message is the command-line program's."
);
create_exception!(
    wheelrail,
    CaseFileError,
    WheelrailError,
    "A case or profile could not be read: the file is missing or unreadable, or the TOML is malformed."
);
create_exception!(
    wheelrail,
    ValidationError,
    WheelrailError,
    "A case's `[section] key` is missing, unknown or out of range."
);
create_exception!(
    wheelrail,
    SolveError,
    WheelrailError,
    "A study failed numerically (no convergence, a non-finite result)."
);
create_exception!(
    wheelrail,
    WheelrailWarning,
    PyUserWarning,
    "A warning of a study (the command-line program's `warning: ...` lines)."
);

/// The Python exception of a library error.
fn to_py_err(e: CaseError) -> PyErr {
    match e.kind {
        ErrorKind::Input => CaseFileError::new_err(e.message),
        ErrorKind::Invalid => ValidationError::new_err(e.message),
        ErrorKind::Solve => SolveError::new_err(e.message),
    }
}

/// How a case was given, once taken out of Python objects.
enum Source {
    /// a TOML file on disk
    Path(PathBuf),
    /// TOML text and the name it goes by in messages (its folder anchors
    /// relative profile paths)
    Text(String, PathBuf),
}

/// The name of a case given as text or a dict: `<string>` or `<dict>` in
/// `base_dir` (default: the working directory, which is what an empty parent
/// means to the profile loader).
fn text_name(label: &str, base_dir: Option<&Path>) -> PathBuf {
    match base_dir {
        Some(dir) => dir.join(label),
        None => PathBuf::from(label),
    }
}

/// Whether a string case is TOML text rather than a path: it holds a
/// newline or an `=` (no case-file path needs either, and every non-empty
/// case has a `key = value` line).
fn is_toml_text(s: &str) -> bool {
    s.contains('\n') || s.contains('=')
}

/// The case of a Python argument: a dict (→ TOML text), a str (text or a
/// path, [`is_toml_text`]) or an `os.PathLike`.
fn source_of(case: &Bound<'_, PyAny>, base_dir: Option<&Path>) -> PyResult<Source> {
    if let Ok(dict) = case.cast::<PyDict>() {
        let table = dict_to_table(dict, "")?;
        let text = toml::to_string(&table)
            .map_err(|e| PyTypeError::new_err(format!("the case dict has no TOML form: {e}")))?;
        return Ok(Source::Text(text, text_name("<dict>", base_dir)));
    }
    if let Ok(s) = case.cast::<PyString>() {
        let s = s.to_cow()?;
        return Ok(if is_toml_text(&s) {
            Source::Text(s.into_owned(), text_name("<string>", base_dir))
        } else {
            Source::Path(PathBuf::from(&*s))
        });
    }
    match case.extract::<PathBuf>() {
        Ok(p) => Ok(Source::Path(p)),
        Err(_) => Err(PyTypeError::new_err(format!(
            "a case is a path (str or os.PathLike), TOML text (str) or a dict, not {}",
            case.get_type().name()?
        ))),
    }
}

/// The dotted key of `key` under `prefix`, for messages.
fn dotted(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}

/// A Python dict as a TOML table (keys must be str).
fn dict_to_table(dict: &Bound<'_, PyDict>, prefix: &str) -> PyResult<toml::Table> {
    let mut table = toml::Table::new();
    for (k, v) in dict.iter() {
        let key: String = k.extract().map_err(|_| {
            PyTypeError::new_err(format!(
                "case dict keys are str; {} under '{prefix}' is not",
                k.repr().map(|r| r.to_string()).unwrap_or_default()
            ))
        })?;
        let at = dotted(prefix, &key);
        table.insert(key, to_toml(&v, &at)?);
    }
    Ok(table)
}

/// One Python value as a TOML value: bool, int, float, str, dict, a
/// sequence (list, tuple, numpy array), or an `os.PathLike` (a string).
fn to_toml(v: &Bound<'_, PyAny>, at: &str) -> PyResult<toml::Value> {
    if let Ok(b) = v.cast::<PyBool>() {
        return Ok(toml::Value::Boolean(b.is_true()));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        return Ok(toml::Value::Table(dict_to_table(d, at)?));
    }
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(toml::Value::String(s.to_cow()?.into_owned()));
    }
    if let Ok(f) = v.cast::<PyFloat>() {
        return Ok(toml::Value::Float(f.value()));
    }
    // int and anything with __index__ (numpy integers)
    if v.hasattr("__index__")? {
        let i: i64 = v.extract().map_err(|_| {
            PyTypeError::new_err(format!(
                "case key '{at}': the integer {} does not fit in 64 bits",
                v.repr().map(|r| r.to_string()).unwrap_or_default()
            ))
        })?;
        return Ok(toml::Value::Integer(i));
    }
    if v.hasattr("__float__")? {
        return Ok(toml::Value::Float(v.extract()?));
    }
    if v.hasattr("__fspath__")? {
        let p: PathBuf = v.extract()?;
        return Ok(toml::Value::String(p.to_string_lossy().into_owned()));
    }
    if v.cast::<PyList>().is_ok() || v.cast::<PyTuple>().is_ok() || v.hasattr("tolist")? {
        let mut items = Vec::new();
        for (i, item) in v.try_iter()?.enumerate() {
            items.push(to_toml(&item?, &format!("{at}[{i}]"))?);
        }
        return Ok(toml::Value::Array(items));
    }
    Err(PyTypeError::new_err(format!(
        "case key '{at}': a {} has no TOML form (use bool, int, float, str, dict or list)",
        v.get_type().name()?
    )))
}

/// A JSON value as Python objects: objects → dict, arrays → list, numbers
/// → int or float as JSON has them (so the result equals `json.loads` of the
/// command-line program's `--json`).
fn json_to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_pyobject(py)?.into_any()
            } else if let Some(u) = n.as_u64() {
                u.into_pyobject(py)?.into_any()
            } else {
                PyFloat::new(py, n.as_f64().unwrap_or(f64::NAN)).into_any()
            }
        }
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(json_to_py(py, item)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, item) in map {
                dict.set_item(k, json_to_py(py, item)?)?;
            }
            dict.into_any()
        }
    })
}

/// The study of a command name, or a `ValueError` listing them.
fn study_of(name: &str) -> PyResult<Study> {
    Study::from_name(name).ok_or_else(|| {
        let names: Vec<&str> = Study::ALL.iter().map(Study::name).collect();
        PyValueError::new_err(format!("unknown study '{name}' (one of {})", names.join(", ")))
    })
}

/// Runs `study` on `case` and returns `(result, warnings)`: the result as
/// the JSON document `wheelrail STUDY CASE --json` prints, as Python
/// objects, and the study's warnings (the Python half issues them).
/// The GIL is released while the case is read and solved.
/// `name`, when given, names a text or dict case in messages instead of
/// `<string>`/`<dict>` (and its folder anchors relative profile paths, as a
/// file's does): a batch job's `STUDY.toml#k`.
#[pyfunction]
#[pyo3(signature = (study, case, base_dir=None, name=None))]
fn run<'py>(
    py: Python<'py>,
    study: &str,
    case: &Bound<'py, PyAny>,
    base_dir: Option<PathBuf>,
    name: Option<PathBuf>,
) -> PyResult<(Bound<'py, PyAny>, Vec<String>)> {
    let kind = study_of(study)?;
    let source = match (source_of(case, base_dir.as_deref())?, name) {
        (Source::Text(text, _), Some(name)) => Source::Text(text, name),
        (source, _) => source,
    };
    let outcome = py
        .detach(move || {
            let case: CaseFile = match source {
                Source::Path(p) => wheelrail_case::read_case(&p)?,
                Source::Text(text, name) => wheelrail_case::parse_case(&text, &name)?,
            };
            kind.run(&case)
        })
        .map_err(to_py_err)?;
    Ok((json_to_py(py, &outcome.json)?, outcome.warnings))
}

/// Whether `case` (as `run` takes it) would be read as TOML text.
#[pyfunction]
fn is_text(case: &Bound<'_, PyAny>) -> bool {
    case.cast::<PyString>()
        .ok()
        .and_then(|s| s.to_cow().ok().map(|s| is_toml_text(&s)))
        .unwrap_or(false)
}

/// The TOML text a dict case becomes (what `run` parses for it).
#[pyfunction]
fn dict_to_toml(case: &Bound<'_, PyDict>) -> PyResult<String> {
    let table = dict_to_table(case, "")?;
    toml::to_string(&table).map_err(|e| PyTypeError::new_err(format!("the case dict has no TOML form: {e}")))
}

/// The raw points of a profile (a file path, relative to `base_dir`, or a
/// built-in name `S1002`, `UIC60`): a dict of `name`, `kind` (`"wheel"`,
/// `"rail"` or `None` when the file declares none), `s`, `z` (lists of
/// floats, metres) and `lines` (each point's 1-based source line, 0 for
/// built-in points).
#[pyfunction]
#[pyo3(signature = (spec, base_dir=None))]
fn profile_points<'py>(py: Python<'py>, spec: &str, base_dir: Option<PathBuf>) -> PyResult<Bound<'py, PyDict>> {
    let spec_owned = spec.to_string();
    let points = py
        .detach(move || {
            let base = base_dir.unwrap_or_else(|| PathBuf::from("."));
            wheelrail_case::profiles::load_points(&spec_owned, &base)
        })
        .map_err(|e| CaseFileError::new_err(error_text(&e)))?;
    let d = PyDict::new(py);
    d.set_item("name", &points.name)?;
    d.set_item("kind", points.kind.map(|k| k.to_string()))?;
    d.set_item("s", points.s)?;
    d.set_item("z", points.z)?;
    d.set_item("lines", points.lines)?;
    Ok(d)
}

/// The jobs of a batch study file (`wheelrail batch STUDY.toml`, docs/batch.md),
/// as the library expands them: a dict of `path`, `study`, `title`,
/// `columns` and `kinds` (of the rows `wheelrail batch` writes), `wheels`
/// and `rails` (the labels of the rows), `vary` (the varied keys) and
/// `jobs`: per job its `index`, `wheel` and `rail` labels, `values` (of
/// the varied keys, as written), `group` (the jobs sharing a contact
/// table), `case` (its case as TOML text) and `name` (`STUDY.toml#k`, the
/// name its messages use; its folder anchors relative paths).
#[pyfunction]
fn batch_jobs<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let (batch, jobs) = py
        .detach(move || {
            let batch = wheelrail_case::batch::Batch::load(&path)?;
            let jobs = batch.jobs();
            anyhow::Ok((batch, jobs))
        })
        .map_err(|e| {
            let unreadable = e
                .chain()
                .any(|c| c.downcast_ref::<std::io::Error>().is_some() || c.downcast_ref::<toml::de::Error>().is_some());
            if unreadable {
                CaseFileError::new_err(error_text(&e))
            } else {
                ValidationError::new_err(error_text(&e))
            }
        })?;
    let d = PyDict::new(py);
    d.set_item("path", batch.path.display().to_string())?;
    d.set_item("study", batch.study.name())?;
    d.set_item("title", batch.title.clone())?;
    let columns = batch.columns();
    d.set_item("columns", columns.iter().map(|c| c.0.clone()).collect::<Vec<_>>())?;
    d.set_item(
        "kinds",
        columns
            .iter()
            .map(|c| format!("{:?}", c.1).to_lowercase())
            .collect::<Vec<_>>(),
    )?;
    d.set_item(
        "wheels",
        batch.wheels.iter().map(|e| e.label.clone()).collect::<Vec<_>>(),
    )?;
    d.set_item("rails", batch.rails.iter().map(|e| e.label.clone()).collect::<Vec<_>>())?;
    d.set_item("vary", batch.vary.iter().map(|v| v.0.clone()).collect::<Vec<_>>())?;
    let list = PyList::empty(py);
    for job in &jobs {
        let j = PyDict::new(py);
        j.set_item("index", job.index)?;
        j.set_item("wheel", &batch.wheels[job.wheel].label)?;
        j.set_item("rail", &batch.rails[job.rail].label)?;
        j.set_item("values", job.values.clone())?;
        j.set_item("group", job.group)?;
        j.set_item("case", &job.case)?;
        j.set_item("name", batch.job_name(job).display().to_string())?;
        list.append(j)?;
    }
    d.set_item("jobs", list)?;
    Ok(d)
}

/// For the overhead benchmark (bench/overhead.py): the wall-clock seconds
/// of each of `repeats` runs of `study` on the case file `path` in Rust
/// alone (read, validate, solve; no Python objects), with the GIL released.
#[pyfunction]
fn time_study(py: Python<'_>, study: &str, path: PathBuf, repeats: usize) -> PyResult<Vec<f64>> {
    let kind = study_of(study)?;
    py.detach(move || {
        (0..repeats)
            .map(|_| {
                let start = std::time::Instant::now();
                let case = wheelrail_case::read_case(&path)?;
                let outcome = kind.run(&case)?;
                std::hint::black_box(outcome);
                Ok(start.elapsed().as_secs_f64())
            })
            .collect::<Result<Vec<f64>, CaseError>>()
    })
    .map_err(to_py_err)
}

/// The compiled half of the Python package `wheelrail` (see its docstrings
/// and docs/python.md).
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("WheelrailError", py.get_type::<WheelrailError>())?;
    m.add("CaseFileError", py.get_type::<CaseFileError>())?;
    m.add("ValidationError", py.get_type::<ValidationError>())?;
    m.add("SolveError", py.get_type::<SolveError>())?;
    m.add("WheelrailWarning", py.get_type::<WheelrailWarning>())?;
    let names: Vec<&str> = Study::ALL.iter().map(Study::name).collect();
    m.add("STUDIES", PyTuple::new(py, names)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(is_text, m)?)?;
    m.add_function(wrap_pyfunction!(dict_to_toml, m)?)?;
    m.add_function(wrap_pyfunction!(profile_points, m)?)?;
    m.add_function(wrap_pyfunction!(time_study, m)?)?;
    m.add_function(wrap_pyfunction!(batch_jobs, m)?)?;
    Ok(())
}
