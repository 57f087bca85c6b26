//! The verification suite of railfmu. The cases live in `railfmu::cases` (one registry for the CLI,
//! the report and these tests); this crate's tests snapshot them (`tests/snapshots.rs`) and check that
//! the committed `validation/REPORT.md` is current.
pub use railfmu::cases::registry;
