//! Hydrodynamic coefficients: the common frequency-domain data type, 2D section
//! hydrodynamics (Frank close-fit), strip theory, retardation kernels, the import of
//! WAMIT-format and ShipX Veres files, strip-theory wave excitation, the documented
//! estimate of the constant added-mass matrix used until a∞ comes from the data, and
//! the linear frequency-domain response (motion RAOs) with the interpolation of the data
//! in frequency and heading, and Ikeda's roll damping components ([`ikeda`](crate::hydro::ikeda)).

pub mod coefficients;
pub mod estimate;
pub mod frank;
pub mod green2d;
pub mod ikeda;
pub mod import;
pub mod linear_response;
pub mod rao;
pub mod retardation;
pub mod source;
pub mod strip;
pub mod strip_excitation;
