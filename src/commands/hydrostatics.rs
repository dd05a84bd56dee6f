//! `rollrisk hydrostatics SHIP.toml`: the equilibrium hydrostatics and the GZ curve,
//! and the roll damping by Ikeda's method ([`RollDampingReport`]).

use std::path::Path;

use super::CommandError;
use crate::config::ship::RollModel;
use crate::config::ship::ShipConfig;
use crate::error::ConfigError;
use crate::forces::roll_damping::{IkedaSetup, REPORT_AMPLITUDES_DEG};
use crate::hull::report::HydrostaticsReport;
use crate::hydro::ikeda::{IkedaComponents, wave_speed_factor};
use crate::ship::Ship;
use crate::units::knots_to_m_s;

/// Speeds of the roll-damping report, knots: at rest and the RoPax's service speed.
pub const REPORT_SPEEDS_KN: [f64; 2] = [0.0, 16.5];

/// One line of the roll-damping report: Ikeda's components at ω_φ, one amplitude and
/// one speed.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct RollDampingRow {
    /// Speed, knots.
    pub speed_kn: f64,
    /// Roll amplitude φ_a, degrees.
    pub amplitude_deg: f64,
    /// The components (equivalent linear, N·m·s/rad).
    pub components: IkedaComponents,
    /// ζ of the components' sum, B_eq/(2 ω_φ (I_x + a₄₄)).
    pub zeta_components: f64,
    /// ζ_eq of the time-domain law (B₁ + (8/3π) ω_φ φ_a B₂, friction and bilge-keel
    /// pressure fitted over 2°–30°), as used by `roll_model = "ikeda"`.
    pub zeta_time_domain: f64,
}

/// Ikeda's roll damping of a ship at its natural roll frequency (printed by
/// `rollrisk hydrostatics` for every ship, whatever roll model it uses).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct RollDampingReport {
    /// The roll model the ship file selects (`linear` or `ikeda`).
    pub roll_model: &'static str,
    /// ζ of the linear model (`damping.roll_zeta`).
    pub linear_zeta: f64,
    /// ω_φ, rad/s.
    pub roll_frequency_rad_s: f64,
    /// I_x + a₄₄, kg·m².
    pub roll_inertia_total_kg_m2: f64,
    /// OG (G below the waterline positive), m.
    pub og_m: f64,
    /// Zero-speed wave damping B_W0(ω_φ) from the strip theory, N·m·s/rad.
    pub wave_zero_speed_n_m_s: f64,
    /// Ikeda's wave speed factor B_W/B_W0 at each report speed.
    pub wave_speed_factors: Vec<f64>,
    /// The rows: each speed × each amplitude.
    pub rows: Vec<RollDampingRow>,
}

impl RollDampingReport {
    /// The report of `setup` for a ship of total roll inertia `inertia_kg_m2`.
    #[must_use]
    pub fn new(
        setup: &IkedaSetup,
        inertia_kg_m2: f64,
        roll_model: &'static str,
        linear_zeta: f64,
    ) -> Self {
        let w = setup.roll_frequency_rad_s;
        let critical = 2.0 * w * inertia_kg_m2;
        let mut rows = Vec::new();
        for &kn in &REPORT_SPEEDS_KN {
            let u = knots_to_m_s(kn);
            for &deg in &REPORT_AMPLITUDES_DEG {
                let components = setup.components(deg.to_radians(), u);
                rows.push(RollDampingRow {
                    speed_kn: kn,
                    amplitude_deg: deg,
                    components,
                    zeta_components: components.total() / critical,
                    zeta_time_domain: setup.law.equivalent_linear(deg.to_radians(), u) / critical,
                });
            }
        }
        Self {
            roll_model,
            linear_zeta,
            roll_frequency_rad_s: w,
            roll_inertia_total_kg_m2: inertia_kg_m2,
            og_m: setup.ship.og_m,
            wave_zero_speed_n_m_s: setup.wave_zero_speed_n_m_s,
            wave_speed_factors: REPORT_SPEEDS_KN
                .iter()
                .map(|&kn| {
                    wave_speed_factor(w, knots_to_m_s(kn), setup.ship.draught_m, setup.ship.g_m_s2)
                })
                .collect(),
            rows,
        }
    }

