//! The tables of a study: `runs.parquet`, `cells.parquet`, `focusing.parquet` and
//! `imo.parquet` (README, "Outputs").
//!
//! ## Focusing
//! Per cell, from the cell's spectrum sampled every 1 mrad/s over its energy band: the
//! focusing frequency ω* = g/(2U cos μ) where it exists (NaN otherwise), the
//! encounter period of the stationary point T_e* = 2π/ω_e*, the encounter spectrum's
//! peak period and interquartile bandwidth, and the focusing index: the fraction of the
//! wave variance met within ±10 % of the natural roll frequency
//! ([`crate::study::focusing`]).
//!
//! ## IMO
//! Per cell, every rule of MSC.1/Circ.1228 §4 with the quantities it was decided from,
//! in the guidance's own angle α (0° head sea, 90° sea from starboard;
//! [`crate::study::imo`]), TW = T1, TR the natural roll period with the mass matrix in
//! waves; beside it `sim_dangerous`: the fraction of the cell's runs that failed above
//! `imo.dangerous_probability`. A run fails ([`run_failed`]) by `imo.failure`:
//! `"roll_threshold"` (default) when max |φ| reaches `imo.dangerous_threshold_deg` or
//! it capsized; `"circ1627"` (MSC.1/Circ.1627 §3.2.1) when max |φ| reaches the least
//! of 40°, the calm-water angle of vanishing stability and the angle of submergence of
//! unprotected openings, when the lateral acceleration at the crew point exceeds
//! 9.81 m/s², or when it capsized. `failure_roll_deg` gives the angle used.
//!
//! ## Peaks over threshold
//! `cells.parquet` carries, per threshold, `rate_pot_<θ>_per_h` with `_lo`/`_hi`: the
//! generalised Pareto extrapolation of the rate of |φ| peaks beyond θ
//! ([`crate::stats::cell`]), NaN for θ at or below the cell's level `pot_threshold_deg`
//! or with fewer peaks than [`crate::stats::extremes::MIN_PEAKS`]; and per cell the
//! level, the peak count and the fitted shape and scale.

use serde::Serialize;

use super::{Cell, RunRow, StudyRuns, cells, run_seed};
use crate::commands::CommandError;
use crate::config::sea::SeaState;
use crate::config::study::StudyConfig;
use crate::config::study::{FailureDefinition, ImoSettings};
use crate::io::Table;
use crate::stats::cell::{CellStats, CellTail, RunRoll, reduce_cell};
use crate::stats::extremes::TailRate;
use crate::study::focusing::{
    DEFAULT_BAND_FRACTION, encounter_peak_and_bandwidth, focusing_frequency_rad_s, focusing_index,
    te_focus_s,
};
use crate::study::imo::{ImoInputs, alpha_deg_from_mu_deg, assess};
use crate::units::knots_to_m_s;

/// Spacing of the spectrum samples of the focusing reductions, rad/s.
const SPECTRUM_STEP_RAD_S: f64 = 1e-3;

/// Bins of the encounter histogram (its peak's resolution is max |ω_e| / bins).
const ENCOUNTER_BINS: usize = 2000;

/// The name of a threshold's column: `<prefix>_<θ>` with θ in degrees as written
/// (`10`, `12.5`).
fn threshold_column(prefix: &str, theta_deg: f64) -> String {
    format!("{prefix}_{theta_deg}")
}

