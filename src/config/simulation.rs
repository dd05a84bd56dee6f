//! The simulation file of `rollrisk simulate` (one run; its messages still call it the
//! simulation file): which ship, how long, which manoeuvre, and the sea with the wave-model
//! options. A study (`rollrisk run`, [`super::study`]) is a grid of such runs.
//! Every key with its unit, default and range: docs/study-file.md.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::check::Checker;
use super::options::{
    EquationsOfMotion, FroudeKrylovPath, ManoeuvringVelocity, MemoryModel, MemoryStages,
};
use super::propulsion::{Propulsion, RawPropulsion};
use super::sea::{RawWaves, SeaState};
use super::ship::ShipConfig;
use super::toml_file::{FileKind, parse_toml_as, read_config_input};
use crate::error::ConfigError;
use crate::units::knots_to_m_s;

/// `[manoeuvre]` as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawManoeuvre {
    /// `"free"`, `"roll_decay"`, `"turning_circle"`, `"zigzag"` or `"course_keeping"`.
    #[serde(rename = "type")]
    pub kind: String,
    /// Approach speed, knots (default 0 for free and roll_decay; required otherwise).
    pub speed_kn: Option<f64>,
    /// Course ψ₀ the ship is set on at the start (the compass heading of its bow, and the
    /// course a `course_keeping` autopilot holds), degrees clockwise from north
    /// (default 0). Not the relative wave heading μ of a study's `headings_deg`.
    /// `heading_deg`, its former name, is still read but deprecated.
    #[serde(alias = "heading_deg")]
    pub course_deg: Option<f64>,
    /// Initial heel, degrees (roll_decay; default 10).
    pub initial_roll_deg: Option<f64>,
    /// Rudder angle, degrees (turning_circle default 35, zigzag default = zigzag_deg).
    pub rudder_deg: Option<f64>,
    /// `"starboard"` or `"port"`: direction of the turn or of the first zig-zag rudder.
    pub side: Option<String>,
    /// Time of the rudder execute, s (default 60).
    pub execute_s: Option<f64>,
    /// Heading change that triggers each zig-zag rudder reversal, degrees (default 10).
    pub zigzag_deg: Option<f64>,
    /// Autopilot heading gain, rudder degrees per degree of heading error (default 2).
    pub autopilot_kp: Option<f64>,
    /// Autopilot yaw-rate gain, rudder degrees per degree/s of yaw rate (default 20 s).
    pub autopilot_kd_s: Option<f64>,
}

/// The simulation file as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSimulation {
    /// Ship file, relative to the simulation file.
    pub ship: PathBuf,
    /// Simulated duration, s.
    pub duration_s: f64,
    /// Time step, s (default 0.05).
    pub dt_s: Option<f64>,
    /// Interval between output rows, s (default 0.5; rounded to a whole number of steps).
    pub output_interval_s: Option<f64>,
    /// Roll beyond which the run stops as a capsize, degrees (default 50).
    pub capsize_roll_deg: Option<f64>,
    /// Coriolis terms of the equations of motion: `"seed"` (default) or
    /// `"full_added_mass_coriolis"`.
    pub equations_of_motion: Option<String>,
    /// Velocities of the manoeuvring hull forces: `"low_frequency"` (default) or
    /// `"total"`.
    pub manoeuvring_velocity: Option<String>,
    /// The manoeuvre.
    pub manoeuvre: RawManoeuvre,
    /// How the propeller rate is set (default: the self-propulsion rate held).
    pub propulsion: Option<RawPropulsion>,
    /// The sea (absent: the calm-water model without radiation memory).
    pub waves: Option<RawWaves>,
    /// Froude–Krylov path in waves: `"sectional"` (default) or `"panel"`.
    pub froude_krylov: Option<String>,
    /// Memory length of the radiation convolution, s (default: where the kernels have
    /// decayed).
    pub memory_s: Option<f64>,
    /// Memory force in the RK4 stages: `"interpolated"` (default), `"stage_velocity"`
    /// or `"frozen"`.
    pub memory_stages: Option<String>,
    /// Radiation memory: `"convolution"` (default) or `"state_space"`.
    pub memory_model: Option<String>,
    /// Start-up ramp of the wave amplitudes, s (default 20).
    pub wave_ramp_s: Option<f64>,
    /// Standard deviation of the symmetry-breaking roll moment as the static heel it
    /// would cause, degrees (default 0: none; [`crate::forces::disturbance`]).
    pub roll_disturbance_deg: Option<f64>,
    /// Seed of the roll disturbance (default: the waves' seed, 1 without one).
    pub roll_disturbance_seed: Option<u64>,
}

