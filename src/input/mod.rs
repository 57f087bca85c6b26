//! The user-facing edge: scenario files in user units, unit conversions, and the reference problems
//! of the thesis as typed scenarios.
pub mod reference;
pub mod scenario;
pub mod table;
pub mod units;
