//! The ship's model in waves at one approach speed ([`SpeedModel`]), built once and
//! shared read-only (by `Arc`) by every run at that speed; each run adds its own
//! realisation ([`SpeedModel::prepare_run`]).

use std::sync::Arc;
use std::time::Instant;

use nalgebra::Matrix6;

use super::error::SimulationError;
use super::run::{SeawaySetup, Simulation};
use crate::cancel::CancelToken;
use crate::config::sea::SeaState;
use crate::config::simulation::{SeawayConfig, SimulationConfig};
use crate::dynamics::mass_matrix::MassMatrix;
use crate::dynamics::rk4::Rk4;
use crate::dynamics::simulate::Simulator;
use crate::forces::diffraction::ExcitationBySpeed;
use crate::forces::disturbance::RollDisturbance;
use crate::forces::seaway::{
    FroudeKrylovModel, SeawayModel, ShipForces, radiating_dofs, seakeeping_kernels_of,
};
use crate::hydro::rao::radiation_at;
use crate::hydro::retardation::{KernelOptions, RetardationKernels};
use crate::hydro::source::{FloatingBody, seaway_data_at_speeds};
use crate::ship::Ship;

impl<'a> From<&'a Ship> for FloatingBody<'a> {
    /// What the hydrodynamic sources need of the assembled ship: its hull, design
    /// draught, LCG, KG and the constant surge added mass a₁₁ of its mass matrix.
    fn from(ship: &'a Ship) -> Self {
        FloatingBody {
            hull: &ship.hull,
            draught_m: ship.draught_m,
            lcg_m: ship.lcg_m,
            kg_m: ship.kg_m,
            surge_added_mass_kg: ship.mass_matrix.added[(0, 0)],
        }
    }
}

/// The ship's model in waves at one approach speed: the mass matrix with a∞, the
/// radiation and excitation data and the kernels (shared read-only by every run at
/// that speed, [`SeawayModel`]), built once; each run adds its own realisation.
#[derive(Clone, Debug)]
pub struct SpeedModel {
    ship: Ship,
    mass: MassMatrix,
    model: SeawayModel,
    hydro_source: String,
    seaway_roll_period_s: Option<f64>,
    setup: Vec<SetupPhase>,
}

/// One timed phase of a set-up (what a study reports while it prepares).
#[derive(Clone, Debug, PartialEq)]
pub struct SetupPhase {
    /// What the phase computes (`hydrodynamics`, `kernels`, …).
    pub name: &'static str,
    /// Its wall time, s.
    pub wall_s: f64,
}

/// Times the phases of a set-up and stops it between two phases once `cancel` is
/// cancelled.
struct PhaseClock<'a> {
    cancel: &'a CancelToken,
    phases: Vec<SetupPhase>,
    since: Instant,
}

impl<'a> PhaseClock<'a> {
    fn new(cancel: &'a CancelToken) -> Self {
        Self {
            cancel,
            phases: Vec::new(),
            since: Instant::now(),
        }
    }

    /// Record the phase `name` as ended now.
    ///
    /// # Errors
    /// [`SimulationError::Interrupted`] when a stop has been requested.
    fn done(&mut self, name: &'static str) -> Result<(), SimulationError> {
        let now = Instant::now();
        self.phases.push(SetupPhase {
            name,
            wall_s: now.duration_since(self.since).as_secs_f64(),
        });
        self.since = now;
        if self.cancel.is_cancelled() {
            return Err(SimulationError::Interrupted { after: name });
        }
        Ok(())
    }
}

impl SpeedModel {
    /// The model of `ship` for the run `config` in the sea `sc` (its approach speed,
    /// Froude–Krylov path and memory; the sea state itself is the run's).
    ///
    /// # Errors
    /// [`SimulationError`] when the hydrodynamics, the kernels or the mass matrix
    /// cannot be formed.
    pub fn new(
        config: &SimulationConfig,
        ship: Ship,
        sc: &SeawayConfig,
    ) -> Result<Self, SimulationError> {
        Self::new_cancellable(config, ship, sc, &CancelToken::new())
    }

    /// [`SpeedModel::new`], timing its phases ([`SpeedModel::setup_phases`]) and
    /// stopping between two of them once `cancel` is cancelled.
    ///
    /// # Errors
    /// As [`SpeedModel::new`]; [`SimulationError::Interrupted`] after a stop request.
    pub fn new_cancellable(
        config: &SimulationConfig,
        ship: Ship,
        sc: &SeawayConfig,
        cancel: &CancelToken,
    ) -> Result<Self, SimulationError> {
        let mut clock = PhaseClock::new(cancel);
        let (mass, model, hydro_source, a44) = seaway_model_timed(config, &ship, sc, &mut clock)?;
        let seaway_roll_period_s = ship.roll_period_s.map(|t| {
            t * ((mass.inertia_kg_m2[(0, 0)] + a44) / ship.roll_inertia_total_kg_m2).sqrt()
        });
        Ok(Self {
            ship,
            mass,
            model,
            hydro_source,
            seaway_roll_period_s,
            setup: clock.phases,
        })
    }

