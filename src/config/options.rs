//! The model options a simulation or study file chooses by name: plain enums, no
//! physics, each read from its key by `from_key` (the name as written, `None` when the
//! key is absent: the default). They live here, below `forces`, so that `config`
//! depends on no force model; [`crate::forces::radiation`] and
//! [`crate::forces::seaway`] re-export them where their meaning is explained.

use super::check::Checker;
use crate::error::ConfigError;

/// How the memory force is evaluated in the stages of an RK4 step (key `memory_stages`;
/// the treatments are explained in [`crate::forces::radiation`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MemoryStages {
    /// (a) Frozen over the step at its value at t_n, from the history alone.
    Frozen,
    /// (b) The τ = 0 term follows each stage's velocity; the lags stay those of t_n.
    StageVelocity,
    /// (c) The τ = 0 term follows each stage's velocity; the lags are interpolated in
    /// time between t_n and t_{n+1} (second order; the default).
    #[default]
    Interpolated,
}

/// How the memory force is computed (key `memory_model`): the convolution of
/// [`crate::forces::radiation`], or the state-space approximation of
/// [`radiation_state_space`](crate::forces::radiation_state_space) (cost independent
/// of the memory length).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MemoryModel {
    /// The trapezoid convolution over the ring buffer (the default).
    #[default]
    Convolution,
    /// Sums of complex exponentials fitted to each kernel entry at start-up.
    StateSpace,
}

/// Which Froude–Krylov path a run uses (key `froude_krylov`;
/// [`crate::forces::froude_krylov`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FroudeKrylovPath {
    /// The fast sectional method (the default).
    #[default]
    Sectional,
    /// The exact panel integration (the reference; slow).
    Panel,
    /// Linear Froude–Krylov (the excitation table's, on the mean wetted hull) and
    /// linear hydrostatic restoring: the frequency-domain-consistent reference model,
    /// not the seed paper's ([`crate::forces::froude_krylov::linear`]).
    Linear,
}

/// The equations of motion's Coriolis–centripetal terms (key `equations_of_motion`;
/// [`crate::dynamics::mass_matrix`] gives both in full).
///
/// [`FullAddedMassCoriolis`](Self::FullAddedMassCoriolis) is not the default because it
/// is not the seed's model and because its rotational added-mass terms act on the
/// wave-frequency motions: with the infinite-frequency added masses it gives roll
/// moments of heave and pitch added mass (≈ (a₃₃ v² + a₅₅ r²) φ in a heeled turn, a
/// quarter of the roll restoring: the roll period in a steady turn 22.7 s against 19 s
/// straight), a parasitic roll moment at wave periods about twice the linear wave roll
/// excitation, difference-frequency roll forcing near ω_φ in irregular seas, and a
/// mean forward push in waves (issue 21). Fossen's unified model, where it comes from,
/// linearises C_A about the forward speed only.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum EquationsOfMotion {
    /// The seed's equations (5): the rigid-body Coriolis–centripetal terms in full
    /// (m ω × v and Euler's ω × I_g ω), and of the added masses only (m + a₂₂)(r v − q w)
    /// in surge and (m + a₁₁)(p w − r u) in sway (the default).
    #[default]
    Seed,
    /// Fossen's body-frame C_RB(ν) ν + C_A(ν) ν with the full constant added-mass
    /// matrix (Fossen 2011, eq. 6.43): kept for comparison, not the default (above).
    FullAddedMassCoriolis,
}

impl EquationsOfMotion {
    /// The key `equations_of_motion`: `"seed"` (the default) or
    /// `"full_added_mass_coriolis"`.
    ///
    /// # Errors
    /// [`ConfigError::OutOfRange`] for any other name.
    pub fn from_key(c: &Checker, name: Option<&str>) -> Result<Self, ConfigError> {
        match name {
            None | Some("seed") => Ok(Self::Seed),
            Some("full_added_mass_coriolis") => Ok(Self::FullAddedMassCoriolis),
            Some(other) => Err(c.error(
                "equations_of_motion",
                format!("\"{other}\""),
                "\"seed\" or \"full_added_mass_coriolis\"",
            )),
        }
    }
}

/// Which velocities the manoeuvring hull forces are evaluated on (key
/// `manoeuvring_velocity`; [`crate::forces::manoeuvring`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ManoeuvringVelocity {
    /// The total body velocities u, v, r, as the seed's Y_man = Y_v v + Y_r r.
    Total,
    /// Their low-frequency part: a causal second-order low-pass of u, v, r
    /// ([`crate::forces::manoeuvring::LowFrequencyVelocity`]); goes beyond the seed
    /// (the default).
    #[default]
    LowFrequency,
}

impl ManoeuvringVelocity {
    /// The key `manoeuvring_velocity`: `"low_frequency"` (the default) or `"total"`.
    ///
    /// # Errors
    /// [`ConfigError::OutOfRange`] for any other name.
    pub fn from_key(c: &Checker, name: Option<&str>) -> Result<Self, ConfigError> {
        match name {
            None | Some("low_frequency") => Ok(Self::LowFrequency),
            Some("total") => Ok(Self::Total),
            Some(other) => Err(c.error(
                "manoeuvring_velocity",
                format!("\"{other}\""),
                "\"low_frequency\" or \"total\"",
            )),
        }
    }
}

impl MemoryStages {
    /// The key `memory_stages`: `"interpolated"` (the default), `"stage_velocity"` or
    /// `"frozen"`.
    ///
    /// # Errors
    /// [`ConfigError::OutOfRange`] for any other name.
    pub fn from_key(c: &Checker, name: Option<&str>) -> Result<Self, ConfigError> {
        match name {
            None | Some("interpolated") => Ok(Self::Interpolated),
            Some("stage_velocity") => Ok(Self::StageVelocity),
            Some("frozen") => Ok(Self::Frozen),
            Some(other) => Err(c.error(
                "memory_stages",
                format!("\"{other}\""),
                "\"interpolated\", \"stage_velocity\" or \"frozen\"",
            )),
        }
    }
}

impl MemoryModel {
    /// The key `memory_model`: `"convolution"` (the default) or `"state_space"`.
    ///
    /// # Errors
    /// [`ConfigError::OutOfRange`] for any other name.
    pub fn from_key(c: &Checker, name: Option<&str>) -> Result<Self, ConfigError> {
        match name {
            None | Some("convolution") => Ok(Self::Convolution),
            Some("state_space") => Ok(Self::StateSpace),
            Some(other) => Err(c.error(
                "memory_model",
                format!("\"{other}\""),
                "\"convolution\" or \"state_space\"",
            )),
        }
    }
}

impl FroudeKrylovPath {
    /// The key `froude_krylov`: `"sectional"` (the default), `"panel"` or `"linear"`.
    ///
    /// # Errors
    /// [`ConfigError::OutOfRange`] for any other name.
    pub fn from_key(c: &Checker, name: Option<&str>) -> Result<Self, ConfigError> {
        match name {
            None | Some("sectional") => Ok(Self::Sectional),
            Some("panel") => Ok(Self::Panel),
            Some("linear") => Ok(Self::Linear),
            Some(other) => Err(c.error(
                "froude_krylov",
                format!("\"{other}\""),
                "\"sectional\", \"panel\" or \"linear\"",
            )),
        }
    }
}