/// The model of a run in waves, validated.
#[derive(Clone, Debug)]
pub struct SeawayConfig {
    /// The sea state.
    pub sea: SeaState,
    /// Froude–Krylov path.
    pub froude_krylov: FroudeKrylovPath,
    /// Memory length, s (`None`: the kernels' own).
    pub memory_s: Option<f64>,
    /// Memory force in the RK4 stages.
    pub memory_stages: MemoryStages,
    /// How the memory is evaluated: the convolution or the state-space approximation.
    pub memory_model: MemoryModel,
    /// Start-up ramp, s.
    pub wave_ramp_s: f64,
    /// Standard deviation of the symmetry-breaking roll moment as a static heel, rad
    /// (0: none; [`crate::forces::disturbance`]).
    pub roll_disturbance_rad: f64,
    /// Seed of the roll disturbance.
    pub roll_disturbance_seed: u64,
}

/// The largest roll disturbance accepted, degrees of static heel: beyond 1° it is no
/// longer a small seed but a heeling moment of its own (the study default is 0.02°).
pub const MAX_ROLL_DISTURBANCE_DEG: f64 = 1.0;

/// Default start-up ramp of the wave amplitudes, s: about three peak periods of the
/// seed's sea, short against a 30-minute run.
pub const DEFAULT_WAVE_RAMP_S: f64 = 20.0;

/// Turn or first-rudder direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// To starboard (positive rudder and yaw rate).
    Starboard,
    /// To port.
    Port,
}

impl Side {
    /// +1 for starboard, −1 for port.
    #[must_use]
    pub fn sign(self) -> f64 {
        match self {
            Side::Starboard => 1.0,
            Side::Port => -1.0,
        }
    }
}

/// A manoeuvre, validated, SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Manoeuvre {
    /// Released at rest; nothing acts but gravity and buoyancy (and damping).
    Free,
    /// Released heeled from a straight course.
    RollDecay {
        /// Initial heel, rad.
        initial_roll_rad: f64,
    },
    /// Straight approach, then rudder to `rudder_rad` at `execute_s`.
    TurningCircle {
        /// Rudder angle, rad (positive magnitude; the side gives the sign).
        rudder_rad: f64,
        /// Turn direction.
        side: Side,
        /// Rudder execute, s.
        execute_s: f64,
    },
    /// Zig-zag δ/ψ.
    Zigzag {
        /// Rudder angle, rad.
        rudder_rad: f64,
        /// Heading change for each reversal, rad.
        heading_change_rad: f64,
        /// First rudder direction.
        side: Side,
        /// First execute, s.
        execute_s: f64,
    },
    /// PD autopilot holding the course ψ₀.
    CourseKeeping {
        /// Heading gain, rad of rudder per rad of heading error.
        kp: f64,
        /// Yaw-rate gain, rad of rudder per rad/s.
        kd_s: f64,
    },
}

/// The simulation file, validated: one run.
#[derive(Clone, Debug)]
pub struct SimulationConfig {
    /// The simulation file.
    pub path: PathBuf,
    /// The ship.
    pub ship: ShipConfig,
    /// Duration, s.
    pub duration_s: f64,
    /// Step, s.
    pub dt_s: f64,
    /// Steps between output rows.
    pub output_every_steps: u64,
    /// Capsize limit, rad.
    pub capsize_roll_rad: f64,
    /// Approach speed, m/s.
    pub speed_m_s: f64,
    /// Course ψ₀ at the start (the initial yaw angle and the autopilot's reference),
    /// rad clockwise from north.
    pub course_rad: f64,
    /// The manoeuvre.
    pub manoeuvre: Manoeuvre,
    /// Manoeuvre name as written.
    pub manoeuvre_name: String,
    /// The sea and the wave-model options (`None`: calm-water model).
    pub seaway: Option<SeawayConfig>,
    /// The equations of motion (calm water and waves).
    pub equations_of_motion: EquationsOfMotion,
    /// How the propeller rate is set (`[propulsion]`; default [`Propulsion::Rpm`]).
    pub propulsion: Propulsion,
    /// The velocities the manoeuvring hull forces are evaluated on.
    pub manoeuvring_velocity: ManoeuvringVelocity,
}

