//! Hydrodynamic coefficients: the common frequency-domain data type, and the documented
//! estimate of the constant added-mass matrix used until a∞ comes from the data.

pub mod coefficients;
pub mod estimate;
pub mod frank;
pub mod green2d;
