//! Sec. 3.3 and 3.6: the track's parameters, railpad and ballast laws, and natural frequencies.
pub mod laws;
pub mod modes;
pub mod params;

pub use laws::{ForceLaw, Law};
pub use params::*;
