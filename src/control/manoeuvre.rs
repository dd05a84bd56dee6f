//! Manoeuvre controllers: rudder commands for the standard trials.
//!
//! - turning circle: δ = 0 until the execute, then ±δ (starboard positive);
//! - zig-zag δ/ψ: at the execute, rudder to δ towards `side`; each time the heading
//!   has changed by ψ from the initial heading towards the rudder side, the rudder
//!   is reversed (IMO MSC.137(76), ITTC 7.5-04-02-01);
//! - course keeping: PD autopilot δ = −k_p (ψ − ψ_ref) − k_d r;
//! - free and roll decay: rudder amidships.
//!
//! The propeller rate is held at the self-propulsion point, or set every step by the
//! speed governor ([`crate::control::governor`], [`ManoeuvreController::with_governor`]).

use crate::config::simulation::{Manoeuvre, Side};
use crate::control::governor::SpeedGovernor;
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
    /// The speed governor (`None`: `propeller_rps` held).
    governor: Option<SpeedGovernor>,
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
            governor: None,
            heading_ref_rad,
            zigzag_sign,
        }
    }

    /// This controller with its propeller rate set by `governor` (`None`: held).
    #[must_use]
    pub fn with_governor(mut self, governor: Option<SpeedGovernor>) -> Self {
        self.governor = governor;
        self
    }

    /// The speed governor, if any (for a commanded speed changed within a run).
    pub fn governor_mut(&mut self) -> Option<&mut SpeedGovernor> {
        self.governor.as_mut()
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
        let rudder_rad = self.gear.follow(cmd, dt_s);
        let propeller_rps = match &mut self.governor {
            Some(g) => g.rate(state, rudder_rad, dt_s),
            None => self.propeller_rps,
        };
        Actuators {
            rudder_rad,
            propeller_rps,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gear() -> SteeringGear {
        SteeringGear {
            angle_rad: 0.0,
            max_angle_rad: 35f64.to_radians(),
            max_rate_rad_s: 1000.0,
        }
    }

    fn with_yaw(yaw_deg: f64, r_rad_s: f64) -> State {
        let mut s = State::default();
        s.eta[5] = yaw_deg.to_radians();
        s.nu[5] = r_rad_s;
        s
    }

    #[test]
    fn autopilot_steers_back_towards_the_reference() {
        let m = Manoeuvre::CourseKeeping {
            kp: 2.0,
            kd_s: 20.0,
        };
        let mut c = ManoeuvreController::new(m, gear(), 2.0, 0.0);
        // Bow 5° to starboard of the course: rudder to port (negative), 2 × 5° = 10°.
        let a = c.actuators(0.0, 0.05, &with_yaw(5.0, 0.0));
        assert!((a.rudder_rad.to_degrees() + 10.0).abs() < 1e-9);
        assert!((a.propeller_rps - 2.0).abs() < 1e-12);
    }

    #[test]
    fn zigzag_reverses_at_the_check_headings() {
        let m = Manoeuvre::Zigzag {
            rudder_rad: 10f64.to_radians(),
            heading_change_rad: 10f64.to_radians(),
            side: Side::Starboard,
            execute_s: 5.0,
        };
        let mut c = ManoeuvreController::new(m, gear(), 0.0, 0.0);
        assert!(c.actuators(1.0, 0.05, &with_yaw(0.0, 0.0)).rudder_rad.abs() < 1e-12);
        assert!(c.actuators(6.0, 0.05, &with_yaw(3.0, 0.0)).rudder_rad > 0.0);
        assert!(c.actuators(7.0, 0.05, &with_yaw(10.0, 0.0)).rudder_rad < 0.0);
        assert!(c.actuators(8.0, 0.05, &with_yaw(0.0, 0.0)).rudder_rad < 0.0);
        assert!(c.actuators(9.0, 0.05, &with_yaw(-10.0, 0.0)).rudder_rad > 0.0);
    }

    #[test]
    fn turning_circle_port_is_negative_after_execute() {
        let m = Manoeuvre::TurningCircle {
            rudder_rad: 35f64.to_radians(),
            side: Side::Port,
            execute_s: 10.0,
        };
        let mut c = ManoeuvreController::new(m, gear(), 0.0, 0.0);
        assert!(c.actuators(9.0, 0.05, &with_yaw(0.0, 0.0)).rudder_rad.abs() < 1e-12);
        assert!(
            (c.actuators(10.0, 0.05, &with_yaw(0.0, 0.0)).rudder_rad + 35f64.to_radians()).abs()
                < 1e-12
        );
    }
}