/// `runs.parquet`: one row per run (module docs).
#[must_use]
pub fn runs_table(study: &StudyConfig, rows: &[RunRow]) -> Table {
    let f = |g: &dyn Fn(&RunRow) -> f64| rows.iter().map(g).collect::<Vec<f64>>();
    let roll = |g: &dyn Fn(&RunRoll) -> f64| {
        rows.iter()
            .map(|r| r.roll.as_ref().map_or(f64::NAN, g))
            .collect::<Vec<f64>>()
    };
    let mut table = Table::new()
        .with_column("speed_kn", f(&|r| study.speeds_kn[r.cell.speed]))
        .with_column("heading_deg", f(&|r| study.headings_deg[r.cell.heading]))
        .with_column("t1_s", f(&|r| study.seas[r.cell.sea].t1_s))
        .with_column("hs_m", f(&|r| study.seas[r.cell.sea].hs_m))
        .with_column(
            "replicate",
            rows.iter().map(|r| r.replicate).collect::<Vec<u64>>(),
        )
        .with_column("seed", rows.iter().map(|r| r.seed).collect::<Vec<u64>>())
        .with_column("max_abs_roll_deg", roll(&|r| r.max_abs_roll_deg))
        .with_column("roll_std_deg", roll(&|r| r.roll_std_deg))
        .with_column("roll_sig_amp_deg", roll(&|r| r.roll_sig_amp_deg));
    for (i, &theta) in study.thresholds_deg.iter().enumerate() {
        table = table.with_column(
            threshold_column("upcross", theta),
            rows.iter()
                .map(|r| r.roll.as_ref().map_or(-1, |x| x.upcrossings[i] as i64))
                .collect::<Vec<i64>>(),
        );
    }
    table
        .with_column(
            "capsized",
            rows.iter()
                .map(|r| r.capsize_time_s.is_finite())
                .collect::<Vec<bool>>(),
        )
        .with_column("capsize_time_s", f(&|r| r.capsize_time_s))
        .with_column(
            "diverged",
            rows.iter().map(|r| r.diverged).collect::<Vec<bool>>(),
        )
        .with_column("max_lat_acc_m_s2", f(&|r| r.max_lat_acc_m_s2))
        .with_column("exposure_s", roll(&|r| r.exposure_s))
        .with_column("cpu_s", f(&|r| r.cpu_s))
}

/// The bootstrap seed of the peaks-over-threshold intervals of `cell`: the seed of a
/// replicate no run has ([`run_seed`] with replicate `u64::MAX`), a pure function of
/// the study seed and the cell.
fn cell_seed(study: &StudyConfig, cell: Cell) -> u64 {
    let sea = &study.seas[cell.sea];
    run_seed(
        study.seed,
        study.speeds_kn[cell.speed],
        study.headings_deg[cell.heading],
        sea.t1_s,
        sea.hs_m,
        u64::MAX,
    )
}

/// The statistics of every cell, in grid order (`None` for a cell whose runs all
/// diverged).
#[must_use]
pub fn cell_stats(study: &StudyConfig, rows: &[RunRow]) -> Vec<(Cell, Option<CellStats>)> {
    let per_cell = study.replicates as usize;
    rows.chunks(per_cell.max(1))
        .map(|chunk| {
            let runs: Vec<RunRoll> = chunk.iter().filter_map(|r| r.roll.clone()).collect();
            let cell = chunk[0].cell;
            (
                cell,
                reduce_cell(
                    &runs,
                    &study.thresholds_deg,
                    study.confidence,
                    cell_seed(study, cell),
                ),
            )
        })
        .collect()
}

