//! The study file of `rollrisk run`: a grid of ship speed × relative wave heading ×
//! sea state with replicates, the exposure of each run and the statistics to reduce.
//!
//! ```toml
//! ship = "ropax.toml"          # relative to this file
//! seed = 2026                  # study seed: each run's seed is a pure function of it,
//!                              # the cell and the replicate
//! replicates = 10              # runs per cell, independent wave phases
//! exposure_s = 1800.0          # counted duration of each run, in [10, 604800] s
//! ramp_s = 100.0               # simulated before the exposure and discarded
//! dt_s = 0.05                  # time step (default 0.05)
//! speeds_kn = [8.0, 16.5]      # approach speeds, knots, each in [0, 40]
//! headings_deg = [0, 30, 60]   # relative headings μ (0 following, 90 waves travelling
//!                              # to starboard, 180 head), each in [0, 360)
//! thresholds_deg = [10, 20]    # roll thresholds, increasing, each in (0, 90)
//! confidence = 0.95            # two-sided level of the intervals (default 0.95)
//! froude_krylov = "sectional"  # or "panel" (default "sectional")
//! memory_s = 60.0              # radiation memory (default: the kernels' own)
//! memory_model = "convolution"  # or "state_space" (default "convolution")
//! equations_of_motion = "seed"  # or "full_added_mass_coriolis" (default "seed")
//! manoeuvring_velocity = "low_frequency"  # or "total" (default "low_frequency")
//! roll_disturbance_deg = 0.02  # symmetry-breaking roll moment, std as a static heel,
//!                              # in [0, 1] degrees (default 0.02; 0 switches it off)
//! output = "../results/polar"  # study folder, relative to this file like `ship`
//!                              # (default: results/<file stem> in the working
//!                              # directory; `--out`, also relative to the working
//!                              # directory, overrides)
//!
//! [sea]
//! spectrum = "jonswap"         # or "pierson_moskowitz"
//! t1_s = [5.9, 8.0]            # mean periods T1, each in (0, 30] s
//! hs_m = [4.8]                 # significant heights, each in (0, 30] m, ≤ 0.142 g T1²/2π
//! gamma = 3.3                  # JONSWAP peak enhancement (default 3.3)
//! components = 150             # wave components per run (default 150)
//!
//! [manoeuvre]
//! type = "course_keeping"      # on the cell's heading (default); or "turning_circle"
//! rudder_deg = 35.0            # turning circle only (default 35)
//! side = "starboard"           # turning circle only (default "starboard")
//! execute_s = 0.0              # turning circle: rudder execute after the ramp (default 0)
//!
//! [propulsion]
//! control = "speed"            # or "rpm" (default "speed": a governor holds the
//!                              # cell's speed; crate::config::propulsion)
//!
//! [imo]
//! tolerance = 0.1              # relative tolerance of "TE ≈ TR" (default 0.1)
//! dangerous_threshold_deg = 25 # sim_dangerous: P(max |roll| ≥ this) …
//! dangerous_probability = 0.1  # … above this (defaults 25°, 0.1)
//! ```
//!
//! In a turning-circle study the cell's heading is the relative heading at the rudder
//! execute; the ship then turns through every heading.
//!
//! Every key with its meaning, unit, default and allowed range: docs/study-file.md.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::check::Checker;
use super::options::{EquationsOfMotion, FroudeKrylovPath, ManoeuvringVelocity, MemoryModel};
use super::propulsion::{Propulsion, RawPropulsion};
use super::sea::{RawWaves, SeaState};
use super::toml_file::{FileKind, parse_toml_as, read_config_input};
use crate::error::ConfigError;
use crate::input::EMBEDDED_ROOT;

/// The study that `rollrisk run` runs without a file: the RoPax at two speeds in the
/// seed's sea, four headings, two replicates of 10 minutes (a few minutes on 2 cores).
pub const EMBEDDED_STUDY: &str = include_str!("../../configs/quickstart.toml");

