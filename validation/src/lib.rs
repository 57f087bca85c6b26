//! The verification suite of railfmu: every number the thesis prints, as a built-in case ([`cases`]),
//! the generated report with its figures ([`report`], [`plot`]) and the committed evidence
//! ([`evidence`]). The CLI's `validate` command and this crate's tests (`tests/snapshots.rs`: insta
//! snapshots of every case, the staleness check of `validation/REPORT.md`) share the one registry.
pub mod cases;
pub mod convergence;
pub mod evidence;
pub mod face;
pub mod plot;
pub mod report;

pub use cases::registry;
