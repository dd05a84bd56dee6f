//! Controllers: the steering gear, the manoeuvres that command it, and the propeller
//! rate that holds the approach speed.

pub mod manoeuvre;
pub mod steering;
