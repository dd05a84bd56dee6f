//! `rollrisk simulate RUN.toml --out DIR`: one simulation, its time series and summary.
//!
//! Three stages so that tests can call each: [`prepare`] reads and checks every input
//! and builds the ship (nothing is written if it fails), [`execute`] integrates and
//! reduces, [`write_outputs`] writes `timeseries.parquet` and `summary.json`.

use std::path::Path;

use serde::Serialize;

use super::CommandError;
use crate::config::run::{Manoeuvre, RunConfig};
use crate::control::manoeuvre::ManoeuvreController;
use crate::control::steering::SteeringGear;
use crate::dynamics::record::Recording;
use crate::dynamics::rk4::Rk4;
use crate::dynamics::simulate::{RunEnd, Simulator};
use crate::forces::calm_water::CalmWaterForces;
use crate::io::Table;
use crate::io::parquet::write_parquet;
use crate::io::summary::write_json_atomic;
use crate::ship::Ship;
use crate::stats::{DecayMetrics, RollStats, TurningMetrics, ZigzagMetrics};
use crate::units::m_s_to_knots;

/// Roll amplitude below which a decay cycle counts as "small" for the fitted
/// small-amplitude damping ratio, rad (3°: the linear range of roll damping).
pub const SMALL_ROLL_AMPLITUDE_RAD: f64 = 3.0 * std::f64::consts::PI / 180.0;

/// The most output rows reserved before a run starts (about 120 MB of recording).
const MAX_PREALLOCATED_SAMPLES: usize = 1 << 20;

/// Everything a run needs, checked.
#[derive(Clone, Debug)]
pub struct Prepared {
    /// The run configuration.
    pub config: RunConfig,
    /// The ship.
    pub ship: Ship,
    /// The simulator (mass matrix, forces, integrator).
    pub simulator: Simulator<CalmWaterForces>,
    /// Propeller rate held during the run, rev/s.
    pub propeller_rps: f64,
}

/// Read and check a run file and its ship, build the simulator.
///
/// # Errors
/// [`CommandError::Config`] for any bad input.
pub fn prepare(run_path: &Path) -> Result<Prepared, CommandError> {
    let config = RunConfig::from_file(run_path)?;
    let ship = Ship::from_config(&config.ship)?;
    let rk4 = Rk4::new(config.dt_s, run_path)?;
    let simulator = Simulator {
        mass: ship.mass_matrix.clone(),
        forces: ship.forces.clone(),
        rk4,
        capsize_roll_rad: config.capsize_roll_rad,
    };
    let propeller_rps = ship.self_propulsion_rps(config.speed_m_s);
    Ok(Prepared {
        config,
        ship,
        simulator,
        propeller_rps,
    })
}

/// The equilibrium in output units.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct EquilibriumSummary {
    /// Earth Z of the CG at rest (down positive), m.
    pub z_g_m: f64,
    /// Trim (pitch) at rest, degrees, bow up positive.
    pub pitch_deg: f64,
}

/// The contents of `summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// Engine version.
    pub rollrisk_version: String,
    /// The run file.
    pub run_file: String,
    /// The ship's name.
    pub ship: String,
    /// The manoeuvre type.
    pub manoeuvre: String,
    /// Requested duration, s.
    pub duration_s: f64,
    /// Time step, s.
    pub dt_s: f64,
    /// `completed`, `capsized` or `diverged`.
    pub end: String,
    /// Time the run ended, s.
    pub end_time_s: f64,
    /// Approach speed, knots.
    pub approach_speed_kn: f64,
    /// Propeller rate from the self-propulsion point, rpm.
    pub propeller_rpm: f64,
    /// Transverse metacentric height of the simulated hull at rest, m.
    pub gm_t_m: f64,
    /// The ship's natural roll period 2π√((I_x + a₄₄)/(ρ g ∇ GM)), s.
    pub natural_roll_period_s: f64,
    /// Floating position at rest.
    pub equilibrium: EquilibriumSummary,
    /// Roll statistics over the whole record.
    pub roll: Option<RollStats>,
    /// Turning-circle metrics (turning circles only).
    pub turning: Option<TurningMetrics>,
    /// Roll-decay metrics (roll decays only).
    pub decay: Option<DecayMetrics>,
    /// Zig-zag metrics (zig-zags only).
    pub zigzag: Option<ZigzagMetrics>,
    /// Warnings about the input.
    pub warnings: Vec<String>,
}

/// A finished run.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The sampled time series.
    pub recording: Recording,
    /// How the run ended.
    pub end: RunEnd,
    /// The summary.
    pub summary: Summary,
}

/// Integrate the prepared run and reduce it.
#[must_use]
pub fn execute(p: &Prepared) -> Outcome {
    let cfg = &p.config;
    let gear = SteeringGear {
        angle_rad: 0.0,
        max_angle_rad: p.ship.rudder_max_rad,
        max_rate_rad_s: p.ship.rudder_rate_rad_s,
    };
    let mut controller =
        ManoeuvreController::new(cfg.manoeuvre, gear, p.propeller_rps, cfg.heading_rad);
    let initial_roll = match cfg.manoeuvre {
        Manoeuvre::RollDecay { initial_roll_rad } => initial_roll_rad,
        _ => 0.0,
    };
    let initial = p
        .ship
        .initial_state(cfg.speed_m_s, cfg.heading_rad, initial_roll);
    let every = cfg.output_every_steps;
    // A capacity hint only, capped so that a very long run with fine output does not
    // ask for all its memory up front; the recording grows past it if it must.
    let samples = ((cfg.duration_s / cfg.dt_s / every as f64).ceil() as usize)
        .saturating_add(2)
        .min(MAX_PREALLOCATED_SAMPLES);
    let mut recording = Recording::with_capacity(samples);
    let mut step: u64 = 0;
    let end = p
        .simulator
        .run(initial, cfg.duration_s, &mut controller, |t, s, a| {
            if step.is_multiple_of(every) {
                recording.push(t, s, a);
            }
            step += 1;
        });
    let summary = summarise(p, &recording, end);
    Outcome {
        recording,
        end,
        summary,
    }
}

