//! A study folder on disk: one part file per finished run and a manifest per shard;
//! [`StudyFolder`] is the [`RunSink`](crate::study::RunSink) that writes it, and reads
//! it back to resume.
//!
//! - `parts/cell_<index>_run_<replicate>.parquet`: one finished run (every column of
//!   `runs.parquet`, the cell index, and the run's roll turning points as a list
//!   column `roll_extrema_deg` for the peaks-over-threshold statistics), written
//!   atomically (temporary file, rename) as soon as the run has finished, so an
//!   interrupted study keeps every finished run and never shows a partial file under a
//!   final name.
//! - `manifest.json`: the study's hash (FNV-1a over the engine version and the content
//!   of every input: study, ship, offsets, hydrodynamic data, sea states; [`inputs`]),
//!   each input's hash, the engine version, the shard K/N and its cells, its runs and
//!   how many are done, what the reductions need of the ship (natural roll periods,
//!   Lpp, g, the angle of vanishing stability), the study's text so that `merge` can
//!   rebuild it, the segments (one per process that worked on it: runs, wall and CPU
//!   time) and `tables_written`, set last. The count of runs done is written when the
//!   shard starts and when it stops; the part files are the truth in between.
//! - `.rollrisk.lock`: the folder's advisory lock ([`lock_folder`]), held by the one
//!   process writing into the folder, with its pid ([`lock`]).
//!
//! ## Which folder is accepted
//! A study writes only into a new or empty folder or one holding this engine's
//! manifest, and holds the folder's lock while it writes; a folder holding this study's
//! results is refused without [`Reuse::Resume`] (keep the runs, check their parts, run
//! the rest) or [`Reuse::Force`] (delete what a study wrote there, nothing else, and
//! start over) ([`StudyFolder::open`]).
//!
//! The final tables are always assembled from the parts (a single run is the shard
//! 1/1), so merged shards ([`merge`]) give exactly the tables of one run.

pub mod inputs;
pub mod lock;
pub mod merge;
mod writer;

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::config::study::StudyConfig;
use crate::io::parquet::{read_parquet, write_parquet};
use crate::io::summary::write_json_atomic;
use crate::io::{ColumnData, Table};
use crate::stats::cell::RunRoll;
use crate::study::{Cell, RunRow, StudyRunError, runs_table, threshold_column};

pub use inputs::{
    InputHash, changed_input, engine_version, study_hash, study_hash_of, study_inputs,
};
pub use lock::{FolderLock, LOCK, STUDY_FILES, check_out_folder, lock_folder};
pub use merge::{MergedShards, read_runs};
pub use writer::{Reuse, StudyFolder};

/// The folder of the part files inside a study folder.
pub const PARTS: &str = "parts";

/// The manifest's file name.
pub const MANIFEST: &str = "manifest.json";

/// The part file of replicate `replicate` of cell `index` in the study folder `dir`.
#[must_use]
pub fn run_path(dir: &Path, index: usize, replicate: u64) -> PathBuf {
    dir.join(PARTS)
        .join(format!("cell_{index:06}_run_{replicate:06}.parquet"))
}

/// One stretch of a shard's work by one process (a start, or a `--resume`, or a merge).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    /// Runs finished in it.
    pub runs: u64,
    /// Its wall-clock time, s: from the command's start to its last write.
    pub wall_s: f64,
    /// The process's CPU time over it (every thread, user + system), s (`null` where
    /// the clock is not available).
    pub process_cpu_s: Option<f64>,
    /// Worker threads.
    pub threads: usize,
}

/// A segment's clock: started at the command's start.
#[derive(Clone, Copy, Debug)]
pub struct SegmentClock {
    started: std::time::Instant,
    cpu_s: Option<f64>,
}

impl SegmentClock {
    /// A clock started now.
    #[must_use]
    pub fn start() -> Self {
        Self::since(std::time::Instant::now())
    }

    /// A clock started at `started` (the process CPU time counted from now).
    #[must_use]
    pub fn since(started: std::time::Instant) -> Self {
        Self {
            started,
            cpu_s: crate::study::cpu::process_cpu_s(),
        }
    }

