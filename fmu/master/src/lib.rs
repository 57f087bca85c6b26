//! Test-only crate: `tests/cosim.rs` loads `target/fmu/*.fmu` (built by `cargo xtask fmu`) with the
//! `fmi` 0.8 importer and couples RailVehicle and RailTrack as a third-party master would.
