//! The studies a case file can run, by name, from a validated case to a
//! serialisable result: what the command-line program's `--json` prints
//! and what the Python package returns.

use crate::case::CaseFile;
use crate::error::{CaseError, ErrorKind};
use crate::{contact, creep, curve, geometry, hertz};
use std::path::Path;

/// One study type of a case file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Study {
    /// exact Hertz contact and Kalker's coefficients (`[hertz]`)
    Hertz,
    /// the rigid contact-geometry table (`[wheelset]`, `[track]`, `[geometry]`)
    Geometry,
    /// creep forces of one patch by several models (`[creep]`)
    Creep,
    /// one contact problem of the exact theory (`[contact]`)
    Contact,
    /// steady curving of a wheelset (`[curving]`)
    Curve,
}

/// A study's result: the JSON value `wheelrail <study> --json` prints (the
/// same structs, serialised by the same code), and the warnings it emitted.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    pub json: serde_json::Value,
    pub warnings: Vec<String>,
}

impl Study {
    /// Every study, in the order of the command list.
    pub const ALL: [Study; 5] = [
        Study::Hertz,
        Study::Geometry,
        Study::Creep,
        Study::Contact,
        Study::Curve,
    ];

    /// The command's name (`"curve"`).
    pub fn name(&self) -> &'static str {
        match self {
            Study::Hertz => "hertz",
            Study::Geometry => "geometry",
            Study::Creep => "creep",
            Study::Contact => "contact",
            Study::Curve => "curve",
        }
    }

    /// The study of a command name, ignoring case.
    pub fn from_name(name: &str) -> Option<Study> {
        let name = name.trim().to_ascii_lowercase();
        Study::ALL.into_iter().find(|s| s.name() == name)
    }

    /// Runs the study on a case: [`ErrorKind::Invalid`] when its
    /// validation refuses the case, [`ErrorKind::Solve`] when the solve
    /// fails. The warnings emitted on this thread are collected, not printed.
    pub fn run(&self, case: &CaseFile) -> Result<Outcome, CaseError> {
        self.run_with(case, &mut |_| {})
    }

    /// [`run`](Self::run), calling `tick` with the index of each finished
    /// operating point (curving) or evaluation (creep).
    pub fn run_with(&self, case: &CaseFile, tick: &mut dyn FnMut(usize)) -> Result<Outcome, CaseError> {
        let (json, warnings) = crate::warn::collect(|| self.json(case, tick));
        Ok(Outcome { json: json?, warnings })
    }

    fn json(&self, file: &CaseFile, tick: &mut dyn FnMut(usize)) -> Result<serde_json::Value, CaseError> {
        let invalid = |e: anyhow::Error| CaseError::new(ErrorKind::Invalid, &e);
        let failed = |e: anyhow::Error| CaseError::new(ErrorKind::Solve, &e);
        let value = match self {
            Study::Hertz => {
                let case = hertz::load_case(file).map_err(invalid)?;
                serde_json::to_value(hertz::solve_checked(file, &case).map_err(failed)?)
            }
            Study::Geometry => {
                let case = geometry::load_case(file).map_err(invalid)?;
                serde_json::to_value(geometry::solve_checked(file, &case).map_err(failed)?)
            }
            Study::Creep => {
                let case = creep::load_case(file).map_err(invalid)?;
                let mut k = 0;
                let evals = creep::evaluate_checked(file, &case, || {
                    tick(k);
                    k += 1;
                })
                .map_err(failed)?;
                serde_json::to_value(evals)
            }
            Study::Contact => {
                let case = contact::load_case(file).map_err(invalid)?;
                let (_, all) = contact::solve_checked(file, &case).map_err(failed)?;
                serde_json::to_value(contact::ContactJson::of(&case, &all))
            }
            Study::Curve => {
                let case = curve::load_case(file).map_err(invalid)?;
                let points = curve::solve_checked(file, &case, tick).map_err(failed)?;
                // a non-finite number in a converged point turned it into a failed one
                serde_json::to_value(points)
            }
        };
        value.map_err(|e| CaseError {
            kind: ErrorKind::Solve,
            message: format!("{}: the result could not be serialised: {e}", file.path.display()),
        })
    }
}

/// Reads and parses a case file ([`ErrorKind::Input`] on failure).
pub fn read_case(path: &Path) -> Result<CaseFile, CaseError> {
    CaseFile::load(path).map_err(|e| CaseError::new(ErrorKind::Input, &e))
}

/// Parses case-file text; `name` stands for the file in messages and its
/// folder anchors relative profile paths ([`ErrorKind::Input`] on failure).
pub fn parse_case(text: &str, name: &Path) -> Result<CaseFile, CaseError> {
    CaseFile::from_text(text, name).map_err(|e| CaseError::new(ErrorKind::Input, &e))
}
