//! Gravity, buoyancy and the non-linear Froude–Krylov force in long-crested irregular
//! waves: the undisturbed pressure integrated over the instantaneous wetted hull under
//! the incident free surface, at the true position and attitude.
//!
//! ## The pressure
//! Earth frame X north, Y east, Z down, the calm surface at Z = 0. The waves
//! ([`WaveComponents`]) travel to the direction β (clockwise from north); with the
//! along-wave coordinate ξ = X cos β + Y sin β and the phase θ_j = ω_j t − k_j ξ + ε_j,
//! the linear elevation (positive up) is ζ(ξ, t) = Σ a_j cos θ_j. The pressure head
//! (pressure over ρg, m) is
//!
//! - below the mean level (Z ≥ 0): p/ρg = Z + Σ a_j e^{−k_j Z} cos θ_j (Airy, deep water);
//! - above it (Z < 0, in a crest), the hydrostatic extension p/ρg = Z + ζ(ξ, t),
//!
//! one formula: p/ρg = Z + Σ a_j e^{−k_j max(Z, 0)} cos θ_j. It is continuous at Z = 0,
//! zero exactly at the free surface Z = −ζ in a crest, and in a trough zero at the depth
//! Z* > 0 where Z* + Σ a_j e^{−k_j Z*} cos θ_j = 0 (slightly shallower than −ζ). Points
//! where p < 0 lie above the local surface and are dry: the pressure there is 0.
//!
//! ## The force
//! With the outward normal n of the hull surface S (body axes, at the CG),
//! F = −∫_S p⁺ n dS, M = −∫_S p⁺ (r × n) dS, p⁺ = max(p, 0), plus gravity m g d at
//! the CG, d the earth's down vertical in body axes ([`down_in_body`]). In calm water
//! this is [`HydrostaticForce`](super::hydrostatic::HydrostaticForce); in waves it adds
//! the undisturbed (Froude–Krylov) part of the wave force and every non-linearity of
//! the immersion: large heel, deck immersion, the change of waterplane in a crest or a
//! trough (parametric roll). The diffraction and radiation forces are elsewhere.
//!
//! Two paths share the [`WettedHull`] description of a ship and the [`WaveForce`]
//! interface:
//! - [`panel::PanelFroudeKrylov`], the reference: the hull surface lofted between the
//!   stations, cut into small panels, the pressure at Gauss points, the dry part cut off
//!   at the zero line of the pressure. Slow, converged by refinement.
//! - [`sectional::SectionalFroudeKrylov`], the default: per station, the section clipped
//!   by the zero line of a local linear pressure field, plus a linear correction
//!   tabulated per run (its module docs state the method and its assumptions). It costs
//!   a small multiple of one phasor per wave component per station.
//!
//! Beside them, not the paper's model: [`linear::LinearFroudeKrylov`], the linear
//! incident-pressure force of the excitation table on the mean hull with linear
//! hydrostatic restoring (key `froude_krylov = "linear"`), the frequency-domain-consistent
//! reference that separates the non-linearity of the two paths above.
//!
//! ## References
//! - J. Matusiak, "On certain types of ship response disclosed by the two-stage approach
//!   to ship dynamics", Archives of Civil and Mechanical Engineering VII (4), 2007,
//!   151–166; J. Matusiak, C. Stigler, "Ship motion in irregular waves during a turning
//!   circle manoeuvre" (the seed paper): the Laidyn model, non-linear Froude–Krylov and
//!   hydrostatic forces on the instantaneous hull.
//! - J. N. Newman, *Marine Hydrodynamics*, MIT Press 1977, §6.17 (the Froude–Krylov
//!   force), §6.16 (Airy waves, pressure).

pub mod linear;
pub mod panel;
pub mod sectional;

use nalgebra::Vector3;

use super::Force6;
use crate::error::WaveForceError;
use crate::frames::{down_in_body, rotation_body_to_earth};
use crate::hull::Hull;
use crate::state::State;
use crate::waves::realisation::WaveComponents;

/// A force model of gravity, buoyancy and Froude–Krylov force in waves, prepared per
/// ship; [`WaveForce::prepare_waves`] makes its per-run form of a wave realisation.
pub trait WaveForce {
    /// The per-run form of the waves (validated, with whatever the model tabulates).
    type Waves;

