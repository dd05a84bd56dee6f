//! The linear Froude–Krylov and hydrostatic model (key `froude_krylov = "linear"`): the
//! frequency-domain-consistent reference model, **not the seed paper's** (which
//! integrates the pressure over the instantaneous wetted hull, [`super::sectional`],
//! [`super::panel`]).
//!
//! F(t) = F_hs(η₀) − C (η − η₀) + r(t) Σ_j Re[X_FK(ω_j, μ(t)) c_j(t)],
//!
//! body axes at the CG, N and N·m:
//!
//! - η₀ the calm-water equilibrium (CG depth Z₀, trim θ₀, upright), F_hs(η₀) the
//!   engine's hydrostatic force there (zero to the equilibrium's tolerance), and
//!   η − η₀ = (0, 0, Z − Z₀, φ, θ − θ₀, 0);
//! - C the linear hydrostatic restoring: the Jacobian −∂F_hs/∂(Z, φ, θ) of the
//!   engine's own calm-water hydrostatics ([`crate::forces::hydrostatic`]) at η₀, by
//!   central differences ([`hydrostatic_stiffness`]); so C₃₃ = ρ g A_WP, C₄₄ = ρ g ∇ GM_T,
//!   C₅₅ = ρ g ∇ GM_L, … of the discretised hull;
//! - X_FK the Froude–Krylov part of the excitation table of the run (the linear
//!   incident pressure integrated over the mean wetted hull, per unit amplitude at the
//!   CG), applied per component at the ship's instantaneous position and relative
//!   heading exactly as the diffraction force is ([`crate::forces::diffraction`],
//!   c_j(t) = a_j e^{i(ω_j t − k_j ξ_G + ε_j)}), so that the ship's motion turns ω_j into
//!   the encounter frequency; r(t) the start-up ramp.
//!
//! With this model the wave forces are exactly those of the frequency-domain linear
//! response ([`crate::hydro::linear_response`]): a test in small seas can then isolate
//! what the other time-domain terms (the equations of motion, the manoeuvring forces)
//! add, and the difference from the non-linear default is the non-linearity of the
//! Froude–Krylov and hydrostatic forces (docs/linear-check.md). It has no large-angle
//! restoring, no deck immersion and no change of waterplane in waves (no parametric
//! roll): do not use it for capsize or large roll.

use nalgebra::{Matrix6, Vector3};

use super::{Force6, PreparedWaves, WettedHull};
use crate::error::WaveForceError;
use crate::forces::diffraction::DiffractionForce;
use crate::forces::hydrostatic::HydrostaticForce;
use crate::hydro::coefficients::ExcitationForces;
use crate::state::State;
use crate::waves::realisation::WaveComponents;

/// Step of the central differences of [`hydrostatic_stiffness`]: 1 cm in heave,
/// 1 mrad in roll and pitch (small against the draught and the angles at which the
/// waterplane changes shape, large against the rounding of the clipped areas).
const STIFFNESS_STEP: [f64; 3] = [1.0e-2, 1.0e-3, 1.0e-3];

/// The linear hydrostatic restoring C = −∂F_hs/∂η (6×6, columns heave, roll and pitch;
/// N/m, N/rad, N·m/m, N·m/rad) of the hydrostatic force `hydrostatic` at the CG depth
/// `z_g_m` (earth Z, m) and trim `pitch_rad` (rad), upright, by central differences;
/// body axes at the CG.
#[must_use]
pub fn hydrostatic_stiffness(
    hydrostatic: &HydrostaticForce,
    z_g_m: f64,
    pitch_rad: f64,
) -> Matrix6<f64> {
    let mut c = Matrix6::zeros();
    for (k, &h) in STIFFNESS_STEP.iter().enumerate() {
        let at = |s: f64| {
            let mut x = [z_g_m, 0.0, pitch_rad];
            x[k] += s * h;
            hydrostatic.force(x[0], x[1], x[2]).to_vector()
        };
        let derivative = (at(1.0) - at(-1.0)) / (2.0 * h);
        for i in 0..6 {
            c[(i, 2 + k)] = -derivative[i];
        }
    }
    c
}

/// The linear model of a ship (module docs), shared read-only by its runs.
#[derive(Clone, Debug)]
pub struct LinearFroudeKrylov {
    stiffness: Matrix6<f64>,
    at_rest: Force6,
    equilibrium_z_g_m: f64,
    equilibrium_pitch_rad: f64,
    /// The excitation table with its Froude–Krylov part in the place of the
    /// diffraction part (so that [`DiffractionForce`] applies it).
    incident: ExcitationForces,
}

/// The per-run form of the waves of the linear model.
#[derive(Clone, Debug)]
pub struct LinearWaves {
    incident: DiffractionForce,
}