/// The name the embedded study goes by in messages; its relative paths resolve against
/// [`EMBEDDED_ROOT`], where the binary holds its ship file and offsets (no file of the
/// source tree is read).
pub const EMBEDDED_STUDY_NAME: &str = "configs/quickstart.toml (embedded)";

/// The shortest exposure of a run, s: a count of roll exceedances needs a few wave
/// and roll periods (10 s is about one roll period of a ship).
const MIN_EXPOSURE_S: f64 = 10.0;

/// The largest number of runs a study may hold (a larger grid is a typo).
const MAX_RUNS: u64 = 10_000_000;

/// Default standard deviation of the symmetry-breaking roll moment of a study run as
/// the static heel it would cause, degrees ([`crate::forces::disturbance`]): without
/// it a symmetric ship in exact head or following seas never rolls and parametric
/// rolling cannot appear. 0.02° rolls the RoPax by about 0.06° (standard deviation)
/// in calm water, and changes the roll standard deviation of the quick-start's beam
/// and quartering runs by less than 1 % (README, "Roll disturbance").
pub const DEFAULT_ROLL_DISTURBANCE_DEG: f64 = 0.02;

/// `[sea]` as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawStudySea {
    /// `"jonswap"` or `"pierson_moskowitz"`.
    pub spectrum: String,
    /// Mean periods T1, s.
    pub t1_s: Vec<f64>,
    /// Significant heights, m.
    pub hs_m: Vec<f64>,
    /// JONSWAP γ.
    pub gamma: Option<f64>,
    /// Components per realisation.
    pub components: Option<usize>,
}

/// `[manoeuvre]` as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawStudyManoeuvre {
    /// `"course_keeping"` or `"turning_circle"`.
    #[serde(rename = "type")]
    pub kind: Option<String>,
    /// Turning circle rudder, degrees.
    pub rudder_deg: Option<f64>,
    /// `"starboard"` or `"port"`.
    pub side: Option<String>,
    /// Rudder execute after the ramp, s.
    pub execute_s: Option<f64>,
}

/// `[imo]` as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawStudyImo {
    /// Relative tolerance of the resonance rules.
    pub tolerance: Option<f64>,
    /// Threshold of `sim_dangerous`, degrees.
    pub dangerous_threshold_deg: Option<f64>,
    /// Probability of `sim_dangerous`.
    pub dangerous_probability: Option<f64>,
    /// `"roll_threshold"` or `"circ1627"`: what makes a run fail.
    pub failure: Option<String>,
    /// Angle of submergence of unprotected openings, degrees (Circ.1627).
    pub openings_submergence_deg: Option<f64>,
    /// The highest crewed point: x from the AP, y to starboard, z above the baseline, m.
    pub crew_point_m: Option<[f64; 3]>,
}

/// The study file as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawStudy {
    /// Ship file, relative to the study file.
    pub ship: PathBuf,
    /// Study seed.
    pub seed: u64,
    /// Runs per cell.
    pub replicates: u64,
    /// Counted duration per run, s.
    pub exposure_s: f64,
    /// Discarded start of each run, s.
    pub ramp_s: f64,
    /// Time step, s.
    pub dt_s: Option<f64>,
    /// Speeds, knots.
    pub speeds_kn: Vec<f64>,
    /// Relative headings, degrees.
    pub headings_deg: Vec<f64>,
    /// Roll thresholds, degrees.
    pub thresholds_deg: Vec<f64>,
    /// Confidence level.
    pub confidence: Option<f64>,
    /// `"sectional"` or `"panel"`.
    pub froude_krylov: Option<String>,
    /// Radiation memory, s.
    pub memory_s: Option<f64>,
    /// Radiation memory: `"convolution"` or `"state_space"`.
    pub memory_model: Option<String>,
    /// Equations of motion: `"seed"` or `"full_added_mass_coriolis"`.
    pub equations_of_motion: Option<String>,
    /// Manoeuvring hull velocities: `"low_frequency"` or `"total"`.
    pub manoeuvring_velocity: Option<String>,
    /// Symmetry-breaking roll moment, standard deviation as a static heel, degrees.
    pub roll_disturbance_deg: Option<f64>,
    /// Study folder, relative to the study file.
    pub output: Option<PathBuf>,
    /// The sea states.
    pub sea: RawStudySea,
    /// The manoeuvre of each run.
    pub manoeuvre: Option<RawStudyManoeuvre>,
    /// The IMO comparison.
    pub imo: Option<RawStudyImo>,
    /// How the propeller rate is set (default: speed control).
    pub propulsion: Option<RawPropulsion>,
}

