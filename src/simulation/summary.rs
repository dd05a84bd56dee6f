//! The reduction of a run: `summary.json`'s contents ([`Summary`]).

use serde::Serialize;

use super::run::{SeawaySetup, Simulation};
use crate::config::sea::SeaState;
use crate::config::simulation::Manoeuvre;
use crate::dynamics::record::Recording;
use crate::dynamics::simulate::RunEnd;
use crate::stats::SectorRoll;
use crate::stats::{DecayMetrics, RollStats, TurningMetrics, ZigzagMetrics};
use crate::units::m_s_to_knots;

/// Roll amplitude below which a decay cycle counts as "small" for the fitted
/// small-amplitude damping ratio, rad (3°: the linear range of roll damping).
pub const SMALL_ROLL_AMPLITUDE_RAD: f64 = 3.0 * std::f64::consts::PI / 180.0;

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
    /// The simulation file.
    pub simulation_file: String,
    /// The ship's name.
    pub ship: String,
    /// The manoeuvre type.
    pub manoeuvre: String,
    /// Requested duration, s.
    pub duration_s: f64,
    /// Time step, s.
    pub dt_s: f64,
    /// `completed`, `capsized`, `diverged` or `interrupted` (stopped on request; the
    /// record ends at `end_time_s`).
    pub end: String,
    /// Time the run ended, s.
    pub end_time_s: f64,
    /// Approach speed, knots.
    pub approach_speed_kn: f64,
    /// Propeller rate from the self-propulsion point, rpm.
    pub propeller_rpm: f64,
    /// How the rate was set and the speed and rate the ship made over the record.
    pub propulsion: PropulsionSummary,
    /// Transverse metacentric height of the simulated hull at rest, m.
    pub gm_t_m: f64,
    /// The ship's natural roll period in calm water, 2π√((I_x + a₄₄)/(ρ g ∇ GM)) with the
    /// ship file's roll inertia (`mass.roll_period_s` or `kxx_m`), s; `None` (null in
    /// `summary.json`) when GM ≤ 0. Not the period of the model in waves:
    /// [`SeaSummary::seaway_roll_period_s`].
    pub calm_water_roll_period_s: Option<f64>,
    /// Floating position at rest.
    pub equilibrium: EquilibriumSummary,
    /// The roll damping used: model and ζ_eq at 5°, 10°, 20° at the approach speed.
    pub roll_damping: crate::forces::roll_damping::RollDampingSummary,
    /// Roll statistics over the whole record.
    pub roll: Option<RollStats>,
    /// The sea and the wave model (runs in waves only).
    pub sea: Option<SeaSummary>,
    /// Roll per sector of relative wave heading (runs in waves only).
    pub roll_by_heading: Vec<SectorRoll>,
    /// Turning-circle metrics (turning circles only).
    pub turning: Option<TurningMetrics>,
    /// Roll-decay metrics (roll decays only).
    pub decay: Option<DecayMetrics>,
    /// Zig-zag metrics (zig-zags only).
    pub zigzag: Option<ZigzagMetrics>,
    /// Warnings about the input.
    pub warnings: Vec<String>,
}

/// The propulsion of a run over its whole record (the initial state and every output
/// row): the speed through water V = √(u² + v²) and the propeller rate.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct PropulsionSummary {
    /// `rpm` (the self-propulsion rate held) or `speed` (the speed governor).
    pub control: &'static str,
    /// Mean speed through water, knots.
    pub mean_speed_kn: f64,
    /// Least speed through water, knots.
    pub min_speed_kn: f64,
    /// Greatest speed through water, knots.
    pub max_speed_kn: f64,
    /// Mean propeller rate, rpm.
    pub mean_rpm: f64,
    /// Greatest propeller rate, rpm.
    pub max_rpm: f64,
}

/// The [`PropulsionSummary`] of the run `p` that recorded `rec`.
fn propulsion_summary(p: &Simulation, rec: &Recording) -> PropulsionSummary {
    let speed = rec.speed_kn();
    let count = speed.len().max(1) as f64;
    let fold = |v: &[f64], f: fn(f64, f64) -> f64, start: f64| v.iter().copied().fold(start, f);
    PropulsionSummary {
        control: p.config.propulsion.name(),
        mean_speed_kn: speed.iter().sum::<f64>() / count,
        min_speed_kn: fold(&speed, f64::min, f64::INFINITY),
        max_speed_kn: fold(&speed, f64::max, f64::NEG_INFINITY),
        mean_rpm: 60.0 * rec.propeller_rps.iter().sum::<f64>() / count,
        max_rpm: 60.0 * fold(&rec.propeller_rps, f64::max, f64::NEG_INFINITY),
    }
}