    /// Validate and prepare a realisation for this model (once per run).
    ///
    /// # Errors
    /// [`WaveForceError`] for a component with a non-finite or out-of-range value or
    /// arrays of different lengths.
    fn prepare_waves(&self, waves: &WaveComponents) -> Result<Self::Waves, WaveForceError>;

    /// Gravity + buoyancy + Froude–Krylov force at time `t_s` for the ship in `state`,
    /// body axes, about the CG.
    fn force(&self, state: &State, waves: &Self::Waves, t_s: f64) -> Force6 {
        self.force_scaled(state, waves, t_s, 1.0)
    }

    /// As [`WaveForce::force`] with every wave amplitude multiplied by `wave_scale`
    /// (the start-up ramp of a run: 0 is calm water, 1 the realisation as prepared).
    fn force_scaled(&self, state: &State, waves: &Self::Waves, t_s: f64, wave_scale: f64)
    -> Force6;
}

/// A validated wave realisation (the common per-run part of both paths).
#[derive(Clone, Debug, PartialEq)]
pub struct PreparedWaves {
    omega_rad_s: Vec<f64>,
    wavenumber_per_m: Vec<f64>,
    amplitude_m: Vec<f64>,
    phase_rad: Vec<f64>,
    cos_beta: f64,
    sin_beta: f64,
}

impl PreparedWaves {
    /// Check and copy a realisation: equal lengths, ω > 0, k > 0, a ≥ 0, finite phases
    /// and direction. Zero components is calm water.
    ///
    /// # Errors
    /// [`WaveForceError::LengthMismatch`], [`WaveForceError::BadComponent`],
    /// [`WaveForceError::OutOfRange`] (the direction).
    pub fn new(waves: &WaveComponents) -> Result<Self, WaveForceError> {
        let n = waves.omega_rad_s.len();
        for (field, len) in [
            ("wavenumber_per_m", waves.wavenumber_per_m.len()),
            ("amplitude_m", waves.amplitude_m.len()),
            ("phase_rad", waves.phase_rad.len()),
        ] {
            if len != n {
                return Err(WaveForceError::LengthMismatch {
                    field: field.into(),
                    found: len,
                    expected: n,
                });
            }
        }
        let check = |field: &str, values: &[f64], ok: fn(f64) -> bool, allowed: &str| match values
            .iter()
            .position(|&v| !ok(v))
        {
            Some(index) => Err(WaveForceError::BadComponent {
                index,
                field: field.into(),
                value: values[index],
                allowed: allowed.into(),
            }),
            None => Ok(()),
        };
        let positive = |v: f64| v.is_finite() && v > 0.0;
        check(
            "omega_rad_s",
            &waves.omega_rad_s,
            positive,
            "finite and > 0",
        )?;
        check(
            "wavenumber_per_m",
            &waves.wavenumber_per_m,
            positive,
            "finite and > 0",
        )?;
        check(
            "amplitude_m",
            &waves.amplitude_m,
            |v| v.is_finite() && v >= 0.0,
            "finite and ≥ 0",
        )?;
        check("phase_rad", &waves.phase_rad, f64::is_finite, "finite")?;
        if !waves.direction_rad.is_finite() {
            return Err(WaveForceError::OutOfRange {
                key: "direction_rad".into(),
                value: waves.direction_rad.to_string(),
                allowed: "finite".into(),
            });
        }
        let (sin_beta, cos_beta) = waves.direction_rad.sin_cos();
        Ok(Self {
            omega_rad_s: waves.omega_rad_s.clone(),
            wavenumber_per_m: waves.wavenumber_per_m.clone(),
            amplitude_m: waves.amplitude_m.clone(),
            phase_rad: waves.phase_rad.clone(),
            cos_beta,
            sin_beta,
        })
    }

    /// Number of components.
    #[must_use]
    pub fn len(&self) -> usize {
        self.omega_rad_s.len()
    }