/// The manoeuvre of every run of a study.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StudyManoeuvre {
    /// An autopilot holds the cell's heading.
    CourseKeeping,
    /// A turning circle from the cell's heading.
    TurningCircle {
        /// Rudder angle, rad (positive: to starboard).
        rudder_rad: f64,
        /// Rudder execute after the ramp, s.
        execute_s: f64,
    },
}

/// What makes a run of a study fail, for `sim_dangerous`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FailureDefinition {
    /// Max |φ| at or beyond `imo.dangerous_threshold_deg`, or a capsize.
    RollThreshold,
    /// MSC.1/Circ.1627 §3.2.1: roll beyond the least of 40°, the calm-water angle of
    /// vanishing stability and the angle of submergence of unprotected openings, or a
    /// lateral acceleration above 9.81 m/s² at the highest crewed point, or a capsize.
    Circ1627 {
        /// Angle of submergence of unprotected openings, rad (`None`: none given).
        openings_submergence_rad: Option<f64>,
    },
}

/// The IMO comparison's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImoSettings {
    /// Relative tolerance of "TE ≈ TR".
    pub tolerance: f64,
    /// `sim_dangerous` threshold, degrees (the roll-threshold failure).
    pub dangerous_threshold_deg: f64,
    /// `sim_dangerous` probability: a cell is dangerous when more than this fraction of
    /// its runs fail.
    pub dangerous_probability: f64,
    /// What makes a run fail.
    pub failure: FailureDefinition,
    /// The point where the lateral acceleration is taken: x from the AP, y to starboard,
    /// z above the baseline, m (`None`: on the centreline above G at the hull's
    /// closing deck).
    pub crew_point_m: Option<[f64; 3]>,
}

/// One sea state of the grid.
#[derive(Clone, Debug, PartialEq)]
pub struct StudySea {
    /// Mean period T1, s.
    pub t1_s: f64,
    /// Significant height, m.
    pub hs_m: f64,
    /// The validated sea, travelling north (the driver turns it to each heading) with
    /// the default seed (the driver gives each run its own).
    pub sea: SeaState,
}

/// A study, validated; SI inside but for the grid's knots and degrees, which name the
/// cells in the outputs.
#[derive(Clone, Debug)]
pub struct StudyConfig {
    /// The study file (or [`EMBEDDED_STUDY_NAME`]).
    pub path: PathBuf,
    /// The study file's text (what a shard's manifest keeps and hashes).
    pub text: String,
    /// The folder its relative paths resolve against.
    pub base: PathBuf,
    /// The ship file, resolved.
    pub ship_path: PathBuf,
    /// Study seed.
    pub seed: u64,
    /// Runs per cell.
    pub replicates: u64,
    /// Counted duration per run, s.
    pub exposure_s: f64,
    /// Discarded start, s.
    pub ramp_s: f64,
    /// Time step, s.
    pub dt_s: f64,
    /// Speeds, knots, as given.
    pub speeds_kn: Vec<f64>,
    /// Relative headings μ, degrees, as given.
    pub headings_deg: Vec<f64>,
    /// Sea states: every T1 with every Hs, T1 outer.
    pub seas: Vec<StudySea>,
    /// Roll thresholds, degrees, increasing.
    pub thresholds_deg: Vec<f64>,
    /// Confidence level of the intervals.
    pub confidence: f64,
    /// Froude–Krylov path.
    pub froude_krylov: FroudeKrylovPath,
    /// Radiation memory, s.
    pub memory_s: Option<f64>,
    /// Radiation memory model.
    pub memory_model: MemoryModel,
    /// Equations of motion of every run.
    pub equations_of_motion: EquationsOfMotion,
    /// The velocities of the manoeuvring hull forces of every run.
    pub manoeuvring_velocity: ManoeuvringVelocity,
    /// Symmetry-breaking roll moment of each run, standard deviation as a static heel,
    /// rad (0: none), seeded with the run's seed.
    pub roll_disturbance_rad: f64,
    /// Study folder (before `--out`): `output` resolved against [`StudyConfig::base`]
    /// like the ship file, else `results/<file stem>` in the working directory.
    pub output: PathBuf,
    /// Manoeuvre of each run.
    pub manoeuvre: StudyManoeuvre,
    /// IMO comparison settings.
    pub imo: ImoSettings,
    /// How the propeller rate of each run is set (default [`Propulsion::Speed`]).
    pub propulsion: Propulsion,
}