/// `cells.parquet`: one row per cell.
#[must_use]
pub fn cells_table(study: &StudyConfig, cells: &[(Cell, Option<CellStats>)]) -> Table {
    let f = |g: &dyn Fn(&Cell) -> f64| cells.iter().map(|(c, _)| g(c)).collect::<Vec<f64>>();
    let stat = |g: &dyn Fn(&CellStats) -> f64| {
        cells
            .iter()
            .map(|(_, s)| s.as_ref().map_or(f64::NAN, g))
            .collect::<Vec<f64>>()
    };
    let mut table = Table::new()
        .with_column("speed_kn", f(&|c| study.speeds_kn[c.speed]))
        .with_column("heading_deg", f(&|c| study.headings_deg[c.heading]))
        .with_column("t1_s", f(&|c| study.seas[c.sea].t1_s))
        .with_column("hs_m", f(&|c| study.seas[c.sea].hs_m))
        .with_column(
            "n_runs",
            cells
                .iter()
                .map(|(_, s)| s.as_ref().map_or(0, |s| s.n_runs))
                .collect::<Vec<u64>>(),
        )
        .with_column(
            "n_capsized",
            cells
                .iter()
                .map(|(_, s)| s.as_ref().map_or(0, |s| s.capsized_runs))
                .collect::<Vec<u64>>(),
        )
        .with_column("exposure_s", stat(&|s| s.exposure_s));
    for (i, &theta) in study.thresholds_deg.iter().enumerate() {
        table = table
            .with_column(
                threshold_column("p_exceed", theta),
                stat(&|s| s.thresholds[i].p_exceed),
            )
            .with_column(
                format!("{}_lo", threshold_column("p_exceed", theta)),
                stat(&|s| s.thresholds[i].p_interval.lower),
            )
            .with_column(
                format!("{}_hi", threshold_column("p_exceed", theta)),
                stat(&|s| s.thresholds[i].p_interval.upper),
            )
            .with_column(
                format!("rate_{theta}_per_h"),
                stat(&|s| s.thresholds[i].rate_per_h),
            )
            .with_column(
                format!("rate_{theta}_per_h_lo"),
                stat(&|s| s.thresholds[i].rate_interval.lower),
            )
            .with_column(
                format!("rate_{theta}_per_h_hi"),
                stat(&|s| s.thresholds[i].rate_interval.upper),
            );
    }
    for (i, &theta) in study.thresholds_deg.iter().enumerate() {
        let pot = |g: fn(&TailRate) -> f64| {
            stat(&|s: &CellStats| s.thresholds[i].pot_rate_per_h.as_ref().map_or(f64::NAN, g))
        };
        table = table
            .with_column(format!("rate_pot_{theta}_per_h"), pot(|t| t.rate))
            .with_column(format!("rate_pot_{theta}_per_h_lo"), pot(|t| t.lower))
            .with_column(format!("rate_pot_{theta}_per_h_hi"), pot(|t| t.upper));
    }
    let tail = |g: fn(&CellTail) -> f64| stat(&|s: &CellStats| s.tail.as_ref().map_or(f64::NAN, g));
    table
        .with_column("expected_max_roll_deg", stat(&|s| s.expected_max_roll_deg))
        .with_column("pot_threshold_deg", tail(|t| t.threshold_deg))
        .with_column(
            "pot_peaks",
            cells
                .iter()
                .map(|(_, s)| s.as_ref().and_then(|s| s.tail).map_or(0, |t| t.peaks))
                .collect::<Vec<u64>>(),
        )
        .with_column("pot_shape", tail(|t| t.fit.map_or(f64::NAN, |f| f.shape)))
        .with_column(
            "pot_scale_deg",
            tail(|t| t.fit.map_or(f64::NAN, |f| f.scale)),
        )
}

