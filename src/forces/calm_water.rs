//! All calm-water forces of the seed's equations (5) combined in one concrete type:
//! gravity and hydrostatics, resistance, propellers, rudders, manoeuvring hull forces
//! and damping. Later contributions (waves, radiation memory) are added beside these.

use super::hydrostatic::HydrostaticForce;
use super::manoeuvring::{
    LOW_FREQUENCY_TIME_CONSTANT_S, LowFrequencyVelocity, ManoeuvringHull, ManoeuvringVelocity,
};
use super::propeller::Propeller;
use super::resistance::Resistance;
use super::roll_damping::Damping;
use super::rudder::Rudder;
use super::{Actuators, Force6, ForceModel};
use crate::state::State;

/// The calm-water force model.
#[derive(Clone, Debug)]
pub struct CalmWaterForces {
    /// Gravity and non-linear buoyancy.
    pub hydrostatic: HydrostaticForce,
    /// Surge resistance (`None`: off).
    pub resistance: Option<Resistance>,
    /// Propellers; rudder i sits behind propeller i when both exist.
    pub propellers: Vec<Propeller>,
    /// Rudders.
    pub rudders: Vec<Rudder>,
    /// Manoeuvring hull forces (`None`: off).
    pub manoeuvring: Option<ManoeuvringHull>,
    /// Roll, heave and pitch damping.
    pub damping: Damping,
    /// Water density, kg/m³.
    pub rho_kg_m3: f64,
    /// Which velocities the manoeuvring hull forces see.
    pub manoeuvring_velocity: ManoeuvringVelocity,
    /// The low-frequency part of u, v, r (used with
    /// [`ManoeuvringVelocity::LowFrequency`]; its state changes only in
    /// [`ForceModel::advance`]).
    pub low_frequency: LowFrequencyVelocity,
}

impl CalmWaterForces {
    /// Only gravity and buoyancy: the conservative system of the energy check.
    #[must_use]
    pub fn hydrostatic_only(&self) -> Self {
        Self {
            hydrostatic: self.hydrostatic.clone(),
            resistance: None,
            propellers: Vec::new(),
            rudders: Vec::new(),
            manoeuvring: None,
            damping: Damping::default(),
            rho_kg_m3: self.rho_kg_m3,
            manoeuvring_velocity: self.manoeuvring_velocity,
            low_frequency: LowFrequencyVelocity::new(LOW_FREQUENCY_TIME_CONSTANT_S),
        }
    }

    /// Evaluate the manoeuvring hull forces on the velocities `choice` says, the
    /// filter restarted.
    pub fn set_manoeuvring_velocity(&mut self, choice: ManoeuvringVelocity) {
        self.manoeuvring_velocity = choice;
        self.low_frequency = LowFrequencyVelocity::new(self.low_frequency.time_constant_s);
    }
}

impl CalmWaterForces {
    /// Every force of the model but gravity and buoyancy: resistance, propellers,
    /// rudders, manoeuvring hull forces and damping (in waves the Froude–Krylov model
    /// supplies the hydrostatics).
    #[must_use]
    pub fn without_hydrostatics(&self, state: &State, actuators: &Actuators, t_s: f64) -> Force6 {
        let nu = &state.nu;
        let mut total = Force6::ZERO;
        if let Some(r) = &self.resistance {
            total += r.evaluate(state, actuators, t_s);
        }
        let n = actuators.propeller_rps;
        for (i, rudder) in self.rudders.iter().enumerate() {
            let op = self
                .propellers
                .get(i)
                .map(|p| p.operate(nu[0], nu[5], n, self.rho_kg_m3));
            total += rudder.force(nu, actuators.rudder_rad, op.as_ref(), n);
        }
        for p in &self.propellers {
            total += p.force(&p.operate(nu[0], nu[5], n, self.rho_kg_m3));
        }
        if let Some(m) = &self.manoeuvring {
            total += match self.manoeuvring_velocity {
                ManoeuvringVelocity::Total => m.force(nu),
                ManoeuvringVelocity::LowFrequency => m.force(&self.low_frequency.apply(nu)),
            };
        }
        total += self.damping.force(nu);
        total
    }
}

impl ForceModel for CalmWaterForces {
    fn evaluate(&self, state: &State, actuators: &Actuators, t_s: f64) -> Force6 {
        self.hydrostatic.evaluate(state, actuators, t_s)
            + self.without_hydrostatics(state, actuators, t_s)
    }

    fn advance(&mut self, t_s: f64, state: &State) {
        if self.manoeuvring_velocity == ManoeuvringVelocity::LowFrequency {
            self.low_frequency.advance(t_s, &state.nu);
        }
    }
}