    /// The segment so far, with `runs` runs finished on `threads` threads.
    #[must_use]
    pub fn segment(&self, runs: u64, threads: usize) -> Segment {
        Segment {
            runs,
            wall_s: self.started.elapsed().as_secs_f64(),
            process_cpu_s: crate::study::cpu::process_cpu_s()
                .zip(self.cpu_s)
                .map(|(now, started)| now - started),
            threads,
        }
    }
}

/// What a shard folder says of itself.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// [`study_hash`] of the study.
    pub study_hash: String,
    /// Engine version.
    pub version: String,
    /// This shard, 1-based.
    pub shard: u64,
    /// Number of shards.
    pub shards: u64,
    /// The cells of this shard (grid indices).
    pub cells: Vec<usize>,
    /// Its runs (cells × replicates).
    pub runs: u64,
    /// How many of them are finished.
    pub runs_done: u64,
    /// Natural roll period with the mass matrix in waves per speed, s (`null` for a
    /// ship without one; read from `natural_roll_period_s` in manifests written before
    /// the name was changed).
    #[serde(alias = "natural_roll_period_s")]
    pub seaway_roll_period_s: Vec<Option<f64>>,
    /// Lpp, m.
    pub lpp_m: f64,
    /// Gravity, m/s².
    pub g_m_s2: f64,
    /// The calm-water angle of vanishing stability, degrees (`None`: GZ positive to
    /// 89°).
    pub vanishing_stability_deg: Option<f64>,
    /// The study file's name and text and the folder its paths resolve against.
    pub study_path: PathBuf,
    /// See `study_path`.
    pub study_text: String,
    /// See `study_path`.
    pub study_base: PathBuf,
    /// Every input and its content hash ([`study_inputs`]).
    #[serde(default)]
    pub inputs: Vec<InputHash>,
    /// The processes that worked on it, in order (a segment killed by SIGKILL is not
    /// recorded: its finished runs are kept, its time is lost).
    #[serde(default)]
    pub segments: Vec<Segment>,
    /// Whether the tables, the SVGs and `study.json` are written (set last; `false`
    /// while runs go on, in a shard folder, and after a failure in writing them).
    #[serde(default)]
    pub tables_written: bool,
    /// The shard folders this folder's tables were merged from (empty: a study or
    /// shard folder with its own parts).
    #[serde(default)]
    pub merged_from: Vec<PathBuf>,
}

/// Write `manifest` into `dir` (atomically).
///
/// # Errors
/// [`StudyRunError::Runtime`] when it cannot be written.
pub fn write_manifest(dir: &Path, manifest: &Manifest) -> Result<(), StudyRunError> {
    write_json_atomic(&dir.join(MANIFEST), manifest)
        .map_err(|e| StudyRunError::Runtime(e.to_string()))
}

/// The manifest of the shard folder `dir`, `None` when it has none.
///
/// # Errors
/// [`StudyRunError::Runtime`] for a manifest that cannot be read or parsed.
pub fn read_manifest(dir: &Path) -> Result<Option<Manifest>, StudyRunError> {
    let path = dir.join(MANIFEST);
    if !path.exists() {
        return Ok(None);
    }
    let text = std::fs::read_to_string(&path)
        .map_err(|e| StudyRunError::Runtime(format!("{}: {e}", path.display())))?;
    serde_json::from_str(&text).map(Some).map_err(|e| {
        StudyRunError::Folder(format!(
            "{}: not a study manifest of this engine ({e}): choose another --out",
            path.display()
        ))
    })
}

/// Write the finished run `row` of cell `index` as its part file.
///
/// # Errors
/// [`StudyRunError::Runtime`] when the file cannot be written.
pub fn write_run(
    dir: &Path,
    study: &StudyConfig,
    index: usize,
    row: &RunRow,
) -> Result<(), StudyRunError> {
    let path = run_path(dir, index, row.replicate);
    let extrema = row
        .roll
        .as_ref()
        .map_or_else(Vec::new, |r| r.extrema_deg.clone());
    let table = runs_table(study, std::slice::from_ref(row))
        .with_column("cell", vec![index as u64])
        .with_column("roll_extrema_deg", vec![extrema]);
    write_parquet(&path, &table, &[]).map_err(|e| StudyRunError::Runtime(e.to_string()))
}

