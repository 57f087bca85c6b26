//! Subcommands of the `railfmu` binary beyond simulate / sweep / validate, and their file helpers.
use railfmu::error::{Error, Result};
use std::path::Path;

pub mod beam;
pub mod cosim;
pub mod indicator;
pub mod mems;
pub mod modes;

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
