//! Hydrodynamic coefficients: the common frequency-domain data type, the documented
//! estimate of the constant added-mass matrix used until a∞ comes from the data, and the
//! import of WAMIT-format and ShipX Veres files.

pub mod coefficients;
pub mod estimate;
pub mod import;