/// The sea of a run in waves, as summarised.
#[derive(Clone, Debug, Serialize)]
pub struct SeaSummary {
    /// `calm`, `regular` or `irregular`.
    pub kind: String,
    /// Significant (irregular) or regular wave height, m.
    pub height_m: Option<f64>,
    /// Mean period T1 (irregular) or the period (regular), s.
    pub period_s: Option<f64>,
    /// Peak period of the spectrum, s.
    pub peak_period_s: Option<f64>,
    /// Earth direction the waves travel to, degrees clockwise from north.
    pub direction_deg: Option<f64>,
    /// Number of wave components.
    pub components: usize,
    /// Seed of the realisation (irregular seas).
    pub seed: Option<u64>,
    /// `sectional` or `panel`.
    pub froude_krylov: String,
    /// Source of the frequency-domain data.
    pub hydrodynamics: String,
    /// Memory length of the radiation convolution, s.
    pub memory_s: f64,
    /// Start-up ramp of the waves, s.
    pub wave_ramp_s: f64,
    /// Standard deviation of the symmetry-breaking roll moment as a static heel,
    /// degrees (0: none).
    pub roll_disturbance_deg: f64,
    /// Standard deviation of the encountered elevation at the CG after the ramp, m.
    pub encountered_elevation_std_m: Option<f64>,
    /// Natural roll period of the model in waves, s: the mass matrix with a∞, the
    /// hydrodynamic data's a₄₄ at ω_φ added (differs from
    /// [`Summary::calm_water_roll_period_s`] when the data's a₄₄ differs from the estimate;
    /// null when GM ≤ 0).
    pub seaway_roll_period_s: Option<f64>,
}

fn sea_summary(p: &Simulation, sw: &SeawaySetup, rec: &Recording) -> SeaSummary {
    let sc = p.config.seaway.as_ref();
    let (kind, height, period, direction, seed) = match sc.map(|s| &s.sea) {
        Some(SeaState::Regular {
            height_m,
            period_s,
            direction_rad,
            ..
        }) => (
            "regular",
            Some(*height_m),
            Some(*period_s),
            Some(direction_rad.to_degrees()),
            None,
        ),
        Some(SeaState::Irregular {
            spectrum,
            direction_rad,
            seed,
            ..
        }) => (
            "irregular",
            Some(spectrum.significant_height_m()),
            Some(spectrum.mean_period_s()),
            Some(direction_rad.to_degrees()),
            Some(*seed),
        ),
        _ => ("calm", None, None, None, None),
    };
    let ramp = sc.map_or(0.0, |s| s.wave_ramp_s);
    let after: Vec<f64> = rec
        .t_s
        .iter()
        .zip(&rec.wave_elevation_m)
        .filter(|(t, _)| **t >= ramp)
        .map(|(_, z)| *z)
        .collect();
    let std = (after.len() > 1).then(|| {
        let m = after.iter().sum::<f64>() / after.len() as f64;
        (after.iter().map(|z| (z - m).powi(2)).sum::<f64>() / after.len() as f64).sqrt()
    });
    SeaSummary {
        kind: kind.to_string(),
        height_m: height,
        period_s: period,
        peak_period_s: sw.peak_omega_rad_s.map(|w| std::f64::consts::TAU / w),
        direction_deg: direction,
        components: sw.waves.omega_rad_s.len(),
        seed,
        froude_krylov: match sc.map(|s| s.froude_krylov) {
            Some(crate::forces::seaway::FroudeKrylovPath::Panel) => "panel",
            Some(crate::forces::seaway::FroudeKrylovPath::Linear) => "linear",
            _ => "sectional",
        }
        .to_string(),
        hydrodynamics: sw.hydro_source.clone(),
        memory_s: sw.memory_s,
        wave_ramp_s: ramp,
        roll_disturbance_deg: sc.map_or(0.0, |s| s.roll_disturbance_rad.to_degrees()),
        encountered_elevation_std_m: std,
        seaway_roll_period_s: sw.seaway_roll_period_s,
    }
}

/// The summary of the run `p` that recorded `rec` and ended as `end`.
pub(super) fn summarise(p: &Simulation, rec: &Recording, end: RunEnd) -> Summary {
    let cfg = &p.config;
    let roll = rec.eta_column(3);
    let (end_name, end_time_s) = match end {
        RunEnd::Completed => ("completed", rec.t_s.last().copied().unwrap_or(0.0)),
        RunEnd::Capsized { t_s } => ("capsized", t_s),
        RunEnd::Diverged { t_s } => ("diverged", t_s),
        RunEnd::Interrupted { t_s } => ("interrupted", t_s),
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
        simulation_file: cfg.path.display().to_string(),
        ship: p.ship.name.clone(),
        manoeuvre: cfg.manoeuvre_name.clone(),
        duration_s: cfg.duration_s,
        dt_s: cfg.dt_s,
        end: end_name.to_string(),
        end_time_s,
        approach_speed_kn: m_s_to_knots(cfg.speed_m_s),
        propeller_rpm: 60.0 * p.propeller_rps,
        propulsion: propulsion_summary(p, rec),
        gm_t_m: p.ship.gm_t_m,
        calm_water_roll_period_s: p.ship.roll_period_s,
        roll_damping: p.ship.forces.damping.roll_summary(
            cfg.speed_m_s,
            std::f64::consts::TAU / p.ship.roll_period_s.unwrap_or(f64::NAN),
            p.ship.roll_inertia_total_kg_m2,
        ),
        equilibrium: EquilibriumSummary {
            z_g_m: p.ship.equilibrium.z_g_m,
            pitch_deg: p.ship.equilibrium.pitch_rad.to_degrees(),
        },
        roll: crate::stats::roll_statistics(&roll),
        sea: p.seaway.as_ref().map(|sw| sea_summary(p, sw, rec)),
        roll_by_heading: if p.seaway.is_some() {
            crate::stats::roll_by_sector(&rec.t_s, &rec.heading_rad, &roll)
        } else {
            Vec::new()
        },
        turning,
        decay,
        zigzag,
        warnings: p.ship.warnings.clone(),
    }
}
