//! One replicate of a study: the run of one cell with its seed, simulated and reduced.
//!
//! The ship heads north at the cell's speed, the waves travel to the relative heading μ
//! (so μ is the relative heading at the start, held by the autopilot in course keeping);
//! it is simulated for the ramp-in plus the exposure ([`template`], [`run_sea`]), and
//! the roll after the ramp-in is reduced ([`crate::stats::cell::run_roll`]). A capsized
//! run is counted as exceeding every threshold; a diverged one is kept with its flag and
//! left out of the cell statistics; a run the engine cannot finish (a panic) is kept as
//! diverged and said on stderr ([`without_panic`]). Each run carries the study's
//! symmetry-breaking roll moment (`roll_disturbance_deg`, on by default), drawn from the
//! run's wave seed ([`crate::forces::disturbance`]).

use super::{Cell, RunRow, Simulation, SpeedModel, StudyRunError, cell_run_seed, cpu};
use crate::config::sea::SeaState;
use crate::config::ship::ShipConfig;
use crate::config::simulation::{Manoeuvre, SeawayConfig, Side, SimulationConfig};
use crate::config::study::{StudyConfig, StudyManoeuvre};
use crate::dynamics::simulate::RunEnd;
use crate::forces::radiation::MemoryStages;
use crate::ship::Ship;
use crate::stats::acceleration::max_lateral_acceleration;
use crate::stats::cell::run_roll;
use crate::units::{knots_to_m_s, m_s_to_knots};

/// Roll beyond which a study run counts as capsized, rad (50°).
pub const CAPSIZE_ROLL_RAD: f64 = 50.0 * std::f64::consts::PI / 180.0;

/// A study run records its state every this many time steps.
pub const OUTPUT_EVERY_STEPS: u64 = 2;

/// The run configuration of the speed `speed_kn` of `study`: course keeping heading
/// north (or the study's turning circle), the first sea state travelling north; each
/// run replaces the sea ([`run_sea`]) and the seed of its roll disturbance.
#[must_use]
pub fn template(study: &StudyConfig, ship: &ShipConfig, speed_kn: f64) -> SimulationConfig {
    let manoeuvre = match study.manoeuvre {
        StudyManoeuvre::CourseKeeping => Manoeuvre::CourseKeeping {
            kp: 2.0,
            kd_s: 20.0,
        },
        StudyManoeuvre::TurningCircle {
            rudder_rad,
            execute_s,
        } => Manoeuvre::TurningCircle {
            rudder_rad: rudder_rad.abs(),
            side: if rudder_rad >= 0.0 {
                Side::Starboard
            } else {
                Side::Port
            },
            execute_s: study.ramp_s + execute_s,
        },
    };
    SimulationConfig {
        path: study.path.clone(),
        ship: ship.clone(),
        duration_s: study.ramp_s + study.exposure_s,
        dt_s: study.dt_s,
        output_every_steps: OUTPUT_EVERY_STEPS,
        capsize_roll_rad: CAPSIZE_ROLL_RAD,
        speed_m_s: knots_to_m_s(speed_kn),
        course_rad: 0.0,
        manoeuvre,
        propulsion: study.propulsion,
        manoeuvre_name: match study.manoeuvre {
            StudyManoeuvre::CourseKeeping => "course_keeping".to_string(),
            StudyManoeuvre::TurningCircle { .. } => "turning_circle".to_string(),
        },
        seaway: Some(SeawayConfig {
            sea: study.seas[0].sea.clone(),
            froude_krylov: study.froude_krylov,
            memory_s: study.memory_s,
            memory_stages: MemoryStages::default(),
            memory_model: study.memory_model,
            wave_ramp_s: crate::config::simulation::DEFAULT_WAVE_RAMP_S,
            roll_disturbance_rad: study.roll_disturbance_rad,
            // Each run sets its own (`one_run`).
            roll_disturbance_seed: 0,
        }),
        equations_of_motion: study.equations_of_motion,
        manoeuvring_velocity: study.manoeuvring_velocity,
    }
}

/// The sea of a run: the cell's sea state travelling to the relative heading (the ship
/// heads north) with the run's seed.
#[must_use]
pub fn run_sea(sea: &SeaState, heading_deg: f64, seed: u64) -> SeaState {
    match sea {
        SeaState::Irregular {
            spectrum, options, ..
        } => SeaState::Irregular {
            spectrum: spectrum.clone(),
            options: *options,
            direction_rad: heading_deg.to_radians(),
            seed,
        },
        other => other.clone(),
    }
}

/// What every run of a study needs of the ship beside its speed's model.
#[derive(Clone, Copy, Debug)]
pub(super) struct RunPoint {
    /// The crew point (the lateral acceleration's), body frame (origin G, x forward,
    /// y to starboard, z down), m.
    crew_point_body_m: [f64; 3],
    /// Gravity, m/s².
    g_m_s2: f64,
}

impl RunPoint {
    /// The crew point of `study` on `ship`: `imo.crew_point_m` (x from the AP, y to
    /// starboard, z above the baseline) or, by default, on the centreline above G at
    /// the hull's closing deck; moved to the body frame.
    pub(super) fn new(study: &StudyConfig, ship: &Ship) -> Self {
        let [x, y, z] = study
            .imo
            .crew_point_m
            .unwrap_or([ship.lcg_m, 0.0, ship.hull.closed_at_m]);
        Self {
            crew_point_body_m: [x - ship.lcg_m, y, -(z - ship.kg_m)],
            g_m_s2: ship.forces.hydrostatic.g_m_s2(),
        }
    }
}

