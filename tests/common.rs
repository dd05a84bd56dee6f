//! Shared helpers of the integration tests.

use std::path::{Path, PathBuf};

use rollrisk::commands::simulate::{Outcome, Prepared, execute, prepare};
use rollrisk::config::ship::ShipConfig;
use rollrisk::hydro::frank::FrankOptions;
use rollrisk::hydro::strip::StripModel;
use rollrisk::ship::Ship;

/// A path inside the repository.
pub fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// The reference RoPax ship.
pub fn ropax() -> Ship {
    let cfg = ShipConfig::from_file(&repo("configs/ropax.toml")).expect("ship file");
    Ship::from_config(&cfg).expect("ship")
}

/// The built-in strip theory of `ship` with the default Frank options.
pub fn strip_model(ship: &Ship) -> StripModel {
    StripModel::new(
        &ship.hull,
        ship.draught_m,
        ship.lcg_m,
        ship.kg_m,
        FrankOptions::default(),
    )
    .expect("strip model")
}

/// Prepare and execute a run file of the repository.
pub fn run_config(path: &str) -> (Prepared, Outcome) {
    let p = prepare(&repo(path)).expect("run file");
    let o = execute(&p);
    (p, o)
}

/// Write a run file into `dir` that uses the repository's RoPax, with the given body
/// (everything but the `ship` line), and prepare it.
pub fn prepare_inline(dir: &Path, body: &str) -> Prepared {
    let ship = repo("configs/ropax.toml");
    let text = format!("ship = \"{}\"\n{body}", ship.display());
    let path = dir.join("run.toml");
    std::fs::write(&path, text).expect("write run file");
    prepare(&path).expect("run file")
}
