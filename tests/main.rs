//! One integration-test binary (faster to build than one per file).

mod common;
mod invariants;
mod reference;
mod reference_data;
mod reference_hydrostatics;
