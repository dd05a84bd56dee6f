//! The ship in waves: every force of the seed's equations (5) for one run.
//!
//! F(t, η, ν) = F_FK+hs(η, t) + F_D(X_G, Y_G, ψ, t) + μ(t) + F_calm(ν, actuators),
//! body axes at the CG, N and N·m:
//!
//! - F_FK+hs: gravity, buoyancy and the non-linear Froude–Krylov force on the
//!   instantaneous wetted hull ([`super::froude_krylov`], sectional or panel path);
//! - F_D: the linear diffraction force per wave component at the instantaneous relative
//!   heading ([`super::diffraction`]);
//! - μ: the Cummins memory force ([`super::radiation`]) of the radiating DOFs
//!   [`MEMORY_DOFS`] (sway, heave, roll, pitch, yaw; and surge when the data give surge
//!   radiation, [`radiating_dofs`]), whose a∞ sits in the mass matrix
//!   ([`crate::ship::Ship::seaway_mass_matrix_of`]);
//! - F_calm: resistance, propellers, rudders, manoeuvring hull forces and roll damping
//!   of the calm-water model ([`super::calm_water`]), without its hydrostatics (the
//!   Froude–Krylov model includes them) and without its stand-in heave and pitch damping
//!   (the memory supplies the wave damping);
//! - K_d: an optional small roll moment that breaks the port–starboard symmetry
//!   ([`super::disturbance`]; [`SeaForces::set_roll_disturbance`]), ramped with the
//!   waves.
//!
//! ## Manoeuvring and radiation together (the seed's section 2 and equations (5))
//! Sway, heave, roll, pitch and yaw carry a∞ in the mass matrix and the memory of the
//! zero-speed kernels k₂₂, k₂₄, k₂₆, k₃₃, k₃₅, k₄₄, k₄₂, k₄₆, k₅₅, k₅₃, k₆₆, k₆₂, k₆₄
//! (with the other entries among these DOFs, which vanish by symmetry). For slow
//! manoeuvring motion the convolution tends to −(a(0) − a∞) ν̇ − (b(0) − b∞) ν with
//! b(0) = 0, so the low-frequency added mass of manoeuvring theory is recovered and the
//! steady turn is not damped by it; the lift and cross-flow forces of the hull stay the
//! manoeuvring model's, Y_man = Y_v v + Y_r r + cross flow. The manoeuvring derivatives
//! are total captive values, from which the added-mass Coriolis parts are taken away
//! ([`super::manoeuvring`]); in waves those parts are formed with the a∞ of the mass
//! matrix ([`ShipForces::in_waves`]), so the sum is still the measured derivative. With
//! the built-in strip theory surge keeps its constant added mass (strip theory has no
//! surge radiation); imported data that give b₁₁(ω) radiate in surge too: their a∞ row
//! and column of surge (a₁₁, the surge–pitch coupling a₁₅, …) replace the estimate in
//! the mass matrix and the kernels k₁ⱼ, kᵢ₁ join the memory. At forward
//! speed the speed terms of the radiation enter through the Coriolis terms of a∞ in the
//! body frame ([`crate::dynamics::mass_matrix`]), as in Fossen's unified
//! manoeuvring–seakeeping model; the frequency-domain forward-speed (STF) radiation
//! terms are not added again.
//!
//! ## Start-up ramp
//! The wave amplitudes grow as r(t) = ½(1 − cos(π t / T_r)) over the first T_r seconds
//! (`wave_ramp_s`; 0 switches the ramp off): every term that the waves cause (the
//! incident pressure, the diffraction force) is scaled by r, so a run that starts in
//! calm-water equilibrium does not receive a jolt that would set off slow, undamped
//! horizontal-plane drifts at zero speed.
//!
//! ## Memory within the RK4 stages
//! The memory history is pushed once per accepted step ([`ForceModel::advance`]); the
//! stages evaluate it by [`MemoryStages`] (default: the τ = 0 term follows the stage
//! velocity and the lag part is interpolated in time over the step).

use std::sync::Arc;

use nalgebra::{Matrix6, Vector3};

