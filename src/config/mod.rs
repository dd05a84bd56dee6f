//! Configuration: TOML files in, validated SI values out.
//!
//! Two stages: serde reads the file into `Raw*` types exactly as written (unknown keys
//! are errors); `*Config::from_file` checks every value against its allowed range,
//! converts knots and degrees to SI and resolves relative paths. Nothing downstream
//! sees raw input.

pub mod check;
pub mod options;
pub mod propulsion;
pub mod sea;
pub mod ship;
pub mod simulation;
pub mod study;
pub mod toml_file;
