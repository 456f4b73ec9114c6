//! The options every command that reads a case file shares (`--json`,
//! `--out`), apart from `main.rs` so that the fuzz targets (`fuzz/`) can
//! compile the command modules without the command line.

use std::path::PathBuf;

/// Options every command that reads a case file shares.
#[derive(clap::Args, Debug, Clone)]
pub struct CommonArgs {
    /// Print one JSON document (SI units) on stdout instead of the text summary.
    #[arg(long)]
    pub json: bool,
    /// Directory for the CSV/SVG output files (created if missing; default
    /// `out/<case or profile name>/`).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

impl CommonArgs {
    /// The output folder of a profile: `--out`, or `out/<file name with its
    /// extension>` (a rail `x.prr` and a wheel `x.prw` do not share a folder).
    pub fn out_dir_with_extension(&self, input: &str) -> PathBuf {
        self.out.clone().unwrap_or_else(|| {
            let name = std::path::Path::new(input)
                .file_name()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "wheelrail".into());
            PathBuf::from("out").join(name)
        })
    }

    /// The output folder: `--out`, or `out/<stem of the input file>`.
    pub fn out_dir(&self, input: &str) -> PathBuf {
        self.out.clone().unwrap_or_else(|| {
            let stem = std::path::Path::new(input)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "wheelrail".into());
            PathBuf::from("out").join(stem)
        })
    }
}
