//! `rollrisk hydrostatics SHIP.toml`: the equilibrium hydrostatics and the GZ curve.

use std::path::Path;

use super::CommandError;
use crate::config::ship::ShipConfig;
use crate::hull::report::HydrostaticsReport;
use crate::ship::Ship;

/// Compute the report for a ship file. Warnings are returned beside it.
///
/// # Errors
/// [`CommandError::Config`] for a bad ship file, [`CommandError::Runtime`] when the
/// solvers fail.
pub fn hydrostatics_report(path: &Path) -> Result<(HydrostaticsReport, Vec<String>), CommandError> {
    let cfg = ShipConfig::from_file(path)?;
    let ship = Ship::from_config(&cfg)?;
    let report = HydrostaticsReport::compute(
        &ship.hull,
        ship.volume_m3,
        ship.lcg_m,
        ship.kg_m,
        0.5 * ship.lpp_m,
    )
    .map_err(|e| CommandError::Runtime(format!("{}: {e}", path.display())))?;
    Ok((report, ship.warnings))
}