/// The longest run accepted, s (one week): a longer one is a typo.
const MAX_DURATION_S: f64 = 604_800.0;

/// The shortest time step accepted, s (0.1 ms). The fastest rigid-body mode of a ship
/// (heave, a few seconds) needs nothing near it, and a smaller step makes the step count
/// of a long run overflow (a 1e-300 s step would never finish).
const MIN_DT_S: f64 = 1.0e-4;

impl SimulationConfig {
    /// Read and validate a simulation file and the ship file it names.
    ///
    /// # Errors
    /// Any [`ConfigError`] of either file.
    pub fn from_file(path: &Path) -> Result<Self, ConfigError> {
        let text = read_config_input(path)?;
        let raw: RawSimulation = parse_toml_as(&text, path, FileKind::Simulation)?;
        let c = Checker::new(path);
        let ship = raw.ship_config(&c, path)?;
        let timing = raw.timing(&c)?;
        let m = &raw.manoeuvre;
        let (manoeuvre, speed_kn, course_rad) =
            m.check(&c, timing.duration_s, ship.rudder_max_rad.to_degrees())?;
        let seaway = raw.seaway(&c, timing.dt_s, timing.duration_s)?;
        let equations_of_motion =
            EquationsOfMotion::from_key(&c, raw.equations_of_motion.as_deref())?;
        let propulsion = RawPropulsion::check(raw.propulsion.as_ref(), &c, Propulsion::Rpm)?;
        let manoeuvring_velocity =
            ManoeuvringVelocity::from_key(&c, raw.manoeuvring_velocity.as_deref())?;
        Ok(Self {
            equations_of_motion,
            propulsion,
            manoeuvring_velocity,
            path: path.to_path_buf(),
            seaway,
            ship,
            duration_s: timing.duration_s,
            dt_s: timing.dt_s,
            output_every_steps: timing.output_every_steps,
            capsize_roll_rad: timing.capsize_roll_rad,
            speed_m_s: knots_to_m_s(speed_kn),
            course_rad,
            manoeuvre,
            manoeuvre_name: m.kind.clone(),
        })
    }
}

/// The time keys of a simulation file, validated.
struct Timing {
    duration_s: f64,
    dt_s: f64,
    output_every_steps: u64,
    capsize_roll_rad: f64,
}

impl RawSimulation {
    /// The ship file named by `ship`, resolved relative to the simulation file `path`, read
    /// and validated.
    fn ship_config(&self, c: &Checker, path: &Path) -> Result<ShipConfig, ConfigError> {
        let base = path.parent().unwrap_or_else(|| Path::new("."));
        let ship_path = base.join(&self.ship);
        c.input_file(
            "ship",
            &self.ship,
            &ship_path,
            "an existing ship file (path relative to the simulation file)",
        )?;
        ShipConfig::from_file(&ship_path)
    }

    /// `duration_s`, `dt_s`, `output_interval_s` (as a whole number of steps) and
    /// `capsize_roll_deg`.
    fn timing(&self, c: &Checker) -> Result<Timing, ConfigError> {
        let duration_s =
            c.in_open_closed("duration_s", self.duration_s, 0.0, MAX_DURATION_S, "s")?;
        let dt_s = c.in_closed("dt_s", self.dt_s.unwrap_or(0.05), MIN_DT_S, 1.0, "s")?;
        let out = c.in_closed(
            "output_interval_s",
            self.output_interval_s.unwrap_or(0.5),
            dt_s,
            3600.0,
            "s (at least dt_s)",
        )?;
        let output_every_steps = ((out / dt_s).round() as u64).max(1);
        let capsize_roll_rad = c
            .in_open_closed(
                "capsize_roll_deg",
                self.capsize_roll_deg.unwrap_or(50.0),
                0.0,
                90.0,
                "degrees",
            )?
            .to_radians();
        Ok(Timing {
            duration_s,
            dt_s,
            output_every_steps,
            capsize_roll_rad,
        })
    }

