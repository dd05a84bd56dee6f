//! Linear wave diffraction force in the time domain, from the frequency-domain transfer
//! functions at each component's frequency and the instantaneous relative heading.
//!
//! With the incident elevation at the CG of component j
//! ζ_j(t) = Re[c_j(t)], c_j(t) = a_j e^{i(ω_j t − k_j (X_G cos β + Y_G sin β) + ε_j)}
//! (earth frame, [`crate::waves::realisation`]), the diffraction force is
//!
//! F_D(t) = Σ_j Re[X_D(ω_j, μ(t)) c_j(t)],  μ(t) = β − ψ(t),
//!
//! body axes, about the CG, N and N·m. X_D is the diffraction force per unit amplitude
//! relative to the elevation at the CG ([`crate::hydro::coefficients`]); at forward speed
//! it already holds the encounter-frequency dependence (the data are computed at the
//! run's speed), and the ship's own motion X_G(t), Y_G(t) in c_j turns ω_j into the
//! encounter frequency of the time series. X_D is interpolated linearly in ω once per
//! run (per component), and linearly in μ at every evaluation, wrapping at 360°. Data
//! that cover one side of the ship only (0° ≤ μ ≤ 180°, as from Veres, or μ = 0° and
//! 180° ≤ μ < 360°, as WAMIT's β = 0…180°) are mirrored to the other side (sway, roll and
//! yaw change sign: the ship is symmetric; [`ExcitationForces::around_the_circle`]); data
//! on both sides are used as they are. Outside the data's frequency band the force is held at
//! the lowest frequency's value below (long waves: diffraction vanishes there anyway) and
//! taken as zero above (short waves do not reach the hull's depth).
//!
//! ## At the speed the ship makes
//! X_D depends on the forward speed U (the encounter frequency of the radiation
//! potentials and the U/(iω_e) terms of pitch and yaw, [`crate::hydro::strip_excitation`]).
//! A table of several speeds U₀ < U₁ < … ([`ExcitationBySpeed`]) is interpolated
//! linearly in the instantaneous forward speed u(t) (body surge velocity) at every
//! evaluation, held at the end speeds outside the grid:
//!
//! X_D(ω_j, μ, u) = (1 − w) X_D(ω_j, μ, U_k) + w X_D(ω_j, μ, U_{k+1}),
//! w = (u − U_k)/(U_{k+1} − U_k),
//!
//! so that at a tabulated speed (w = 0) the force is that of the table alone, to the
//! bit ([`DiffractionForce::force_at`]). A table of one speed gives the force at that
//! speed whatever u.
//!
//! The Froude–Krylov part is not used here: the engine integrates the incident pressure
//! non-linearly (the Froude–Krylov force model). A data set that gives only the total force
//! is refused, since the diffraction part cannot be separated from it.

use rustfft::num_complex::Complex64;

use crate::hydro::coefficients::ExcitationForces;
use crate::hydro::rao::GridBracket;
use crate::trig::{Arith, Plain, REDUCTION_LIMIT_RAD, Reference};
use crate::waves::realisation::WaveComponents;

/// What is wrong with the excitation data for the diffraction force.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum DiffractionError {
    /// The data have no Froude–Krylov split.
    #[error(
        "the excitation data give only the total force; the diffraction part needs the \
         Froude–Krylov part beside it (WAMIT: a .3fk file; or use the built-in strip theory)"
    )]
    NoSplit,
    /// Empty frequency or heading lists.
    #[error("the excitation data have no frequencies or no headings")]
    Empty,
    /// The tables of several speeds do not fit together.
    #[error("excitation tables by speed: {0}")]
    Speeds(String),
}

/// Excitation tables at several forward speeds, increasing, on one grid of headings
/// (the diffraction force interpolates between them at the instantaneous speed).
#[derive(Clone, Debug, PartialEq)]
pub struct ExcitationBySpeed {
    tables: Vec<ExcitationForces>,
}

