//! Viscous roll damping and linear stand-in damping of heave and pitch.
//!
//! Roll: K = −2 ζ ω_φ (I_x + a₄₄) p − B_q p |p| (the seed's equation (5), fourth line,
//! plus an optional quadratic term), with ω_φ = 2π / T_φ the natural roll frequency.
//!
//! Heave and pitch: until the radiation memory (the hydrodynamics issue) supplies the
//! wave damping, a linear damping of a fraction ζ of critical, −2 ζ_k ω_k M_kk ν_k,
//! keeps transients from ringing forever. The ω_k come from the hydrostatic stiffness
//! and the mass matrix diagonal; set ζ_k = 0 to switch it off.

use super::Force6;
use nalgebra::Vector6;

/// Linear and quadratic damping coefficients.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Damping {
    /// Linear roll damping coefficient 2 ζ ω_φ (I_x + a₄₄), N·m·s/rad.
    pub roll_linear_n_m_s: f64,
    /// Quadratic roll damping B_q, N·m·s²/rad².
    pub roll_quadratic_n_m_s2: f64,
    /// Linear heave damping, N·s/m.
    pub heave_linear_n_s_m: f64,
    /// Linear pitch damping, N·m·s/rad.
    pub pitch_linear_n_m_s: f64,
}

impl Damping {
    /// The damping force at body velocities ν.
    #[must_use]
    pub fn force(&self, nu: &Vector6<f64>) -> Force6 {
        let (w, p, q) = (nu[2], nu[3], nu[4]);
        let mut f = Force6::ZERO;
        f.force_n.z = -self.heave_linear_n_s_m * w;
        f.moment_n_m.x = -self.roll_linear_n_m_s * p - self.roll_quadratic_n_m_s2 * p * p.abs();
        f.moment_n_m.y = -self.pitch_linear_n_m_s * q;
        f
    }

    /// The linear coefficient 2 ζ ω (inertia) for a damping ratio ζ of a mode with
    /// natural frequency ω and total inertia.
    #[must_use]
    pub fn linear_from_ratio(zeta: f64, omega_rad_s: f64, inertia: f64) -> f64 {
        2.0 * zeta * omega_rad_s * inertia
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn inv_damping_dissipates() {
        let d = Damping {
            roll_linear_n_m_s: 2.0,
            roll_quadratic_n_m_s2: 3.0,
            heave_linear_n_s_m: 1.0,
            pitch_linear_n_m_s: 4.0,
        };
        let nu = Vector6::new(1.0, 2.0, -0.5, 0.3, -0.2, 0.1);
        let power = d.force(&nu).to_vector().dot(&nu);
        assert!(power < 0.0);
        assert_relative_eq!(d.force(&nu).moment_n_m.x, -2.0 * 0.3 - 3.0 * 0.09);
        assert_relative_eq!(Damping::linear_from_ratio(0.1, 2.0, 5.0), 2.0);
    }
}
