//! One run, set up ([`Simulation`]) and run to its [`Outcome`].

use std::path::Path;

use super::error::SimulationError;
use super::model::SpeedModel;
use super::summary::{Summary, summarise};
use crate::cancel::CancelToken;
use crate::config::propulsion::{DEFAULT_MAX_RATE_FACTOR, Propulsion};
use crate::config::simulation::{Manoeuvre, SimulationConfig};
use crate::control::governor::{RateLimits, SpeedGovernor};
use crate::control::manoeuvre::ManoeuvreController;
use crate::control::steering::SteeringGear;
use crate::dynamics::mass_matrix::MassMatrix;
use crate::dynamics::record::Recording;
use crate::dynamics::rk4::Rk4;
use crate::dynamics::simulate::{RunEnd, Simulator};
use crate::forces::seaway::{SeawayModel, ShipForces, ramp_factor};
use crate::ship::Ship;
use crate::state::State;
use crate::waves::realisation::WaveComponents;

/// The most output rows reserved before a run starts (about 120 MB of recording).
const MAX_PREALLOCATED_SAMPLES: usize = 1 << 20;

/// The wave model of a prepared run.
#[derive(Clone, Debug)]
pub struct SeawaySetup {
    /// The per-ship wave model (for further runs with other realisations).
    pub model: SeawayModel,
    /// The realisation of the simulation file's seed.
    pub waves: WaveComponents,
    /// Peak frequency of the sea, rad/s (the encountered period is that of this
    /// frequency; `None` in calm water).
    pub peak_omega_rad_s: Option<f64>,
    /// Where the frequency-domain data came from (`strip`, `wamit`, `veres`).
    pub hydro_source: String,
    /// Memory length of the radiation convolution, s.
    pub memory_s: f64,
    /// Natural roll period with the mass matrix in waves and the data's a₄₄ at the roll
    /// frequency: T_φ √((I_x + a₄₄(ω_φ)) / (I_x + a₄₄)_ship), s (`None` for a ship
    /// without a calm-water roll period, GM ≤ 0).
    pub seaway_roll_period_s: Option<f64>,
}

/// One run, set up and checked: everything it needs to run, nothing run yet.
#[derive(Clone, Debug)]
pub struct Simulation {
    /// The run configuration.
    pub config: SimulationConfig,
    /// The ship.
    pub ship: Ship,
    /// The simulator (mass matrix, forces, integrator), ready for one run.
    pub simulator: Simulator<ShipForces>,
    /// Propeller rate at the self-propulsion point of the approach speed, rev/s: held
    /// over the run without a governor, the governor's start with one.
    pub propeller_rps: f64,
    /// The speed governor of the run (`None`: `propeller_rps` held; `speed_governor`).
    pub governor: Option<SpeedGovernor>,
    /// The wave model (`None`: calm-water model).
    pub seaway: Option<SeawaySetup>,
}

/// A finished run, in memory.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The sampled time series.
    pub recording: Recording,
    /// How the run ended.
    pub end: RunEnd,
    /// The summary.
    pub summary: Summary,
}

impl Simulation {
    /// Read and check a simulation file and its ship, and set the run up
    /// ([`Simulation::new`]).
    ///
    /// # Errors
    /// [`SimulationError::Config`] for any bad input; as [`Simulation::new`].
    pub fn from_file(run_path: &Path) -> Result<Self, SimulationError> {
        Self::new(SimulationConfig::from_file(run_path)?)
    }

    /// Build the ship of the validated run `config` and its simulator (in waves: the
    /// hydrodynamic data, the kernels, the Froude–Krylov model and the run's
    /// realisation, through a [`SpeedModel`] of the run's speed).
    ///
    /// # Errors
    /// [`SimulationError::Config`] for a bad ship or step; the other variants when the
    /// model in waves cannot be formed.
    pub fn new(config: SimulationConfig) -> Result<Self, SimulationError> {
        let ship = Ship::from_config(&config.ship)?;
        match &config.seaway {
            None => {
                let rk4 = Rk4::new(config.dt_s, &config.path)?;
                let propeller_rps = ship.self_propulsion_rps(config.speed_m_s);
                let governor = speed_governor(&config, &ship, &ship.mass_matrix);
                Ok(Simulation {
                    governor,
                    simulator: Simulator {
                        mass: ship.mass_matrix.clone(),
                        forces: ShipForces::calm(ship.forces.clone()),
                        rk4,
                        capsize_roll_rad: config.capsize_roll_rad,
                    }
                    .with_equations_of_motion(config.equations_of_motion)
                    .with_manoeuvring_velocity(config.manoeuvring_velocity),
                    config,
                    ship,
                    propeller_rps,
                    seaway: None,
                })
            }
            Some(sc) => {
                // The step is checked before the hydrodynamics are computed.
                Rk4::new(config.dt_s, &config.path)?;
                SpeedModel::new(&config, ship, sc)?.prepare_run(config)
            }
        }
    }

