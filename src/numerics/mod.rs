//! Numerical building blocks: the fixed-step integrator, banded symmetric solves, a vectorisable
//! exponential, a fast sine transform, the choice of SIMD build, cache-line-aligned buffers.
pub(crate) mod aligned;
pub mod banded;
pub mod fast_exp;
pub mod integrate;
pub mod simd;
pub(crate) mod sine_transform;
