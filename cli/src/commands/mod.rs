//! Subcommands of the `railfmu` binary, and their file helpers.
use railfmu::error::{Error, Result};
use std::path::Path;

pub mod beam;
pub mod convergence;
pub mod cosim;
pub mod indicator;
pub mod mems;
pub mod modes;
pub mod scenario;
pub mod simulate;
pub mod validate;

/// How a command that did not stop on an error ended.
pub enum Done {
    /// Everything it was asked to compute.
    All,
    /// Its output is written, but `failed` of its `total` runs failed (their rows carry the error).
    Partly {
        failed: usize,
        total: usize,
        what: &'static str,
    },
}

/// A command's result: an error that stopped it, or how it ended.
pub type Outcome = Result<Done>;

impl Done {
    /// `Partly` when any of `total` runs failed.
    pub fn failures(failed: usize, total: usize, what: &'static str) -> Self {
        if failed == 0 {
            Done::All
        } else {
            Done::Partly {
                failed,
                total,
                what,
            }
        }
    }
}

/// Maps an I/O error to [`Error::Io`] with a context.
pub fn io(context: String) -> impl FnOnce(std::io::Error) -> Error {
    move |source| Error::Io { context, source }
}

/// Writes a text file, naming it in the error.
pub fn write(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(io(format!("writing {}", path.display())))
}

/// Creates an output directory, naming it in the error.
pub fn create_dir(path: &Path) -> Result<()> {
    std::fs::create_dir_all(path).map_err(io(format!("creating {}", path.display())))
}

/// Checks a count given on the command line is at least one.
pub fn at_least_one(flag: &str, n: usize) -> Result<usize, railfmu::InputError> {
    if n == 0 {
        return Err(railfmu::InputError::NotPositive {
            field: flag.into(),
            value: 0.0,
        });
    }
    Ok(n)
}

/// A progress bar on stderr with a time-left estimate (hidden when stderr is not a terminal).
pub fn progress(n: usize, unit: &str) -> indicatif::ProgressBar {
    let pb = indicatif::ProgressBar::new(n as u64);
    pb.set_style(
        indicatif::ProgressStyle::with_template(&format!(
            "{{bar:40}} {{pos}}/{{len}} {unit}, {{elapsed}} elapsed, {{eta}} left"
        ))
        .expect("valid template"),
    );
    pb
}