impl StudyConfig {
    /// Read and validate a study file.
    ///
    /// # Errors
    /// Any [`ConfigError`]: the file, the key and the allowed range.
    pub fn from_file(path: &Path) -> Result<Self, ConfigError> {
        let text = read_config_input(path)?;
        let base = path.parent().unwrap_or(Path::new("")).to_path_buf();
        Self::from_text(&text, path, &base)
    }

    /// A study from its text `text`, named `path` in errors, its relative paths
    /// resolved against `base` (a shard's manifest keeps both, for `merge`).
    ///
    /// The ship file must be there: a missing one, a directory or a FIFO is an error
    /// naming this file, the key `ship` and the resolved path.
    ///
    /// # Errors
    /// As [`StudyConfig::from_file`].
    pub fn from_text(text: &str, path: &Path, base: &Path) -> Result<Self, ConfigError> {
        let raw: RawStudy = parse_toml_as(text, path, FileKind::Study)?;
        Checker::new(path).input_file(
            "ship",
            &raw.ship,
            &base.join(&raw.ship),
            "an existing ship file (path relative to the study file)",
        )?;
        let stem = path
            .file_stem()
            .map_or_else(|| "study".into(), |s| s.to_string_lossy().into_owned());
        let stem = stem
            .trim_end_matches(" (embedded)")
            .trim_end_matches(".toml");
        let mut config = raw.check(path, base, stem)?;
        config.text = text.to_string();
        config.base = base.to_path_buf();
        Ok(config)
    }

    /// The embedded default study ([`EMBEDDED_STUDY`]), its paths relative to
    /// [`EMBEDDED_ROOT`]: its ship file and offsets are built into the binary too.
    ///
    /// # Errors
    /// As [`StudyConfig::from_file`] (a broken build only).
    pub fn embedded() -> Result<Self, ConfigError> {
        Self::from_text(
            EMBEDDED_STUDY,
            Path::new(EMBEDDED_STUDY_NAME),
            Path::new(EMBEDDED_ROOT),
        )
    }

    /// Number of cells (speeds × headings × sea states).
    #[must_use]
    pub fn cell_count(&self) -> u64 {
        (self.speeds_kn.len() * self.headings_deg.len() * self.seas.len()) as u64
    }

    /// Number of runs.
    #[must_use]
    pub fn run_count(&self) -> u64 {
        self.cell_count() * self.replicates
    }
}