    /// The phases of this model's set-up with their wall times, in order.
    #[must_use]
    pub fn setup_phases(&self) -> &[SetupPhase] {
        &self.setup
    }

    /// The ship.
    #[must_use]
    pub fn ship(&self) -> &Ship {
        &self.ship
    }

    /// Natural roll period with the mass matrix in waves, s.
    #[must_use]
    pub fn seaway_roll_period_s(&self) -> Option<f64> {
        self.seaway_roll_period_s
    }

    /// A run of `config` (its speed and model options those this model was built
    /// for; its sea, seed, manoeuvre and duration its own), ready to run.
    ///
    /// # Errors
    /// [`SimulationError::Config`] for a bad step, [`SimulationError::Run`] when the
    /// realisation or the run's wave forces cannot be formed; a calm-water `config`
    /// is a [`SimulationError::Run`] too.
    pub fn prepare_run(&self, config: SimulationConfig) -> Result<Simulation, SimulationError> {
        let run_path = config.path.clone();
        let runtime = |e: &dyn std::fmt::Display| SimulationError::Run {
            path: run_path.clone(),
            message: e.to_string(),
        };
        let Some(sc) = &config.seaway else {
            return Err(runtime(&"the run has no [waves]"));
        };
        let rk4 = Rk4::new(config.dt_s, &run_path)?;
        let ship = self.ship.clone();
        let propeller_rps = ship.self_propulsion_rps(config.speed_m_s);
        let g = ship.forces.hydrostatic.g_m_s2();
        let waves = sc
            .sea
            .components(g)
            .map_err(|e| runtime(&format!("waves: {e}")))?;
        let mut sea = self
            .model
            .start_run(&waves, config.dt_s)
            .map_err(|e| runtime(&e))?;
        // The symmetry-breaking roll moment: σ_K = m g GM φ_d in the band of the
        // natural roll frequency in waves ([`crate::forces::disturbance`]).
        // A ship without a roll period (GM ≤ 0) gets none: its band does not exist.
        if let (true, Some(roll_period_s)) =
            (sc.roll_disturbance_rad > 0.0, self.seaway_roll_period_s)
        {
            sea.set_roll_disturbance(Some(RollDisturbance::new(
                ship.mass_kg * g * ship.gm_t_m * sc.roll_disturbance_rad,
                std::f64::consts::TAU / roll_period_s,
                sc.roll_disturbance_seed,
            )));
        }
        let memory_s = self.model.kernels.as_ref().map_or(0.0, |k| k.memory_s());
        let peak_omega_rad_s = match &sc.sea {
            SeaState::Calm => None,
            SeaState::Regular { period_s, .. } => Some(std::f64::consts::TAU / period_s),
            SeaState::Irregular { spectrum, .. } => Some(spectrum.peak_frequency_rad_s()),
        };
        let mut calm = ship.forces.clone();
        // The radiation memory carries the zero-speed wave damping (Ikeda's law keeps its speed correction).
        calm.damping = calm.damping.with_wave_radiation_from_memory();
        let forces = ShipForces::in_waves(calm, sea, &self.mass.added);
        let governor = super::run::speed_governor(&config, &ship, &self.mass);
        Ok(Simulation {
            governor,
            simulator: Simulator {
                mass: self.mass.clone(),
                forces,
                rk4,
                capsize_roll_rad: config.capsize_roll_rad,
            }
            .with_equations_of_motion(config.equations_of_motion)
            .with_manoeuvring_velocity(config.manoeuvring_velocity),
            seaway: Some(SeawaySetup {
                model: self.model.clone(),
                waves,
                peak_omega_rad_s,
                hydro_source: self.hydro_source.clone(),
                memory_s,
                seaway_roll_period_s: self.seaway_roll_period_s,
            }),
            config,
            ship,
            propeller_rps,
        })
    }
}

/// The ship's model in waves for the run `config`: the mass matrix with a∞, the wave
/// model, the name of the hydrodynamic data's source and a₄₄ at the natural roll
/// frequency (kg·m²). The radiation (a∞, kernels)
/// is the zero-speed data's ([`crate::forces::seaway`]); the excitation is computed at
/// the speeds `excitation_speeds_m_s` (strip theory; Veres: the file's closest) or taken
/// at zero speed (WAMIT), the model's `excitation` that at the approach speed, and the
/// diffraction force is interpolated at the instantaneous speed.
///
/// # Errors
/// [`SimulationError`] when the data, the kernels or the mass matrix cannot be formed.
pub fn seaway_model(
    config: &SimulationConfig,
    ship: &Ship,
    sc: &SeawayConfig,
) -> Result<(MassMatrix, SeawayModel, String, f64), SimulationError> {
    seaway_model_timed(config, ship, sc, &mut PhaseClock::new(&CancelToken::new()))
}

