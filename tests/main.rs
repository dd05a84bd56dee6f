//! One integration-test binary (faster to build than one per file).

mod architecture;
mod cli;
mod common;
mod diffraction_speed;
mod froude_krylov;
mod hydrodynamics;
mod invariants;
mod linear_irregular;
mod malformed;
mod mirror_symmetry;
mod parametric_roll;
mod reference;
mod reference_2d;
mod reference_data;
mod reference_hydrostatics;
mod reference_s175;
mod roll_damping;
mod seaway;
mod second_order;
mod speed_control;
mod steady_turn;
mod study;
mod surge_radiation;
mod waves;