impl ExcitationBySpeed {
    /// The tables `tables`, sorted by their speed.
    ///
    /// # Errors
    /// [`DiffractionError::Speeds`] when there is none, two share a speed, a speed is
    /// not finite, or their headings (around the circle) differ;
    /// [`DiffractionError::NoSplit`] when one has no Froude–Krylov split.
    pub fn new(mut tables: Vec<ExcitationForces>) -> Result<Self, DiffractionError> {
        if tables.is_empty() {
            return Err(DiffractionError::Speeds("no table".to_string()));
        }
        if tables.iter().any(|t| t.froude_krylov.is_none()) {
            return Err(DiffractionError::NoSplit);
        }
        if tables.iter().any(|t| !t.speed_m_s.is_finite()) {
            return Err(DiffractionError::Speeds(
                "a speed is not finite".to_string(),
            ));
        }
        tables.sort_by(|a, b| a.speed_m_s.total_cmp(&b.speed_m_s));
        if tables
            .windows(2)
            .any(|w| w[0].speed_m_s.total_cmp(&w[1].speed_m_s).is_eq())
        {
            return Err(DiffractionError::Speeds(
                "two tables at one speed".to_string(),
            ));
        }
        let headings = tables[0].around_the_circle().heading_rad.clone();
        if tables
            .iter()
            .any(|t| t.around_the_circle().heading_rad != headings)
        {
            return Err(DiffractionError::Speeds(
                "the tables have different headings".to_string(),
            ));
        }
        Ok(Self { tables })
    }

    /// The speeds of the tables, m/s, increasing.
    pub fn speeds_m_s(&self) -> impl Iterator<Item = f64> + '_ {
        self.tables.iter().map(|t| t.speed_m_s)
    }

    /// The tables, by increasing speed.
    #[must_use]
    pub fn tables(&self) -> &[ExcitationForces] {
        &self.tables
    }
}

/// The diffraction force of one run: the transfer functions of its wave components,
/// tabulated over heading and forward speed.
#[derive(Clone, Debug)]
pub struct DiffractionForce {
    /// Relative headings of the table, rad, increasing in [0, 2π).
    headings_rad: Vec<f64>,
    /// Forward speeds of the table, m/s, increasing (one or more).
    speeds_m_s: Vec<f64>,
    /// `table[(speed * headings + heading) * components + component]`: X_D per unit
    /// amplitude, 6 DOFs (heading-major within a speed, so that the columns an
    /// evaluation interpolates between are contiguous runs over the components).
    table: Vec<[Complex64; 6]>,
    omega_rad_s: Vec<f64>,
    wavenumber_per_m: Vec<f64>,
    amplitude_m: Vec<f64>,
    phase_rad: Vec<f64>,
    direction_rad: f64,
    /// The largest ω, k and |ε|: a bound on the phases (the fast `sin_cos` is exact to
    /// [`REDUCTION_LIMIT_RAD`]).
    largest: [f64; 3],
}

impl DiffractionForce {
    /// Tabulate the diffraction transfer functions of `excitation` for the components of
    /// `waves`.
    ///
    /// # Errors
    /// [`DiffractionError`] when the data have no Froude–Krylov split or are empty.
    pub fn new(
        excitation: &ExcitationForces,
        waves: &WaveComponents,
    ) -> Result<Self, DiffractionError> {
        let mut table = Vec::new();
        let headings_rad = tabulate(excitation, waves, &mut table)?;
        Ok(Self::of_table(
            headings_rad,
            vec![excitation.speed_m_s],
            table,
            waves,
        ))
    }

    /// Tabulate the diffraction transfer functions of the tables of `by_speed` for the
    /// components of `waves`, to be interpolated at the instantaneous speed.
    ///
    /// # Errors
    /// [`DiffractionError`] when a table has no Froude–Krylov split or is empty.
    pub fn at_speeds(
        by_speed: &ExcitationBySpeed,
        waves: &WaveComponents,
    ) -> Result<Self, DiffractionError> {
        let mut table = Vec::new();
        let mut headings_rad = Vec::new();
        for excitation in by_speed.tables() {
            headings_rad = tabulate(excitation, waves, &mut table)?;
        }
        Ok(Self::of_table(
            headings_rad,
            by_speed.speeds_m_s().collect(),
            table,
            waves,
        ))
    }

