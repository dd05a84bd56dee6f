//! A finished run of a study ([`RunRow`]) and its columns in `runs.parquet`
//! ([`runs_table`]; README, "Outputs").

use crate::config::study::StudyConfig;
use crate::io::Table;
use crate::stats::cell::RunRoll;

use super::Cell;

/// One finished run.
#[derive(Clone, Debug)]
pub struct RunRow {
    /// Its cell.
    pub cell: Cell,
    /// Its replicate number, from 0.
    pub replicate: u64,
    /// Its wave seed.
    pub seed: u64,
    /// The roll over the exposure (`None` when the run ended before the exposure began
    /// or diverged).
    pub roll: Option<RunRoll>,
    /// Capsize time, s from the start of the run (`None` when it did not capsize).
    pub capsize_time_s: Option<f64>,
    /// Whether the state became non-finite.
    pub diverged: bool,
    /// Largest lateral acceleration at the crew point over the exposure, m/s² (`None`
    /// when the run diverged or ended before the exposure;
    /// [`crate::stats::acceleration`]).
    pub max_lat_acc_m_s2: Option<f64>,
    /// Mean speed through water √(u² + v²) over the exposure, knots (`None` when the run
    /// diverged or ended before the exposure).
    pub mean_speed_kn: Option<f64>,
    /// Mean propeller rate over the exposure, rpm (`None` as `mean_speed_kn`).
    pub mean_rpm: Option<f64>,
    /// CPU time of the run: of the pool thread that ran it from start to end
    /// (`CLOCK_THREAD_CPUTIME_ID`; [`crate::study::cpu`]), s (`None` where the clock is
    /// not available).
    pub cpu_s: Option<f64>,
}

/// The name of a threshold's column: `<prefix>_<θ>` with θ in degrees as written
/// (`10`, `12.5`).
#[must_use]
pub fn threshold_column(prefix: &str, theta_deg: f64) -> String {
    format!("{prefix}_{theta_deg}")
}

/// `runs.parquet`: one row per run, in the order of `rows` (and a part file of a study
/// folder, [`crate::study::folder`], its first columns). A value that does not exist
/// (the roll statistics and up-crossings of a run without an exposure, the capsize
/// time of a run that did not capsize) is a null (docs/CONVENTIONS.md §Outputs).
#[must_use]
pub fn runs_table(study: &StudyConfig, rows: &[RunRow]) -> Table {
    let f = |g: &dyn Fn(&RunRow) -> f64| rows.iter().map(g).collect::<Vec<f64>>();
    let optional =
        |g: &dyn Fn(&RunRow) -> Option<f64>| rows.iter().map(g).collect::<Vec<Option<f64>>>();
    let roll = |g: &dyn Fn(&RunRoll) -> f64| {
        rows.iter()
            .map(|r| r.roll.as_ref().map(g))
            .collect::<Vec<Option<f64>>>()
    };
    let mut table = Table::new()
        .with_column("speed_kn", f(&|r| study.speeds_kn[r.cell.speed_index]))
        .with_column(
            "heading_deg",
            f(&|r| study.headings_deg[r.cell.heading_index]),
        )
        .with_column("t1_s", f(&|r| study.seas[r.cell.sea_index].t1_s))
        .with_column("hs_m", f(&|r| study.seas[r.cell.sea_index].hs_m))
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
                .map(|r| r.roll.as_ref().map(|x| x.upcrossings[i] as i64))
                .collect::<Vec<Option<i64>>>(),
        );
    }
    table
        .with_column(
            "capsized",
            rows.iter()
                .map(|r| r.capsize_time_s.is_some())
                .collect::<Vec<bool>>(),
        )
        .with_column("capsize_time_s", optional(&|r| r.capsize_time_s))
        .with_column(
            "diverged",
            rows.iter().map(|r| r.diverged).collect::<Vec<bool>>(),
        )
        .with_column("max_lat_acc_m_s2", optional(&|r| r.max_lat_acc_m_s2))
        .with_column("mean_speed_kn", optional(&|r| r.mean_speed_kn))
        .with_column("mean_rpm", optional(&|r| r.mean_rpm))
        .with_column("exposure_s", roll(&|r| r.exposure_s))
        .with_column("cpu_s", optional(&|r| r.cpu_s))
}
