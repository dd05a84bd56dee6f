//! `rollrisk hydrostatics SHIP.toml`: the equilibrium hydrostatics and the GZ curve.

use std::path::Path;

use super::CommandError;
use crate::config::ship::ShipConfig;
use crate::error::ConfigError;
use crate::hull::report::HydrostaticsReport;
use crate::ship::Ship;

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
