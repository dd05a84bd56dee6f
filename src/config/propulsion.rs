//! `[propulsion]` of a simulation or study file: how the propeller rate is set.
//!
//! ```toml
//! [propulsion]
//! control = "speed"            # "speed": a governor holds the approach speed through
//!                              # water (crate::control::governor); "rpm": the
//!                              # self-propulsion rate at the approach speed is held
//! max_rpm = 240.0              # speed control: largest rate, rpm, in (0, 1000]
//!                              # (default: 2 × the self-propulsion rate)
//! rpm_rate_limit_rpm_s = 5.0   # speed control: largest change of the rate, rpm/s,
//!                              # in (0, 100] (default 5)
//! ```
//!
//! Defaults: `"rpm"` for a simulation file (the standard manoeuvring trials keep the
//! engine setting, and the speed lost in a turn is one of their results), `"speed"` for
//! a study (a cell's speed is then the speed the ship makes, as in the seed's model
//! test). The limits may be given only with `control = "speed"`.

use serde::Deserialize;

use super::check::Checker;
use crate::error::ConfigError;

/// Default largest rate of speed control as a multiple of the self-propulsion rate at
/// the approach speed: the margin the seed's model test needed. The RoPax holds
/// 16.5 kn through a 35° turn in calm water at 1.53 × (at most 181 of 119 rpm, with
/// the governor's feed-forward); in the seed sea the rate peaks at 208–231 rpm over
/// seeds 1–5 (up to 1.95 ×), and 1.5 × was not enough (the rate stayed at its maximum
/// and the speed fell).
pub const DEFAULT_MAX_RATE_FACTOR: f64 = 2.0;

/// Default largest change of the rate under speed control, rpm/s: the rate the
/// governor asks for at the onset of a 35° turn at 16.5 kn (about 3 rpm/s for the
/// RoPax) with margin, so that the limit guards against wild commands rather than
/// slowing the governor.
pub const DEFAULT_RPM_RATE_LIMIT_RPM_S: f64 = 5.0;

/// `[propulsion]` as written.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPropulsion {
    /// `"rpm"` or `"speed"`.
    pub control: Option<String>,
    /// Largest rate under speed control, rpm.
    pub max_rpm: Option<f64>,
    /// Largest change of the rate under speed control, rpm/s.
    pub rpm_rate_limit_rpm_s: Option<f64>,
}

/// How the propeller rate is set, validated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Propulsion {
    /// The self-propulsion rate at the approach speed, held.
    Rpm,
    /// A governor holds the approach speed ([`crate::control::governor`]).
    Speed {
        /// Largest rate, rpm (`None`: [`DEFAULT_MAX_RATE_FACTOR`] × the self-propulsion
        /// rate).
        max_rpm: Option<f64>,
        /// Largest change of the rate, rpm/s.
        rpm_rate_limit_rpm_s: f64,
    },
}

impl Propulsion {
    /// The name written in the outputs: `rpm` or `speed`.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::Rpm => "rpm",
            Self::Speed { .. } => "speed",
        }
    }

    /// Speed control with the default limits.
    #[must_use]
    pub fn speed_default() -> Self {
        Self::Speed {
            max_rpm: None,
            rpm_rate_limit_rpm_s: DEFAULT_RPM_RATE_LIMIT_RPM_S,
        }
    }
}

impl RawPropulsion {
    /// The propulsion of `raw` (absent: `default`), its keys checked in the order
    /// control, max_rpm, rpm_rate_limit_rpm_s.
    ///
    /// # Errors
    /// An unknown control, a limit out of range, or a limit given with `"rpm"`.
    pub fn check(
        raw: Option<&Self>,
        c: &Checker,
        default: Propulsion,
    ) -> Result<Propulsion, ConfigError> {
        let Some(raw) = raw else {
            return Ok(default);
        };
        let control = raw.control.as_deref().unwrap_or(default.name());
        match control {
            "rpm" => {
                for (key, given) in [
                    ("propulsion.max_rpm", raw.max_rpm.is_some()),
                    (
                        "propulsion.rpm_rate_limit_rpm_s",
                        raw.rpm_rate_limit_rpm_s.is_some(),
                    ),
                ] {
                    if given {
                        return Err(c.error(key, "given", "absent for control = \"rpm\""));
                    }
                }
                Ok(Propulsion::Rpm)
            }
            "speed" => Ok(Propulsion::Speed {
                max_rpm: match raw.max_rpm {
                    Some(m) => {
                        Some(c.in_open_closed("propulsion.max_rpm", m, 0.0, 1000.0, "rpm")?)
                    }
                    None => None,
                },
                rpm_rate_limit_rpm_s: c.in_open_closed(
                    "propulsion.rpm_rate_limit_rpm_s",
                    raw.rpm_rate_limit_rpm_s
                        .unwrap_or(DEFAULT_RPM_RATE_LIMIT_RPM_S),
                    0.0,
                    100.0,
                    "rpm/s",
                )?,
            }),
            other => Err(c.error(
                "propulsion.control",
                format!("\"{other}\""),
                "\"rpm\" or \"speed\"",
            )),
        }
    }
}