    /// Integrate the run and reduce it, stopped at the next time step once `cancel` is
    /// cancelled: the outcome then holds the record up to there and ends as
    /// [`RunEnd::Interrupted`].
    #[must_use]
    pub fn run(&self, cancel: &CancelToken) -> Outcome {
        self.run_until(|| cancel.is_cancelled())
    }

    /// Integrate the run to its end (its duration, a capsize or a divergence) and
    /// reduce it: never stopped midway (as the runs of a study, which stops between
    /// runs).
    #[must_use]
    pub fn run_to_end(&self) -> Outcome {
        self.run_until(|| false)
    }

    /// [`Simulation::run_to_end`], asking `stop` before every time step.
    fn run_until(&self, stop: impl Fn() -> bool) -> Outcome {
        let cfg = &self.config;
        let gear = SteeringGear {
            angle_rad: 0.0,
            max_angle_rad: self.ship.rudder_max_rad,
            max_rate_rad_s: self.ship.rudder_rate_rad_s,
        };
        let mut controller =
            ManoeuvreController::new(cfg.manoeuvre, gear, self.propeller_rps, cfg.course_rad)
                .with_governor(self.governor.clone());
        let initial_roll = match cfg.manoeuvre {
            Manoeuvre::RollDecay { initial_roll_rad } => initial_roll_rad,
            _ => 0.0,
        };
        let initial = self
            .ship
            .initial_state(cfg.speed_m_s, cfg.course_rad, initial_roll);
        let every = cfg.output_every_steps;
        // A capacity hint only, capped so that a very long run with fine output does not
        // ask for all its memory up front; the recording grows past it if it must.
        let samples = ((cfg.duration_s / cfg.dt_s / every as f64).ceil() as usize)
            .saturating_add(2)
            .min(MAX_PREALLOCATED_SAMPLES);
        let mut recording = Recording::with_capacity(samples);
        let mut step: u64 = 0;
        let mut simulator = self.simulator.clone();
        let g = self.ship.forces.hydrostatic.g_m_s2();
        let sea = self.seaway.as_ref().map(|sw| SeaObserver::new(sw, cfg, g));
        let end = simulator.run_until(
            initial,
            cfg.duration_s,
            &mut controller,
            |t, s, a| {
                if step.is_multiple_of(every) {
                    recording.push(t, s, a);
                    let (elevation, mu, period) =
                        sea.as_ref().map_or((0.0, None, None), |o| o.observe(t, s));
                    recording.push_sea(elevation, mu, period);
                }
                step += 1;
            },
            stop,
        );
        let summary = summarise(self, &recording, end);
        Outcome {
            recording,
            end,
            summary,
        }
    }
}

/// The speed governor of the run `config` of `ship` in the run's mass matrix `mass`
/// (its M₁₁ the surge mass, its centripetal terms those of the governor's
/// feed-forward): `None` for `control = "rpm"`, and for speed control
/// where the ship cannot be governed (no speed, no propellers:
/// [`SpeedGovernor::for_ship`]). Its largest rate is `max_rpm`, by default
/// [`DEFAULT_MAX_RATE_FACTOR`] × the self-propulsion rate at the approach speed.
#[must_use]
pub fn speed_governor(
    config: &SimulationConfig,
    ship: &Ship,
    mass: &MassMatrix,
) -> Option<SpeedGovernor> {
    let Propulsion::Speed {
        max_rpm,
        rpm_rate_limit_rpm_s,
    } = config.propulsion
    else {
        return None;
    };
    let self_propulsion_rps = ship.self_propulsion_rps(config.speed_m_s);
    let limits = RateLimits {
        max_rps: max_rpm.map_or(DEFAULT_MAX_RATE_FACTOR * self_propulsion_rps, |m| m / 60.0),
        max_rate_rps_s: rpm_rate_limit_rpm_s / 60.0,
    };
    SpeedGovernor::for_ship(ship, config.speed_m_s, mass, limits)
}

/// What the time series records of the waves.
struct SeaObserver<'a> {
    waves: &'a WaveComponents,
    ramp_s: f64,
    peak_omega_rad_s: Option<f64>,
    peak_wavenumber_per_m: Option<f64>,
}

impl<'a> SeaObserver<'a> {
    fn new(setup: &'a SeawaySetup, cfg: &SimulationConfig, g: f64) -> Self {
        let ramp_s = cfg.seaway.as_ref().map_or(0.0, |s| s.wave_ramp_s);
        Self {
            waves: &setup.waves,
            ramp_s,
            peak_omega_rad_s: setup.peak_omega_rad_s,
            peak_wavenumber_per_m: setup.peak_omega_rad_s.map(|w| w.powi(2) / g),
        }
    }