impl RawStudy {
    fn check(self, path: &Path, base: &Path, stem: &str) -> Result<StudyConfig, ConfigError> {
        let c = Checker::new(path);
        let list = |key: &str, values: &[f64], lo: f64, hi: f64, unit: &str, open_hi: bool| {
            if values.is_empty() {
                return Err(c.error(key, "[]", "a non-empty list"));
            }
            for &v in values {
                let inside = v >= lo && if open_hi { v < hi } else { v <= hi };
                if !(v.is_finite() && inside) {
                    let close = if open_hi { ")" } else { "]" };
                    return Err(c.error(key, v, &format!("each in [{lo}, {hi}{close} {unit}")));
                }
            }
            if let Some(v) = values
                .iter()
                .enumerate()
                .find_map(|(i, v)| values[..i].contains(v).then_some(v))
            {
                return Err(c.error(key, v, "listed once (a duplicate)"));
            }
            Ok(values.to_vec())
        };
        let speeds_kn = list("speeds_kn", &self.speeds_kn, 0.0, 40.0, "knots", false)?;
        let headings_deg = list(
            "headings_deg",
            &self.headings_deg,
            0.0,
            360.0,
            "degrees",
            true,
        )?;
        if self.thresholds_deg.is_empty() {
            return Err(c.error("thresholds_deg", "[]", "a non-empty increasing list"));
        }
        for (i, &t) in self.thresholds_deg.iter().enumerate() {
            if !(t.is_finite() && t > 0.0 && t < 90.0) {
                return Err(c.error("thresholds_deg", t, "each in (0, 90) degrees"));
            }
            if i > 0 && t <= self.thresholds_deg[i - 1] {
                return Err(c.error(
                    "thresholds_deg",
                    t,
                    "strictly increasing (no duplicates, sorted)",
                ));
            }
        }
        if !(1..=1_000_000).contains(&self.replicates) {
            return Err(c.error("replicates", self.replicates, "in [1, 1000000]"));
        }
        let exposure_s = c.in_closed(
            "exposure_s",
            self.exposure_s,
            MIN_EXPOSURE_S,
            604_800.0,
            "s",
        )?;
        let ramp_s = c.in_closed("ramp_s", self.ramp_s, 0.0, 86_400.0, "s")?;
        let dt_s = c.in_closed("dt_s", self.dt_s.unwrap_or(0.05), 1e-4, 1.0, "s")?;
        let confidence = c.in_open_closed(
            "confidence",
            self.confidence.unwrap_or(0.95),
            0.0,
            0.999_999,
            "",
        )?;
        let froude_krylov = FroudeKrylovPath::from_key(&c, self.froude_krylov.as_deref())?;
        let memory_model = MemoryModel::from_key(&c, self.memory_model.as_deref())?;
        let equations_of_motion =
            EquationsOfMotion::from_key(&c, self.equations_of_motion.as_deref())?;
        let manoeuvring_velocity =
            ManoeuvringVelocity::from_key(&c, self.manoeuvring_velocity.as_deref())?;
        let memory_s = match self.memory_s {
            Some(m) => Some(c.in_open_closed("memory_s", m, 0.0, 600.0, "s")?),
            None => None,
        };
        let roll_disturbance_rad = c
            .in_closed(
                "roll_disturbance_deg",
                self.roll_disturbance_deg
                    .unwrap_or(DEFAULT_ROLL_DISTURBANCE_DEG),
                0.0,
                crate::config::simulation::MAX_ROLL_DISTURBANCE_DEG,
                "degrees (static heel of the moment's standard deviation)",
            )?
            .to_radians();
        let seas = self.seas(&c)?;
        let manoeuvre = self.manoeuvre(&c)?;
        let imo = self.imo(&c)?;
        let propulsion =
            RawPropulsion::check(self.propulsion.as_ref(), &c, Propulsion::speed_default())?;
        let config = StudyConfig {
            propulsion,
            path: path.to_path_buf(),
            text: String::new(),
            base: base.to_path_buf(),
            ship_path: base.join(&self.ship),
            seed: self.seed,
            replicates: self.replicates,
            exposure_s,
            ramp_s,
            dt_s,
            speeds_kn,
            headings_deg,
            seas,
            thresholds_deg: self.thresholds_deg.clone(),
            confidence,
            froude_krylov,
            memory_s,
            memory_model,
            equations_of_motion,
            manoeuvring_velocity,
            roll_disturbance_rad,
            output: self
                .output
                .as_ref()
                .map_or_else(|| Path::new("results").join(stem), |o| base.join(o)),
            manoeuvre,
            imo,
        };
        if config.run_count() > MAX_RUNS {
            return Err(c.error(
                "replicates",
                config.run_count(),
                &format!("a grid of at most {MAX_RUNS} runs (cells × replicates)"),
            ));
        }
        Ok(config)
    }