fn summarise(p: &Prepared, rec: &Recording, end: RunEnd) -> Summary {
    let cfg = &p.config;
    let roll = rec.eta_column(3);
    let (end_name, end_time_s) = match end {
        RunEnd::Completed => ("completed", rec.t_s.last().copied().unwrap_or(0.0)),
        RunEnd::Capsized { t_s } => ("capsized", t_s),
        RunEnd::Diverged { t_s } => ("diverged", t_s),
    };
    let (mut turning, mut decay, mut zigzag) = (None, None, None);
    match cfg.manoeuvre {
        Manoeuvre::TurningCircle { execute_s, .. } => {
            turning = crate::stats::turning_metrics(
                &rec.t_s,
                &rec.eta_column(0),
                &rec.eta_column(1),
                &rec.eta_column(5),
                &roll,
                &rec.speed_m_s(),
                execute_s,
            );
        }
        Manoeuvre::RollDecay { .. } => {
            decay = crate::stats::decay_metrics(&rec.t_s, &roll, SMALL_ROLL_AMPLITUDE_RAD);
        }
        Manoeuvre::Zigzag {
            heading_change_rad, ..
        } => {
            zigzag = crate::stats::zigzag_metrics(
                &rec.t_s,
                &rec.eta_column(5),
                &rec.rudder_rad,
                heading_change_rad,
            );
        }
        Manoeuvre::Free | Manoeuvre::CourseKeeping { .. } => {}
    }
    Summary {
        rollrisk_version: env!("CARGO_PKG_VERSION").to_string(),
        run_file: cfg.path.display().to_string(),
        ship: p.ship.name.clone(),
        manoeuvre: cfg.manoeuvre_name.clone(),
        duration_s: cfg.duration_s,
        dt_s: cfg.dt_s,
        end: end_name.to_string(),
        end_time_s,
        approach_speed_kn: m_s_to_knots(cfg.speed_m_s),
        propeller_rpm: 60.0 * p.propeller_rps,
        gm_t_m: p.ship.gm_t_m,
        natural_roll_period_s: p.ship.roll_period_s,
        equilibrium: EquilibriumSummary {
            z_g_m: p.ship.equilibrium.z_g_m,
            pitch_deg: p.ship.equilibrium.pitch_rad.to_degrees(),
        },
        roll: crate::stats::roll_statistics(&roll),
        turning,
        decay,
        zigzag,
        warnings: p.ship.warnings.clone(),
    }
}

/// The time series as a table with unit-suffixed columns (degrees at this edge).
#[must_use]
pub fn timeseries_table(rec: &Recording) -> Table {
    let deg = |v: Vec<f64>| v.into_iter().map(f64::to_degrees).collect::<Vec<f64>>();
    Table::new()
        .with_column("t_s", rec.t_s.clone())
        .with_column("x_m", rec.eta_column(0))
        .with_column("y_m", rec.eta_column(1))
        .with_column("z_m", rec.eta_column(2))
        .with_column("roll_deg", deg(rec.eta_column(3)))
        .with_column("pitch_deg", deg(rec.eta_column(4)))
        .with_column("yaw_deg", deg(rec.eta_column(5)))
        .with_column("u_m_s", rec.nu_column(0))
        .with_column("v_m_s", rec.nu_column(1))
        .with_column("w_m_s", rec.nu_column(2))
        .with_column("p_deg_s", deg(rec.nu_column(3)))
        .with_column("q_deg_s", deg(rec.nu_column(4)))
        .with_column("r_deg_s", deg(rec.nu_column(5)))
        .with_column("rudder_deg", deg(rec.rudder_rad.clone()))
        .with_column(
            "rpm",
            rec.propeller_rps
                .iter()
                .map(|n| 60.0 * n)
                .collect::<Vec<f64>>(),
        )
        .with_column("speed_kn", rec.speed_kn())
        .with_column("drift_deg", deg(rec.drift_rad()))
}

/// Write `timeseries.parquet` and `summary.json` into `out_dir` (created if needed).
///
/// # Errors
/// [`CommandError::Runtime`] on any file-system or encoding failure.
pub fn write_outputs(p: &Prepared, outcome: &Outcome, out_dir: &Path) -> Result<(), CommandError> {
    std::fs::create_dir_all(out_dir).map_err(|e| {
        CommandError::Runtime(format!("{}: cannot create folder: {e}", out_dir.display()))
    })?;
    let read = |path: &Path| std::fs::read_to_string(path).unwrap_or_default();
    let metadata = vec![
        (
            "rollrisk_version".to_string(),
            env!("CARGO_PKG_VERSION").to_string(),
        ),
        ("run_file".to_string(), p.config.path.display().to_string()),
        ("run_config".to_string(), read(&p.config.path)),
        ("ship_config".to_string(), read(&p.config.ship.path)),
        ("end".to_string(), outcome.summary.end.clone()),
    ];
    write_parquet(
        &out_dir.join("timeseries.parquet"),
        &timeseries_table(&outcome.recording),
        &metadata,
    )
    .map_err(|e| CommandError::Runtime(e.to_string()))?;
    write_json_atomic(&out_dir.join("summary.json"), &outcome.summary)
        .map_err(|e| CommandError::Runtime(e.to_string()))?;
    Ok(())
}
