//! Manoeuvring hull forces in sway and yaw, and the heel moment they cause.
//!
//! Linear part from non-dimensional derivatives (Clarke et al. 1983 normalisation,
//! U = √(u² + v²)): Y = ½ρL²U Y′ᵥ v + ½ρL³U Y′ᵣ r, N = ½ρL³U N′ᵥ v + ½ρL⁴U N′ᵣ r.
//! The derivatives are total captive-test values, which already contain the parts that
//! the equations of motion produce through their added-mass Coriolis terms; those parts
//! are subtracted here so that the sum is the measured derivative and nothing is
//! counted twice (Fossen 2011, §6.4). Which parts depends on the equations of motion
//! ([`EquationsOfMotion`], [`crate::dynamics::mass_matrix`]): the seed's keep only
//! −a₁₁ u r in sway (its (m + a₁₁)(p w − r u)), so only Y_r is corrected; the full
//! C_A(ν) also gives the Munk moment (a₁₁ − a₂₂) u v and −a₂₆ u r in yaw, so N_v and
//! N_r are corrected too.
//!
//! Non-linear part: cross-flow drag on strips along the hull,
//! Y_cf = −½ρ Σ wᵢ Tᵢ C_D |v + xᵢ r| (v + xᵢ r), N_cf = −½ρ Σ wᵢ Tᵢ C_D |v + xᵢ r| (v + xᵢ r) xᵢ,
//! which dominates at large drift and in the steady turn.
//! Heel: the side force acts at body depth z_H below the CG, K = −z_H Y.
//!
//! ## Low-frequency velocities (beyond the seed)
//! These forces are low-frequency physics: derivatives from captive tests at steady
//! drift and yaw, cross-flow drag of a steady cross flow, U = √(u² + v²). Evaluated on
//! the wave-frequency sway and yaw velocities (as the seed's Y_man = Y_v v + Y_r r on the
//! total v does) they add a second, viscous-lift damping to the radiation damping that
//! the Cummins memory already gives at those frequencies, and their products
//! (|v| v, U v, and at the lever z_H in roll) force roll at difference frequencies,
//! among them the natural roll frequency: at zero speed in beam seas the roll std came
//! out 2.6 times linear theory at Hs 1 m (issue 21). With
//! [`ManoeuvringVelocity::LowFrequency`] (key `manoeuvring_velocity`, the default) the
//! forces are evaluated on the low-frequency part of u, v, r, the output of the causal
//! filter [`LowFrequencyVelocity`] advanced once per accepted step, as in the two-time-
//! scale (low-frequency manoeuvring + wave-frequency seakeeping) separation of unified
//! manoeuvring–seakeeping models: the manoeuvring model driven by the slowly varying
//! velocities, the wave-frequency motions left to the radiation model (Fossen 2005;
//! Skejic & Faltinsen 2008). In a steady turn the filter passes the velocities
//! unchanged, so the steady turn is the same with either setting.
//!
//! When the derivatives are not given, Clarke's regression on the main dimensions:
//! Y′ᵥ = −π(T/L)²(1 + 0.40 C_B B/T), Y′ᵣ = −π(T/L)²(−0.5 + 2.2 B/L − 0.080 B/T),
//! N′ᵥ = −π(T/L)²(0.5 + 2.4 T/L), N′ᵣ = −π(T/L)²(0.25 + 0.039 B/T − 0.56 B/L).
//!
//! ## References
//! - D. Clarke, P. Gedling, G. Hine, "The application of manoeuvring criteria in hull
//!   design using linear theory", Trans. RINA 125 (1983) 45–68.
//! - T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control*, 2011,
//!   §6.4 (C_A and the Munk moment), §7.1 (cross-flow drag).
//! - T. I. Fossen, "A nonlinear unified state-space model for ship maneuvering and
//!   control in a seaway", Int. J. Bifurcation and Chaos 15 (2005) 2717–2746 (the
//!   low-frequency / wave-frequency separation of ship models).
//! - R. Skejic, O. M. Faltinsen, "A unified seakeeping and maneuvering analysis of ships
//!   in regular waves", J. Mar. Sci. Technol. 13 (2008) 371–394 (two time scales).

