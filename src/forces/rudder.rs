//! Rudders behind propellers (MMG standard method).
//!
//! Inflow at the rudder: axial u_R from the propeller slipstream, lateral
//! v_R = γ_R (v + x_R r) (the hull straightens the cross flow by γ_R):
//! u_R = ε √(η (u_A + κ(u_∞ − u_A))² + (1 − η) u_A²), with u_A the propeller's advance
//! speed, u_∞ = √(u_A² + 8 K_T n² D² / π) the fully developed slipstream of momentum
//! theory and η = D / span the fraction of the rudder in the slipstream.
//! Angle of attack α = δ + atan2(v_R, u_R); normal force
//! F_N = ½ ρ A U_R² f_α sin α, f_α = 6.13 Λ / (Λ + 2.25) (Fujii), Λ = span² / A.
//! Forces on the ship: X = −(1 − t_R) F_N sin δ and Y = −F_N cos δ at the rudder, and the
//! hull's induced side force −a_H F_N cos δ at (x_H, 0, z_H). With δ > 0 (trailing edge
//! to starboard) the stern is pushed to port and the ship turns to starboard.
//!
//! ## References
//! - H. Yasukawa, Y. Yoshimura, "Introduction of MMG standard method for ship
//!   maneuvering predictions", J. Mar. Sci. Technol. 20 (2015) 37–52, eqs. (27)–(41).
//! - H. Fujii, T. Tuda, "Experimental research on rudder performance", J. Zosen
//!   Kiokai 110 (1961).

use nalgebra::Vector3;

use super::Force6;
use super::propeller::PropellerState;

/// One rudder.
#[derive(Clone, Debug, PartialEq)]
pub struct Rudder {
    /// Lateral area A, m².
    pub area_m2: f64,
    /// Span (height), m.
    pub span_m: f64,
    /// Centre of pressure, body frame relative to the CG, m.
    pub position_m: Vector3<f64>,
    /// Diameter of the propeller ahead of it, m (0 when none).
    pub propeller_diameter_m: f64,
    /// Steering resistance deduction t_R.
    pub drag_deduction: f64,
    /// Hull interaction factor a_H: the hull's side force induced per unit rudder force.
    pub hull_interaction: f64,
    /// Where the induced hull force acts: body x_H, m.
    pub hull_force_x_m: f64,
    /// Where the induced hull force acts: body z_H, m.
    pub hull_force_z_m: f64,
    /// Flow straightening γ_R of the lateral inflow.
    pub flow_straightening: f64,
    /// Slipstream contraction factor κ.
    pub slipstream_kappa: f64,
    /// Ratio ε = (1 − w_R)/(1 − w_P) of rudder to propeller wake.
    pub wake_ratio: f64,
    /// Water density, kg/m³.
    pub rho_kg_m3: f64,
}

impl Rudder {
    /// Lift-slope factor f_α of the normal force (Fujii).
    #[must_use]
    pub fn normal_force_slope(&self) -> f64 {
        let aspect = self.span_m * self.span_m / self.area_m2;
        6.13 * aspect / (aspect + 2.25)
    }

    /// Force on the ship at rudder angle `delta_rad`, body velocities ν and the operating
    /// point of the propeller ahead (`None` without one), at propeller rate `n_rps`.
    #[must_use]
    pub fn force(
        &self,
        nu: &nalgebra::Vector6<f64>,
        delta_rad: f64,
        propeller: Option<&PropellerState>,
        n_rps: f64,
    ) -> Force6 {
        let (u, v, r) = (nu[0], nu[1], nu[5]);
        let u_a = propeller.map_or(u, |p| p.advance_speed_m_s);
        let u_r = match propeller {
            Some(p) if n_rps > 0.0 && self.propeller_diameter_m > 0.0 => {
                let d = self.propeller_diameter_m;
                let eta = (d / self.span_m).min(1.0);
                let jet2 = (8.0 * p.kt * n_rps * n_rps * d * d / std::f64::consts::PI).max(0.0);
                let u_inf = (u_a * u_a + jet2).sqrt();
                let in_jet = u_a + self.slipstream_kappa * (u_inf - u_a);
                self.wake_ratio * (eta * in_jet * in_jet + (1.0 - eta) * u_a * u_a).sqrt()
            }
            _ => self.wake_ratio * u_a,
        };
        let v_r = self.flow_straightening * (v + self.position_m.x * r);
        let alpha = delta_rad + v_r.atan2(u_r);
        let inflow2 = u_r * u_r + v_r * v_r;
        let f_n =
            0.5 * self.rho_kg_m3 * self.area_m2 * inflow2 * self.normal_force_slope() * alpha.sin();
        let (sd, cd) = delta_rad.sin_cos();
        let on_rudder = Vector3::new(-(1.0 - self.drag_deduction) * f_n * sd, -f_n * cd, 0.0);
        let on_hull = Vector3::new(0.0, -self.hull_interaction * f_n * cd, 0.0);
        Force6::at_point(on_rudder, self.position_m)
            + Force6::at_point(
                on_hull,
                Vector3::new(self.hull_force_x_m, 0.0, self.hull_force_z_m),
            )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::Vector6;

    fn rudder() -> Rudder {
        Rudder {
            area_m2: 10.0,
            span_m: 4.0,
            position_m: Vector3::new(-78.0, 5.0, 6.0),
            propeller_diameter_m: 0.0,
            drag_deduction: 0.3,
            hull_interaction: 0.0,
            hull_force_x_m: -70.0,
            hull_force_z_m: 6.0,
            flow_straightening: 0.5,
            slipstream_kappa: 0.5,
            wake_ratio: 1.0,
            rho_kg_m3: 1025.0,
        }
    }

    #[test]
    fn val_normal_force_in_open_flow() {
        // No propeller, straight flow at 8 m/s, δ = 10°: F_N = ½ρA U² f_α sin δ.
        let r = rudder();
        let nu = Vector6::new(8.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        let delta = 10f64.to_radians();
        let f = r.force(&nu, delta, None, 0.0);
        let aspect: f64 = 1.6;
        let fa = 6.13 * aspect / (aspect + 2.25);
        let fnorm = 0.5 * 1025.0 * 10.0 * 64.0 * fa * delta.sin();
        assert_relative_eq!(f.force_n.y, -fnorm * delta.cos(), max_relative = 1e-12);
        assert_relative_eq!(
            f.force_n.x,
            -0.7 * fnorm * delta.sin(),
            max_relative = 1e-12
        );
        // Stern pushed to port → yaw moment to starboard; rudder below G → roll to starboard.
        assert!(f.moment_n_m.z > 0.0);
        assert!(f.moment_n_m.x > 0.0);
    }

    #[test]
    fn inv_mirror_symmetry() {
        let r = rudder();
        let mut m = rudder();
        m.position_m.y = -5.0;
        let nu = Vector6::new(7.0, 0.4, 0.0, 0.0, 0.0, -0.01);
        let nu_m = Vector6::new(7.0, -0.4, 0.0, 0.0, 0.0, 0.01);
        let a = r.force(&nu, 0.3, None, 0.0);
        let b = m.force(&nu_m, -0.3, None, 0.0);
        assert_relative_eq!(a.force_n.x, b.force_n.x, max_relative = 1e-14);
        assert_relative_eq!(a.force_n.y, -b.force_n.y, max_relative = 1e-14);
        assert_relative_eq!(a.moment_n_m.z, -b.moment_n_m.z, max_relative = 1e-14);
    }
}
