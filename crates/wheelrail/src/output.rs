//! Writing results: a command's files are written as a whole set or not at
//! all.
//!
//! Results are computed completely before anything is written. The set is
//! then written into a staging folder on the same file system as the
//! output folder (`.NAME.wheelrail-new-PID` beside a new output folder,
//! `.wheelrail-new-PID` inside an existing one), every file synced, and
//! only then put in place:
//!
//! * a new output folder: the staging folder is renamed to it, one rename;
//! * an existing folder (it may hold an earlier set, and files of the
//!   user's, which stay): each file of the set, and each file of an earlier
//!   run that the set replaces ([`Outputs::replacing`]), is moved aside
//!   into a backup folder `.wheelrail-old-PID` and the new file renamed in;
//!   if one of these renames fails, the moves are undone in reverse.
//!
//! So a failure (a full disk, a folder in the way, no permission) leaves the
//! earlier files as they were and no part of the new set; the staging and
//! backup folders are removed and the message names the file. A run killed
//! mid-write can leave its hidden staging folder behind, never a mixed set.
//!
//! `WHEELRAIL_FAIL_WRITE_AFTER=n` ([`FAIL_WRITE_AFTER`]) makes the write of
//! the (n+1)-th file of a set fail as on a full disk: the tests inject the
//! failure with it (docs/errors.md).

pub use wheelrail_case::error::error_text;
pub use wheelrail_case::finite::check_finite;
pub use wheelrail_case::numbers::{csv_string, format_number, round_off};

use anyhow::{anyhow, bail, Result};
use std::io::Write;
use std::path::{Component, Path, PathBuf};

/// The environment variable that makes the (n+1)-th file of an output set
/// fail to write, as on a full disk (for tests; docs/errors.md).
pub const FAIL_WRITE_AFTER: &str = "WHEELRAIL_FAIL_WRITE_AFTER";

/// A set of output files, collected in memory and written together.
#[derive(Default)]
pub struct Outputs {
    files: Vec<(PathBuf, Vec<u8>)>,
    /// Names (in the output folder) of files an earlier run may have left
    /// that this set replaces even where it has no file of that name.
    stale: Option<fn(&str) -> bool>,
}

/// The files a command wrote: where, and their names in that folder.
pub struct Written {
    pub dir: PathBuf,
    pub names: Vec<PathBuf>,
}

impl Written {
    /// `wrote 3 files to DIR: a.csv, b.svg, c.svg`; a run of more than
    /// three numbered files (`s_0000.vtu`, `s_0001.vtu`, …) is told as
    /// `s_0000.vtu … s_0052.vtu (53 files)`.
    pub fn line(&self) -> String {
        let n = self.names.len();
        let all: Vec<String> = self.names.iter().map(|p| p.display().to_string()).collect();
        // the name without its trailing digits, its extension, and the number
        let series = |s: &str| -> Option<(String, String, u64)> {
            let (stem, ext) = s.rsplit_once('.')?;
            let base = stem.trim_end_matches(|c: char| c.is_ascii_digit());
            let number = stem[base.len()..].parse().ok()?;
            Some((base.to_string(), ext.to_string(), number))
        };
        let mut names = Vec::new();
        let mut i = 0;
        while i < all.len() {
            let mut j = i + 1;
            if let Some((base, ext, mut number)) = series(&all[i]) {
                // consecutive numbers only: fig19, fig21 are not a run
                while let Some((b, e, n)) = all.get(j).and_then(|s| series(s)) {
                    if b != base || e != ext || n != number + 1 {
                        break;
                    }
                    number = n;
                    j += 1;
                }
            }
            if j - i > 3 {
                names.push(format!("{} … {} ({} files)", all[i], all[j - 1], j - i));
            } else {
                names.extend(all[i..j].iter().cloned());
            }
            i = j;
        }
        format!(
            "wrote {n} file{} to {}: {}",
            if n == 1 { "" } else { "s" },
            self.dir.display(),
            names.join(", ")
        )
    }

    /// Says which files were written, as a command's last line of output:
    /// on stdout, or with `--json` (stdout holds only the JSON document) on
    /// stderr.
    pub fn tell(&self, json: bool) {
        if json {
            eprintln!("{}", self.line());
        } else {
            say(self.line());
        }
    }
}

/// A rename done while putting a set in place, to be undone on failure.
enum Moved {
    /// `dir/name` moved to `backup/name`
    Aside(PathBuf),
    /// `staging/name` moved to `dir/name`
    In(PathBuf),
}