    /// The report as a text table: ζ_eq per speed and amplitude and the components as
    /// fractions of critical damping 2 ω_φ (I_x + a₄₄).
    #[must_use]
    pub fn to_table(&self) -> String {
        use std::fmt::Write;
        let mut t = String::new();
        let critical = 2.0 * self.roll_frequency_rad_s * self.roll_inertia_total_kg_m2;
        let _ = writeln!(
            t,
            "\nRoll damping, Ikeda's method (original components; docs/CONVENTIONS.md § Roll damping)"
        );
        let model = if self.roll_model == "linear" {
            format!(
                "linear, zeta {:.3} (Ikeda shown for comparison)",
                self.linear_zeta
            )
        } else {
            "ikeda".to_string()
        };
        let _ = writeln!(
            t,
            "  roll model used: {model}; omega_phi {:.4} rad/s, I_x + a44 {:.4e} kg m2, OG {:.2} m",
            self.roll_frequency_rad_s, self.roll_inertia_total_kg_m2, self.og_m
        );
        let _ = writeln!(
            t,
            "  B_W0(omega_phi) {:.4e} N m s (strip theory); wave speed factor {}",
            self.wave_zero_speed_n_m_s,
            REPORT_SPEEDS_KN
                .iter()
                .zip(&self.wave_speed_factors)
                .map(|(kn, f)| format!("{f:.2} at {kn} kn"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        let _ = writeln!(
            t,
            "  {:>5} {:>7} | {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} | {:>7} {:>7}",
            "U kn",
            "phi deg",
            "zeta_F",
            "zeta_E",
            "zeta_L",
            "zeta_W",
            "zeta_BKN",
            "zeta_BKH",
            "sum",
            "law"
        );
        for r in &self.rows {
            let c = &r.components;
            let _ = writeln!(
                t,
                "  {:>5.1} {:>7.1} | {:>8.4} {:>8.4} {:>8.4} {:>8.4} {:>8.4} {:>8.4} | {:>7.4} {:>7.4}",
                r.speed_kn,
                r.amplitude_deg,
                c.friction / critical,
                c.eddy / critical,
                c.lift / critical,
                c.wave / critical,
                c.bilge_keel_normal / critical,
                c.bilge_keel_hull_pressure / critical,
                r.zeta_components,
                r.zeta_time_domain
            );
        }
        let _ = writeln!(
            t,
            "  (sum: the components; law: B1 + (8/3pi) omega phi_a B2 of the time-domain model)"
        );
        t
    }
}

/// Compute the report for a ship file, at its configured mass (free trim) or, with
/// `draught` = (draught at Lpp/2, m; trim by the stern over Lpp, m), at that draught.
/// Warnings are returned beside it.
///
/// # Errors
/// [`CommandError::Config`] for a bad ship file or draught, [`CommandError::Runtime`]
/// when the solvers fail.
pub fn hydrostatics_report(
    path: &Path,
    draught: Option<(f64, f64)>,
) -> Result<(HydrostaticsReport, Vec<String>), CommandError> {
    let cfg = ShipConfig::from_file(path)?;
    let ship = Ship::from_config(&cfg)?;
    let x_ref = 0.5 * ship.lpp_m;
    let report = match draught {
        None => {
            HydrostaticsReport::compute(&ship.hull, ship.volume_m3, ship.lcg_m, ship.kg_m, x_ref)
        }
        Some((draught_m, trim_m)) => {
            let top = ship.hull.closed_at_m;
            if !(draught_m.is_finite() && draught_m > 0.0 && draught_m < top) {
                return Err(CommandError::Config(ConfigError::out_of_range(
                    path,
                    "--draught-m",
                    draught_m,
                    format!("in (0, {top}) m (below the closing height)"),
                )));
            }
            let max_trim = 0.1 * ship.lpp_m;
            if !(trim_m.is_finite() && trim_m.abs() < max_trim) {
                return Err(CommandError::Config(ConfigError::out_of_range(
                    path,
                    "--trim-m",
                    trim_m,
                    format!("within ±{max_trim} m (10 % of Lpp)"),
                )));
            }
            // Trim by the stern (T_aft > T_fwd) is bow up: θ = atan(trim / Lpp).
            let trim_rad = (trim_m / ship.lpp_m).atan();
            HydrostaticsReport::from_draught(&ship.hull, draught_m, trim_rad, ship.kg_m, x_ref)
        }
    }
    .map_err(|e| CommandError::Runtime(format!("{}: {e}", path.display())))?;
    Ok((report, ship.warnings))
}

/// Ikeda's roll damping of the ship file `path` ([`RollDampingReport`]); `None` when
/// the ship has no natural roll period (GM ≤ 0).
///
/// # Errors
/// [`CommandError::Config`] for a bad ship file.
pub fn roll_damping_report(path: &Path) -> Result<Option<RollDampingReport>, CommandError> {
    let cfg = ShipConfig::from_file(path)?;
    let ship = Ship::from_config(&cfg)?;
    let model = match cfg.damping.roll_model {
        RollModel::Linear => "linear",
        RollModel::Ikeda { .. } => "ikeda",
    };
    Ok(ship.ikeda_roll_damping(&cfg)?.map(|setup| {
        RollDampingReport::new(
            &setup,
            ship.roll_inertia_total_kg_m2,
            model,
            cfg.damping.roll_zeta,
        )
    }))
}
