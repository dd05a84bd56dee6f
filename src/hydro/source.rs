//! The source of a ship's frequency-domain hydrodynamics: built-in strip theory, or the
//! WAMIT-format or ShipX Veres data set that the ship file names under
//! `[hydrodynamics]` ([`HydrodynamicsSource`]); and the retardation kernels of those
//! data ([`Hydrodynamics::compute`]).
//!
//! Strip theory runs on the engine's default grid ([`default_strip_frequencies`] ×
//! [`default_strip_headings_rad`]); WAMIT data are at zero speed; from a Veres set the
//! speed closest to the one asked for is taken. A data set that cannot be read or is
//! malformed is bad input ([`HydroSourceError::Data`]); a failure of strip theory or of
//! the kernels is not ([`HydroSourceError::Compute`]).

use std::path::PathBuf;
use std::sync::Arc;

use nalgebra::Matrix6;

use super::coefficients::{ExcitationForces, HydroData, RadiationCoefficients};
use super::frank::FrankOptions;
use super::import::veres::read_veres;
use super::import::wamit::{WamitFiles, WamitOptions, read_wamit};
use super::retardation::{KernelOptions, RetardationKernels};
use super::strip::StripModel;
use crate::config::ship::{HydrodynamicsSource, ShipConfig};
use crate::error::{HydroDataError, HydroError};
use crate::hull::Hull;

/// The engine's default frequency band for built-in strip theory: 0.05 to 5 rad/s by
/// 0.05 rad/s. Wide enough that the damping has decayed before the documented kernel
/// tail takes over (sway and yaw damping of a 158 m RoPax are still a quarter of their
/// peak at 2.5 rad/s).
#[must_use]
pub fn default_strip_frequencies() -> Vec<f64> {
    (1..=100).map(|i| 0.05 * f64::from(i)).collect()
}

/// The relative headings of the built-in strip theory's excitation: 0° to 357.5° by
/// 2.5° (the time-domain diffraction force and the frequency-domain response interpolate
/// linearly between them, wrapping at 360°). The excitation of a ship of length L turns
/// in heading like e^{−ik(L/2) cos μ} at its ends: linear interpolation over 15° erred by
/// up to 12 % of a DOF's peak over the headings at ω = 0.85 rad/s and 22 % at 1 rad/s
/// for the RoPax (k L/2 ≈ 6 and 8); over 2.5° by 0.4 % and 1.1 % (1.8 % at 1.2 rad/s).
#[must_use]
pub fn default_strip_headings_rad() -> Vec<f64> {
    (0..144)
        .map(|i| (2.5 * f64::from(i)).to_radians())
        .collect()
}

/// What the hydrodynamic sources need of the ship floating at rest (the assembled ship
/// gives it: `FloatingBody::from(&ship)`, [`crate::simulation`]).
#[derive(Clone, Copy, Debug)]
pub struct FloatingBody<'a> {
    /// The hull (its sections for strip theory).
    pub hull: &'a Hull,
    /// Design draught, m (strip theory: even keel).
    pub draught_m: f64,
    /// LCG from the AP, m.
    pub lcg_m: f64,
    /// KG above the baseline, m.
    pub kg_m: f64,
    /// Surge added mass a₁₁ of the ship's constant added-mass matrix, kg (strip theory
    /// has no surge of its own).
    pub surge_added_mass_kg: f64,
}

/// Why the hydrodynamic data of a ship cannot be had.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum HydroSourceError {
    /// An imported data set that cannot be read or is malformed: bad input, like the
    /// ship file that names it.
    #[error(transparent)]
    Data(#[from] HydroDataError),
    /// Strip theory or the retardation kernels failed for the ship file `path`.
    #[error("{}: {source}", path.display())]
    Compute {
        /// The ship file.
        path: PathBuf,
        /// What failed.
        source: HydroError,
    },
    /// A Veres data set that holds no speed.
    #[error("{}: no speeds in the data", path.display())]
    NoSpeeds {
        /// The `.re7` file.
        path: PathBuf,
    },
}

/// Hydrodynamic data and kernels of a ship at one speed.
#[derive(Clone, Debug)]
pub struct Hydrodynamics {
    /// The frequency-domain data.
    pub data: HydroData,
    /// The retardation kernels (shared read-only).
    pub kernels: Arc<RetardationKernels>,
}