impl LinearFroudeKrylov {
    /// For the ship `hull` with the excitation table `excitation` of its runs (its
    /// Froude–Krylov part is used).
    ///
    /// # Errors
    /// [`WaveForceError::OutOfRange`] when the table has no separate Froude–Krylov part
    /// (WAMIT `.3` alone: give the `.3fk` file) or no frequencies or headings.
    pub fn new(hull: &WettedHull, excitation: &ExcitationForces) -> Result<Self, WaveForceError> {
        let Some(fk) = &excitation.froude_krylov else {
            return Err(WaveForceError::OutOfRange {
                key: "froude_krylov".into(),
                value: "\"linear\"".into(),
                allowed: "used with excitation data that give the Froude–Krylov part \
                          apart (WAMIT: a .3fk file; or the built-in strip theory)"
                    .into(),
            });
        };
        if excitation.omega_rad_s.is_empty() || excitation.heading_rad.is_empty() {
            return Err(WaveForceError::OutOfRange {
                key: "excitation".into(),
                value: "empty".into(),
                allowed: "at least one frequency and one heading".into(),
            });
        }
        let hydrostatic = HydrostaticForce::new(
            hull.hull(),
            hull.lcg_m(),
            hull.kg_m(),
            hull.mass_kg(),
            hull.rho_kg_m3(),
            hull.g_m_s2(),
        );
        let (z0, theta0) = hull.equilibrium();
        let incident = ExcitationForces {
            speed_m_s: excitation.speed_m_s,
            omega_rad_s: excitation.omega_rad_s.clone(),
            heading_rad: excitation.heading_rad.clone(),
            froude_krylov: Some(fk.clone()),
            diffraction: fk.clone(),
        };
        Ok(Self {
            stiffness: hydrostatic_stiffness(&hydrostatic, z0, theta0),
            at_rest: hydrostatic.force(z0, 0.0, theta0),
            equilibrium_z_g_m: z0,
            equilibrium_pitch_rad: theta0,
            incident,
        })
    }

    /// The linear restoring C (6×6, body axes at the CG).
    #[must_use]
    pub fn stiffness(&self) -> &Matrix6<f64> {
        &self.stiffness
    }

    /// Validate `waves` and tabulate the Froude–Krylov transfer functions of its
    /// components (once per run).
    ///
    /// # Errors
    /// [`WaveForceError`] for a bad component.
    pub fn prepare(&self, waves: &WaveComponents) -> Result<LinearWaves, WaveForceError> {
        PreparedWaves::new(waves)?;
        let incident = DiffractionForce::new(&self.incident, waves).map_err(|e| {
            WaveForceError::OutOfRange {
                key: "excitation".into(),
                value: "the Froude–Krylov table".into(),
                allowed: e.to_string(),
            }
        })?;
        Ok(LinearWaves { incident })
    }

    /// The force at `t_s` for the ship in `state` with the incident part scaled by
    /// `wave_scale` (module docs); allocation-free.
    #[must_use]
    pub fn force_in_scaled(
        &self,
        state: &State,
        waves: &LinearWaves,
        t_s: f64,
        wave_scale: f64,
    ) -> Force6 {
        let delta = nalgebra::Vector6::new(
            0.0,
            0.0,
            state.eta[2] - self.equilibrium_z_g_m,
            state.eta[3],
            state.eta[4] - self.equilibrium_pitch_rad,
            0.0,
        );
        let restoring = -(self.stiffness * delta);
        let mut f = self.at_rest
            + Force6 {
                force_n: Vector3::new(restoring[0], restoring[1], restoring[2]),
                moment_n_m: Vector3::new(restoring[3], restoring[4], restoring[5]),
            };
        if wave_scale != 0.0 {
            let x = waves
                .incident
                .force(state.eta[0], state.eta[1], state.eta[5], t_s);
            f += Force6 {
                force_n: Vector3::new(x[0], x[1], x[2]) * wave_scale,
                moment_n_m: Vector3::new(x[3], x[4], x[5]) * wave_scale,
            };
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hull::hydrostatics::test_support::box_hull;

    /// A box barge L × B × T with the CG at height KG: C₃₃ = ρ g L B,
    /// C₄₄ = ρ g ∇ GM_T with GM_T = T/2 + B²/(12 T) − KG, C₅₅ = ρ g ∇ GM_L with
    /// GM_L = T/2 + L²/(12 T) − KG (exact for a box; the sections are exact polygons).
    #[test]
    fn val_box_barge_stiffness_is_the_closed_form() {
        let (l, b, t, kg) = (40.0, 10.0, 3.0, 4.0);
        let (rho, g) = (1025.0, 9.81);
        let hull = box_hull(l, b, 8.0, 41);
        let volume = l * b * t;
        let mass = rho * volume;
        let hs = HydrostaticForce::new(&hull, l / 2.0, kg, mass, rho, g);
        // CG at KG above the keel, the waterline at T: Z_G = T − KG (down positive).
        let c = hydrostatic_stiffness(&hs, t - kg, 0.0);
        let rg = rho * g;
        let c33 = rg * l * b;
        let c44 = rg * volume * (t / 2.0 + b * b / (12.0 * t) - kg);
        let c55 = rg * volume * (t / 2.0 + l * l / (12.0 * t) - kg);
        for (i, exact) in [(2, c33), (3, c44), (4, c55)] {
            let rel = (c[(i, i)] - exact).abs() / exact.abs();
            assert!(rel < 2e-3, "C{0}{0} {1} vs {exact}", i + 1, c[(i, i)]);
        }
        // No coupling of a fore-aft symmetric, upright box; no horizontal restoring.
        let scale = c33.max(c44.abs()).max(c55);
        for (i, j) in [(2, 3), (2, 4), (3, 4), (4, 2), (0, 2), (1, 3), (5, 3)] {
            assert!(
                c[(i, j)].abs() < 1e-6 * scale,
                "C[{i}][{j}] = {}",
                c[(i, j)]
            );
        }
    }
}