    /// (ζ at the CG with the ramp, m; μ = β − ψ in [0, 2π), rad; the encounter period
    /// of the spectral peak 2π/|ω_p − k_p V·e_β|, s, with V the CG's velocity over
    /// ground). A sea without components has neither a direction nor a peak.
    fn observe(&self, t_s: f64, state: &State) -> (f64, Option<f64>, Option<f64>) {
        if self.waves.omega_rad_s.is_empty() {
            return (0.0, None, None);
        }
        let (x, y) = (state.eta[0], state.eta[1]);
        let elevation = ramp_factor(t_s, self.ramp_s) * self.waves.elevation_m(x, y, t_s);
        let beta = self.waves.direction_rad;
        let mu = (beta - state.eta[5]).rem_euclid(std::f64::consts::TAU);
        let rate = state.eta_rate();
        let along = rate[0] * beta.cos() + rate[1] * beta.sin();
        let period = self
            .peak_omega_rad_s
            .zip(self.peak_wavenumber_per_m)
            .map(|(omega, k)| std::f64::consts::TAU / (omega - k * along).abs());
        (elevation, Some(mu), period)
    }
}

#[cfg(test)]
mod tests {
    use std::path::{Path, PathBuf};

    use super::*;
    use crate::input::{EMBEDDED_ROOT, embedded_text};

    /// The embedded RoPax and a simulation file of `body` in `dir`; the simulation file's path.
    fn simulation_file(dir: &Path, body: &str) -> PathBuf {
        for file in ["ropax.toml", "hulls/ropax_offsets.csv"] {
            let text = embedded_text(&Path::new(EMBEDDED_ROOT).join(file)).unwrap();
            std::fs::create_dir_all(dir.join(file).parent().unwrap()).unwrap();
            std::fs::write(dir.join(file), text).unwrap();
        }
        let path = dir.join("run.toml");
        std::fs::write(&path, format!("ship = \"ropax.toml\"\n{body}")).unwrap();
        path
    }

    /// A token nobody cancels changes nothing of a run; a cancelled one stops it before
    /// its first step, the initial state its whole record and its end `interrupted`.
    #[test]
    fn inv_the_cancel_token_stops_a_run_and_only_when_cancelled() {
        let dir = tempfile::tempdir().unwrap();
        let path = simulation_file(
            dir.path(),
            "duration_s = 20.0\n[manoeuvre]\ntype = \"roll_decay\"\ninitial_roll_deg = 5.0\n",
        );
        let simulation = Simulation::from_file(&path).unwrap();
        let full = simulation.run_to_end();
        assert_eq!(full.end, RunEnd::Completed);
        assert_eq!(full.summary.end, "completed");
        let uncancelled = simulation.run(&CancelToken::new());
        assert_eq!(uncancelled.end, RunEnd::Completed);
        assert_eq!(uncancelled.recording.t_s, full.recording.t_s);
        assert_eq!(uncancelled.recording.eta, full.recording.eta);
        assert_eq!(uncancelled.recording.nu, full.recording.nu);
        let cancel = CancelToken::new();
        cancel.cancel();
        let stopped = simulation.run(&cancel);
        assert_eq!(stopped.end, RunEnd::Interrupted { t_s: 0.0 });
        assert_eq!(stopped.summary.end, "interrupted");
        assert_eq!(stopped.recording.t_s, vec![0.0]);
        assert_eq!(stopped.recording.eta[0], full.recording.eta[0]);
    }

    /// A stop requested before the set-up of a model in waves ends it after its first
    /// phase, the hydrodynamics, with nothing run.
    #[test]
    fn inv_a_cancelled_set_up_stops_after_the_hydrodynamics() {
        let dir = tempfile::tempdir().unwrap();
        let path = simulation_file(
            dir.path(),
            "duration_s = 20.0\n[manoeuvre]\ntype = \"course_keeping\"\nspeed_kn = 10.0\n\
             [waves]\nspectrum = \"regular\"\nheight_m = 1.0\nperiod_s = 8.0\ndirection_deg = 90.0\n",
        );
        let config = SimulationConfig::from_file(&path).unwrap();
        let ship = Ship::from_config(&config.ship).unwrap();
        let sc = config.seaway.clone().unwrap();
        let cancel = CancelToken::new();
        cancel.cancel();
        let e = SpeedModel::new_cancellable(&config, ship, &sc, &cancel).unwrap_err();
        assert!(
            matches!(
                e,
                SimulationError::Interrupted {
                    after: "hydrodynamics"
                }
            ),
            "{e:?}"
        );
        assert_eq!(
            e.to_string(),
            "interrupted during the set-up (after the hydrodynamics): no run started"
        );
    }
}
