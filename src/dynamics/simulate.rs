//! The time loop: RK4 over the rigid-body equations with a controller and an observer.
//!
//! The actuators (rudder angle, propeller rate) are set by the controller once per step
//! and held over the four RK4 stages. Nothing is allocated inside the loop; the
//! observer decides what to keep. A run ends early, cleanly, when the roll exceeds the
//! capsize limit or the state stops being finite.

use crate::dynamics::mass_matrix::{EquationsOfMotion, MassMatrix};
use crate::dynamics::rk4::Rk4;
use crate::forces::manoeuvring::ManoeuvringVelocity;
use crate::forces::seaway::ShipForces;
use crate::forces::{Actuators, ForceModel};
use crate::state::State;

/// Sets the actuators from the time and the state at the start of a step.
pub trait Controller {
    /// Actuators to hold over the step starting at `t_s`, of length `dt_s`.
    fn actuators(&mut self, t_s: f64, dt_s: f64, state: &State) -> Actuators;
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RunEnd {
    /// Reached the requested duration.
    Completed,
    /// |φ| exceeded the capsize limit at `t_s`.
    Capsized {
        /// Time of the capsize, s.
        t_s: f64,
    },
    /// The state became non-finite at `t_s`.
    Diverged {
        /// Time of the divergence, s.
        t_s: f64,
    },
    /// Stopped on request ([`Simulator::run_until`]) at `t_s`, the last state
    /// observed.
    Interrupted {
        /// Time of the last state, s.
        t_s: f64,
    },
}

/// A rigid ship with its force model, ready to integrate.
#[derive(Clone, Debug)]
pub struct Simulator<F> {
    /// The constant mass matrix, factored.
    pub mass: MassMatrix,
    /// The force model.
    pub forces: F,
    /// The integrator.
    pub rk4: Rk4,
    /// Roll beyond which the run is called a capsize, rad.
    pub capsize_roll_rad: f64,
}

impl Simulator<ShipForces> {
    /// The same simulator with the equations of motion `equations`: the Coriolis terms
    /// of the mass matrix and the parts of them taken out of the manoeuvring
    /// derivatives, together ([`crate::dynamics::mass_matrix`]).
    #[must_use]
    pub fn with_equations_of_motion(mut self, equations: EquationsOfMotion) -> Self {
        self.mass.equations = equations;
        self.forces.set_equations_of_motion(equations);
        self
    }

    /// The same simulator with the manoeuvring hull forces evaluated on the velocities
    /// `choice` says ([`crate::forces::manoeuvring`]).
    #[must_use]
    pub fn with_manoeuvring_velocity(mut self, choice: ManoeuvringVelocity) -> Self {
        self.forces.calm.set_manoeuvring_velocity(choice);
        self
    }
}

impl<F: ForceModel> Simulator<F> {
    /// State derivative: (J(η) ν, M⁻¹ (τ − C(ν) ν)).
    #[must_use]
    pub fn rate(&self, state: &State, actuators: &Actuators, t_s: f64) -> State {
        let tau = self.forces.evaluate(state, actuators, t_s).to_vector()
            + self.mass.coriolis_force(&state.nu);
        State {
            eta: state.eta_rate(),
            nu: self.mass.inverse * tau,
        }
    }

    /// One RK4 step.
    #[must_use]
    pub fn step(&self, state: &State, actuators: &Actuators, t_s: f64) -> State {
        self.rk4.step(state, t_s, |s, t| self.rate(s, actuators, t))
    }

    /// Integrate from `initial` for `duration_s`. The force model sees the initial state
    /// and every accepted state ([`ForceModel::advance`]). The controller is asked once per step;
    /// the observer sees the state at t = 0 and after every step, with the actuators
    /// that were held over the step just taken (at t = 0, those of the first step).
    pub fn run<C, O>(
        &mut self,
        initial: State,
        duration_s: f64,
        controller: &mut C,
        observer: O,
    ) -> RunEnd
    where
        C: Controller,
        O: FnMut(f64, &State, &Actuators),
    {
        self.run_until(initial, duration_s, controller, observer, || false)
    }

    /// [`Simulator::run`], asking `stop` before every step: when it answers true the run
    /// ends as [`RunEnd::Interrupted`] at the time of the last observed state (the
    /// states up to there are those of an uninterrupted run).
    pub fn run_until<C, O, S>(
        &mut self,
        initial: State,
        duration_s: f64,
        controller: &mut C,
        mut observer: O,
        stop: S,
    ) -> RunEnd
    where
        C: Controller,
        O: FnMut(f64, &State, &Actuators),
        S: Fn() -> bool,
    {
        let dt = self.rk4.dt_s();
        let steps = (duration_s / dt).round() as u64;
        let mut state = initial;
        self.forces.advance(0.0, &state);
        let mut actuators = controller.actuators(0.0, dt, &state);
        observer(0.0, &state, &actuators);
        for k in 0..steps {
            let t = k as f64 * dt;
            if stop() {
                return RunEnd::Interrupted { t_s: t };
            }
            if k > 0 {
                actuators = controller.actuators(t, dt, &state);
            }
            state = self.step(&state, &actuators, t);
            let t_next = (k + 1) as f64 * dt;
            if !state.is_finite() {
                return RunEnd::Diverged { t_s: t_next };
            }
            self.forces.advance(t_next, &state);
            observer(t_next, &state, &actuators);
            if state.roll_rad().abs() > self.capsize_roll_rad {
                return RunEnd::Capsized { t_s: t_next };
            }
        }
        RunEnd::Completed
    }
}