impl Outputs {
    /// Adds a file (relative to the output folder).
    pub fn add(&mut self, name: impl Into<PathBuf>, contents: impl Into<Vec<u8>>) {
        self.files.push((name.into(), contents.into()));
    }

    /// Takes the files out, for merging into another set.
    pub fn into_files(self) -> Vec<(PathBuf, Vec<u8>)> {
        self.files
    }

    /// Files of the output folder whose names `stale` accepts (those an
    /// earlier run of the command wrote, e.g. `pressure_3.svg` of a case
    /// with more patches) are removed when this set is put in place, and
    /// kept if it is not.
    pub fn replacing(&mut self, stale: fn(&str) -> bool) {
        self.stale = Some(stale);
    }

    /// Writes the whole set under `dir` or nothing ([`Outputs::write_all`]);
    /// the result names the files, for [`Written::tell`].
    pub fn write(&self, dir: &Path) -> Result<Written> {
        self.write_all(dir)?;
        Ok(Written {
            dir: dir.to_path_buf(),
            names: self.files.iter().map(|(n, _)| n.clone()).collect(),
        })
    }

    /// Writes the whole set under `dir` or, on failure, nothing (module
    /// docs); returns the paths written.
    pub fn write_all(&self, dir: &Path) -> Result<Vec<PathBuf>> {
        if dir.exists() && !dir.is_dir() {
            bail!("output folder {}: exists and is not a folder", dir.display());
        }
        for (name, _) in &self.files {
            if name.as_os_str().is_empty() || !name.components().all(|c| matches!(c, Component::Normal(_))) {
                bail!("output file name {} is not a plain relative path", name.display());
            }
        }
        if dir.is_dir() {
            self.write_over(dir)?;
        } else {
            self.write_new(dir)?;
        }
        Ok(self.files.iter().map(|(n, _)| dir.join(n)).collect())
    }

    /// Writes every file into `staging` (created here), each synced;
    /// messages name the file's place in `dir`.
    fn stage(&self, staging: &Path, dir: &Path) -> Result<()> {
        std::fs::create_dir(staging)
            .map_err(|e| anyhow!("cannot create the temporary folder {}: {e}", staging.display()))?;
        let fail_after = std::env::var(FAIL_WRITE_AFTER)
            .ok()
            .and_then(|v| v.trim().parse::<usize>().ok());
        for (i, (name, contents)) in self.files.iter().enumerate() {
            let path = staging.join(name);
            let result = (|| -> std::io::Result<()> {
                if let Some(parent) = path.parent() {
                    std::fs::create_dir_all(parent)?;
                }
                let mut f = std::fs::File::create(&path)?;
                if fail_after.is_some_and(|n| i >= n) {
                    return Err(std::io::Error::new(
                        std::io::ErrorKind::StorageFull,
                        format!("No space left on device (injected by {FAIL_WRITE_AFTER})"),
                    ));
                }
                f.write_all(contents)?;
                f.sync_all()
            })();
            result.map_err(|e| anyhow!("cannot write {}: {e}", dir.join(name).display()))?;
        }
        Ok(())
    }

    /// A new output folder: stage beside it, then rename the staging folder.
    fn write_new(&self, dir: &Path) -> Result<()> {
        let parent = match dir.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        let Some(name) = dir.file_name() else {
            bail!("output folder {}: not a folder name", dir.display());
        };
        let created = create_missing(parent)?;
        let staging = parent.join(format!(
            ".{}.wheelrail-new-{}",
            name.to_string_lossy(),
            std::process::id()
        ));
        let result = self.stage(&staging, dir).and_then(|()| {
            std::fs::rename(&staging, dir)
                .map_err(|e| anyhow!("cannot create the output folder {}: {e}", dir.display()))
        });
        if let Err(e) = result {
            let _ = std::fs::remove_dir_all(&staging);
            for d in created.iter().rev() {
                let _ = std::fs::remove_dir(d);
            }
            bail!(
                "{e:#}; nothing written: the output folder {} was not created",
                dir.display()
            );
        }
        Ok(())
    }