use super::calm_water::CalmWaterForces;
use super::diffraction::{DiffractionError, DiffractionForce, ExcitationBySpeed};
use super::disturbance::RollDisturbance;
use super::froude_krylov::linear::{LinearFroudeKrylov, LinearWaves};
use super::froude_krylov::panel::{PanelFroudeKrylov, PanelOptions};
use super::froude_krylov::sectional::{SectionalFroudeKrylov, SectionalWaves};
use super::froude_krylov::{PreparedWaves, WaveForce, WettedHull};
use super::radiation::{LagForce, MemoryForce, MemoryModel, MemoryStages, RadiationMemory};
use super::radiation_state_space::{DEFAULT_TOLERANCE, StateSpaceMemory};

/// The Froude–Krylov path, chosen by name in the simulation and study files.
pub use crate::config::options::FroudeKrylovPath;

/// Error bound of the state-space fit of each kernel entry in the simulation: the
/// largest deviation over the memory length as a fraction of the entry's peak
/// ([`radiation_state_space`](super::radiation_state_space)), a tenth of that module's
/// [`DEFAULT_TOLERANCE`]. The bound is on the kernel, but a lightly damped roll feels
/// b₄₄ at its natural frequency, where the RoPax's roll damping is under 1 % of its
/// peak: at 1 % the fitted b₄₄(ω_φ) erred by 16 % and the seed case's peak roll by 6 %;
/// at 0.1 % by 0.8 % (orders 8–14 per entry, 76 complex states for the RoPax).
pub const STATE_SPACE_TOLERANCE: f64 = 0.1 * DEFAULT_TOLERANCE;
use super::{Actuators, Force6, ForceModel};
use crate::config::options::EquationsOfMotion;
use crate::error::{HydroError, WaveForceError};
use crate::hydro::coefficients::{ExcitationForces, RadiationCoefficients};
use crate::hydro::retardation::RetardationKernels;
use crate::state::State;
use crate::waves::realisation::WaveComponents;

/// The radiating DOFs of the memory convolution and of a∞ in the mass matrix (0-based:
/// sway, heave, roll, pitch, yaw), as in the seed's equations (5), for data without
/// surge radiation (the built-in strip theory).
pub const MEMORY_DOFS: [usize; 5] = [1, 2, 3, 4, 5];

/// The radiating DOFs when the data give surge radiation too: all six.
pub const MEMORY_DOFS_WITH_SURGE: [usize; 6] = [0, 1, 2, 3, 4, 5];

/// The radiating DOFs of the data `radiation`: all six ([`MEMORY_DOFS_WITH_SURGE`]) when
/// they give surge wave damping, b₁₁(ω) ≠ 0 at some frequency (imported WAMIT, Capytaine
/// or Veres sets, whose a₁₁(ω), b₁₁(ω) and surge couplings such as a₁₅ then replace the
/// constant estimate of a₁₁); otherwise [`MEMORY_DOFS`] (the built-in strip theory, which
/// has no surge radiation and carries the estimate a₁₁ = 2.7ρ∇^{5/3}/L² unchanged).
#[must_use]
pub fn radiating_dofs(radiation: &RadiationCoefficients) -> &'static [usize] {
    if radiation.damping.iter().any(|b| b[(0, 0)] != 0.0) {
        &MEMORY_DOFS_WITH_SURGE
    } else {
        &MEMORY_DOFS
    }
}

/// The Froude–Krylov model of a ship, either path, shared read-only by its runs.
#[derive(Clone, Debug)]
pub enum FroudeKrylovModel {
    /// The sectional path.
    Sectional(Arc<SectionalFroudeKrylov>),
    /// The panel path.
    Panel(Arc<PanelFroudeKrylov>),
    /// The linear reference model ([`super::froude_krylov::linear`]).
    Linear(Arc<LinearFroudeKrylov>),
}

/// The Froude–Krylov model of one run with its prepared waves.
#[derive(Clone, Debug)]
enum FroudeKrylovRun {
    Sectional(Arc<SectionalFroudeKrylov>, SectionalWaves),
    Panel(Arc<PanelFroudeKrylov>, PreparedWaves),
    Linear(Arc<LinearFroudeKrylov>, LinearWaves),
}

