//! # rollrisk
//!
//! A seakeeping risk engine: a Laidyn-type unified manoeuvring and seakeeping simulator
//! of a rigid ship in six degrees of freedom, built to be run thousands of times and
//! reduced into roll-exceedance statistics.
//!
//! ## Brief overview
//! - [`hull::Hull`]: the hull as closed sections from an offsets table; its
//!   [`hull::hydrostatics`] give volume, centres, metacentric heights and GZ curves.
//! - [`forces::ForceModel`]: every force contribution returns a body-frame
//!   [`forces::Force6`] at the centre of gravity.
//! - [`dynamics::simulate`]: RK4 integration of (M_RB + A) ν̇ + C(ν) ν = τ.
//!
//! Conventions (frames, signs, units) are in `docs/CONVENTIONS.md`.
#![warn(missing_docs)]
#![warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
#![deny(clippy::float_cmp)]
#![cfg_attr(test, allow(clippy::unwrap_used, clippy::expect_used, clippy::float_cmp))]

/// Error types, one per layer.
pub mod error;
/// Frames, degrees of freedom and Euler kinematics.
pub mod frames;
/// Hull geometry, hydrostatics and mass properties.
pub mod hull;
/// Output files: column tables as Parquet with metadata, JSON summaries, atomic writes.
pub mod io;
/// Statistics of time series: turning-circle, zig-zag and roll-decay metrics, roll statistics.
pub mod stats;
/// Physical constants and unit conversions.
pub mod units;
