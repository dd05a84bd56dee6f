//! Calm-water resistance in surge.
//!
//! R(u) = ½ ρ S u² C_T, with C_T either from a table C_T(Fn) or from the ITTC-1957
//! friction line with a form factor and a residual table:
//! C_T = (1 + k) C_F(Re) + C_R(Fn) + C_A, C_F = 0.075 / (log₁₀ Re − 2)²,
//! Re = u L / ν, Fn = u / √(g L). The force is X = −R(|u|) sign(u), at the CG (its
//! vertical lever is neglected: the thrust–resistance trim moment is small and the
//! propeller lever is kept separately).
//!
//! ## References
//! - ITTC Recommended Procedure 7.5-02-02-01 (resistance test), ITTC-1957 line.

use super::{Actuators, Force6, ForceModel};
use crate::interp::interp_clamped;
use crate::state::State;

/// The lowest Reynolds number used in the ITTC-57 line: below it (a ship almost at
/// rest) the formula is outside its range, and the resistance is negligible anyway.
const MIN_REYNOLDS: f64 = 1.0e5;

/// How C_T is obtained.
#[derive(Clone, Debug, PartialEq)]
pub enum ResistanceCurve {
    /// Total resistance coefficient tabulated against Froude number.
    CtTable {
        /// Froude numbers, increasing.
        froude: Vec<f64>,
        /// C_T at those Froude numbers.
        ct: Vec<f64>,
    },
    /// ITTC-1957 friction, form factor, residual table and correlation allowance.
    Ittc57 {
        /// Form factor k in (1 + k) C_F.
        form_factor: f64,
        /// Correlation allowance C_A.
        allowance: f64,
        /// Froude numbers, increasing.
        froude: Vec<f64>,
        /// Residual resistance coefficient C_R at those Froude numbers.
        cr: Vec<f64>,
    },
}

/// Calm-water resistance model.
#[derive(Clone, Debug, PartialEq)]
pub struct Resistance {
    /// The coefficient curve.
    pub curve: ResistanceCurve,
    /// Wetted surface S at rest, m².
    pub wetted_surface_m2: f64,
    /// Length between perpendiculars, m (for Fn and Re).
    pub lpp_m: f64,
    /// Water density, kg/m³.
    pub rho_kg_m3: f64,
    /// Kinematic viscosity, m²/s.
    pub nu_m2_s: f64,
    /// Gravity, m/s².
    pub g_m_s2: f64,
}

impl Resistance {
    /// Total resistance coefficient at speed `speed_m_s` (≥ 0).
    #[must_use]
    pub fn ct(&self, speed_m_s: f64) -> f64 {
        let froude = speed_m_s / (self.g_m_s2 * self.lpp_m).sqrt();
        match &self.curve {
            ResistanceCurve::CtTable { froude: f, ct } => interp_clamped(f, ct, froude),
            ResistanceCurve::Ittc57 {
                form_factor,
                allowance,
                froude: f,
                cr,
            } => {
                let re = (speed_m_s * self.lpp_m / self.nu_m2_s).max(MIN_REYNOLDS);
                let cf = 0.075 / (re.log10() - 2.0).powi(2);
                (1.0 + form_factor) * cf + interp_clamped(f, cr, froude) + allowance
            }
        }
    }

    /// Resistance R ≥ 0 at speed |u|, N.
    #[must_use]
    pub fn resistance_n(&self, speed_m_s: f64) -> f64 {
        let u = speed_m_s.abs();
        0.5 * self.rho_kg_m3 * self.wetted_surface_m2 * u * u * self.ct(u)
    }
}

impl ForceModel for Resistance {
    fn evaluate(&self, state: &State, _actuators: &Actuators, _t_s: f64) -> Force6 {
        let u = state.nu[0];
        let mut f = Force6::ZERO;
        f.force_n.x = -self.resistance_n(u) * u.signum();
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn val_ittc57_friction_line() {
        // Re = 1e9: C_F = 0.075 / 7² = 1.5306e-3 (ITTC-57 by hand).
        let r = Resistance {
            curve: ResistanceCurve::Ittc57 {
                form_factor: 0.0,
                allowance: 0.0,
                froude: vec![0.0, 1.0],
                cr: vec![0.0, 0.0],
            },
            wetted_surface_m2: 1.0,
            lpp_m: 100.0,
            rho_kg_m3: 1000.0,
            nu_m2_s: 1e-6,
            g_m_s2: 9.81,
        };
        assert_relative_eq!(r.ct(10.0), 0.075 / 49.0, max_relative = 1e-12);
        assert_relative_eq!(r.resistance_n(-10.0), 0.5 * 1000.0 * 100.0 * 0.075 / 49.0);
        let mut s = State::default();
        s.nu[0] = -10.0;
        assert!(r.evaluate(&s, &Actuators::default(), 0.0).force_n.x > 0.0);
    }
}