impl Hydrodynamics {
    /// The ship's hydrodynamics ([`hydro_data`] of the ship file `cfg` and its floating
    /// body `body`) and kernels at `speed_m_s` (imported sets: the WAMIT data are at
    /// zero speed; from Veres the speed closest to `speed_m_s`), with the
    /// high-frequency damping limit b∞ of [`damping_limit`] and the default
    /// [`KernelOptions`].
    ///
    /// # Errors
    /// As [`hydro_data`]; [`HydroSourceError::Compute`] when the kernels fail.
    pub fn compute(
        cfg: &ShipConfig,
        body: &FloatingBody<'_>,
        speed_m_s: f64,
    ) -> Result<Self, HydroSourceError> {
        let data = hydro_data(cfg, body, speed_m_s)?;
        let runtime = |source: HydroError| HydroSourceError::Compute {
            path: cfg.path.clone(),
            source,
        };
        // b∞: zero at zero speed; at speed the STF cross terms keep U·a∞-type limits.
        let damping_inf = damping_limit(&data.radiation);
        let kernels =
            RetardationKernels::compute(&data.radiation, damping_inf, KernelOptions::default())
                .map_err(runtime)?;
        Ok(Self { data, kernels })
    }
}

/// The frequency-domain data of the ship file `cfg` (its floating body `body`) at
/// `speed_m_s`: built-in strip theory on [`default_strip_frequencies`] ×
/// [`default_strip_headings_rad`], or the data set the ship file names (WAMIT at zero
/// speed; Veres at the speed closest to `speed_m_s`).
///
/// # Errors
/// [`HydroSourceError::Data`] for a bad data set, [`HydroSourceError::Compute`] when
/// strip theory fails, [`HydroSourceError::NoSpeeds`] for a Veres set without speeds.
pub fn hydro_data(
    cfg: &ShipConfig,
    body: &FloatingBody<'_>,
    speed_m_s: f64,
) -> Result<HydroData, HydroSourceError> {
    seaway_data(cfg, body, speed_m_s, speed_m_s)
}

/// The radiation at `radiation_speed_m_s` with the excitation at
/// `excitation_speed_m_s` ([`hydro_data`] at each): strip theory computes both from one
/// set of section solutions; an imported data set is read once per distinct speed.
///
/// # Errors
/// As [`hydro_data`].
pub fn seaway_data(
    cfg: &ShipConfig,
    body: &FloatingBody<'_>,
    radiation_speed_m_s: f64,
    excitation_speed_m_s: f64,
) -> Result<HydroData, HydroSourceError> {
    let speed_m_s = radiation_speed_m_s;
    let runtime = |source: HydroError| HydroSourceError::Compute {
        path: cfg.path.clone(),
        source,
    };
    let data = match &cfg.hydrodynamics {
        HydrodynamicsSource::Strip => {
            let options = FrankOptions {
                rho_kg_m3: cfg.rho_kg_m3,
                g_m_s2: cfg.g_m_s2,
                ..FrankOptions::default()
            };
            let model = StripModel::new(body.hull, body.draught_m, body.lcg_m, body.kg_m, options)
                .map_err(runtime)?;
            let (radiation, excitation) = model
                .hydrodynamics_at(
                    &default_strip_frequencies(),
                    &default_strip_headings_rad(),
                    radiation_speed_m_s,
                    excitation_speed_m_s,
                    body.surge_added_mass_kg,
                )
                .map_err(runtime)?;
            HydroData {
                source: "strip".to_string(),
                radiation,
                excitation: Some(excitation),
                hydrostatic_stiffness: None,
            }
        }
        HydrodynamicsSource::Wamit {
            stem,
            ulen_m,
            origin_x_ap_m,
            origin_z_bl_m,
        } => {
            let options = WamitOptions {
                ulen_m: *ulen_m,
                rho_kg_m3: cfg.rho_kg_m3,
                g_m_s2: cfg.g_m_s2,
                // The CG relative to the file's origin, WAMIT axes (x forward, y port, z up).
                cg_wamit_m: nalgebra::Vector3::new(
                    body.lcg_m - origin_x_ap_m,
                    0.0,
                    body.kg_m - origin_z_bl_m,
                ),
                ..WamitOptions::default()
            };
            read_wamit(&WamitFiles::from_stem(stem), &options)?
        }
        HydrodynamicsSource::Veres { re7, re8 } => {
            let veres = read_veres(re7, re8.as_deref())?;
            veres
                .hydro
                .into_iter()
                .min_by(|a, b| {
                    (a.radiation.speed_m_s - speed_m_s)
                        .abs()
                        .total_cmp(&(b.radiation.speed_m_s - speed_m_s).abs())
                })
                .ok_or_else(|| HydroSourceError::NoSpeeds { path: re7.clone() })?
        }
    };
    if excitation_speed_m_s.total_cmp(&radiation_speed_m_s).is_eq()
        || matches!(cfg.hydrodynamics, HydrodynamicsSource::Strip)
    {
        return Ok(data);
    }
    let excitation = seaway_data(cfg, body, excitation_speed_m_s, excitation_speed_m_s)?.excitation;
    Ok(HydroData { excitation, ..data })
}