    fn seas(&self, c: &Checker) -> Result<Vec<StudySea>, ConfigError> {
        let s = &self.sea;
        if !matches!(s.spectrum.as_str(), "jonswap" | "pierson_moskowitz") {
            return Err(c.error(
                "sea.spectrum",
                format!("\"{}\"", s.spectrum),
                "\"jonswap\" or \"pierson_moskowitz\"",
            ));
        }
        for (key, values) in [("sea.t1_s", &s.t1_s), ("sea.hs_m", &s.hs_m)] {
            if values.is_empty() {
                return Err(c.error(key, "[]", "a non-empty list"));
            }
            if let Some(v) = values
                .iter()
                .enumerate()
                .find_map(|(i, v)| values[..i].contains(v).then_some(v))
            {
                return Err(c.error(key, v, "listed once (a duplicate)"));
            }
        }
        let mut seas = Vec::new();
        for &t1_s in &s.t1_s {
            for &hs_m in &s.hs_m {
                let raw = RawWaves {
                    spectrum: s.spectrum.clone(),
                    hs_m: Some(hs_m),
                    t1_s: Some(t1_s),
                    gamma: s.gamma,
                    direction_deg: Some(0.0),
                    components: s.components,
                    ..RawWaves::default()
                };
                seas.push(StudySea {
                    t1_s,
                    hs_m,
                    sea: raw.check_in(c, "sea")?,
                });
            }
        }
        Ok(seas)
    }

    fn manoeuvre(&self, c: &Checker) -> Result<StudyManoeuvre, ConfigError> {
        let m = self.manoeuvre.clone().unwrap_or_default();
        match m.kind.as_deref().unwrap_or("course_keeping") {
            "course_keeping" => {
                for (key, given) in [
                    ("manoeuvre.rudder_deg", m.rudder_deg.is_some()),
                    ("manoeuvre.side", m.side.is_some()),
                    ("manoeuvre.execute_s", m.execute_s.is_some()),
                ] {
                    if given {
                        return Err(c.error(key, "given", "absent for type = \"course_keeping\""));
                    }
                }
                Ok(StudyManoeuvre::CourseKeeping)
            }
            "turning_circle" => {
                let rudder = c.in_open_closed(
                    "manoeuvre.rudder_deg",
                    m.rudder_deg.unwrap_or(35.0),
                    0.0,
                    45.0,
                    "degrees",
                )?;
                let sign = match m.side.as_deref().unwrap_or("starboard") {
                    "starboard" => 1.0,
                    "port" => -1.0,
                    other => {
                        return Err(c.error(
                            "manoeuvre.side",
                            format!("\"{other}\""),
                            "\"starboard\" or \"port\"",
                        ));
                    }
                };
                let execute_s = c.in_closed(
                    "manoeuvre.execute_s",
                    m.execute_s.unwrap_or(0.0),
                    0.0,
                    86_400.0,
                    "s",
                )?;
                Ok(StudyManoeuvre::TurningCircle {
                    rudder_rad: sign * rudder.to_radians(),
                    execute_s,
                })
            }
            other => Err(c.error(
                "manoeuvre.type",
                format!("\"{other}\""),
                "\"course_keeping\" or \"turning_circle\"",
            )),
        }
    }

