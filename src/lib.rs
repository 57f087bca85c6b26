//! # railfmu
//!
//! Railway wheel-flat impact dynamics after the thesis "Analysis of a three-dimensional railway
//! vehicle-track system and development of a smart wheelset": a 17-DOF freight car ([`vehicle`]) on two
//! Timoshenko rails with discrete pads, sleepers and ballast ([`track`], [`model`]), coupled through
//! nonlinear Hertz contact ([`contact`]) with wheel flats ([`flat`]).
//!
//! A run goes: build a [`model::ModelConfig`] (usually from a [`scenario::Scenario`]), make a
//! [`model::Model`], and call [`simulate::run`], which starts from the static equilibrium
//! ([`statics`]) and integrates with fixed-step RK4 ([`integrate`]).
//!
//! Units are SI everywhere inside; [`units`] converts at the edges.
pub mod banded;
pub mod beam;
pub mod beam_modal;
pub mod cases;
pub mod contact;
pub mod cosim;
pub mod error;
pub mod fast_exp;
pub mod flat;
pub mod indicator;
pub mod integrate;
pub mod kernels;
pub mod mems;
pub mod model;
pub mod plot;
pub mod report;
pub mod residual;
pub mod scenario;
pub mod simulate;
pub mod statics;
pub mod support;
pub mod sweep;
pub mod testing;
pub mod track;
pub mod track_modes;
pub mod units;
pub mod vehicle;
pub mod vehicle_modes;

pub use error::{Error, InputError, Result};
