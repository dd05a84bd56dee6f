//! The in-memory frequency-domain hydrodynamic data every source produces (built-in strip
//! theory, WAMIT-format files, ShipX Veres files).
//!
//! Conventions (docs/CONVENTIONS.md): SI units, body axes of this engine (x forward,
//! y starboard, z down), DOF order surge … yaw, matrices `[influenced][radiating]`,
//! moments about the ship's centre of gravity. Harmonic quantities are phasors X with
//! x(t) = Re[X e^{iωt}] (the WAMIT convention). Excitation is per unit incident-wave
//! amplitude (N/m, N·m/m), for the wave elevation ζ(t) = Re[A e^{iωt}] at the CG, and
//! the heading is the relative heading μ of design.md §2 (0 following, 90° waves
//! travelling to starboard, 180° head seas).

use nalgebra::Matrix6;
use rustfft::num_complex::Complex64;

/// Added mass and damping over frequency at one forward speed.
#[derive(Clone, Debug, PartialEq)]
pub struct RadiationCoefficients {
    /// Forward speed the data belong to, m/s.
    pub speed_m_s: f64,
    /// Wave frequencies ω, rad/s, strictly increasing, all > 0.
    pub omega_rad_s: Vec<f64>,
    /// a_ij(ω), kg, kg·m, kg·m², one matrix per frequency.
    pub added_mass: Vec<Matrix6<f64>>,
    /// b_ij(ω), kg/s, kg·m/s, kg·m²/s, one matrix per frequency.
    pub damping: Vec<Matrix6<f64>>,
    /// a_ij(∞) when the source gives it (WAMIT PER = 0), else `None`.
    pub added_mass_inf: Option<Matrix6<f64>>,
    /// a_ij(0) when the source gives it (WAMIT PER = −1), else `None`.
    pub added_mass_zero: Option<Matrix6<f64>>,
}

/// Wave excitation per unit amplitude, split into Froude–Krylov and diffraction.
#[derive(Clone, Debug, PartialEq)]
pub struct ExcitationForces {
    /// Forward speed, m/s.
    pub speed_m_s: f64,
    /// Wave frequencies ω, rad/s, strictly increasing.
    pub omega_rad_s: Vec<f64>,
    /// Relative headings μ, rad, increasing.
    pub heading_rad: Vec<f64>,
    /// Froude–Krylov part, `[frequency][heading][dof]`, N/m or N·m/m. Sources that give
    /// only the total (WAMIT `.3`) leave it `None`; see [`ExcitationForces::total`].
    pub froude_krylov: Option<Vec<Vec<[Complex64; 6]>>>,
    /// Diffraction part, or the total when `froude_krylov` is `None`.
    pub diffraction: Vec<Vec<[Complex64; 6]>>,
}

impl ExcitationForces {
    /// Total excitation (Froude–Krylov + diffraction) at frequency index `i`, heading
    /// index `j`.
    #[must_use]
    pub fn total(&self, i: usize, j: usize) -> [Complex64; 6] {
        let mut out = self.diffraction[i][j];
        if let Some(fk) = &self.froude_krylov {
            for (o, f) in out.iter_mut().zip(fk[i][j]) {
                *o += f;
            }
        }
        out
    }
}

/// All frequency-domain data of one ship at one speed.
#[derive(Clone, Debug, PartialEq)]
pub struct HydroData {
    /// Where the data came from (for reports): `strip`, a file path, …
    pub source: String,
    /// Radiation coefficients.
    pub radiation: RadiationCoefficients,
    /// Excitation, when the source has it.
    pub excitation: Option<ExcitationForces>,
    /// Linear hydrostatic stiffness about the CG, when the source has it (N/m, N, N·m).
    pub hydrostatic_stiffness: Option<Matrix6<f64>>,
}