    fn of_table(
        headings_rad: Vec<f64>,
        speeds_m_s: Vec<f64>,
        table: Vec<[Complex64; 6]>,
        waves: &WaveComponents,
    ) -> Self {
        Self {
            headings_rad,
            speeds_m_s,
            table,
            omega_rad_s: waves.omega_rad_s.clone(),
            wavenumber_per_m: waves.wavenumber_per_m.clone(),
            amplitude_m: waves.amplitude_m.clone(),
            phase_rad: waves.phase_rad.clone(),
            direction_rad: waves.direction_rad,
            largest: [
                &waves.omega_rad_s,
                &waves.wavenumber_per_m,
                &waves.phase_rad,
            ]
            .map(|v| v.iter().fold(0.0f64, |m, x| m.max(x.abs()))),
        }
    }

    /// The forward speeds of the table, m/s, increasing.
    #[must_use]
    pub fn speeds_m_s(&self) -> &[f64] {
        &self.speeds_m_s
    }

    /// The diffraction force at the lowest speed of the table (the only one of a table
    /// built by [`DiffractionForce::new`]): [`DiffractionForce::force_at`].
    #[must_use]
    pub fn force(&self, x_m: f64, y_m: f64, yaw_rad: f64, t_s: f64) -> [f64; 6] {
        self.force_at(x_m, y_m, yaw_rad, self.speeds_m_s[0], t_s)
    }

    /// The diffraction force at time `t_s` on a ship with its CG at earth (X, Y) =
    /// (`x_m`, `y_m`), heading `yaw_rad` and forward speed `speed_m_s` (the body surge
    /// velocity u): body axes, about the CG, `[F; 6]` in N and N·m, the table
    /// interpolated linearly in the speed and held at its end speeds outside them (module
    /// documentation). Allocation-free.
    #[must_use]
    pub fn force_at(&self, x_m: f64, y_m: f64, yaw_rad: f64, speed_m_s: f64, t_s: f64) -> [f64; 6] {
        let Ok(bracket) = GridBracket::heading(&self.headings_rad, self.direction_rad - yaw_rad)
        else {
            // Only a non-finite heading fails: a diverged state.
            return [f64::NAN; 6];
        };
        let (lo, hi, frac) = (bracket.lower(), bracket.upper(), bracket.upper_weight());
        let (sb, cb) = self.direction_rad.sin_cos();
        let travel = x_m * cb + y_m * sb;
        let mut out = [0.0; 6];
        let [omega_max, k_max, phase_max] = self.largest;
        let polynomial =
            omega_max * t_s.abs() + k_max * travel.abs() + phase_max <= REDUCTION_LIMIT_RAD;
        let n = self.omega_rad_s.len();
        let (speed, speed_weight) = self.speed_bracket(speed_m_s);
        let columns = n * self.headings_rad.len();
        let block = |k: usize| &self.table[k * columns..(k + 1) * columns];
        let this = block(speed);
        let (lower, upper) = (&this[lo * n..(lo + 1) * n], &this[hi * n..(hi + 1) * n]);
        if speed_weight > 0.0 {
            let next = block(speed + 1);
            let (next_lower, next_upper) =
                (&next[lo * n..(lo + 1) * n], &next[hi * n..(hi + 1) * n]);
            for j in 0..n {
                let c = self.component_phasor(j, t_s, travel, polynomial);
                let (a, b, p, q) = (&lower[j], &upper[j], &next_lower[j], &next_upper[j]);
                for d in 0..6 {
                    let x = (a[d] * (1.0 - frac) + b[d] * frac) * (1.0 - speed_weight)
                        + (p[d] * (1.0 - frac) + q[d] * frac) * speed_weight;
                    out[d] += x.re * c.re - x.im * c.im;
                }
            }
            return out;
        }
        for j in 0..n {
            let c = self.component_phasor(j, t_s, travel, polynomial);
            let (a, b) = (&lower[j], &upper[j]);
            for d in 0..6 {
                let x = a[d] * (1.0 - frac) + b[d] * frac;
                out[d] += x.re * c.re - x.im * c.im;
            }
        }
        out
    }

