//! Error types, one enum per layer. Every message names the file, the key and the
//! allowed range, on one line, so that a user can fix the input without reading code.

use std::path::PathBuf;

/// An input (configuration or data file) that cannot be used.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ConfigError {
    /// A file could not be read.
    #[error("{}: cannot read file: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// The TOML does not parse or does not match the schema (unknown key, wrong type).
    #[error("{}: {message}", path.display())]
    Parse {
        /// The file.
        path: PathBuf,
        /// What the parser said, including the key.
        message: String,
    },
    /// A value outside its allowed range.
    #[error("{}: key `{key}` = {value}: must be {allowed}", path.display())]
    OutOfRange {
        /// The file.
        path: PathBuf,
        /// The dotted key, e.g. `hull.draught_m`.
        key: String,
        /// The offending value as written.
        value: String,
        /// The allowed range in words, e.g. `in (0, 30] m`.
        allowed: String,
    },
    /// A data file (e.g. hull offsets) with a bad row.
    #[error("{}: line {line}, column `{column}` = {value}: must be {allowed}", path.display())]
    BadData {
        /// The data file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// The column name.
        column: String,
        /// The offending value.
        value: String,
        /// What is allowed.
        allowed: String,
    },
}

impl ConfigError {
    /// Shorthand for [`ConfigError::OutOfRange`].
    pub fn out_of_range(
        path: impl Into<PathBuf>,
        key: impl Into<String>,
        value: impl std::fmt::Display,
        allowed: impl Into<String>,
    ) -> Self {
        ConfigError::OutOfRange {
            path: path.into(),
            key: key.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}

/// A failure of the hydrostatic or equilibrium solvers.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum HydrostaticsError {
    /// The ship does not float at any draught within the hull (too heavy or too light).
    #[error("no floating position: {0}")]
    NoEquilibrium(String),
    /// An iterative solver did not converge.
    #[error("solver did not converge: {0}")]
    NotConverged(String),
}

/// A failure of the frequency-domain hydrodynamics (kernels, strip theory).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum HydroError {
    /// The retardation-kernel computation cannot proceed.
    #[error("retardation kernels: {0}")]
    Kernel(String),
    /// Strip theory cannot proceed.
    #[error("strip theory: {0}")]
    Strip(String),
}

/// A failure during a time-domain simulation. Such a run is recorded, not fatal to a batch.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SimError {
    /// The state became non-finite.
    #[error("simulation diverged at t = {t_s} s (non-finite state)")]
    Diverged {
        /// Time of the failure, s.
        t_s: f64,
    },
    /// The mass matrix is singular.
    #[error("mass matrix is singular")]
    SingularMassMatrix,
}

/// A failure writing output files.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OutputError {
    /// File-system error.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// Arrow or Parquet encoding error.
    #[error("{}: {message}", path.display())]
    Encode {
        /// The file.
        path: PathBuf,
        /// The encoder's message.
        message: String,
    },
}
