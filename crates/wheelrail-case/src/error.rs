//! The error of a study as the user sees it: what kind of failure, and the
//! message the command-line program prints after `error: ` (the file, the
//! line or the `[section] key`, and what was expected).

use serde::Serialize;

/// Where a study failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorKind {
    /// The case could not be read: an unreadable file, a TOML syntax error,
    /// an unknown key or a value of the wrong type (with its line).
    Input,
    /// The case was read but refused before solving: a missing section or
    /// key, a value out of range, a wrong unit (`[section] key`).
    Invalid,
    /// The solve failed: no contact found, Newton not converging, a
    /// non-finite result (the message names the input that caused it).
    Solve,
}

/// A failed study: its [`ErrorKind`] and the message.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct CaseError {
    pub kind: ErrorKind,
    /// the text `wheelrail` prints after `error: `
    pub message: String,
}

impl CaseError {
    /// The error of `kind` with the text of `e` and its causes ([`error_text`]).
    pub fn new(kind: ErrorKind, e: &anyhow::Error) -> CaseError {
        CaseError {
            kind,
            message: error_text(e),
        }
    }
}

/// The text of an error and its causes, joined by ": " as anyhow's `{:#}`
/// joins them, leaving out a cause whose text is already there: an error
/// that shows its source in its own message and also returns it as its
/// `source()` (`exact theory: {0}` with `#[from]`) would print it twice.
pub fn error_text(e: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in e.chain() {
        let part = cause.to_string();
        if part.is_empty() || text.contains(&part) {
            continue;
        }
        if !text.is_empty() {
            text.push_str(": ");
        }
        text.push_str(&part);
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cause the message already holds is not repeated (issue #14: the
    /// exact theory's grid-edge sentence came twice); other causes are
    /// joined with ": ".
    #[test]
    fn error_text_has_no_repeated_sentence() {
        #[derive(Debug, thiserror::Error)]
        #[error("the contact area touches the grid edge")]
        struct Edge;
        #[derive(Debug, thiserror::Error)]
        #[error("exact theory: {0}")]
        struct Exact(#[from] Edge);
        let e = anyhow::Error::from(Exact(Edge)).context("c.toml");
        assert_eq!(
            error_text(&e),
            "c.toml: exact theory: the contact area touches the grid edge"
        );
        let e = anyhow::anyhow!("cause").context("middle").context("top");
        assert_eq!(error_text(&e), "top: middle: cause");
    }
}
