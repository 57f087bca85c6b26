//! Sec. 3.2 and 3.6: the 17-DOF freight car, its parameters and natural frequencies.
pub mod modes;
pub mod params;

pub use params::*;
