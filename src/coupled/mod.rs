//! Sec. 3.4–3.5: the coupled vehicle–track model, its contact and flats, static equilibrium, time
//! integration and the partitioned (co-simulation) run the FMUs use.
pub mod config;
pub mod contact;
pub mod cosim;
pub mod flat;
pub mod model;
pub mod pad_basis;
mod rail_modes;
pub mod residual;
pub mod simulate;
mod sleepers;
pub mod statics;
mod vehicle_accel;
