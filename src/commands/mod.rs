//! The work behind each subcommand, callable from tests without a process.

pub mod hydrostatics;
pub mod kernels;
pub mod run;
pub mod simulate;

use crate::error::ConfigError;

/// A command's failure, split by the exit code it deserves.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CommandError {
    /// Bad input (exit code 2).
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// Anything else (exit code 1).
    #[error("{0}")]
    Runtime(String),
    /// Stopped on request (Ctrl-C or SIGTERM) with its finished work kept (exit code
    /// 130, the shell's for SIGINT).
    #[error("{0}")]
    Interrupted(String),
}
