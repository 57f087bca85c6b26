//! # railfmu
//!
//! Railway wheel-flat impact dynamics after the thesis "Analysis of a three-dimensional railway
//! vehicle-track system and development of a smart wheelset", as a physics library: the crate that the
//! CLI (`cli/`), the validation suite (`validation/`) and the three FMUs (`fmu/`) all call.
//!
//! Modules follow the thesis chapters:
//! - [`beam`] (ch. 2): infinite beam on a Winkler / Pasternak foundation, finite beam under a moving mass;
//! - [`vehicle`] (3.2, 3.6): the 17-DOF freight car and its natural frequencies;
//! - [`track`] (3.3, 3.6): two Timoshenko rails on discrete pads, sleepers and ballast; the laws;
//! - [`coupled`] (3.4–3.5): the coupled model ([`coupled::model::Model`]), Hertz contact, wheel flats,
//!   static equilibrium, time integration ([`coupled::simulate::run`]) and the partitioned run the FMUs use;
//! - [`indicator`] (ch. 6): the smart-wheelset flat-size indicator; [`mems`] (ch. 7): the accelerometer;
//! - [`input`]: scenario files (user units) and the thesis' reference problems; [`numerics`]: RK4 and
//!   friends.
//!
//! A run goes: build a [`coupled::model::ModelConfig`] (usually from an [`input::scenario::Scenario`]),
//! make a [`coupled::model::Model`], and call [`coupled::simulate::run`], which starts from the static
//! equilibrium ([`coupled::statics`]) and integrates with fixed-step RK4 ([`numerics::integrate`]).
//!
//! Units are SI everywhere inside; [`input::units`] converts at the edges.
// Index loops over modes, sleepers and wheels read like the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod beam;
pub mod coupled;
pub mod error;
pub mod indicator;
pub mod input;
pub mod mems;
pub mod numerics;
pub mod track;
pub mod vehicle;

pub use error::{Error, InputError, Result};
