//! One run of the ship, in calm water or in waves, as a library type: set up →
//! run → outcome, all in memory.
//!
//! - [`Simulation::from_file`] (or [`Simulation::new`] from a validated
//!   [`SimulationConfig`](crate::config::simulation::SimulationConfig)) reads and checks every input and
//!   builds the ship and its simulator; in waves through a [`SpeedModel`], the model at
//!   the run's approach speed: the mass matrix with a∞, the hydrodynamic data of the
//!   ship's source ([`crate::hydro::source`]), the retardation kernels, the
//!   Froude–Krylov sections and the excitation tables, shared by `Arc` between every
//!   run at that speed ([`SpeedModel::prepare_run`] adds a run's own realisation).
//!   Nothing has run when it fails ([`SimulationError`]).
//! - [`Simulation::run`] integrates the equations of motion (RK4, fixed step) and
//!   reduces the record; it stops at the next time step once its [`CancelToken`] is
//!   cancelled, the run so far then an outcome like any other, its end
//!   [`RunEnd::Interrupted`](crate::dynamics::simulate::RunEnd::Interrupted).
//!   [`Simulation::run_to_end`] is never stopped midway.
//! - [`Outcome`]: the recording (the sampled time series), how the run ended and the
//!   [`Summary`] (the contents of `summary.json`). Writing files is the command
//!   layer's (`rollrisk simulate`).
//!
//! [`CancelToken`]: crate::cancel::CancelToken
//! [`Simulation::from_file`]: crate::simulation::Simulation::from_file
//! [`Simulation::new`]: crate::simulation::Simulation::new
//! [`Simulation::run`]: crate::simulation::Simulation::run
//! [`Simulation::run_to_end`]: crate::simulation::Simulation::run_to_end
//! [`SpeedModel`]: crate::simulation::SpeedModel
//! [`SpeedModel::prepare_run`]: crate::simulation::SpeedModel::prepare_run
//! [`SimulationError`]: crate::simulation::SimulationError
//! [`Outcome`]: crate::simulation::Outcome
//! [`Summary`]: crate::simulation::Summary
//!
//! # Example
//!
//! A minute of the quick-start RoPax in a beam sea is on the crate's front page
//! ([`crate`], "One run in waves").

mod error;
mod linear;
mod model;
mod run;
mod summary;

pub use error::SimulationError;
pub use linear::LinearCheck;
pub use model::{SetupPhase, SpeedModel, seaway_model};
pub use run::{Outcome, SeawaySetup, Simulation};
pub use summary::{EquilibriumSummary, SMALL_ROLL_AMPLITUDE_RAD, SeaSummary, Summary};
