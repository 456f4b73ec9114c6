//! TEMPORARY stand-in for `wheelrail-case` (see Cargo.toml): the API of the
//! case library, implemented by running `target/release/wheelrail` (or
//! `$WHEELRAIL_BIN`) on the case.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A case file: its text and the name it goes by.
#[derive(Clone, Debug)]
pub struct CaseFile {
    text: String,
    path: PathBuf,
    on_disk: bool,
}

/// What kind of error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// file unreadable, TOML syntax
    Input,
    /// a `[section] key` out of range or missing
    Invalid,
    /// numerical failure
    Solve,
}

/// An error with the CLI's message.
#[derive(Clone, Debug)]
pub struct CaseError {
    pub kind: ErrorKind,
    pub message: String,
}

impl std::fmt::Display for CaseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for CaseError {}

fn input(message: String) -> CaseError {
    CaseError {
        kind: ErrorKind::Input,
        message,
    }
}

/// Reads a case file.
pub fn read_case(path: &Path) -> Result<CaseFile, CaseError> {
    let text = std::fs::read_to_string(path).map_err(|e| input(format!("cannot read {}: {e}", path.display())))?;
    let mut case = parse_case(&text, path)?;
    case.on_disk = true;
    Ok(case)
}

/// Parses a case from text; `name` names it in messages.
pub fn parse_case(text: &str, name: &Path) -> Result<CaseFile, CaseError> {
    text.parse::<toml::Table>()
        .map_err(|e| input(format!("{}: {e}", name.display())))?;
    Ok(CaseFile {
        text: text.to_string(),
        path: name.to_path_buf(),
        on_disk: false,
    })
}

/// The studies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Study {
    Hertz,
    Geometry,
    Creep,
    Contact,
    Curve,
    Fem,
}

/// The result of a study.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub json: serde_json::Value,
    pub warnings: Vec<String>,
}

impl Study {
    /// By name.
    pub fn from_name(name: &str) -> Option<Study> {
        Some(match name {
            "hertz" => Study::Hertz,
            "geometry" => Study::Geometry,
            "creep" => Study::Creep,
            "contact" => Study::Contact,
            "curve" => Study::Curve,
            "fem" => Study::Fem,
            _ => return None,
        })
    }

    /// Its name.
    pub fn name(&self) -> &'static str {
        match self {
            Study::Hertz => "hertz",
            Study::Geometry => "geometry",
            Study::Creep => "creep",
            Study::Contact => "contact",
            Study::Curve => "curve",
            Study::Fem => "fem",
        }
    }

    /// Runs the study (by the binary).
    pub fn run(&self, case: &CaseFile) -> Result<Outcome, CaseError> {
        let bin = std::env::var_os("WHEELRAIL_BIN")
            .map(PathBuf::from)
            .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../target/release/wheelrail"));
        let tmp = std::env::temp_dir().join(format!(
            "wheelrail-stub-{}-{:?}",
            std::process::id(),
            std::thread::current().id()
        ));
        std::fs::create_dir_all(&tmp).map_err(|e| input(e.to_string()))?;
        let path = if case.on_disk {
            case.path.clone()
        } else {
            let p = tmp.join(case.path.file_name().unwrap_or("case.toml".as_ref()));
            std::fs::write(&p, &case.text).map_err(|e| input(e.to_string()))?;
            p
        };
        let out = Command::new(bin)
            .arg(self.name())
            .arg(&path)
            .arg("--json")
            .arg("--out")
            .arg(tmp.join("out"))
            .output()
            .map_err(|e| input(e.to_string()))?;
        let _ = std::fs::remove_dir_all(&tmp);
        let stderr = String::from_utf8_lossy(&out.stderr);
        let warnings = stderr
            .lines()
            .filter_map(|l| l.strip_prefix("warning: "))
            .map(str::to_string)
            .collect();
        if !out.status.success() {
            let message = stderr
                .lines()
                .find_map(|l| l.strip_prefix("error: "))
                .unwrap_or(&stderr)
                .to_string();
            let kind = if message.contains("TOML parse error") || message.contains("cannot read") {
                ErrorKind::Input
            } else if message.contains('[') {
                ErrorKind::Invalid
            } else {
                ErrorKind::Solve
            };
            return Err(CaseError { kind, message });
        }
        let json = serde_json::from_slice(&out.stdout).map_err(|e| input(e.to_string()))?;
        Ok(Outcome { json, warnings })
    }
}

/// Finding profiles.
pub mod profiles {
    use anyhow::{Context, Result};
    use std::path::Path;
    use wheelrail_profile::{builtin, parse_profile, ProfilePoints};

    /// Reads the raw points of a profile given by built-in name or path.
    pub fn load_points(spec: &str, base: &Path) -> Result<ProfilePoints> {
        if let Some(points) = builtin(spec) {
            return Ok(points);
        }
        let path = if Path::new(spec).is_absolute() || base.as_os_str().is_empty() || base == Path::new(".") {
            Path::new(spec).to_path_buf()
        } else {
            base.join(spec)
        };
        let text = std::fs::read(&path).with_context(|| {
            format!(
                "cannot read profile file {} (and '{}' is not a built-in profile name)",
                path.display(),
                spec
            )
        })?;
        let text = String::from_utf8_lossy(&text);
        let name = path.display().to_string();
        Ok(parse_profile(&text, &name, None)?)
    }
}