/// `f()`, or the message of the panic that stopped it (the panic hook has printed it
/// too): how a run the engine cannot finish becomes a recorded outcome or an error
/// instead of an abort. A panic is deterministic in the run's inputs, so a study stays
/// bit-identical whatever the threads.
///
/// # Errors
/// The panic's message (`a panic without a message` when it carried none).
pub fn without_panic<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).map_err(|payload| {
        payload
            .downcast_ref::<&str>()
            .map(|m| (*m).to_owned())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "a panic without a message".to_owned())
    })
}

/// Simulate and reduce replicate `replicate` of `cell` with its speed's template and
/// model.
pub(super) fn one_run(
    study: &StudyConfig,
    (template, model): &(SimulationConfig, SpeedModel),
    point: RunPoint,
    cell: Cell,
    replicate: u64,
) -> Result<RunRow, StudyRunError> {
    let cpu_started_s = cpu::thread_cpu_s();
    let sea = &study.seas[cell.sea_index];
    let heading_deg = study.headings_deg[cell.heading_index];
    let seed = cell_run_seed(study, cell, replicate);
    let mut config = template.clone();
    if let Some(sc) = config.seaway.as_mut() {
        sc.sea = run_sea(&sea.sea, heading_deg, seed);
        sc.roll_disturbance_seed = seed;
    }
    let prepared = model.prepare_run(config)?;
    let outcome = match without_panic(|| Simulation::run_to_end(&prepared)) {
        Ok(outcome) => outcome,
        Err(message) => {
            // The last resort of "the batch goes on": a run the engine could not
            // finish (an internal error, reached only through a state that has
            // already left the physical range) is kept as diverged, and said.
            eprintln!(
                "rollrisk: warning: run at {} kn, heading {heading_deg}°, T1 {} s, Hs {} m, replicate {replicate} (seed {seed}) stopped by an internal error ({message}); recorded as diverged",
                study.speeds_kn[cell.speed_index], sea.t1_s, sea.hs_m
            );
            return Ok(RunRow {
                cell,
                replicate,
                seed,
                roll: None,
                capsize_time_s: None,
                diverged: true,
                max_lat_acc_m_s2: None,
                mean_speed_kn: None,
                mean_rpm: None,
                cpu_s: cpu_since(cpu_started_s),
            });
        }
    };
    let rec = &outcome.recording;
    let start = rec.t_s.partition_point(|&t| t < study.ramp_s - 1e-9);
    let roll: Vec<f64> = rec.eta[start..].iter().map(|e| e[3]).collect();
    let (capsized, capsize_time_s, diverged) = match outcome.end {
        RunEnd::Completed => (false, None, false),
        RunEnd::Capsized { t_s } => (true, Some(t_s), false),
        // A study run is never stopped midway (the runs in progress finish).
        RunEnd::Diverged { .. } | RunEnd::Interrupted { .. } => (false, None, true),
    };
    let dt_out = study.dt_s * OUTPUT_EVERY_STEPS as f64;
    // Mean speed through water (knots) and propeller rate (rpm) over the exposure.
    let exposure_mean = |values: &mut dyn Iterator<Item = f64>| {
        let (sum, count) = values.fold((0.0, 0usize), |(s, c), v| (s + v, c + 1));
        (!diverged && count > 0).then(|| sum / count as f64)
    };
    let mean_speed_kn = exposure_mean(
        &mut rec.nu[start..]
            .iter()
            .map(|n| m_s_to_knots(n[0].hypot(n[1]))),
    );
    let mean_rpm = exposure_mean(&mut rec.propeller_rps[start..].iter().map(|n| 60.0 * n));
    let (roll, max_lat_acc_m_s2) = if diverged {
        (None, None)
    } else {
        (
            run_roll(&roll, dt_out, &study.thresholds_deg, capsized),
            max_lateral_acceleration(
                &rec.eta[start..],
                &rec.nu[start..],
                dt_out,
                point.crew_point_body_m,
                point.g_m_s2,
            ),
        )
    };
    Ok(RunRow {
        cell,
        replicate,
        seed,
        roll,
        capsize_time_s,
        diverged,
        max_lat_acc_m_s2,
        mean_speed_kn,
        mean_rpm,
        cpu_s: cpu_since(cpu_started_s),
    })
}

/// The calling thread's CPU time since `started_s` (`None` when the clock is not
/// available).
fn cpu_since(started_s: Option<f64>) -> Option<f64> {
    Some(cpu::thread_cpu_s()? - started_s?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inv_a_panicking_run_is_caught_with_its_message() {
        assert_eq!(without_panic(|| 7), Ok(7));
        let index = std::hint::black_box(9usize);
        let table = [1.0, 2.0];
        let caught = without_panic(|| table.get(index).copied().expect("index past the table"));
        assert_eq!(caught, Err("index past the table".to_owned()));
        let formatted = without_panic(|| -> f64 {
            std::panic::resume_unwind(Box::new(format!("run {index} failed")))
        });
        assert_eq!(formatted, Err("run 9 failed".to_owned()));
    }
}
