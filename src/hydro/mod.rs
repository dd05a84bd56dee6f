//! Hydrodynamic coefficients. Until the frequency-domain hydrodynamics land, this holds
//! the documented estimate of the constant added-mass matrix.

pub mod estimate;