/// The cell's spectrum sampled every [`SPECTRUM_STEP_RAD_S`] over its energy band.
fn spectrum_samples(sea: &SeaState) -> Option<(Vec<f64>, Vec<f64>)> {
    let SeaState::Irregular { spectrum, .. } = sea else {
        return None;
    };
    let (lo, hi) = spectrum.energy_band_rad_s();
    let n = ((hi - lo) / SPECTRUM_STEP_RAD_S).ceil() as usize + 1;
    let omega: Vec<f64> = (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect();
    let density = omega.iter().map(|&w| spectrum.density(w)).collect();
    Some((omega, density))
}

/// `focusing.parquet`: one row per cell (module docs).
///
/// # Errors
/// [`CommandError::Runtime`] when a reduction refuses its input.
pub fn focusing_table(study: &StudyConfig, runs: &StudyRuns) -> Result<Table, CommandError> {
    let err = |e: crate::error::StudyError| CommandError::Runtime(format!("focusing: {e}"));
    let g = runs.g_m_s2;
    let mut columns: [Vec<f64>; 10] = Default::default();
    for c in &cells(study) {
        let speed_kn = study.speeds_kn[c.speed];
        let heading_deg = study.headings_deg[c.heading];
        let sea = &study.seas[c.sea];
        let (u, mu) = (knots_to_m_s(speed_kn), heading_deg.to_radians());
        let roll_period_s = runs.natural_roll_period_s[c.speed];
        let (omega, density) = spectrum_samples(&sea.sea)
            .ok_or_else(|| CommandError::Runtime("focusing: a sea without a spectrum".into()))?;
        let peak = encounter_peak_and_bandwidth(&omega, &density, u, mu, g, ENCOUNTER_BINS)
            .map_err(err)?;
        let index = focusing_index(
            &omega,
            &density,
            u,
            mu,
            g,
            std::f64::consts::TAU / roll_period_s,
            DEFAULT_BAND_FRACTION,
        )
        .map_err(err)?;
        let row = [
            speed_kn,
            heading_deg,
            sea.t1_s,
            sea.hs_m,
            focusing_frequency_rad_s(u, mu, g).unwrap_or(f64::NAN),
            te_focus_s(u, mu, g).unwrap_or(f64::NAN),
            peak.peak_period_s,
            peak.bandwidth_rad_s,
            roll_period_s,
            index,
        ];
        for (col, v) in columns.iter_mut().zip(row) {
            col.push(v);
        }
    }
    let names = [
        "speed_kn",
        "heading_deg",
        "t1_s",
        "hs_m",
        "omega_star_rad_s",
        "te_focus_s",
        "encounter_peak_period_s",
        "encounter_bandwidth_rad_s",
        "roll_period_s",
        "focusing_index",
    ];
    Ok(names
        .iter()
        .zip(columns)
        .fold(Table::new(), |t, (name, col)| t.with_column(*name, col)))
}

/// Lateral acceleration beyond which a run fails under MSC.1/Circ.1627 §3.2.1, m/s².
pub const CIRC1627_LATERAL_ACCELERATION_M_S2: f64 = 9.81;

/// Roll angle of the Circ.1627 failure definition before the ship's own limits, deg.
pub const CIRC1627_ROLL_DEG: f64 = 40.0;

/// The roll angle at or beyond which a run fails, degrees: `imo.dangerous_threshold_deg`
/// for the roll-threshold definition; for MSC.1/Circ.1627 §3.2.1 the least of 40°, the
/// calm-water angle of vanishing stability `vanishing_stability_deg` and the angle of
/// submergence of unprotected openings.
#[must_use]
pub fn failure_roll_deg(imo: &ImoSettings, vanishing_stability_deg: Option<f64>) -> f64 {
    match imo.failure {
        FailureDefinition::RollThreshold => imo.dangerous_threshold_deg,
        FailureDefinition::Circ1627 {
            openings_submergence_rad,
        } => [
            Some(CIRC1627_ROLL_DEG),
            vanishing_stability_deg,
            openings_submergence_rad.map(f64::to_degrees),
        ]
        .into_iter()
        .flatten()
        .fold(f64::INFINITY, f64::min),
    }
}

/// Whether `row` failed (capsized, max |φ| at or beyond [`failure_roll_deg`], or, under
/// Circ.1627, a lateral acceleration above 9.81 m/s² at the crew point); `None` for a
/// run that is not counted (diverged).
#[must_use]
pub fn run_failed(
    row: &RunRow,
    imo: &ImoSettings,
    vanishing_stability_deg: Option<f64>,
) -> Option<bool> {
    let roll = row.roll.as_ref()?;
    let by_roll =
        roll.capsized || roll.max_abs_roll_deg >= failure_roll_deg(imo, vanishing_stability_deg);
    let by_acceleration = matches!(imo.failure, FailureDefinition::Circ1627 { .. })
        && row.max_lat_acc_m_s2 > CIRC1627_LATERAL_ACCELERATION_M_S2;
    Some(by_roll || by_acceleration)
}

/// The fraction of the counted runs of `chunk` (a cell's runs; diverged ones left out)
/// that failed ([`run_failed`]); NaN when none counts. The `p_dangerous` of
/// `imo.parquet` and the colour of the polar diagrams.
#[must_use]
pub fn failure_fraction(chunk: &[RunRow], study: &StudyConfig, runs: &StudyRuns) -> f64 {
    let verdicts: Vec<bool> = chunk
        .iter()
        .filter_map(|r| run_failed(r, &study.imo, runs.vanishing_stability_deg))
        .collect();
    if verdicts.is_empty() {
        f64::NAN
    } else {
        verdicts.iter().filter(|&&f| f).count() as f64 / verdicts.len() as f64
    }
}

/// How the IMO guidance and the simulations agree over the cells.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct ImoAgreement {
    /// Cells both call dangerous.
    pub both_dangerous: u64,
    /// Cells only the guidance calls dangerous.
    pub only_imo: u64,
    /// Cells only the simulations call dangerous.
    pub only_simulation: u64,
    /// Cells neither calls dangerous.
    pub neither: u64,
}

