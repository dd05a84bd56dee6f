//! Equations of motion and their integration in time.
//!
//! (M_RB + A) ν̇ + C(ν) ν = τ(t, η, ν), η̇ = J(η) ν, integrated together with RK4 at a
//! fixed step. The force models are opaque to the integrator.

pub mod mass_matrix;
pub mod record;
pub mod rk4;
pub mod simulate;
