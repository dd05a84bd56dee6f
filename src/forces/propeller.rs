//! Propellers: thrust from open-water K_T(J) with wake fraction and thrust deduction.
//!
//! Each propeller at body position r_P sees the axial inflow u_A = (u − y_P r)(1 − w),
//! advance ratio J = u_A / (n D), thrust T = ρ n² D⁴ K_T(J) along body x. The hull
//! loses t·T to the thrust deduction, so the force on the ship is (1 − t) T at r_P.
//! Only forward rotation (n ≥ 0) is modelled; n = 0 gives no force (a locked or
//! windmilling propeller's drag is neglected).
//!
//! ## References
//! - J. Carlton, *Marine Propellers and Propulsion*, 3rd ed., ch. 6 (open-water
//!   characteristics) and ch. 8 (wake and thrust deduction).

use nalgebra::Vector3;

use super::Force6;
use crate::interp::polynomial;

/// One propeller.
#[derive(Clone, Debug, PartialEq)]
pub struct Propeller {
    /// Diameter D, m.
    pub diameter_m: f64,
    /// K_T(J) = Σ cᵢ Jⁱ.
    pub kt: Vec<f64>,
    /// Wake fraction w (Taylor).
    pub wake_fraction: f64,
    /// Thrust deduction t.
    pub thrust_deduction: f64,
    /// Position of the propeller disc centre, body frame relative to the CG, m.
    pub position_m: Vector3<f64>,
}

/// The operating point of one propeller.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PropellerState {
    /// Axial inflow (advance) speed u_A, m/s.
    pub advance_speed_m_s: f64,
    /// Thrust T, N (before thrust deduction).
    pub thrust_n: f64,
    /// Thrust coefficient K_T at the operating point.
    pub kt: f64,
}

impl Propeller {
    /// Operating point at body velocities (u, r) and rate `n_rps`.
    #[must_use]
    pub fn operate(&self, u_m_s: f64, r_rad_s: f64, n_rps: f64, rho_kg_m3: f64) -> PropellerState {
        let u_a = (u_m_s - self.position_m.y * r_rad_s) * (1.0 - self.wake_fraction);
        if n_rps <= 0.0 {
            return PropellerState {
                advance_speed_m_s: u_a,
                ..PropellerState::default()
            };
        }
        let d = self.diameter_m;
        let j = u_a / (n_rps * d);
        let kt = polynomial(&self.kt, j);
        PropellerState {
            advance_speed_m_s: u_a,
            thrust_n: rho_kg_m3 * n_rps * n_rps * d.powi(4) * kt,
            kt,
        }
    }

    /// The force on the ship for an operating point: (1 − t) T along x at r_P.
    #[must_use]
    pub fn force(&self, op: &PropellerState) -> Force6 {
        Force6::at_point(
            Vector3::new((1.0 - self.thrust_deduction) * op.thrust_n, 0.0, 0.0),
            self.position_m,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn val_thrust_from_kt_polynomial() {
        let p = Propeller {
            diameter_m: 4.0,
            kt: vec![0.5, -0.4],
            wake_fraction: 0.2,
            thrust_deduction: 0.1,
            position_m: Vector3::new(-70.0, 5.0, 6.0),
        };
        // u = 10, r = 0: u_A = 8, n = 2: J = 1, K_T = 0.1, T = 1025·4·256·0.1.
        let op = p.operate(10.0, 0.0, 2.0, 1025.0);
        assert_relative_eq!(op.kt, 0.1, epsilon = 1e-12);
        assert_relative_eq!(op.thrust_n, 1025.0 * 4.0 * 256.0 * 0.1, epsilon = 1e-6);
        let f = p.force(&op);
        assert_relative_eq!(f.force_n.x, 0.9 * op.thrust_n, epsilon = 1e-9);
        // Propeller below the CG (z > 0) pushing forward: bow-down pitch moment (M < 0)?
        // M = z F_x − x F_z = 6 · F_x > 0: bow up. Thrust below G trims the bow up.
        assert!(f.moment_n_m.y > 0.0);
        // Starboard propeller pushing forward turns the bow to port: N = −y F_x < 0.
        assert!(f.moment_n_m.z < 0.0);
        assert_relative_eq!(p.operate(10.0, 0.0, 0.0, 1025.0).thrust_n, 0.0);
    }
}