    /// The wave model of the run: `None` without a `[waves]` table (then none of the
    /// wave-model keys may be given), else the sea and the model options; `dt_s` and
    /// `duration_s` bound the memory and the ramp.
    fn seaway(
        &self,
        c: &Checker,
        dt_s: f64,
        duration_s: f64,
    ) -> Result<Option<SeawayConfig>, ConfigError> {
        let Some(w) = &self.waves else {
            self.refuse_wave_keys_in_calm_water(c)?;
            return Ok(None);
        };
        let sea = w.check(c)?;
        let froude_krylov = FroudeKrylovPath::from_key(c, self.froude_krylov.as_deref())?;
        let memory_stages = MemoryStages::from_key(c, self.memory_stages.as_deref())?;
        let memory_model = MemoryModel::from_key(c, self.memory_model.as_deref())?;
        let memory_s = match self.memory_s {
            None => None,
            Some(m) => Some(c.in_closed("memory_s", m, dt_s, 600.0, "s (at least dt_s)")?),
        };
        let wave_ramp_s = c.in_closed(
            "wave_ramp_s",
            self.wave_ramp_s.unwrap_or(DEFAULT_WAVE_RAMP_S),
            0.0,
            duration_s,
            "s (within the run)",
        )?;
        let roll_disturbance_rad = c
            .in_closed(
                "roll_disturbance_deg",
                self.roll_disturbance_deg.unwrap_or(0.0),
                0.0,
                MAX_ROLL_DISTURBANCE_DEG,
                "degrees (static heel of the moment's standard deviation)",
            )?
            .to_radians();
        let roll_disturbance_seed = self.roll_disturbance_seed.unwrap_or(match &sea {
            SeaState::Irregular { seed, .. } => *seed,
            _ => super::sea::DEFAULT_SEED,
        });
        Ok(Some(SeawayConfig {
            sea,
            froude_krylov,
            memory_s,
            memory_stages,
            memory_model,
            wave_ramp_s,
            roll_disturbance_rad,
            roll_disturbance_seed,
        }))
    }

    /// Without `[waves]`: the roll disturbance and the wave-model options are errors
    /// (the disturbance first).
    fn refuse_wave_keys_in_calm_water(&self, c: &Checker) -> Result<(), ConfigError> {
        for (key, given) in [
            ("roll_disturbance_deg", self.roll_disturbance_deg.is_some()),
            (
                "roll_disturbance_seed",
                self.roll_disturbance_seed.is_some(),
            ),
        ] {
            if given {
                return Err(c.error(
                    key,
                    "given",
                    "only with a [waves] table (the disturbance is part of the model in waves)",
                ));
            }
        }
        for (key, given) in [
            ("froude_krylov", self.froude_krylov.is_some()),
            ("memory_s", self.memory_s.is_some()),
            ("memory_stages", self.memory_stages.is_some()),
            ("memory_model", self.memory_model.is_some()),
            ("wave_ramp_s", self.wave_ramp_s.is_some()),
        ] {
            if given {
                return Err(c.error(
                    key,
                    "given",
                    "only with a [waves] table (the calm-water model has no wave forces)",
                ));
            }
        }
        Ok(())
    }
}