/// The forward speeds at which the excitation is tabulated, as fractions of the
/// approach speed U: the diffraction force is interpolated between them at the
/// instantaneous surge speed ([`crate::forces::diffraction`]). From 0 (a ship stopped
/// in waves) through 0.5 U (the speed a turn at a held rate falls to, the seed case's
/// 16.5 → 9–11 kn) to 1.1 U (what the speed governor and following seas reach), finer
/// near U where a governed ship stays (±3 %).
pub const EXCITATION_SPEED_FRACTIONS: [f64; 7] = [0.0, 0.25, 0.5, 0.75, 0.9, 1.0, 1.1];

/// The speeds of the excitation tables for the approach speed `approach_m_s`, m/s:
/// the approach speed first (the run's reference table), then
/// [`EXCITATION_SPEED_FRACTIONS`] × U, each once (one speed, 0, at U = 0).
#[must_use]
pub fn excitation_speeds_m_s(approach_m_s: f64) -> Vec<f64> {
    let mut speeds = vec![approach_m_s];
    for f in EXCITATION_SPEED_FRACTIONS {
        let speed = f * approach_m_s;
        if !speeds.contains(&speed) {
            speeds.push(speed);
        }
    }
    speeds
}

/// [`seaway_model`], its phases timed by `clock` (which stops it between two phases
/// after a stop request).
fn seaway_model_timed(
    config: &SimulationConfig,
    ship: &Ship,
    sc: &SeawayConfig,
    clock: &mut PhaseClock<'_>,
) -> Result<(MassMatrix, SeawayModel, String, f64), SimulationError> {
    let runtime = |what: &'static str, e: &dyn std::fmt::Display| SimulationError::Model {
        path: config.ship.path.clone(),
        what,
        message: e.to_string(),
    };
    // The radiation at zero speed, the excitation at the approach speed and at the
    // speeds of the diffraction table.
    let speeds = excitation_speeds_m_s(config.speed_m_s.max(0.0));
    let (mut data, by_speed) =
        seaway_data_at_speeds(&config.ship, &FloatingBody::from(ship), 0.0, &speeds)?;
    let by_speed = ExcitationBySpeed::new(by_speed).map_err(|e| runtime("waves", &e))?;
    clock.done("hydrodynamics")?;
    let options = KernelOptions {
        dt_s: None,
        memory_s: sc.memory_s,
    };
    let kernels = RetardationKernels::compute(&data.radiation, Matrix6::zeros(), options)
        .map_err(|e| runtime("kernels", &e))?;
    // Surge radiates too when the data give it (imported sets).
    let dofs = radiating_dofs(&data.radiation);
    clock.done("kernels")?;
    let omega_roll = std::f64::consts::TAU / ship.roll_period_s.unwrap_or(f64::NAN);
    let a44 = if omega_roll.is_finite() {
        let lo = data.radiation.omega_rad_s.first().copied().unwrap_or(0.0);
        radiation_at(&data.radiation, omega_roll.max(lo))
            .map_err(|e| runtime("a44 at the roll frequency", &e))?
            .added_mass[(3, 3)]
    } else {
        kernels.added_mass_inf[(3, 3)]
    };
    let mass = ship
        .seaway_mass_matrix_of(&kernels.added_mass_inf, a44, dofs)
        .map_err(|e| runtime("mass matrix with a∞", &e))?;
    let excitation = data.excitation.take().ok_or_else(|| {
        runtime(
            "waves",
            &"the hydrodynamic data have no excitation forces (give a .3 file)",
        )
    })?;
    // Over the whole circle of headings (a data set of one side mirrored to the other).
    let mirrored = match excitation.around_the_circle() {
        std::borrow::Cow::Owned(full) => Some(full),
        std::borrow::Cow::Borrowed(_) => None,
    };
    let excitation = mirrored.unwrap_or(excitation);
    let wetted = ship.wetted_hull().map_err(|e| runtime("wetted hull", &e))?;
    let froude_krylov = FroudeKrylovModel::new(&wetted, sc.froude_krylov, &excitation)
        .map_err(|e| runtime("Froude–Krylov model", &e))?;
    clock.done("mass matrix and Froude–Krylov sections")?;
    let mut model = SeawayModel {
        froude_krylov,
        excitation: Arc::new(excitation),
        excitation_by_speed: Some(Arc::new(by_speed)),
        radiation: Arc::new(data.radiation),
        kernels: Some(Arc::new(seakeeping_kernels_of(&kernels, dofs))),
        stages: sc.memory_stages,
        state_space: None,
        wave_ramp_s: sc.wave_ramp_s,
    };
    model
        .fit_state_space(sc.memory_model, config.dt_s)
        .map_err(|e| runtime("state-space memory", &e))?;
    clock.done("memory model")?;
    Ok((mass, model, data.source, a44))
}