/// [`seaway_data`] with the excitation at each of `excitation_speeds_m_s` besides:
/// the data (radiation at `radiation_speed_m_s`, excitation at the first speed) and the
/// excitation tables, one per distinct speed of the data (strip theory: every speed,
/// from one set of section solutions; WAMIT: its zero-speed table once; Veres: the
/// file's speeds closest to those asked, each once).
///
/// # Errors
/// As [`hydro_data`]; [`HydroSourceError::NoSpeeds`] for no speed at all.
pub fn seaway_data_at_speeds(
    cfg: &ShipConfig,
    body: &FloatingBody<'_>,
    radiation_speed_m_s: f64,
    excitation_speeds_m_s: &[f64],
) -> Result<(HydroData, Vec<ExcitationForces>), HydroSourceError> {
    let Some(&first) = excitation_speeds_m_s.first() else {
        return Err(HydroSourceError::NoSpeeds {
            path: cfg.path.clone(),
        });
    };
    let mut tables: Vec<ExcitationForces> = Vec::new();
    let data = if matches!(cfg.hydrodynamics, HydrodynamicsSource::Strip) {
        let options = FrankOptions {
            rho_kg_m3: cfg.rho_kg_m3,
            g_m_s2: cfg.g_m_s2,
            ..FrankOptions::default()
        };
        let runtime = |source: HydroError| HydroSourceError::Compute {
            path: cfg.path.clone(),
            source,
        };
        let model = StripModel::new(body.hull, body.draught_m, body.lcg_m, body.kg_m, options)
            .map_err(runtime)?;
        let (radiation, by_speed) = model
            .hydrodynamics_at_speeds(
                &default_strip_frequencies(),
                &default_strip_headings_rad(),
                radiation_speed_m_s,
                excitation_speeds_m_s,
                body.surge_added_mass_kg,
            )
            .map_err(runtime)?;
        tables = by_speed;
        HydroData {
            source: "strip".to_string(),
            radiation,
            excitation: Some(tables[0].clone()),
            hydrostatic_stiffness: None,
        }
    } else {
        let data = seaway_data(cfg, body, radiation_speed_m_s, first)?;
        for &speed in excitation_speeds_m_s {
            if let Some(e) = seaway_data(cfg, body, radiation_speed_m_s, speed)?.excitation {
                tables.push(e);
            }
        }
        data
    };
    tables.sort_by(|a, b| a.speed_m_s.total_cmp(&b.speed_m_s));
    tables.dedup_by(|a, b| a.speed_m_s.total_cmp(&b.speed_m_s).is_eq());
    Ok((data, tables))
}

/// The high-frequency limit of the damping b∞ of the coefficients `c`: zero for the
/// diagonal (radiated waves vanish) and, for the off-diagonal forward-speed terms, their
/// value at the highest frequency; all zero at zero speed.
#[must_use]
pub fn damping_limit(c: &RadiationCoefficients) -> Matrix6<f64> {
    let mut b = c.damping.last().copied().unwrap_or_else(Matrix6::zeros);
    if c.speed_m_s == 0.0 {
        return Matrix6::zeros();
    }
    for i in 0..6 {
        b[(i, i)] = 0.0;
    }
    b
}