use nalgebra::Vector6;

use super::Force6;
use crate::config::options::EquationsOfMotion;
pub use crate::config::options::ManoeuvringVelocity;

/// Time constant τ of each of the two first-order stages of [`LowFrequencyVelocity`], s.
/// The cascade H(s) = 1/(1 + τ s)² passes |H| = 1/(1 + (ωτ)²): 0.52 at the RoPax's
/// natural roll frequency (0.33 rad/s), 0.15 at 0.8 rad/s and 0.09 at 1.06 rad/s (the
/// peak of the seed's sea, T1 5.9 s), so a product of two wave-frequency velocities
/// is cut to 1–2 %; its delay at low frequency, 2τ = 6 s, is a third of the sway and
/// yaw time constants of the hull (about 17 s for the RoPax at 16.5 kn).
pub const LOW_FREQUENCY_TIME_CONSTANT_S: f64 = 3.0;

/// The low-frequency part of the manoeuvring velocities (u, v, r): two first-order
/// low-pass stages in cascade, y₁' = (x − y₁)/τ, y₂' = (y₁ − y₂)/τ, body axes, m/s and
/// rad/s, discretised exactly for a velocity held over each step
/// (y ← y + (1 − e^{−Δt/τ})(x − y)). Advanced once per accepted step
/// ([`LowFrequencyVelocity::advance`]); started at the first accepted state, so a run
/// that starts in a steady state stays in it. Allocation-free.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LowFrequencyVelocity {
    /// τ of each stage, s.
    pub time_constant_s: f64,
    first: [f64; 3],
    second: [f64; 3],
    last_t_s: f64,
    started: bool,
}

impl LowFrequencyVelocity {
    /// A filter with stage time constant `time_constant_s`, not started.
    #[must_use]
    pub fn new(time_constant_s: f64) -> Self {
        Self {
            time_constant_s,
            first: [0.0; 3],
            second: [0.0; 3],
            last_t_s: 0.0,
            started: false,
        }
    }

    /// Take in the accepted body velocities `nu` at `t_s` (the first call sets both
    /// stages to them).
    pub fn advance(&mut self, t_s: f64, nu: &Vector6<f64>) {
        let x = [nu[0], nu[1], nu[5]];
        if !self.started {
            self.first = x;
            self.second = x;
            self.started = true;
        } else {
            let dt = (t_s - self.last_t_s).max(0.0);
            let alpha = 1.0 - (-dt / self.time_constant_s).exp();
            for ((first, second), x) in self.first.iter_mut().zip(&mut self.second).zip(x) {
                *first += alpha * (x - *first);
                *second += alpha * (*first - *second);
            }
        }
        self.last_t_s = t_s;
    }

    /// `nu` with u, v, r replaced by their low-frequency part (unchanged before the
    /// first accepted state).
    #[must_use]
    pub fn apply(&self, nu: &Vector6<f64>) -> Vector6<f64> {
        let mut out = *nu;
        if self.started {
            out[0] = self.second[0];
            out[1] = self.second[1];
            out[5] = self.second[2];
        }
        out
    }
}

/// Non-dimensional linear manoeuvring derivatives (Clarke normalisation).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct LinearDerivatives {
    /// Y′ᵥ = Yᵥ / (½ρL²U).
    pub yv: f64,
    /// Y′ᵣ = Yᵣ / (½ρL³U).
    pub yr: f64,
    /// N′ᵥ = Nᵥ / (½ρL³U).
    pub nv: f64,
    /// N′ᵣ = Nᵣ / (½ρL⁴U).
    pub nr: f64,
}

impl LinearDerivatives {
    /// Clarke et al. (1983) regression from L, B, T and C_B.
    #[must_use]
    pub fn clarke(lpp_m: f64, beam_m: f64, draught_m: f64, block_coefficient: f64) -> Self {
        let (l, b, t, cb) = (lpp_m, beam_m, draught_m, block_coefficient);
        let k = std::f64::consts::PI * (t / l).powi(2);
        Self {
            yv: -k * (1.0 + 0.40 * cb * b / t),
            yr: -k * (-0.5 + 2.2 * b / l - 0.080 * b / t),
            nv: -k * (0.5 + 2.4 * t / l),
            nr: -k * (0.25 + 0.039 * b / t - 0.56 * b / l),
        }
    }
}

