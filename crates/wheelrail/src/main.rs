//! `wheelrail`: the command-line program.
//!
//! The binary only wires the library crates together: it reads case files
//! and profiles (the only place that touches the file system), validates them
//! into SI inputs, calls the kernels, and writes CSV, JSON, SVG and HTML.

mod args;
mod case;
mod clock;
mod columnar;
mod commands;
mod models;
mod output;
mod plot;
mod profiles;
mod report;
mod thesis;

use args::CommonArgs;
use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

/// Wheel/rail contact geometry, contact mechanics and wheelset curving.
#[derive(Parser, Debug)]
#[command(name = "wheelrail", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Exact Hertz contact (elliptic integrals) and Kalker's linear creep coefficients.
    Hertz {
        /// TOML case file (see docs/case-files.md)
        case: PathBuf,
        #[command(flatten)]
        common: CommonArgs,
    },
    /// Creep forces of one contact patch by the models linear, heuristic, fastsim, polach, exact and table; one point or a sweep.
    ///
    /// The models (`[creep] models` in the case file; default the first four):
    /// linear (Kalker's linear theory), heuristic (the thesis' saturation
    /// law), fastsim (Kalker's FASTSIM), polach (Polach's method), exact
    /// (Kalker's exact half-space theory by boundary elements, `[creep.exact]`)
    /// and table (an interpolated table of a model, by default the shipped
    /// table of the exact theory, `[creep.table]`).
    Creep {
        /// TOML case file (see docs/case-files.md)
        case: PathBuf,
        #[command(flatten)]
        common: CommonArgs,
    },
    /// One contact problem by Kalker's exact half-space theory: pressure, traction, stick/slip.
    Contact {
        /// TOML case file (see docs/case-files.md)
        case: PathBuf,
        #[command(flatten)]
        common: CommonArgs,
    },
    /// Steady curving of a wheelset (the thesis' CURV): one operating point or a sweep.
    Curve {
        /// TOML case file (see docs/case-files.md)
        case: PathBuf,
        #[command(flatten)]
        common: CommonArgs,
    },
    /// Static contact of a finite-element wheel and rail (the thesis' ch. 4): both bodies meshed around the contact of a contact case (with `problem = "normal"`), condensed onto its grid and solved by the exact contact solver, beside the half-space solution; VTK files for ParaView.
    Fem {
        /// TOML case file (see docs/case-files.md)
        case: PathBuf,
        #[command(flatten)]
        common: CommonArgs,
    },
    /// Rigid wheelset/track contact geometry table (the thesis' WHRAIL).
    Geometry {
        /// TOML case file (see docs/case-files.md)
        case: PathBuf,
        #[command(flatten)]
        common: CommonArgs,
    },
    /// Summary, conversion to the canonical frame (CSV) and plot of one profile.
    Profile {
        /// Profile file (.prr .prw .whl .ban .csv .txt) or a built-in name (S1002, UIC60)
        file: String,
        /// Smoothing length of the smoothing spline, e.g. "1 mm" (bare numbers are metres;
        /// 0 = interpolating; see docs/profiles.md)
        #[arg(long, default_value = "0", value_parser = parse_length, allow_hyphen_values = true)]
        smoothing: f64,
        #[command(flatten)]
        common: CommonArgs,
    },
    /// Creep-force tables: build one from a model (default the exact theory), or show one.
    Table {
        #[command(subcommand)]
        action: TableAction,
    },
    /// A curving study over the product of wheel profiles, rail profiles and case keys (a study file's batch section), in parallel, resumable, shardable; `batch merge` joins shards.
    #[command(args_conflicts_with_subcommands = true)]
    Batch {
        /// Study file: a case file with a batch section (see docs/batch.md)
        study: Option<PathBuf>,
        /// Run the K-th of N disjoint parts (cluster job arrays), e.g. 2/8
        #[arg(long, value_name = "K/N", value_parser = commands::batch::parse_shard)]
        shard: Option<commands::batch::Shard>,
        /// Output directory (default `out/<study name>/`); the journal of a
        /// resumable run is `<DIR>.journal`.
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Print the summary (batch.json) on stdout.
        #[arg(long)]
        json: bool,
        #[command(subcommand)]
        action: Option<BatchAction>,
    },
    /// Regenerate every thesis example the program can compute, as an HTML report.
    Reproduce {
        /// Output directory of the report (default: out/report)
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Also print the report's numbers as one JSON document on stdout.
        #[arg(long)]
        json: bool,
    },
}

#[derive(Subcommand, Debug)]
enum BatchAction {
    /// Join the output folders of all N shards of one study into the files an unsharded run writes.
    Merge {
        /// the shards' output folders
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Output directory of the merged files
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// Print the merged summary (batch.json) on stdout.
        #[arg(long)]
        json: bool,
    },
}

#[derive(Subcommand, Debug)]
enum TableAction {
    /// Tabulate a creep model over a/b, ν and the creepages (the case file's table section); resumable.
    Build {
        /// TOML case file with a table section (see docs/case-files.md)
        case: PathBuf,
        /// Print the table's summary as JSON on stdout instead of the text summary.
        #[arg(long)]
        json: bool,
        /// Output directory (default `out/<case name>/`); the journal of a
        /// resumable build is `<DIR>.journal`.
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// A table against the model of a case's table section: random off-grid errors and the error map.
    Check {
        /// TOML case file with a table section naming the model to check against
        case: PathBuf,
        /// the table file (.wrct)
        table: PathBuf,
        /// Print the check as JSON on stdout.
        #[arg(long)]
        json: bool,
        /// Output directory (default `out/<table name>_check/`).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// What a table file holds: model, grid, ranges and measured error.
    Show {
        /// a table file (.wrct)
        file: PathBuf,
        /// Print it as JSON.
        #[arg(long)]
        json: bool,
    },
}

fn parse_length(s: &str) -> Result<f64, String> {
    wheelrail_core::parse_quantity(s, wheelrail_core::Dimension::Length).map_err(|e| e.to_string())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Hertz { case, common } => commands::hertz::run(&case, &common),
        Command::Creep { case, common } => commands::creep::run(&case, &common),
        Command::Contact { case, common } => commands::contact::run(&case, &common),
        Command::Curve { case, common } => commands::curve::run(&case, &common),
        Command::Geometry { case, common } => commands::geometry::run(&case, &common),
        Command::Fem { case, common } => commands::fem::run(&case, &common),
        Command::Profile {
            file,
            smoothing,
            common,
        } => commands::profile::run(&file, smoothing, &common),
        Command::Table { action } => match action {
            TableAction::Build { case, json, out } => commands::table::run_build(&case, out, json),
            TableAction::Check { case, table, json, out } => commands::table::run_check(&case, &table, out, json),
            TableAction::Show { file, json } => commands::table::run_show(&file, json),
        },
        Command::Batch {
            study,
            shard,
            out,
            json,
            action,
        } => match (action, study) {
            (Some(BatchAction::Merge { dirs, out, json }), _) => commands::batch::merge(&dirs, &out, json),
            (None, Some(study)) => commands::batch::run(&study, shard, out, json),
            (None, None) => Err(anyhow::anyhow!(
                "give a study file (wheelrail batch STUDY.toml) or merge shards (wheelrail batch merge DIR... --out DIR)"
            )),
        },
        Command::Reproduce { out, json } => commands::reproduce::run(out, json),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", output::error_text(&e));
            ExitCode::FAILURE
        }
    }
}
