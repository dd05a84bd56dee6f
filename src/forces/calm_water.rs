//! All calm-water forces of the seed's equations (5) combined in one concrete type:
//! gravity and hydrostatics, resistance, propellers, rudders, manoeuvring hull forces
//! and damping. Later contributions (waves, radiation memory) are added beside these.

use super::hydrostatic::HydrostaticForce;
use super::manoeuvring::ManoeuvringHull;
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
        }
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
            total += m.force(nu);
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
}