    /// Component j's complex amplitude a_j e^{i(ω_j t − k_j ξ + ε_j)} at time `t_s` and
    /// travel ξ = `travel_m` of the CG along the wave direction (m); the polynomial sin/cos
    /// where `polynomial` (the phase is within its reduction range), the reference one
    /// otherwise.
    #[inline(always)]
    fn component_phasor(&self, j: usize, t_s: f64, travel_m: f64, polynomial: bool) -> Complex64 {
        let theta =
            self.omega_rad_s[j] * t_s - self.wavenumber_per_m[j] * travel_m + self.phase_rad[j];
        let (sin, cos) = if polynomial {
            Plain::sin_cos(theta)
        } else {
            Reference::sin_cos(theta)
        };
        let a = self.amplitude_m[j];
        Complex64::new(a * cos, a * sin)
    }

    /// The speed block k and the weight w of block k + 1 at `speed_m_s`: w = 0 at a
    /// tabulated speed and outside the table (held at its ends), k + 1 a block when
    /// w > 0. A non-finite speed takes the lowest block.
    fn speed_bracket(&self, speed_m_s: f64) -> (usize, f64) {
        let speeds = &self.speeds_m_s;
        let above = speeds.partition_point(|&s| s <= speed_m_s);
        if above == 0 || !speed_m_s.is_finite() {
            return (0, 0.0);
        }
        if above == speeds.len() {
            return (above - 1, 0.0);
        }
        let k = above - 1;
        (k, (speed_m_s - speeds[k]) / (speeds[k + 1] - speeds[k]))
    }
}

