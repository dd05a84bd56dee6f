//! When a study run fails, and the fraction of a cell's runs that failed: the
//! `p_dangerous` of `imo.parquet` and the colour of the polar diagrams.
//!
//! A run fails by `imo.failure`: `"roll_threshold"` (default) when max |φ| reaches
//! `imo.dangerous_threshold_deg` or it capsized; `"circ1627"` (MSC.1/Circ.1627 §3.2.1)
//! when max |φ| reaches the least of 40°, the calm-water angle of vanishing stability
//! and the angle of submergence of unprotected openings, when the lateral acceleration
//! at the crew point exceeds 9.81 m/s², or when it capsized.

use crate::config::study::StudyConfig;
use crate::config::study::{FailureDefinition, ImoSettings};
use crate::study::{RunRow, StudyRuns};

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
        && row
            .max_lat_acc_m_s2
            .is_some_and(|a| a > CIRC1627_LATERAL_ACCELERATION_M_S2);
    Some(by_roll || by_acceleration)
}

/// The fraction of the counted runs of `chunk` (a cell's runs; diverged ones left out)
/// that failed ([`run_failed`]); `None` when none counts. The `p_dangerous` of
/// `imo.parquet` and the colour of the polar diagrams.
#[must_use]
pub fn failure_fraction(chunk: &[RunRow], study: &StudyConfig, runs: &StudyRuns) -> Option<f64> {
    let verdicts: Vec<bool> = chunk
        .iter()
        .filter_map(|r| run_failed(r, &study.imo, runs.vanishing_stability_deg))
        .collect();
    (!verdicts.is_empty())
        .then(|| verdicts.iter().filter(|&&f| f).count() as f64 / verdicts.len() as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::cell::RunRoll;
    use crate::study::Cell;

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
                speed_index: 0,
                sea_index: 0,
                heading_index: 0,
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
            capsize_time_s: capsized.then_some(300.0),
            diverged,
            max_lat_acc_m_s2: (!diverged).then_some(lat_acc),
            mean_speed_kn: None,
            mean_rpm: None,
            cpu_s: Some(1.0),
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