impl RawManoeuvre {
    /// The manoeuvre, its approach speed (knots) and course (rad), checked in the order
    /// side, course, speed, then the keys of the type; `duration_s` bounds
    /// the rudder execute, `max_rudder_deg` (the ship's limit) the rudder angle.
    fn check(
        &self,
        c: &Checker,
        duration_s: f64,
        max_rudder_deg: f64,
    ) -> Result<(Manoeuvre, f64, f64), ConfigError> {
        let m = self;
        let key = |k: &str| format!("manoeuvre.{k}");
        let side = match m.side.as_deref() {
            None | Some("starboard") => Side::Starboard,
            Some("port") => Side::Port,
            Some(other) => {
                return Err(c.error(
                    &key("side"),
                    format!("\"{other}\""),
                    "\"starboard\" or \"port\"",
                ));
            }
        };
        let course_rad = c
            .in_closed(
                &key("course_deg"),
                m.course_deg.unwrap_or(0.0),
                -360.0,
                360.0,
                "degrees",
            )?
            .to_radians();
        let speed_default = match m.kind.as_str() {
            "free" | "roll_decay" => Some(0.0),
            _ => None,
        };
        let speed_kn = match m.speed_kn.or(speed_default) {
            Some(s) => c.in_closed(&key("speed_kn"), s, 0.0, 40.0, "knots")?,
            None => {
                return Err(c.error(
                    &key("speed_kn"),
                    "missing",
                    &format!("given for a {} manoeuvre, in [0, 40] knots", m.kind),
                ));
            }
        };
        // Checked only for the manoeuvres that use it: the default 60 s must not reject a
        // free or roll-decay run shorter than that.
        let execute_s = || {
            c.in_closed(
                &key("execute_s"),
                m.execute_s.unwrap_or(60.0),
                0.0,
                duration_s,
                "s (within the run)",
            )
        };
        let rudder = |default: f64| -> Result<f64, ConfigError> {
            Ok(c.in_open_closed(
                &key("rudder_deg"),
                m.rudder_deg.unwrap_or(default),
                0.0,
                max_rudder_deg,
                "degrees (the ship's rudder limit)",
            )?
            .to_radians())
        };
        let manoeuvre = match m.kind.as_str() {
            "free" => Manoeuvre::Free,
            "roll_decay" => Manoeuvre::RollDecay {
                initial_roll_rad: c
                    .in_closed(
                        &key("initial_roll_deg"),
                        m.initial_roll_deg.unwrap_or(10.0),
                        -60.0,
                        60.0,
                        "degrees",
                    )?
                    .to_radians(),
            },
            "turning_circle" => Manoeuvre::TurningCircle {
                rudder_rad: rudder(35.0)?,
                side,
                execute_s: execute_s()?,
            },
            "zigzag" => {
                let zz = c.in_open_closed(
                    &key("zigzag_deg"),
                    m.zigzag_deg.unwrap_or(10.0),
                    0.0,
                    90.0,
                    "degrees",
                )?;
                Manoeuvre::Zigzag {
                    rudder_rad: rudder(zz)?,
                    heading_change_rad: zz.to_radians(),
                    side,
                    execute_s: execute_s()?,
                }
            }
            "course_keeping" => Manoeuvre::CourseKeeping {
                kp: c.in_closed(
                    &key("autopilot_kp"),
                    m.autopilot_kp.unwrap_or(2.0),
                    0.0,
                    100.0,
                    "",
                )?,
                kd_s: c.in_closed(
                    &key("autopilot_kd_s"),
                    m.autopilot_kd_s.unwrap_or(20.0),
                    0.0,
                    1000.0,
                    "s",
                )?,
            },
            other => {
                return Err(c.error(&key("type"), format!("\"{other}\""), "one of \"free\", \"roll_decay\", \"turning_circle\", \"zigzag\", \"course_keeping\""));
            }
        };
        Ok((manoeuvre, speed_kn, course_rad))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::toml_file::parse_toml;

    /// The manoeuvre of a simulation file with the `[manoeuvre]` lines `lines`.
    fn manoeuvre(lines: &str) -> Result<(Manoeuvre, f64, f64), ConfigError> {
        let path = Path::new("sim.toml");
        let text = format!("ship = \"ropax.toml\"\nduration_s = 600.0\n[manoeuvre]\n{lines}\n");
        let raw: RawSimulation = parse_toml(&text, path)?;
        raw.manoeuvre.check(&Checker::new(path), 600.0, 35.0)
    }

    #[test]
    fn inv_course_deg_sets_the_course_and_the_deprecated_heading_deg_still_reads() {
        let (m, speed_kn, course_rad) =
            manoeuvre("type = \"course_keeping\"\nspeed_kn = 16.5\ncourse_deg = 45.0").unwrap();
        assert_eq!((speed_kn, course_rad), (16.5, 45f64.to_radians()));
        assert_eq!(
            m,
            Manoeuvre::CourseKeeping {
                kp: 2.0,
                kd_s: 20.0
            }
        );
        let old = manoeuvre("type = \"course_keeping\"\nspeed_kn = 16.5\nheading_deg = 45.0");
        assert_eq!(old.unwrap().2, course_rad);
        assert_eq!(manoeuvre("type = \"free\"").unwrap().2, 0.0);
        let e = manoeuvre("type = \"free\"\ncourse_deg = 400.0")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("`manoeuvre.course_deg`") && e.contains("[-360, 360]"),
            "{e}"
        );
        let both = manoeuvre("type = \"free\"\ncourse_deg = 10.0\nheading_deg = 10.0");
        assert!(both.unwrap_err().to_string().contains("course_deg"));
    }
}