impl FroudeKrylovRun {
    fn force(&self, state: &State, t_s: f64, wave_scale: f64) -> Force6 {
        match self {
            Self::Sectional(model, waves) => model.force_in_scaled(state, waves, t_s, wave_scale),
            Self::Panel(model, waves) => model.force_in_scaled(state, waves, t_s, wave_scale),
            Self::Linear(model, waves) => model.force_in_scaled(state, waves, t_s, wave_scale),
        }
    }
}

/// Why a ship cannot be put into waves.
#[derive(Debug, thiserror::Error)]
pub enum SeawayError {
    /// The Froude–Krylov model rejected the hull or the waves.
    #[error("Froude–Krylov force: {0}")]
    FroudeKrylov(#[from] WaveForceError),
    /// The excitation data cannot give the diffraction force.
    #[error("diffraction force: {0}")]
    Diffraction(#[from] DiffractionError),
    /// The kernels cannot be resampled at the run's step.
    #[error("radiation memory: {0}")]
    Memory(#[from] HydroError),
}

/// Everything of a ship in waves that does not depend on the run (read-only, shared).
#[derive(Clone, Debug)]
pub struct SeawayModel {
    /// The Froude–Krylov model.
    pub froude_krylov: FroudeKrylovModel,
    /// Excitation transfer functions (the diffraction part is used).
    pub excitation: Arc<ExcitationForces>,
    /// Excitation at several forward speeds, for the diffraction force at the
    /// instantaneous speed (`None`: `excitation` at every speed).
    pub excitation_by_speed: Option<Arc<ExcitationBySpeed>>,
    /// The zero-speed radiation coefficients the kernels were computed from (for
    /// frequency-domain checks and reports).
    pub radiation: Arc<RadiationCoefficients>,
    /// Retardation kernels with every entry outside [`MEMORY_DOFS`] × [`MEMORY_DOFS`]
    /// set to zero; `None`: no memory force.
    pub kernels: Option<Arc<RetardationKernels>>,
    /// Treatment of the memory force inside the RK4 stages.
    pub stages: MemoryStages,
    /// The state-space approximation of `kernels`, fitted once at the runs' step
    /// (`None`: the convolution; [`SeawayModel::fit_state_space`]).
    pub state_space: Option<Arc<StateSpaceMemory>>,
    /// Duration of the start-up ramp of the wave amplitudes, s (0: none).
    pub wave_ramp_s: f64,
}

/// The radiation memory of one run: the convolution or its state-space approximation
/// (the same interface, [`super::radiation`] and [`super::radiation_state_space`]).
#[derive(Clone, Debug)]
enum Memory {
    Convolution(RadiationMemory),
    StateSpace(StateSpaceMemory),
}

impl MemoryForce for Memory {
    fn lags(&self) -> &LagForce {
        match self {
            Self::Convolution(m) => m.lags(),
            Self::StateSpace(m) => m.lags(),
        }
    }
}

impl Memory {
    fn push(&mut self, velocity: &[f64; 6]) {
        match self {
            Self::Convolution(m) => m.push(velocity),
            Self::StateSpace(m) => m.push(velocity),
        }
    }
}

/// A copy of `kernels` with every entry outside [`MEMORY_DOFS`] × [`MEMORY_DOFS`] zero.
#[must_use]
pub fn seakeeping_kernels(kernels: &RetardationKernels) -> RetardationKernels {
    seakeeping_kernels_of(kernels, &MEMORY_DOFS)
}

/// A copy of `kernels` with every entry outside `dofs` × `dofs` zero (`dofs` from
/// [`radiating_dofs`]).
#[must_use]
pub fn seakeeping_kernels_of(kernels: &RetardationKernels, dofs: &[usize]) -> RetardationKernels {
    let mut k = kernels.clone();
    for i in 0..6 {
        for j in 0..6 {
            if !(dofs.contains(&i) && dofs.contains(&j)) {
                k.values[6 * i + j].iter_mut().for_each(|v| *v = 0.0);
            }
        }
    }
    k
}

impl FroudeKrylovModel {
    /// Build the chosen path for `hull` (the panel path with its default panels; the
    /// linear model with the Froude–Krylov part of `excitation`).
    ///
    /// # Errors
    /// [`WaveForceError`] from the panel mesh, or excitation data without a separate
    /// Froude–Krylov part for the linear model.
    pub fn new(
        hull: &WettedHull,
        path: FroudeKrylovPath,
        excitation: &ExcitationForces,
    ) -> Result<Self, WaveForceError> {
        Ok(match path {
            FroudeKrylovPath::Sectional => {
                Self::Sectional(Arc::new(SectionalFroudeKrylov::new(hull)))
            }
            FroudeKrylovPath::Panel => Self::Panel(Arc::new(PanelFroudeKrylov::new(
                hull,
                PanelOptions::default(),
            )?)),
            FroudeKrylovPath::Linear => {
                Self::Linear(Arc::new(LinearFroudeKrylov::new(hull, excitation)?))
            }
        })
    }

    fn start(&self, waves: &WaveComponents) -> Result<FroudeKrylovRun, WaveForceError> {
        Ok(match self {
            Self::Sectional(m) => FroudeKrylovRun::Sectional(m.clone(), m.prepare_waves(waves)?),
            Self::Panel(m) => FroudeKrylovRun::Panel(m.clone(), m.prepare_waves(waves)?),
            Self::Linear(m) => FroudeKrylovRun::Linear(m.clone(), m.prepare(waves)?),
        })
    }
}

impl SeawayModel {
    /// With `model` [`MemoryModel::StateSpace`], fit the state-space approximation of
    /// the kernels at the runs' step `dt_s` once, to be shared by every run
    /// ([`STATE_SPACE_TOLERANCE`]); with the convolution, or without kernels, nothing.
    ///
    /// # Errors
    /// [`SeawayError::Memory`] when an entry cannot be fitted within the tolerance (the
    /// message names it) or the step does not suit the kernels.
    pub fn fit_state_space(&mut self, model: MemoryModel, dt_s: f64) -> Result<(), SeawayError> {
        self.state_space = match (model, &self.kernels) {
            (MemoryModel::StateSpace, Some(k)) => Some(Arc::new(StateSpaceMemory::new(
                k,
                dt_s,
                STATE_SPACE_TOLERANCE,
            )?)),
            _ => None,
        };
        Ok(())
    }

    /// The per-run forces for the realisation `waves` at the simulation step `dt_s`.
    /// Allocates the run's tables and memory history once.
    ///
    /// # Errors
    /// [`SeawayError`] when the waves, the excitation data or the kernels are unusable.
    pub fn start_run(&self, waves: &WaveComponents, dt_s: f64) -> Result<SeaForces, SeawayError> {
        let memory = match (&self.kernels, &self.state_space) {
            (Some(_), Some(fitted)) if (fitted.dt_s() - dt_s).abs() <= 1e-12 * dt_s => {
                Some(Memory::StateSpace(StateSpaceMemory::clone(fitted)))
            }
            (Some(k), Some(_)) => Some(Memory::StateSpace(StateSpaceMemory::new(
                k,
                dt_s,
                STATE_SPACE_TOLERANCE,
            )?)),
            (Some(k), None) => Some(Memory::Convolution(RadiationMemory::new(k, dt_s)?)),
            (None, _) => None,
        };
        Ok(SeaForces {
            froude_krylov: self.froude_krylov.start(waves)?,
            diffraction: match &self.excitation_by_speed {
                Some(by_speed) => DiffractionForce::at_speeds(by_speed, waves)?,
                None => DiffractionForce::new(&self.excitation, waves)?,
            },
            memory,
            disturbance: None,
            stages: self.stages,
            wave_ramp_s: self.wave_ramp_s,
            dt_s,
            step_start_s: 0.0,
            waves: waves.clone(),
        })
    }
}

/// The wave-dependent forces of one run (owned by the run: the memory history changes).
#[derive(Clone, Debug)]
pub struct SeaForces {
    froude_krylov: FroudeKrylovRun,
    diffraction: DiffractionForce,
    memory: Option<Memory>,
    /// The symmetry-breaking roll moment (`None`: none).
    disturbance: Option<RollDisturbance>,
    stages: MemoryStages,
    wave_ramp_s: f64,
    dt_s: f64,
    /// Start of the current step, s (the time of the last push).
    step_start_s: f64,
    waves: WaveComponents,
}

/// The start-up ramp r(t) = ½(1 − cos(π t/T_r)) for 0 ≤ t < T_r, 0 before, 1 after
/// (and 1 when T_r ≤ 0).
#[must_use]
pub fn ramp_factor(t_s: f64, ramp_s: f64) -> f64 {
    if ramp_s <= 0.0 || t_s >= ramp_s {
        1.0
    } else {
        0.5 * (1.0 - (std::f64::consts::PI * t_s.max(0.0) / ramp_s).cos())
    }
}

impl SeaForces {
    /// The ramp factor of this run at `t_s` ([`ramp_factor`]).
    #[must_use]
    pub fn ramp(&self, t_s: f64) -> f64 {
        ramp_factor(t_s, self.wave_ramp_s)
    }

    /// Tabulate now what the Froude–Krylov model of the run would otherwise tabulate
    /// when first needed (the sectional path's heading nodes): for benches that time
    /// the time stepping apart from the set-up. The results do not change.
    pub fn fill_tables(&self) {
        if let FroudeKrylovRun::Sectional(model, waves) = &self.froude_krylov {
            model.fill_all_nodes(waves);
        }
    }

    /// Apply the roll moment `disturbance` (ramped with the waves) in this run, or none.
    pub fn set_roll_disturbance(&mut self, disturbance: Option<RollDisturbance>) {
        self.disturbance = disturbance;
    }

    /// The roll disturbance of this run, if any.
    #[must_use]
    pub fn roll_disturbance(&self) -> Option<&RollDisturbance> {
        self.disturbance.as_ref()
    }

    /// The realisation of this run.
    #[must_use]
    pub fn waves(&self) -> &WaveComponents {
        &self.waves
    }

    /// Incident wave elevation (up positive, m) at the earth point (x, y) at `t_s`,
    /// ramp included.
    #[must_use]
    pub fn elevation_m(&self, x_m: f64, y_m: f64, t_s: f64) -> f64 {
        self.ramp(t_s) * self.waves.elevation_m(x_m, y_m, t_s)
    }

    /// F_FK+hs + F_D + μ + K_d in the state `state` at `t_s` (within the current step).
    #[must_use]
    pub fn force(&self, state: &State, t_s: f64) -> Force6 {
        let r = self.ramp(t_s);
        let mut total = self.froude_krylov.force(state, t_s, r);
        if r != 0.0 && !self.waves.omega_rad_s.is_empty() {
            let d = self.diffraction.force_at(
                state.eta[0],
                state.eta[1],
                state.eta[5],
                state.nu[0],
                t_s,
            );
            total += Force6 {
                force_n: Vector3::new(d[0], d[1], d[2]) * r,
                moment_n_m: Vector3::new(d[3], d[4], d[5]) * r,
            };
        }
        if let Some(disturbance) = &self.disturbance {
            total.moment_n_m.x += r * disturbance.moment_n_m(t_s);
        }
        if let Some(memory) = &self.memory {
            let fraction = (t_s - self.step_start_s) / self.dt_s;
            let m = memory.stage_force(self.stages, fraction, &state.nu.into());
            total += Force6 {
                force_n: Vector3::new(m[0], m[1], m[2]),
                moment_n_m: Vector3::new(m[3], m[4], m[5]),
            };
        }
        total
    }

    /// Record the accepted state at `t_s` in the memory history.
    pub fn advance(&mut self, t_s: f64, state: &State) {
        self.step_start_s = t_s;
        if let Some(memory) = &mut self.memory {
            memory.push(&state.nu.into());
        }
    }
}

/// The forces of a ship in one run: calm water alone, or in waves.
#[derive(Clone, Debug)]
pub struct ShipForces {
    /// The calm-water model (in waves: everything but its hydrostatics and its heave and
    /// pitch stand-in damping).
    pub calm: CalmWaterForces,
    /// The wave forces of the run (`None`: the calm-water model of the ship issue).
    pub sea: Option<SeaForces>,
}

impl ShipForces {
    /// The calm-water model only.
    #[must_use]
    pub fn calm(calm: CalmWaterForces) -> Self {
        Self { calm, sea: None }
    }

    /// In waves: the calm-water forces without their hydrostatics and their heave and
    /// pitch stand-in damping, plus `sea`; the manoeuvring hull's added-mass Coriolis
    /// corrections use the added masses `added` of the mass matrix in waves.
    #[must_use]
    pub fn in_waves(mut calm: CalmWaterForces, sea: SeaForces, added: &Matrix6<f64>) -> Self {
        calm.damping.heave_linear_n_s_m = 0.0;
        calm.damping.pitch_linear_n_m_s = 0.0;
        if let Some(m) = &mut calm.manoeuvring {
            m.a11_kg = added[(0, 0)];
            m.a22_kg = added[(1, 1)];
            m.a26_kg_m = 0.5 * (added[(1, 5)] + added[(5, 1)]);
        }
        Self {
            calm,
            sea: Some(sea),
        }
    }
}

impl ShipForces {
    /// Subtract from the manoeuvring derivatives the added-mass Coriolis parts of the
    /// equations of motion `equations` ([`super::manoeuvring`]); the mass matrix must
    /// use the same ([`crate::dynamics::simulate::Simulator::with_equations_of_motion`]).
    pub fn set_equations_of_motion(&mut self, equations: EquationsOfMotion) {
        if let Some(m) = &mut self.calm.manoeuvring {
            m.equations = equations;
        }
    }
}

impl ForceModel for ShipForces {
    fn evaluate(&self, state: &State, actuators: &Actuators, t_s: f64) -> Force6 {
        match &self.sea {
            None => self.calm.evaluate(state, actuators, t_s),
            Some(sea) => {
                self.calm.without_hydrostatics(state, actuators, t_s) + sea.force(state, t_s)
            }
        }
    }

    fn advance(&mut self, t_s: f64, state: &State) {
        self.calm.advance(t_s, state);
        if let Some(sea) = &mut self.sea {
            sea.advance(t_s, state);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix6;

    #[test]
    fn ramp_rises_smoothly_from_zero_to_one() {
        assert_eq!(ramp_factor(0.0, 20.0), 0.0);
        assert!((ramp_factor(10.0, 20.0) - 0.5).abs() < 1e-15);
        assert_eq!(ramp_factor(20.0, 20.0), 1.0);
        assert_eq!(ramp_factor(-1.0, 20.0), 0.0);
        assert_eq!(ramp_factor(0.0, 0.0), 1.0);
        // Monotone, with zero slope at both ends (½(1 − cos)).
        let r: Vec<f64> = (0..=200)
            .map(|i| ramp_factor(0.1 * f64::from(i), 20.0))
            .collect();
        assert!(r.windows(2).all(|w| w[1] >= w[0]));
        assert!(r[1] < 1e-3 && 1.0 - r[199] < 1e-3);
    }

    /// Only the entries among sway, heave, roll, pitch and yaw are kept; surge's row and
    /// column are zero.
    #[test]
    fn seakeeping_kernels_drop_surge_only() {
        let kernels = RetardationKernels {
            dt_s: 0.1,
            samples: 3,
            values: (0..36).map(|e| vec![1.0 + e as f64; 3]).collect(),
            added_mass_inf: Matrix6::identity(),
            added_mass_inf_from_data: true,
            damping_inf: Matrix6::zeros(),
        };
        let kept = seakeeping_kernels(&kernels);
        for i in 0..6 {
            for j in 0..6 {
                let v = kept.entry(i, j)[1];
                if i == 0 || j == 0 {
                    assert_eq!(v, 0.0, "({i}, {j})");
                } else {
                    assert_eq!(v, kernels.entry(i, j)[1], "({i}, {j})");
                }
            }
        }
    }
}
