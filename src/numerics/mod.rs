//! Numerical building blocks: the fixed-step integrator, banded symmetric solves, a vectorisable
//! exponential.
pub mod banded;
pub mod fast_exp;
pub mod integrate;