/// One strip of the hull for the cross-flow drag.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CrossFlowStrip {
    /// Body x, m.
    pub x_m: f64,
    /// Length (integration weight), m.
    pub length_m: f64,
    /// Local draught, m.
    pub draught_m: f64,
}

/// Sway and yaw hull forces with the heel moment.
#[derive(Clone, Debug, PartialEq)]
pub struct ManoeuvringHull {
    /// Total linear derivatives.
    pub derivatives: LinearDerivatives,
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Water density, kg/m³.
    pub rho_kg_m3: f64,
    /// Cross-flow drag coefficient C_D of the sections.
    pub cross_flow_cd: f64,
    /// Strips for the cross-flow drag.
    pub strips: Vec<CrossFlowStrip>,
    /// Body z of the side force's line of action (positive below the CG), m.
    pub side_force_z_m: f64,
    /// Surge added mass a₁₁, kg (for the C_A correction).
    pub a11_kg: f64,
    /// Sway added mass a₂₂, kg.
    pub a22_kg: f64,
    /// Sway–yaw added mass a₂₆ = a₆₂, kg·m.
    pub a26_kg_m: f64,
    /// The equations of motion whose added-mass Coriolis parts are subtracted.
    pub equations: EquationsOfMotion,
}

impl ManoeuvringHull {
    /// Hull force at body velocities ν.
    #[must_use]
    pub fn force(&self, nu: &Vector6<f64>) -> Force6 {
        let (u, v, r) = (nu[0], nu[1], nu[5]);
        let speed = u.hypot(v);
        let l = self.lpp_m;
        let half_rho = 0.5 * self.rho_kg_m3;
        let d = &self.derivatives;
        // Linear derivatives minus what the equations of motion already supply (see
        // module docs).
        let (nv_part, nr_part) = match self.equations {
            EquationsOfMotion::Seed => (0.0, 0.0),
            EquationsOfMotion::FullAddedMassCoriolis => {
                ((self.a22_kg - self.a11_kg) * u, self.a26_kg_m * u)
            }
        };
        let yv = half_rho * l * l * speed * d.yv;
        let yr = half_rho * l.powi(3) * speed * d.yr + self.a11_kg * u;
        let nv = half_rho * l.powi(3) * speed * d.nv + nv_part;
        let nr = half_rho * l.powi(4) * speed * d.nr + nr_part;
        let mut y = yv * v + yr * r;
        let mut n = nv * v + nr * r;
        let mut y_cf = 0.0;
        let mut n_cf = 0.0;
        for s in &self.strips {
            let vl = v + s.x_m * r;
            let f = s.length_m * s.draught_m * vl.abs() * vl;
            y_cf += f;
            n_cf += f * s.x_m;
        }
        let k_cf = half_rho * self.cross_flow_cd;
        y -= k_cf * y_cf;
        n -= k_cf * n_cf;
        let mut out = Force6::ZERO;
        out.force_n.y = y;
        out.moment_n_m.z = n;
        out.moment_n_m.x = -self.side_force_z_m * y;
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::mass_matrix::MassMatrix;
    use approx::assert_relative_eq;
    use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

    /// The filter: a constant input passes unchanged; a sinusoid at ω comes out with
    /// the amplitude 1/(1 + (ωτ)²) of the continuous cascade (to the discretisation).
    #[test]
    fn val_low_frequency_velocity_gain() {
        let tau = LOW_FREQUENCY_TIME_CONSTANT_S;
        let mut f = LowFrequencyVelocity::new(tau);
        let nu = Vector6::new(8.0, -0.5, 0.0, 0.0, 0.0, 0.01);
        for k in 0..100 {
            f.advance(0.05 * f64::from(k), &nu);
        }
        assert_eq!(f.apply(&nu), nu);
        for omega in [0.05, 0.33, 1.0] {
            let mut f = LowFrequencyVelocity::new(tau);
            let dt = 0.01;
            let mut peak = 0.0f64;
            for k in 0..200_000 {
                let t = dt * f64::from(k);
                let x = Vector6::new(0.0, (omega * t).sin(), 0.0, 0.0, 0.0, 0.0);
                f.advance(t, &x);
                if t > 150.0 {
                    peak = peak.max(f.apply(&x)[1].abs());
                }
            }
            let expect = 1.0 / (1.0 + (omega * tau).powi(2));
            assert_relative_eq!(peak, expect, max_relative = 0.01);
        }
    }

    #[test]
    fn val_clarke_regression_by_hand() {
        // L 158, B 25, T 6.1, CB 0.571: π(T/L)² = 4.6826e-3.
        let d = LinearDerivatives::clarke(158.0, 25.0, 6.1, 0.571);
        let k = std::f64::consts::PI * (6.1f64 / 158.0).powi(2);
        assert_relative_eq!(
            d.yv,
            -k * (1.0 + 0.4 * 0.571 * 25.0 / 6.1),
            max_relative = 1e-12
        );
        assert_relative_eq!(k, 4.6826e-3, max_relative = 1e-4);
        assert!(d.yv < 0.0 && d.nv < 0.0 && d.nr < 0.0);
    }

    /// Hull force + the equations' Coriolis–centripetal force, less the rigid-body
    /// −m u r, linearised about straight motion at u, must equal the total derivatives
    /// for either form of the equations: differentiate numerically in v and r.
    #[test]
    fn inv_ca_correction_restores_total_linear_derivatives() {
        let (a11, a22, a26) = (8.0e5, 1.2e7, -3.0e7);
        let mut a = Matrix6::zeros();
        a[(0, 0)] = a11;
        a[(1, 1)] = a22;
        a[(1, 5)] = a26;
        a[(5, 1)] = a26;
        a[(2, 2)] = 1.0e7;
        a[(3, 3)] = 3.0e8;
        a[(4, 4)] = 1.0e10;
        a[(5, 5)] = 1.6e10;
        let (mass, inertia) = (
            1.41e7,
            Matrix3::from_diagonal(&Vector3::new(2e9, 2e10, 2e10)),
        );
        for equations in [
            EquationsOfMotion::Seed,
            EquationsOfMotion::FullAddedMassCoriolis,
        ] {
            let m = MassMatrix::new(mass, inertia, a)
                .unwrap()
                .with_equations(equations);
            let hull = ManoeuvringHull {
                derivatives: LinearDerivatives::clarke(158.0, 25.0, 6.1, 0.571),
                lpp_m: 158.0,
                rho_kg_m3: 1025.0,
                cross_flow_cd: 0.0,
                strips: vec![],
                side_force_z_m: 7.0,
                a11_kg: a11,
                a22_kg: a22,
                a26_kg_m: a26,
                equations,
            };
            let u = 8.0;
            let total = |nu: Vector6<f64>| {
                let mut rigid = Vector6::zeros();
                rigid[1] = -mass * nu[0] * nu[5];
                hull.force(&nu).to_vector() + m.coriolis_force(&nu) - rigid
            };
            let h = 1e-5;
            let dv = (total(Vector6::new(u, h, 0., 0., 0., 0.))
                - total(Vector6::new(u, -h, 0., 0., 0., 0.)))
                / (2.0 * h);
            let dr = (total(Vector6::new(u, 0., 0., 0., 0., h))
                - total(Vector6::new(u, 0., 0., 0., 0., -h)))
                / (2.0 * h);
            let q = 0.5 * 1025.0 * u;
            let d = hull.derivatives;
            let l: f64 = 158.0;
            assert_relative_eq!(dv[1], q * l * l * d.yv, max_relative = 1e-6);
            assert_relative_eq!(dr[1], q * l.powi(3) * d.yr, max_relative = 1e-6);
            assert_relative_eq!(dv[5], q * l.powi(3) * d.nv, max_relative = 1e-6);
            assert_relative_eq!(dr[5], q * l.powi(4) * d.nr, max_relative = 1e-6);
        }
    }
}
