//! Subcommands of the `railfmu` binary beyond simulate / sweep / validate.
pub mod modes;