    /// An existing output folder: stage inside it, then move each file of
    /// the set in, its predecessor aside, undoing every move on failure.
    fn write_over(&self, dir: &Path) -> Result<()> {
        let pid = std::process::id();
        let staging = dir.join(format!(".wheelrail-new-{pid}"));
        let backup = dir.join(format!(".wheelrail-old-{pid}"));
        let unchanged = || format!("nothing written: {} holds its earlier files", dir.display());
        if let Err(e) = self.stage(&staging, dir) {
            let _ = std::fs::remove_dir_all(&staging);
            bail!("{e:#}; {}", unchanged());
        }
        // (name, whether the set has a file of that name)
        let mut names: Vec<(PathBuf, bool)> = self.files.iter().map(|(n, _)| (n.clone(), true)).collect();
        if let (Some(stale), Ok(entries)) = (self.stale, std::fs::read_dir(dir)) {
            for e in entries.flatten() {
                let name = PathBuf::from(e.file_name());
                let is_file = e.file_type().is_ok_and(|t| t.is_file());
                if is_file && name.to_str().is_some_and(stale) && !names.iter().any(|(n, _)| *n == name) {
                    names.push((name, false));
                }
            }
        }
        let mut moved = Vec::new();
        let result = std::fs::create_dir(&backup)
            .map_err(|e| anyhow!("cannot create the temporary folder {}: {e}", backup.display()))
            .and_then(|()| {
                for (name, new) in &names {
                    put_in_place(dir, &staging, &backup, name, *new, &mut moved)?;
                }
                Ok(())
            });
        match result {
            Ok(()) => {
                let _ = std::fs::remove_dir_all(&backup);
                let _ = std::fs::remove_dir_all(&staging);
                Ok(())
            }
            Err(e) => {
                let restored = undo(dir, &staging, &backup, &moved);
                let _ = std::fs::remove_dir_all(&staging);
                if restored {
                    let _ = std::fs::remove_dir_all(&backup);
                    Err(anyhow!("{e:#}; {}", unchanged()))
                } else {
                    Err(anyhow!(
                        "{e:#}; {} is not as it was: its earlier files are in {}",
                        dir.display(),
                        backup.display()
                    ))
                }
            }
        }
    }
}

/// Moves `dir/name` (if there) aside into `backup` and, for a file of the
/// set (`new`), `staging/name` into its place, recording each move.
fn put_in_place(
    dir: &Path,
    staging: &Path,
    backup: &Path,
    name: &Path,
    new: bool,
    moved: &mut Vec<Moved>,
) -> Result<()> {
    let target = dir.join(name);
    let cannot = |e: &dyn std::fmt::Display| anyhow!("cannot write {}: {e}", target.display());
    match std::fs::symlink_metadata(&target) {
        Ok(m) if m.is_dir() => return Err(cannot(&"a folder of that name is in the way")),
        Ok(_) => {
            let aside = backup.join(name);
            if let Some(p) = aside.parent() {
                std::fs::create_dir_all(p).map_err(|e| cannot(&e))?;
            }
            std::fs::rename(&target, &aside).map_err(|e| cannot(&e))?;
            moved.push(Moved::Aside(name.to_path_buf()));
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => return Err(cannot(&e)),
    }
    if new {
        if let Some(p) = target.parent() {
            std::fs::create_dir_all(p).map_err(|e| cannot(&e))?;
        }
        std::fs::rename(staging.join(name), &target).map_err(|e| cannot(&e))?;
        moved.push(Moved::In(name.to_path_buf()));
    }
    Ok(())
}

/// Undoes `moved` in reverse; false when an earlier file could not be put back.
fn undo(dir: &Path, staging: &Path, backup: &Path, moved: &[Moved]) -> bool {
    let mut all = true;
    for m in moved.iter().rev() {
        match m {
            Moved::In(name) => {
                if std::fs::rename(dir.join(name), staging.join(name)).is_err() {
                    let _ = std::fs::remove_file(dir.join(name));
                }
            }
            Moved::Aside(name) => all &= std::fs::rename(backup.join(name), dir.join(name)).is_ok(),
        }
    }
    all
}

/// Creates `dir` and its missing ancestors; returns those created, outermost first.
fn create_missing(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut missing = Vec::new();
    let mut d = Some(dir);
    while let Some(p) = d.filter(|p| !p.as_os_str().is_empty() && !p.exists()) {
        missing.push(p.to_path_buf());
        d = p.parent();
    }
    missing.reverse();
    for (i, p) in missing.iter().enumerate() {
        if let Err(e) = std::fs::create_dir(p) {
            for q in missing[..i].iter().rev() {
                let _ = std::fs::remove_dir(q);
            }
            bail!("cannot create folder {}: {e}", p.display());
        }
    }
    Ok(missing)
}

/// FNV-1a (64 bit) of a text: the fingerprint a resumable run's journal
/// carries, so a journal of another case is recognised.
pub fn fnv1a(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x100_0000_01b3)
    })
}

