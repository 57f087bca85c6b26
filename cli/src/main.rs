//! `railfmu`: simulate wheel-flat impacts, sweep parameters, and validate against the thesis.
use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use commands::{Done, Outcome};
use std::path::PathBuf;

mod commands;
mod sweep;

#[derive(Parser)]
#[command(
    name = "railfmu",
    version,
    about = "Railway wheel-flat impact dynamics (17-DOF car on a 3-D Timoshenko track)",
    after_help = "Scenario files are TOML (README.md, \"Scenario file\"); `railfmu scenario CASE` prints a built-in case to start from, and examples/scenarios/ holds one per case and a sweep.\nExit status: 0 when everything ran, 1 on an error or when some runs of a sweep / study failed (their rows carry the error), 2 on a usage error."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run one scenario: timeseries.csv (streamed as it is computed), summary.json and SVG plots in DIR.
    Simulate {
        /// Scenario file (TOML; see `railfmu scenario` and examples/scenarios/).
        scenario: PathBuf,
        /// Output directory (created; checked writable before the run).
        #[arg(long, value_name = "DIR", default_value = "out")]
        out: PathBuf,
    },
    /// Run a grid of scenarios in parallel, one CSV row of peaks per run (an error column for failed runs).
    Sweep {
        /// Sweep file: a scenario plus a [grid] table (speeds_kmh, flat_lengths_mm, flat_depths_mm,
        /// loads_kn, laws), e.g. examples/scenarios/sweep.toml.
        sweep: PathBuf,
        /// Output directory: sweep.csv, or sweep-I-of-N.csv with --shard.
        #[arg(long, value_name = "DIR", default_value = "out")]
        out: PathBuf,
        /// Worker threads (default: all cores).
        #[arg(long, value_name = "N")]
        jobs: Option<usize>,
        /// Run only the I-th (0-based) of N contiguous blocks of the grid and write DIR/sweep-I-of-N.csv
        /// (shard 0 with the header): `cat sweep-0-of-N.csv … sweep-{N-1}-of-N.csv` is the full sweep.
        #[arg(long, value_name = "I/N")]
        shard: Option<String>,
    },
    /// Compare every built-in case with the thesis (a 100-column table and a summary line).
    Validate(commands::validate::Validate),
    /// Print a built-in simulation case as a scenario file to start from (no CASE: list them).
    Scenario {
        /// A built-in simulation case, e.g. sun-dhanasekar/nonlinear.
        case: Option<String>,
    },
    /// Beam on a Winkler / Pasternak foundation under a moving load or mass (thesis ch. 2).
    #[command(subcommand)]
    Beam(commands::beam::Beam),
    /// Coupling error of the partitioned vehicle/track (co-simulation) run vs the monolithic one.
    Cosim(commands::cosim::Cosim),
    /// The smart-wheelset flat-size indicator (thesis ch. 6).
    #[command(subcommand)]
    Indicator(commands::indicator::Indicator),
    /// The MEMS accelerometer of the smart wheelset (thesis ch. 7).
    #[command(subcommand)]
    Mems(commands::mems::Mems),
    /// Natural frequencies of the vehicle or the track (thesis 3.6).
    #[command(subcommand)]
    Modes(commands::modes::Modes),
    /// Convergence study of one built-in case: impact factor and peaks vs modes, dt and rail shear modulus.
    Convergence(commands::convergence::Convergence),
}

/// Negative numbers are values, not flags (`--accel-g -5`), in every subcommand.
fn negative_numbers(cmd: clap::Command) -> clap::Command {
    let names: Vec<String> = cmd
        .get_subcommands()
        .map(|s| s.get_name().to_string())
        .collect();
    names.iter().fold(cmd.allow_negative_numbers(true), |c, n| {
        c.mut_subcommand(n, negative_numbers)
    })
}

fn run(command: &Command) -> Outcome {
    let all = |r: railfmu::error::Result<()>| r.map(|()| Done::All);
    match command {
        Command::Simulate { scenario, out } => all(commands::simulate::run(scenario, out)),
        Command::Sweep {
            sweep,
            out,
            jobs,
            shard,
        } => sweep::run(sweep, out, *jobs, shard.as_deref()),
        Command::Validate(v) => all(commands::validate::run(v)),
        Command::Scenario { case } => all(commands::scenario::run(case.as_deref())),
        Command::Modes(m) => all(commands::modes::run(m)),
        Command::Beam(b) => all(commands::beam::run(b)),
        Command::Mems(m) => all(commands::mems::run(m)),
        Command::Indicator(i) => commands::indicator::run(i),
        Command::Cosim(c) => commands::cosim::run(c),
        Command::Convergence(c) => commands::convergence::run_study(c),
    }
}

fn main() -> std::process::ExitCode {
    let matches = negative_numbers(Cli::command()).get_matches();
    let cli = Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit());
    match run(&cli.command) {
        Ok(Done::All) => std::process::ExitCode::SUCCESS,
        Ok(Done::Partly {
            failed,
            total,
            what,
        }) => {
            eprintln!("error: {failed} of {total} {what} failed (their rows carry the error)");
            std::process::ExitCode::FAILURE
        }
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
