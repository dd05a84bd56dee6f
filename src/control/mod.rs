//! Controllers: the steering gear, the manoeuvres that command it, and the propeller
//! rate: held at the self-propulsion point or set by the speed governor.

pub mod governor;
pub mod manoeuvre;
pub mod steering;