    /// True for calm water (no components).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.omega_rad_s.is_empty()
    }

    /// The along-wave coordinate ξ = X cos β + Y sin β of an earth point, m.
    #[must_use]
    pub fn along_wave_m(&self, x_earth_m: f64, y_earth_m: f64) -> f64 {
        x_earth_m * self.cos_beta + y_earth_m * self.sin_beta
    }

    /// The horizontal unit vector of the wave direction, (cos β, sin β, 0) in earth
    /// axes, expressed in body axes for the attitude of `state`: h = Rᵀ (cos β, sin β, 0).
    #[must_use]
    pub fn direction_in_body(&self, state: &State) -> Vector3<f64> {
        let r = rotation_body_to_earth(state.eta[3], state.eta[4], state.eta[5]);
        r.transpose() * Vector3::new(self.cos_beta, self.sin_beta, 0.0)
    }

    /// Linear elevation ζ, m (up positive), at along-wave coordinate `xi_m`.
    #[must_use]
    pub fn elevation_m(&self, xi_m: f64, t_s: f64) -> f64 {
        let mut zeta = 0.0;
        for j in 0..self.len() {
            let theta =
                self.omega_rad_s[j] * t_s - self.wavenumber_per_m[j] * xi_m + self.phase_rad[j];
            zeta += self.amplitude_m[j] * theta.cos();
        }
        zeta
    }

    /// Pressure head p/(ρg), m, at along-wave coordinate `xi_m` and depth `z_earth_m`
    /// (module docs); negative above the local surface.
    #[must_use]
    pub fn pressure_head_m(&self, xi_m: f64, z_earth_m: f64, t_s: f64) -> f64 {
        self.scaled_pressure_head_m(xi_m, z_earth_m, t_s, 1.0)
    }

    /// [`PreparedWaves::pressure_head_m`] with the amplitudes multiplied by
    /// `wave_scale`.
    #[must_use]
    pub fn scaled_pressure_head_m(
        &self,
        xi_m: f64,
        z_earth_m: f64,
        t_s: f64,
        wave_scale: f64,
    ) -> f64 {
        let mut dynamic = 0.0;
        if z_earth_m > 0.0 {
            for j in 0..self.len() {
                let k = self.wavenumber_per_m[j];
                let theta = self.omega_rad_s[j] * t_s - k * xi_m + self.phase_rad[j];
                dynamic += self.amplitude_m[j] * (-k * z_earth_m).exp() * theta.cos();
            }
        } else {
            dynamic = self.elevation_m(xi_m, t_s);
        }
        z_earth_m + wave_scale * dynamic
    }

    /// Σ a_j min(2, k_j L), m: a bound on how much the dynamic head can change between
    /// two points a distance `length_m` apart (each term's gradient is at most a_j k_j,
    /// its range 2 a_j).
    #[must_use]
    pub fn head_change_bound_m(&self, length_m: f64) -> f64 {
        self.amplitude_m
            .iter()
            .zip(&self.wavenumber_per_m)
            .map(|(a, k)| a * (k * length_m).min(2.0))
            .sum()
    }

    pub(crate) fn cos_beta(&self) -> f64 {
        self.cos_beta
    }
    pub(crate) fn sin_beta(&self) -> f64 {
        self.sin_beta
    }
    pub(crate) fn omega_rad_s(&self) -> &[f64] {
        &self.omega_rad_s
    }
    pub(crate) fn wavenumber_per_m(&self) -> &[f64] {
        &self.wavenumber_per_m
    }
    pub(crate) fn amplitude_m(&self) -> &[f64] {
        &self.amplitude_m
    }
    pub(crate) fn phase_rad(&self) -> &[f64] {
        &self.phase_rad
    }
}

/// The earth position of the body frame needed by the pressure: the along-wave
/// coordinate and depth of the CG and the body components of the along-wave and down
/// directions, so that a body point r lies at ξ = ξ_G + h·r, Z = Z_G + d·r.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    /// Along-wave coordinate of the CG, m.
    pub xi_g_m: f64,
    /// Depth of the CG (earth Z), m.
    pub z_g_m: f64,
    /// Unit vector of the wave direction in body axes.
    pub along_wave_body: Vector3<f64>,
    /// Unit vector of the earth's down vertical in body axes.
    pub down_body: Vector3<f64>,
}

impl Placement {
    /// For the ship in `state` and the waves' direction.
    #[must_use]
    pub fn new(state: &State, waves: &PreparedWaves) -> Self {
        Self {
            xi_g_m: waves.along_wave_m(state.eta[0], state.eta[1]),
            z_g_m: state.eta[2],
            along_wave_body: waves.direction_in_body(state),
            down_body: down_in_body(state.eta[3], state.eta[4]),
        }
    }

    /// (ξ, Z) of the body point `r_body_m`, m.
    #[inline]
    #[must_use]
    pub fn earth_xi_z(&self, r_body_m: &Vector3<f64>) -> (f64, f64) {
        (
            self.xi_g_m + self.along_wave_body.dot(r_body_m),
            self.z_g_m + self.down_body.dot(r_body_m),
        )
    }
}