/// Append the diffraction transfer functions of `excitation` at the components of
/// `waves` to `table`, heading-major (module documentation); the headings of the
/// table, rad, in [0, 2π).
fn tabulate(
    excitation: &ExcitationForces,
    waves: &WaveComponents,
    table: &mut Vec<[Complex64; 6]>,
) -> Result<Vec<f64>, DiffractionError> {
    if excitation.froude_krylov.is_none() {
        return Err(DiffractionError::NoSplit);
    }
    let (omega, headings) = (&excitation.omega_rad_s, &excitation.heading_rad);
    if omega.is_empty() || headings.is_empty() {
        return Err(DiffractionError::Empty);
    }
    // Headings in [0, 2π), sorted, with the other side mirrored when the data cover
    // one side only.
    let excitation = excitation.around_the_circle();
    let headings_rad = excitation.heading_rad.clone();
    let value = |i: usize, column: usize| -> [Complex64; 6] { excitation.diffraction[i][column] };
    table.reserve(waves.omega_rad_s.len() * headings_rad.len());
    let last = omega.len() - 1;
    for column in 0..headings_rad.len() {
        for &w in &waves.omega_rad_s {
            let x = if w > omega[last] {
                [Complex64::new(0.0, 0.0); 6]
            } else {
                let b = GridBracket::frequency(omega, w.max(omega[0]))
                    .map_err(|_| DiffractionError::Empty)?;
                let t = b.upper_weight();
                let (lo, hi) = (value(b.lower(), column), value(b.upper(), column));
                std::array::from_fn(|d| lo[d] * (1.0 - t) + hi[d] * t)
            };
            table.push(x);
        }
    }
    Ok(headings_rad)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn excitation(headings_deg: &[f64]) -> ExcitationForces {
        let omega = vec![0.5, 1.0, 1.5];
        // X_D(ω, μ) = (1 + ω) (cos μ + i sin μ) in every DOF, so that linear
        // interpolation in μ between close columns is checkable.
        let row = |w: f64| -> Vec<[Complex64; 6]> {
            headings_deg
                .iter()
                .map(|&h| [Complex64::from_polar(1.0 + w, h.to_radians()); 6])
                .collect()
        };
        ExcitationForces {
            speed_m_s: 0.0,
            omega_rad_s: omega.clone(),
            heading_rad: headings_deg.iter().map(|h| h.to_radians()).collect(),
            froude_krylov: Some(omega.iter().map(|&w| row(w)).collect()),
            diffraction: omega.iter().map(|&w| row(w)).collect(),
        }
    }

    fn one_wave(omega: f64, direction: f64) -> WaveComponents {
        WaveComponents {
            omega_rad_s: vec![omega],
            wavenumber_per_m: vec![omega * omega / 9.81],
            amplitude_m: vec![1.0],
            phase_rad: vec![0.0],
            direction_rad: direction,
        }
    }

    /// A single unit wave at a tabulated heading gives Re[X e^{iθ}] exactly, with the
    /// phase of the elevation at the CG.
    #[test]
    fn inv_single_component_is_the_transfer_function() {
        let headings: Vec<f64> = (0..24).map(|i| 15.0 * f64::from(i)).collect();
        let exc = excitation(&headings);
        let waves = one_wave(1.0, 0.5);
        let d = DiffractionForce::new(&exc, &waves).unwrap();
        // Ship heading such that μ = 30°: ψ = β − 30°.
        let psi = 0.5 - 30f64.to_radians();
        let (x, y, t) = (12.0, -7.0, 3.3);
        let f = d.force(x, y, psi, t);
        let k = 1.0 / 9.81;
        let theta = t - k * (x * 0.5f64.cos() + y * 0.5f64.sin());
        let want =
            (Complex64::from_polar(2.0, 30f64.to_radians()) * Complex64::from_polar(1.0, theta)).re;
        for v in f {
            assert!((v - want).abs() < 1e-12, "{v} vs {want}");
        }
    }

    /// Starboard-only data are mirrored: at μ = −60° sway, roll and yaw change sign
    /// against μ = +60°, the others keep theirs.
    #[test]
    fn inv_port_side_mirrors_starboard_data() {
        let headings: Vec<f64> = (0..=12).map(|i| 15.0 * f64::from(i)).collect();
        let exc = excitation(&headings);
        let waves = one_wave(1.0, 0.0);
        let d = DiffractionForce::new(&exc, &waves).unwrap();
        let plus = d.force(0.0, 0.0, -60f64.to_radians(), 0.7);
        let minus = d.force(0.0, 0.0, 60f64.to_radians(), 0.7);
        for dof in 0..6 {
            let sign = if dof % 2 == 1 { -1.0 } else { 1.0 };
            assert!((minus[dof] - sign * plus[dof]).abs() < 1e-12);
        }
    }

    /// Data for waves from starboard only (WAMIT's β = 0…180° are μ = 0° and
    /// 180°…360°) are mirrored too: at μ = +60° (no data) sway, roll and yaw are those of
    /// μ = −60° with the sign changed, the others the same, rather than a blend of the
    /// following- and head-sea columns.
    #[test]
    fn inv_starboard_side_data_are_mirrored_to_port() {
        let headings: Vec<f64> = (0..=12).map(|i| -15.0 * f64::from(i)).collect();
        let exc = excitation(&headings);
        let waves = one_wave(1.0, 0.0);
        let d = DiffractionForce::new(&exc, &waves).unwrap();
        for mu_deg in [60.0, 97.5, 165.0] {
            let mu = f64::to_radians(mu_deg);
            let (port, starboard) = (d.force(0.0, 0.0, -mu, 0.7), d.force(0.0, 0.0, mu, 0.7));
            for dof in 0..6 {
                let sign = if dof % 2 == 1 { -1.0 } else { 1.0 };
                assert!(
                    (port[dof] - sign * starboard[dof]).abs() < 1e-12,
                    "μ {mu_deg}° dof {dof}: {} vs {}",
                    port[dof],
                    starboard[dof]
                );
            }
        }
    }

    /// Interpolation across 360°: halfway between 345° and 0° the table value is the
    /// mean of the two columns.
    #[test]
    fn inv_heading_interpolation_wraps() {
        let headings: Vec<f64> = (0..24).map(|i| 15.0 * f64::from(i)).collect();
        let exc = excitation(&headings);
        let waves = one_wave(0.5, 0.0);
        let d = DiffractionForce::new(&exc, &waves).unwrap();
        let psi = 7.5f64.to_radians(); // μ = −7.5° = 352.5°
        let f = d.force(0.0, 0.0, psi, 0.0);
        let mean = (Complex64::from_polar(1.5, 345f64.to_radians())
            + Complex64::from_polar(1.5, 0.0))
            * 0.5;
        assert!((f[0] - mean.re).abs() < 1e-12);
    }

    /// Total-only data are refused.
    #[test]
    fn err_total_without_split_is_refused() {
        let mut exc = excitation(&[0.0, 90.0, 180.0]);
        exc.froude_krylov = None;
        assert_eq!(
            DiffractionForce::new(&exc, &one_wave(1.0, 0.0)).unwrap_err(),
            DiffractionError::NoSplit
        );
    }
}
