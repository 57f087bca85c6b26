//! Chapter 2: a beam on a Winkler / Pasternak foundation under a moving load or mass.
pub mod infinite;
pub mod modal;

pub use infinite::*;
