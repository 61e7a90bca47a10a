//! What the plant's and the controller's models share, in plain Rust: the binary codec of
//! their FMU state ([`codec`]), one classical Runge–Kutta step ([`rk4`]), one random
//! generator ([`rng`]) and their transcendental functions ([`math`], the same bits on every
//! platform). Neither model depends on the other; both depend on this.

pub mod codec;
mod exp_table;
pub mod math;
pub mod rk4;
pub mod rng;