/// `imo.parquet` (module docs) and the agreement summary.
///
/// # Errors
/// [`CommandError::Runtime`] when the assessment refuses its input.
pub fn imo_table(
    study: &StudyConfig,
    runs: &StudyRuns,
) -> Result<(Table, ImoAgreement), CommandError> {
    let per_cell = (study.replicates as usize).max(1);
    let mut agreement = ImoAgreement::default();
    let mut values: [Vec<f64>; 13] = Default::default();
    let failure_roll = failure_roll_deg(&study.imo, runs.vanishing_stability_deg);
    let mut flags: [Vec<bool>; 7] = Default::default();
    for (c, chunk) in cells(study).iter().zip(runs.rows.chunks(per_cell)) {
        let speed_kn = study.speeds_kn[c.speed];
        let heading_deg = study.headings_deg[c.heading];
        let sea = &study.seas[c.sea];
        let a = assess(
            &ImoInputs {
                speed_kn,
                alpha_deg: alpha_deg_from_mu_deg(heading_deg),
                lpp_m: runs.lpp_m,
                wave_period_s: sea.t1_s,
                hs_m: sea.hs_m,
                roll_period_s: runs.natural_roll_period_s[c.speed],
            },
            study.imo.tolerance,
        )
        .map_err(|e| CommandError::Runtime(format!("imo: {e}")))?;
        let p_dangerous = failure_fraction(chunk, study, runs);
        let sim_dangerous = p_dangerous > study.imo.dangerous_probability;
        match (a.any_dangerous, sim_dangerous) {
            (true, true) => agreement.both_dangerous += 1,
            (true, false) => agreement.only_imo += 1,
            (false, true) => agreement.only_simulation += 1,
            (false, false) => agreement.neither += 1,
        }
        let row = [
            speed_kn,
            heading_deg,
            a.alpha_deg,
            sea.t1_s,
            sea.hs_m,
            a.te_s,
            a.tr_s,
            a.te_over_tw,
            a.wave_length_over_l,
            a.hs_over_l,
            a.surf_riding_speed_limit_kn.unwrap_or(f64::NAN),
            failure_roll,
            p_dangerous,
        ];
        for (col, v) in values.iter_mut().zip(row) {
            col.push(v);
        }
        let row_flags = [
            a.surf_riding,
            a.successive_high_waves,
            a.synchronous_rolling,
            a.parametric_rolling,
            a.any_dangerous,
            sim_dangerous,
            a.any_dangerous == sim_dangerous,
        ];
        for (col, v) in flags.iter_mut().zip(row_flags) {
            col.push(v);
        }
    }
    let value_names = [
        "speed_kn",
        "heading_deg",
        "alpha_deg",
        "t1_s",
        "hs_m",
        "te_s",
        "tr_s",
        "te_over_tw",
        "wave_length_over_l",
        "hs_over_l",
        "surf_riding_speed_limit_kn",
        "failure_roll_deg",
        "p_dangerous",
    ];
    let flag_names = [
        "surf_riding",
        "successive_high_waves",
        "synchronous_rolling",
        "parametric_rolling",
        "imo_dangerous",
        "sim_dangerous",
        "agree",
    ];
    let table = value_names
        .iter()
        .zip(values)
        .fold(Table::new(), |t, (name, col)| t.with_column(*name, col));
    let table = flag_names
        .iter()
        .zip(flags)
        .fold(table, |t, (name, col)| t.with_column(*name, col));
    Ok((table, agreement))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings(failure: FailureDefinition) -> ImoSettings {
        ImoSettings {
            tolerance: 0.1,
            dangerous_threshold_deg: 25.0,
            dangerous_probability: 0.1,
            failure,
            crew_point_m: None,
        }
    }

    fn row(max_roll_deg: f64, lat_acc: f64, capsized: bool, diverged: bool) -> RunRow {
        RunRow {
            cell: Cell {
                speed: 0,
                sea: 0,
                heading: 0,
            },
            replicate: 0,
            seed: 1,
            roll: (!diverged).then(|| RunRoll {
                max_abs_roll_deg: max_roll_deg,
                roll_std_deg: 1.0,
                roll_sig_amp_deg: 2.0,
                upcrossings: vec![],
                capsized,
                exposure_s: 600.0,
                extrema_deg: vec![],
            }),
            capsize_time_s: if capsized { 300.0 } else { f64::NAN },
            diverged,
            max_lat_acc_m_s2: lat_acc,
            cpu_s: 1.0,
        }
    }

    /// MSC.1/Circ.1627 §3.2.1 by hand: the least of 40°, the angle of vanishing
    /// stability and the openings' angle; the roll-threshold definition takes the
    /// configured threshold alone.
    #[test]
    fn inv_circ1627_failure_angle_is_the_least_of_its_three() {
        let threshold = settings(FailureDefinition::RollThreshold);
        assert_eq!(failure_roll_deg(&threshold, Some(20.0)), 25.0);
        let circ = |openings: Option<f64>| {
            settings(FailureDefinition::Circ1627 {
                openings_submergence_rad: openings.map(f64::to_radians),
            })
        };
        assert_eq!(failure_roll_deg(&circ(None), Some(66.0)), 40.0);
        assert_eq!(failure_roll_deg(&circ(None), None), 40.0);
        assert_eq!(failure_roll_deg(&circ(None), Some(32.8)), 32.8);
        assert!((failure_roll_deg(&circ(Some(30.0)), Some(66.0)) - 30.0).abs() < 1e-12);
    }

    /// A run fails by roll, by lateral acceleration (Circ.1627 only: above 9.81 m/s²)
    /// or by capsizing; a diverged run is not counted; the fraction counts the rest.
    #[test]
    fn inv_run_failure_by_roll_acceleration_or_capsize() {
        let threshold = settings(FailureDefinition::RollThreshold);
        let circ = settings(FailureDefinition::Circ1627 {
            openings_submergence_rad: None,
        });
        let v = Some(66.0);
        assert_eq!(
            run_failed(&row(35.0, 5.0, false, false), &threshold, v),
            Some(true)
        );
        assert_eq!(
            run_failed(&row(35.0, 5.0, false, false), &circ, v),
            Some(false)
        );
        assert_eq!(
            run_failed(&row(20.0, 10.0, false, false), &threshold, v),
            Some(false)
        );
        assert_eq!(
            run_failed(&row(20.0, 10.0, false, false), &circ, v),
            Some(true)
        );
        assert_eq!(
            run_failed(&row(20.0, 9.81, false, false), &circ, v),
            Some(false)
        );
        assert_eq!(
            run_failed(&row(40.0, 1.0, false, false), &circ, v),
            Some(true)
        );
        assert_eq!(
            run_failed(&row(5.0, 1.0, true, false), &circ, v),
            Some(true)
        );
        assert_eq!(run_failed(&row(5.0, 1.0, false, true), &circ, v), None);
    }
}