/// The journal of a resumable run writing into `dir`: `<DIR>.journal`
/// beside it (`table build`, `batch`).
pub fn journal_path(dir: &Path) -> PathBuf {
    let mut p = dir.as_os_str().to_os_string();
    p.push(".journal");
    PathBuf::from(p)
}

/// Prints a line on stdout. A closed pipe (`wheelrail … | head`) ends the
/// program quietly with status 0 instead of a panic.
pub fn say(text: impl std::fmt::Display) {
    let mut out = std::io::stdout().lock();
    if let Err(e) = writeln!(out, "{text}") {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to stdout: {e}");
        std::process::exit(1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    fn set(files: &[(&str, &str)]) -> Outputs {
        let mut o = Outputs::default();
        for (n, c) in files {
            o.add(*n, c.as_bytes());
        }
        o
    }

    /// A new folder (with a missing parent) gets the set and nothing beside
    /// it is left; over an existing folder the set replaces its files of
    /// the same names and leaves the others; no temporary folder remains.
    #[test]
    fn a_set_is_written_new_and_over_an_earlier_one() {
        let root = std::env::temp_dir().join(format!("wheelrail-out-{}-sets", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let dir = root.join("a/b");
        set(&[("x.csv", "1"), ("y.svg", "2")]).write_all(&dir).unwrap();
        assert_eq!(names(&dir), ["x.csv", "y.svg"]);
        assert_eq!(names(&root.join("a")), ["b"]);
        std::fs::write(dir.join("mine.txt"), "keep").unwrap();
        set(&[("x.csv", "3")]).write_all(&dir).unwrap();
        assert_eq!(names(&dir), ["mine.txt", "x.csv", "y.svg"]);
        assert_eq!(std::fs::read_to_string(dir.join("x.csv")).unwrap(), "3");
        assert_eq!(std::fs::read_to_string(dir.join("y.svg")).unwrap(), "2");
        std::fs::remove_dir_all(&root).unwrap();
    }

    /// A stale file of an earlier run goes with the new set; kept when the
    /// new set fails to go in (a folder in the way of its second file).
    #[test]
    fn stale_files_go_with_the_new_set_and_stay_on_failure() {
        let dir = std::env::temp_dir().join(format!("wheelrail-out-{}-stale", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        set(&[("p_1.svg", "old"), ("p_2.svg", "old"), ("q.csv", "old")])
            .write_all(&dir)
            .unwrap();
        std::fs::create_dir(dir.join("r.csv")).unwrap();
        let mut new = set(&[("p_1.svg", "new"), ("r.csv", "new")]);
        new.replacing(|n| n.starts_with("p_"));
        let e = new.write_all(&dir).unwrap_err();
        assert!(format!("{e:#}").contains("r.csv"), "{e:#}");
        assert_eq!(names(&dir), ["p_1.svg", "p_2.svg", "q.csv", "r.csv"]);
        assert_eq!(std::fs::read_to_string(dir.join("p_1.svg")).unwrap(), "old");
        std::fs::remove_dir(dir.join("r.csv")).unwrap();
        new.write_all(&dir).unwrap();
        assert_eq!(names(&dir), ["p_1.svg", "q.csv", "r.csv"]);
        assert_eq!(std::fs::read_to_string(dir.join("p_1.svg")).unwrap(), "new");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_written_line_names_every_file() {
        let w = Written {
            dir: PathBuf::from("out/x"),
            names: vec![PathBuf::from("a.csv"), PathBuf::from("b.svg")],
        };
        assert_eq!(w.line(), "wrote 2 files to out/x: a.csv, b.svg");
        let one = Written {
            dir: PathBuf::from("d"),
            names: vec![PathBuf::from("a.csv")],
        };
        assert_eq!(one.line(), "wrote 1 file to d: a.csv");
        // a numbered series of more than three is told by its ends; three are listed
        let mut names: Vec<PathBuf> = (0..53).map(|k| PathBuf::from(format!("s_2_{k:04}.vtu"))).collect();
        names.push("s_2.pvd".into());
        names.extend(
            [
                "t_1.svg", "t_2.svg", "t_3.svg", "f19.svg", "f21.svg", "f23.svg", "f24.svg",
            ]
            .map(PathBuf::from),
        );
        let series = Written {
            dir: PathBuf::from("o"),
            names,
        };
        assert_eq!(
            series.line(),
            "wrote 61 files to o: s_2_0000.vtu … s_2_0052.vtu (53 files), s_2.pvd, t_1.svg, t_2.svg, t_3.svg, f19.svg, f21.svg, f23.svg, f24.svg"
        );
    }
}
