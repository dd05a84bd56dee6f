//! Manoeuvre controllers: rudder commands for the standard trials.
//!
//! - turning circle: δ = 0 until the execute, then ±δ (starboard positive);
//! - zig-zag δ/ψ: at the execute, rudder to δ towards `side`; each time the heading
//!   has changed by ψ from the initial heading towards the rudder side, the rudder
//!   is reversed (IMO MSC.137(76), ITTC 7.5-04-02-01);
//! - course keeping: PD autopilot δ = −k_p (ψ − ψ_ref) − k_d r;
//! - free and roll decay: rudder amidships.
//!
//! The propeller rate is constant, set once from the self-propulsion point.

use crate::config::run::{Manoeuvre, Side};
use crate::control::steering::SteeringGear;
use crate::dynamics::simulate::Controller;
use crate::forces::Actuators;
use crate::state::State;

/// A controller for one of the standard manoeuvres.
#[derive(Clone, Debug)]
pub struct ManoeuvreController {
    manoeuvre: Manoeuvre,
    gear: SteeringGear,
    propeller_rps: f64,
    heading_ref_rad: f64,
    /// Current zig-zag rudder direction (+1 starboard, −1 port).
    zigzag_sign: f64,
}

impl ManoeuvreController {
    /// A controller starting from rudder amidships.
    #[must_use]
    pub fn new(
        manoeuvre: Manoeuvre,
        gear: SteeringGear,
        propeller_rps: f64,
        heading_ref_rad: f64,
    ) -> Self {
        let zigzag_sign = match manoeuvre {
            Manoeuvre::Zigzag { side, .. } => side.sign(),
            _ => Side::Starboard.sign(),
        };
        Self {
            manoeuvre,
            gear,
            propeller_rps,
            heading_ref_rad,
            zigzag_sign,
        }
    }

    fn command(&mut self, t_s: f64, state: &State) -> f64 {
        match self.manoeuvre {
            Manoeuvre::Free | Manoeuvre::RollDecay { .. } => 0.0,
            Manoeuvre::TurningCircle {
                rudder_rad,
                side,
                execute_s,
            } => {
                if t_s >= execute_s {
                    side.sign() * rudder_rad
                } else {
                    0.0
                }
            }
            Manoeuvre::Zigzag {
                rudder_rad,
                heading_change_rad,
                execute_s,
                ..
            } => {
                if t_s < execute_s {
                    return 0.0;
                }
                let change = state.yaw_rad() - self.heading_ref_rad;
                if self.zigzag_sign * change >= heading_change_rad {
                    self.zigzag_sign = -self.zigzag_sign;
                }
                self.zigzag_sign * rudder_rad
            }
            Manoeuvre::CourseKeeping { kp, kd_s } => {
                -kp * (state.yaw_rad() - self.heading_ref_rad) - kd_s * state.nu[5]
            }
        }
    }
}

impl Controller for ManoeuvreController {
    fn actuators(&mut self, t_s: f64, dt_s: f64, state: &State) -> Actuators {
        let cmd = self.command(t_s, state);
        Actuators {
            rudder_rad: self.gear.follow(cmd, dt_s),
            propeller_rps: self.propeller_rps,
        }
    }
}