    fn imo(&self, c: &Checker) -> Result<ImoSettings, ConfigError> {
        let i = self.imo.clone().unwrap_or_default();
        Ok(ImoSettings {
            tolerance: c.in_open_closed(
                "imo.tolerance",
                i.tolerance.unwrap_or(0.1),
                0.0,
                0.5,
                "",
            )?,
            dangerous_threshold_deg: c.in_open_closed(
                "imo.dangerous_threshold_deg",
                i.dangerous_threshold_deg.unwrap_or(25.0),
                0.0,
                90.0,
                "degrees",
            )?,
            dangerous_probability: c.in_open_closed(
                "imo.dangerous_probability",
                i.dangerous_probability.unwrap_or(0.1),
                0.0,
                1.0,
                "",
            )?,
            failure: match i.failure.as_deref().unwrap_or("roll_threshold") {
                "roll_threshold" => {
                    if i.openings_submergence_deg.is_some() {
                        return Err(c.error(
                            "imo.openings_submergence_deg",
                            "given",
                            "absent for failure = \"roll_threshold\"",
                        ));
                    }
                    FailureDefinition::RollThreshold
                }
                "circ1627" => FailureDefinition::Circ1627 {
                    openings_submergence_rad: match i.openings_submergence_deg {
                        Some(a) => Some(
                            c.in_open_closed(
                                "imo.openings_submergence_deg",
                                a,
                                0.0,
                                90.0,
                                "degrees",
                            )?
                            .to_radians(),
                        ),
                        None => None,
                    },
                },
                other => {
                    return Err(c.error(
                        "imo.failure",
                        format!("\"{other}\""),
                        "\"roll_threshold\" or \"circ1627\"",
                    ));
                }
            },
            crew_point_m: match i.crew_point_m {
                Some(p) => {
                    for (k, (v, (lo, hi))) in p
                        .iter()
                        .zip([(-100.0, 1000.0), (-100.0, 100.0), (-10.0, 200.0)])
                        .enumerate()
                    {
                        if !(v.is_finite() && (lo..=hi).contains(v)) {
                            return Err(c.error(
                                &format!("imo.crew_point_m[{k}]"),
                                v,
                                &format!("in [{lo}, {hi}] m (x from the AP, y to starboard, z above the baseline)"),
                            ));
                        }
                    }
                    Some(p)
                }
                None => None,
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::toml_file::parse_toml;

    fn parse(text: &str) -> Result<StudyConfig, ConfigError> {
        let path = Path::new("study.toml");
        let raw: RawStudy = parse_toml(text, path)?;
        raw.check(path, Path::new("configs"), "study")
    }

    const GOOD: &str = r#"
ship = "ropax.toml"
seed = 7
replicates = 3
exposure_s = 600.0
ramp_s = 60.0
speeds_kn = [0.0, 16.5]
headings_deg = [0, 45, 90]
thresholds_deg = [10, 20, 30]
[sea]
spectrum = "jonswap"
t1_s = [5.9, 8.0]
hs_m = [4.8]
"#;

    #[test]
    fn inv_a_good_study_has_its_grid_and_defaults() {
        let s = parse(GOOD).unwrap();
        assert_eq!(s.cell_count(), 2 * 3 * 2);
        assert_eq!(s.run_count(), 36);
        assert_eq!(s.ship_path, Path::new("configs/ropax.toml"));
        assert_eq!(s.output, Path::new("results/study"));
        assert_eq!((s.dt_s, s.confidence), (0.05, 0.95));
        assert_eq!(s.manoeuvre, StudyManoeuvre::CourseKeeping);
        assert_eq!(s.seas[1].t1_s, 8.0);
        assert_eq!(s.imo.tolerance, 0.1);
    }

    #[test]
    fn inv_output_resolves_against_the_study_file_like_ship() {
        let s = parse(&format!("output = \"../results/polar\"\n{GOOD}")).unwrap();
        assert_eq!(s.output, Path::new("configs/../results/polar"));
        assert_eq!(s.ship_path, Path::new("configs/ropax.toml"));
    }

    #[test]
    fn inv_the_embedded_study_is_valid_and_small() {
        let s = StudyConfig::embedded().unwrap();
        assert!(
            crate::input::embedded_text(&s.ship_path).is_some(),
            "{}",
            s.ship_path.display()
        );
        assert!(s.run_count() <= 32, "{} runs", s.run_count());
        assert_eq!(s.output, Path::new("results/quickstart"));
    }

    #[test]
    fn inv_the_polar_study_config_is_valid() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/ropax_polar.toml");
        let s = StudyConfig::from_file(&path).unwrap();
        assert_eq!(s.run_count(), 5 * 13 * 3 * 10);
        assert!(s.ship_path.exists());
    }

    /// Each bad input of issue 5 gives one line naming the file, the key and the range.
    #[test]
    fn inv_bad_studies_name_the_key_and_the_range() {
        let cases = [
            (
                "speeds_kn = [0.0, 16.5]",
                "speeds_kn = []",
                "speeds_kn",
                "non-empty",
            ),
            (
                "speeds_kn = [0.0, 16.5]",
                "speeds_kn = [-1.0]",
                "speeds_kn",
                "[0, 40]",
            ),
            (
                "headings_deg = [0, 45, 90]",
                "headings_deg = []",
                "headings_deg",
                "non-empty",
            ),
            (
                "headings_deg = [0, 45, 90]",
                "headings_deg = [0, 45, 45]",
                "headings_deg",
                "duplicate",
            ),
            (
                "thresholds_deg = [10, 20, 30]",
                "thresholds_deg = [20, 10]",
                "thresholds_deg",
                "increasing",
            ),
            (
                "thresholds_deg = [10, 20, 30]",
                "thresholds_deg = [10, 10]",
                "thresholds_deg",
                "increasing",
            ),
            (
                "t1_s = [5.9, 8.0]",
                "t1_s = [5.9, 40.0]",
                "sea.t1_s",
                "(0, 30]",
            ),
            ("t1_s = [5.9, 8.0]", "t1_s = []", "sea.t1_s", "non-empty"),
            ("hs_m = [4.8]", "hs_m = [0.0]", "sea.hs_m", "(0, 30]"),
            (
                "replicates = 3",
                "replicates = 0",
                "replicates",
                "[1, 1000000]",
            ),
            (
                "exposure_s = 600.0",
                "exposure_s = -5.0",
                "exposure_s",
                "[10, 604800]",
            ),
        ];
        for (from, to, key, allowed) in cases {
            let text = GOOD.replace(from, to);
            assert_ne!(text, GOOD, "{from}");
            let e = parse(&text).unwrap_err().to_string();
            assert!(e.starts_with("study.toml: "), "{e}");
            assert!(e.contains(&format!("`{key}`")), "{to}: {e}");
            assert!(e.contains(allowed), "{to}: {e}");
            assert!(!e.contains('\n'), "{e}");
        }
        for (section, key, allowed) in [
            ("failure = \"sometimes\"", "imo.failure", "\"circ1627\""),
            (
                "failure = \"circ1627\"\nopenings_submergence_deg = 95.0",
                "imo.openings_submergence_deg",
                "(0, 90] degrees",
            ),
            (
                "openings_submergence_deg = 30.0",
                "imo.openings_submergence_deg",
                "absent",
            ),
            (
                "crew_point_m = [120.0, 0.0, 500.0]",
                "imo.crew_point_m[2]",
                "[-10, 200] m",
            ),
        ] {
            let e = parse(&format!("{GOOD}\n[imo]\n{section}\n"))
                .unwrap_err()
                .to_string();
            assert!(
                e.contains(&format!("`{key}`")) && e.contains(allowed),
                "{e}"
            );
        }
        let s = parse(&format!(
            "{GOOD}\n[imo]\nfailure = \"circ1627\"\nopenings_submergence_deg = 35.0\ncrew_point_m = [130.0, 0.0, 27.0]\n"
        ))
        .unwrap();
        assert_eq!(s.imo.crew_point_m, Some([130.0, 0.0, 27.0]));
        assert!(matches!(
            s.imo.failure,
            FailureDefinition::Circ1627 { openings_submergence_rad: Some(a) } if (a.to_degrees() - 35.0).abs() < 1e-12
        ));
        let unknown = parse(&format!("{GOOD}\n[imo]\nbogus = 1\n"))
            .unwrap_err()
            .to_string();
        assert!(unknown.contains("bogus"), "{unknown}");
    }
}
