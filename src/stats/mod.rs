//! Statistics of simulated time series: manoeuvre metrics (turning circle, zig-zag,
//! roll decay), roll-record statistics, and the exceedance and extreme-value statistics
//! of a cell of runs.
//!
//! Everything here is a pure function of sampled slices: no simulator types, no I/O,
//! no panics. Records that are too short for a metric give `None`. Inputs are SI
//! (s, m, m/s, rad); the metrics meant to be read by people carry degrees and say so in
//! their names (`steady_heel_deg`). Signs follow docs/CONVENTIONS.md §Frames: yaw
//! positive clockwise seen from above (a starboard turn has a positive yaw rate), roll
//! positive starboard down (a ship heels outward, to port, in a steady starboard turn).
//!
//! Depends on: nothing in the crate (slices in, serialisable structs out).
//!
//! ## References
//! See [`manoeuvre`](crate::stats::manoeuvre): ITTC 7.5-04-02-01, IMO MSC.137(76) and
//! MSC/Circ.1053, Kåsa 1976, ITTC 7.5-02-07-04.5, Himeno 1981.

pub mod acceleration;
pub mod cell;
pub mod exceedance;
pub mod extremes;
pub mod manoeuvre;
pub mod roll;
pub mod sectors;
mod series;
pub mod spectral;

pub use manoeuvre::{
    DecayCycle, DecayMetrics, MIN_STEADY_ARC_RAD, TurningMetrics, ZigzagMetrics, decay_metrics,
    turning_metrics, zigzag_metrics,
};
pub use roll::{RollStats, roll_statistics};
pub use sectors::{SectorRoll, roll_by_sector};