/// A calm-water floating position of the CG.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CalmPosition {
    /// Earth Z of the CG (down positive; negative when G is above the water), m.
    pub z_g_m: f64,
    /// Trim (pitch, bow up positive), rad.
    pub pitch_rad: f64,
}

/// The ship as both wave-force paths need it: the closed sections, the CG, the mass,
/// the water and the calm-water floating position (about which the sectional path
/// linearises its correction).
#[derive(Clone, Debug)]
pub struct WettedHull {
    hull: Hull,
    lcg_m: f64,
    kg_m: f64,
    mass_kg: f64,
    rho_kg_m3: f64,
    g_m_s2: f64,
    equilibrium_z_g_m: f64,
    equilibrium_pitch_rad: f64,
}

impl WettedHull {
    /// From the hull, the CG (LCG from the AP, KG above the baseline), the mass, the
    /// water density, gravity, and the calm-water equilibrium.
    ///
    /// # Errors
    /// [`WaveForceError::OutOfRange`] for a non-finite value, a mass, density or
    /// gravity ≤ 0, or a trim beyond ±0.3 rad.
    pub fn new(
        hull: &Hull,
        lcg_m: f64,
        kg_m: f64,
        mass_kg: f64,
        rho_kg_m3: f64,
        g_m_s2: f64,
        equilibrium: CalmPosition,
    ) -> Result<Self, WaveForceError> {
        let CalmPosition {
            z_g_m: equilibrium_z_g_m,
            pitch_rad: equilibrium_pitch_rad,
        } = equilibrium;
        let bad = |key: &str, v: f64, allowed: &str| WaveForceError::OutOfRange {
            key: key.into(),
            value: v.to_string(),
            allowed: allowed.into(),
        };
        for (key, v) in [
            ("lcg_m", lcg_m),
            ("kg_m", kg_m),
            ("equilibrium_z_g_m", equilibrium_z_g_m),
        ] {
            if !v.is_finite() {
                return Err(bad(key, v, "finite"));
            }
        }
        for (key, v) in [
            ("mass_kg", mass_kg),
            ("rho_kg_m3", rho_kg_m3),
            ("g_m_s2", g_m_s2),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(key, v, "finite and > 0"));
            }
        }
        if equilibrium_pitch_rad.is_nan() || equilibrium_pitch_rad.abs() > 0.3 {
            return Err(bad(
                "equilibrium_pitch_rad",
                equilibrium_pitch_rad,
                "within ±0.3 rad",
            ));
        }
        Ok(Self {
            hull: hull.clone(),
            lcg_m,
            kg_m,
            mass_kg,
            rho_kg_m3,
            g_m_s2,
            equilibrium_z_g_m,
            equilibrium_pitch_rad,
        })
    }

    /// The hull.
    #[must_use]
    pub fn hull(&self) -> &Hull {
        &self.hull
    }

    /// A hull point (x from the AP, y starboard, z above the baseline) in body
    /// coordinates: (x − LCG, y, KG − z), m.
    #[must_use]
    pub fn to_body_m(&self, x_ap_m: f64, y_m: f64, z_bl_m: f64) -> Vector3<f64> {
        Vector3::new(x_ap_m - self.lcg_m, y_m, self.kg_m - z_bl_m)
    }

    /// LCG from the AP, m.
    #[must_use]
    pub fn lcg_m(&self) -> f64 {
        self.lcg_m
    }

    /// KG above the baseline, m.
    #[must_use]
    pub fn kg_m(&self) -> f64 {
        self.kg_m
    }

    /// Mass, kg.
    #[must_use]
    pub fn mass_kg(&self) -> f64 {
        self.mass_kg
    }

    /// ρ g, N/m³.
    #[must_use]
    pub fn rho_g_n_m3(&self) -> f64 {
        self.rho_kg_m3 * self.g_m_s2
    }

    /// Water density, kg/m³.
    #[must_use]
    pub fn rho_kg_m3(&self) -> f64 {
        self.rho_kg_m3
    }

    /// Gravity, m/s².
    #[must_use]
    pub fn g_m_s2(&self) -> f64 {
        self.g_m_s2
    }

    /// The calm-water equilibrium: CG depth (earth Z, m) and trim (rad).
    #[must_use]
    pub fn equilibrium(&self) -> (f64, f64) {
        (self.equilibrium_z_g_m, self.equilibrium_pitch_rad)
    }

    /// The state at rest in the calm-water equilibrium, heading `yaw_rad`, at the
    /// earth origin.
    #[must_use]
    pub fn equilibrium_state(&self, yaw_rad: f64) -> State {
        let mut s = State::default();
        s.eta[2] = self.equilibrium_z_g_m;
        s.eta[4] = self.equilibrium_pitch_rad;
        s.eta[5] = yaw_rad;
        s
    }

    /// Gravity m g d on the ship, body axes, at the CG.
    #[must_use]
    pub fn gravity(&self, down_body: &Vector3<f64>) -> Force6 {
        Force6 {
            force_n: self.mass_kg * self.g_m_s2 * down_body,
            moment_n_m: Vector3::zeros(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one() -> WaveComponents {
        WaveComponents {
            omega_rad_s: vec![0.8, 1.0],
            wavenumber_per_m: vec![0.8 * 0.8 / 9.81, 1.0 / 9.81],
            amplitude_m: vec![1.0, 0.5],
            phase_rad: vec![0.0, 1.0],
            direction_rad: 0.4,
        }
    }

    #[test]
    fn inv_prepared_waves_refuse_bad_components() {
        assert!(PreparedWaves::new(&one()).is_ok());
        assert!(
            PreparedWaves::new(&WaveComponents::calm())
                .unwrap()
                .is_empty()
        );
        let mut w = one();
        w.phase_rad.pop();
        assert_eq!(
            PreparedWaves::new(&w).unwrap_err().to_string(),
            "wave components: `phase_rad` has 1 entries, `omega_rad_s` has 2"
        );
        let mut w = one();
        w.amplitude_m[1] = -0.1;
        assert_eq!(
            PreparedWaves::new(&w).unwrap_err().to_string(),
            "wave component 1: `amplitude_m` = -0.1: must be finite and ≥ 0"
        );
        let mut w = one();
        w.wavenumber_per_m[0] = 0.0;
        assert!(PreparedWaves::new(&w).is_err());
        let mut w = one();
        w.omega_rad_s[0] = f64::NAN;
        assert!(PreparedWaves::new(&w).is_err());
        let mut w = one();
        w.phase_rad[0] = f64::INFINITY;
        assert!(PreparedWaves::new(&w).is_err());
        let mut w = one();
        w.direction_rad = f64::NAN;
        assert_eq!(
            PreparedWaves::new(&w).unwrap_err().to_string(),
            "`direction_rad` = NaN: must be finite"
        );
    }

    /// The head: hydrostatic below calm water, Z + ζ above the mean level (zero at the
    /// surface of a crest), and the Airy decay below.
    #[test]
    fn val_pressure_head_is_airy_with_hydrostatic_extension() {
        let w = PreparedWaves::new(&WaveComponents {
            omega_rad_s: vec![1.0],
            wavenumber_per_m: vec![0.1],
            amplitude_m: vec![2.0],
            phase_rad: vec![0.0],
            direction_rad: 0.0,
        })
        .unwrap();
        // A crest at ξ = 0, t = 0: ζ = 2.
        assert!((w.elevation_m(0.0, 0.0) - 2.0).abs() < 1e-12);
        assert!(w.pressure_head_m(0.0, -2.0, 0.0).abs() < 1e-12);
        assert!((w.pressure_head_m(0.0, -1.0, 0.0) - 1.0).abs() < 1e-12);
        let z: f64 = 5.0;
        assert!((w.pressure_head_m(0.0, z, 0.0) - (z + 2.0 * (-0.5f64).exp())).abs() < 1e-12);
        // A trough: p < 0 just above the calm level, the point is dry.
        let t = std::f64::consts::PI;
        assert!(w.pressure_head_m(0.0, 0.5, t) < 0.0);
        let wet = WettedHull::new(
            &crate::hull::hydrostatics::test_support::box_hull(10.0, 4.0, 3.0, 3),
            5.0,
            2.0,
            1000.0,
            1025.0,
            9.81,
            CalmPosition {
                z_g_m: 0.0,
                pitch_rad: 0.5,
            },
        );
        assert_eq!(
            wet.unwrap_err().to_string(),
            "`equilibrium_pitch_rad` = 0.5: must be within ±0.3 rad"
        );
    }
}