/// A column of `table` by name and type.
fn column<'a, T>(
    table: &'a Table,
    path: &Path,
    name: &str,
    pick: impl Fn(&'a ColumnData) -> Option<&'a Vec<T>>,
) -> Result<&'a Vec<T>, StudyRunError> {
    table
        .column(name)
        .and_then(|c| pick(&c.data))
        .ok_or_else(|| {
            StudyRunError::Runtime(format!("{}: no usable column `{name}`", path.display()))
        })
}

/// Replicate `replicate` of cell `index` from its part file in `dir`; `None` when there
/// is none.
///
/// # Errors
/// [`StudyRunError::Runtime`] for a part that cannot be read or does not hold that run.
pub fn read_run(
    dir: &Path,
    study: &StudyConfig,
    index: usize,
    replicate: u64,
    cell: Cell,
) -> Result<Option<RunRow>, StudyRunError> {
    let path = run_path(dir, index, replicate);
    if !path.exists() {
        return Ok(None);
    }
    let table = read_parquet(&path).map_err(|e| StudyRunError::Runtime(e.to_string()))?;
    let optional_f64 = |name: &str| {
        column(&table, &path, name, |d| match d {
            ColumnData::NullableF64(v) => Some(v),
            _ => None,
        })
        .map(|v| v[0])
    };
    let u64 = |name: &str| {
        column(&table, &path, name, |d| match d {
            ColumnData::U64(v) => Some(v),
            _ => None,
        })
        .map(|v| v[0])
    };
    let bool = |name: &str| {
        column(&table, &path, name, |d| match d {
            ColumnData::Bool(v) => Some(v),
            _ => None,
        })
        .map(|v| v[0])
    };
    let optional_i64 = |name: &str| {
        column(&table, &path, name, |d| match d {
            ColumnData::NullableI64(v) => Some(v),
            _ => None,
        })
        .map(|v| v[0])
    };
    if !matches!(table.check(), Ok(1))
        || u64("cell")? != index as u64
        || u64("replicate")? != replicate
    {
        return Err(StudyRunError::Runtime(format!(
            "{}: does not hold run {replicate} of cell {index} alone",
            path.display()
        )));
    }
    let crossings: Vec<Option<i64>> = study
        .thresholds_deg
        .iter()
        .map(|t| optional_i64(&threshold_column("upcross", *t)))
        .collect::<Result<_, _>>()?;
    let extrema = column(&table, &path, "roll_extrema_deg", |d| match d {
        ColumnData::F64List(v) => Some(v),
        _ => None,
    })?[0]
        .clone();
    let capsized = bool("capsized")?;
    // A run has roll statistics when its exposure was counted: then every statistic is
    // present (a part with some of them null is not one this engine wrote).
    let roll = match optional_f64("exposure_s")? {
        None => None,
        Some(exposure_s) => {
            let present = |name: &str| {
                optional_f64(name)?.ok_or_else(|| {
                    StudyRunError::Runtime(format!(
                        "{}: `{name}` is null in a run with an exposure",
                        path.display()
                    ))
                })
            };
            Some(RunRoll {
                max_abs_roll_deg: present("max_abs_roll_deg")?,
                roll_std_deg: present("roll_std_deg")?,
                roll_sig_amp_deg: present("roll_sig_amp_deg")?,
                upcrossings: crossings
                    .iter()
                    .map(|c| c.and_then(|c| u64::try_from(c).ok()))
                    .collect::<Option<Vec<u64>>>()
                    .ok_or_else(|| {
                        StudyRunError::Runtime(format!(
                            "{}: an up-crossing count is null or negative in a run with an exposure",
                            path.display()
                        ))
                    })?,
                capsized,
                exposure_s,
                extrema_deg: extrema,
            })
        }
    };
    Ok(Some(RunRow {
        cell,
        replicate,
        seed: u64("seed")?,
        roll,
        capsize_time_s: optional_f64("capsize_time_s")?,
        diverged: bool("diverged")?,
        max_lat_acc_m_s2: optional_f64("max_lat_acc_m_s2")?,
        mean_speed_kn: optional_f64("mean_speed_kn")?,
        mean_rpm: optional_f64("mean_rpm")?,
        cpu_s: optional_f64("cpu_s")?,
    }))
}
