//! The frequency-domain linear response of the ship in long-crested irregular waves:
//! the response spectra of sway, heave, roll … over the encounter frequency, their
//! variances, and the share of the variance met near a frequency (the natural roll
//! frequency). The reference against which the time domain is checked in small seas
//! (tests/linear_irregular.rs, docs/linear-check.md).
//!
//! ## The model
//! Body axes at the CG, DOF order surge … yaw, phasors x(t) = Re[X e^{iωt}]
//! (docs/CONVENTIONS.md). Per wave of absolute frequency ω met at the relative heading μ
//! (0 following, π/2 waves travelling to starboard, π head seas) and forward speed U,
//! the ship responds at the encounter frequency ω_e = ω − ω² U cos μ / g (deep water;
//! [`crate::assessment::focusing`] states the map and its focusing) with the motion
//! RAO Ξ(ω, μ) solving ([`super::rao::motion_rao`])
//!
//! [−ω_e² (M_RB + A(ω_e)) + i ω_e (B(ω_e) + B_v) + C] Ξ = X(ω, μ),
//!
//! - M_RB the rigid-body mass matrix (kg, kg·m²);
//! - A(ω_e), B(ω_e) the radiation added mass and damping of the data on the radiating
//!   DOFs (those whose a∞ the time domain puts in the mass matrix and whose memory it
//!   convolves), interpolated linearly in ω_e and held at the table's end values
//!   outside it; on the other DOFs (surge of the built-in strip theory) the constant
//!   added mass of the mass matrix and no wave damping, as in the time domain;
//! - B_v the linear viscous damping the time domain adds (the roll damping
//!   2ζω_φ(I_x + a₄₄), [`crate::forces::roll_damping`]);
//! - C the linear hydrostatic restoring (N/m, N, N·m/rad), the Jacobian of the
//!   engine's calm-water hydrostatics at its equilibrium
//!   ([`crate::forces::froude_krylov::linear::hydrostatic_stiffness`]);
//! - X(ω, μ) the linear excitation per unit amplitude, Froude–Krylov + diffraction of
//!   the table the run uses, at the absolute frequency and the relative heading (the
//!   table holds the speed dependence), with the time domain's rules outside the table
//!   ([`crate::forces::diffraction`]): held at the lowest frequency's value below it, zero
//!   above it. A wave the ship overtakes (ω_e < 0) is the conjugate problem at |ω_e|.
//!
//! No forward-speed radiation terms are added (the engine's radiation is the
//! zero-speed data's), and no manoeuvring, rudder or autopilot forces: the model is
//! the seakeeping part of the engine, linear in the wave amplitude.
//!
//! ## The spectra
//! A sea is a set of components, each of absolute frequency ω_j and elevation variance
//! v_j (m²): either the components a_j of a time-domain realisation (v_j = a_j²/2, so
//! that the estimate is the long-record variance of that very realisation), or a
//! spectrum S(ω) sampled on a grid with trapezoid weights v_j = S(ω_j) Δω_j (the
//! ensemble mean over realisations, [`SeaComponents::from_spectrum`]). The response
//! variance of DOF d is σ_d² = Σ_j v_j |Ξ_d(ω_j, μ)|², met at |ω_e(ω_j)|: the
//! encounter-frequency transformation conserves variance
//! (S_e(ω_e) = Σ_branches S(ω)/|dω_e/dω|), so the sum needs no Jacobian, and the share
//! of σ_d² within a band of encounter frequencies is the sum over the components
//! met inside it.
//!
//! ## References
//! - W. G. Price, R. E. D. Bishop, *Probabilistic Theory of Ship Dynamics*, Chapman and
//!   Hall 1974, ch. 5 (response spectra, the encounter transformation).
//! - O. M. Faltinsen, *Sea Loads on Ships and Offshore Structures*, Cambridge University
//!   Press 1990, §2.3 and §3.2 (linear response in irregular waves, encounter frequency).

use nalgebra::Matrix6;
use rustfft::num_complex::Complex64;

use super::coefficients::{ExcitationForces, RadiationCoefficients};
use super::rao::{ExcitationPart, GridBracket, check_excitation, motion_rao, radiation_at};
use crate::error::HydroError;
use crate::waves::realisation::WaveComponents;
use crate::waves::spectrum::Spectrum;

/// Encounter frequencies below this, rad/s, are not solved: the unrestrained DOFs
/// (surge, sway, yaw) have no response at ω_e = 0 and the component's variance is left
/// out (counted in [`ResponseSpectrum::skipped_variance_m2`]).
pub const MIN_ENCOUNTER_RAD_S: f64 = 1e-3;

/// A long-crested sea as components: absolute frequency ω_j (rad/s) and elevation
/// variance v_j (m²).
#[derive(Clone, Debug, PartialEq)]
pub struct SeaComponents {
    /// Absolute wave frequencies, rad/s.
    pub omega_rad_s: Vec<f64>,
    /// Elevation variance of each component, m².
    pub variance_m2: Vec<f64>,
}

impl SeaComponents {
    /// The components of a realisation: v_j = a_j²/2.
    #[must_use]
    pub fn from_realisation(waves: &WaveComponents) -> Self {
        Self {
            omega_rad_s: waves.omega_rad_s.clone(),
            variance_m2: waves.amplitude_m.iter().map(|a| 0.5 * a * a).collect(),
        }
    }

    /// The spectrum sampled at `points` equally spaced frequencies over
    /// [`omega_lo_rad_s`, `omega_hi_rad_s`] with trapezoid weights v_j = S(ω_j) Δω_j
    /// (half intervals at the ends): the ensemble mean over realisations of that band.
    ///
    /// # Errors
    /// [`HydroError::Response`] for fewer than 2 points or a band not finite, positive
    /// and increasing.
    pub fn from_spectrum(
        spectrum: &Spectrum,
        omega_lo_rad_s: f64,
        omega_hi_rad_s: f64,
        points: usize,
    ) -> Result<Self, HydroError> {
        let band_ok = omega_lo_rad_s.is_finite()
            && omega_hi_rad_s.is_finite()
            && omega_lo_rad_s > 0.0
            && omega_hi_rad_s > omega_lo_rad_s;
        if points < 2 || !band_ok {
            return Err(HydroError::Response(format!(
                "spectrum sampling: {points} points on [{omega_lo_rad_s}, {omega_hi_rad_s}] \
                 rad/s: need ≥ 2 points on a finite band with 0 < ω_lo < ω_hi"
            )));
        }
        let step = (omega_hi_rad_s - omega_lo_rad_s) / (points - 1) as f64;
        let omega_rad_s: Vec<f64> = (0..points)
            .map(|i| omega_lo_rad_s + i as f64 * step)
            .collect();
        let variance_m2 = omega_rad_s
            .iter()
            .enumerate()
            .map(|(i, &w)| {
                let weight = if i == 0 || i == points - 1 {
                    0.5 * step
                } else {
                    step
                };
                spectrum.density(w) * weight
            })
            .collect();
        Ok(Self {
            omega_rad_s,
            variance_m2,
        })
    }

    /// The elevation variance Σ v_j, m².
    #[must_use]
    pub fn variance_m2(&self) -> f64 {
        self.variance_m2.iter().sum()
    }
}

/// The linear seakeeping model of a ship (module docs): what the frequency-domain
/// response needs of it, in body axes at the CG.
#[derive(Clone, Debug)]
pub struct LinearSeakeeping {
    /// Rigid-body mass matrix M_RB, kg, kg·m, kg·m².
    pub mass_rb: Matrix6<f64>,
    /// The added mass of the mass matrix in waves (a∞ on the radiating DOFs, the
    /// constant estimates elsewhere); the radiating entries are replaced by a(ω_e).
    pub added_mass: Matrix6<f64>,
    /// The radiating DOFs (0-based), whose a(ω), b(ω) come from `radiation`.
    pub radiating_dofs: Vec<usize>,
    /// Radiation coefficients a(ω), b(ω).
    pub radiation: RadiationCoefficients,
    /// Excitation per unit amplitude (Froude–Krylov + diffraction), headings round the
    /// circle ([`ExcitationForces::around_the_circle`]).
    pub excitation: ExcitationForces,
    /// Linear viscous damping B_v added to the radiation damping, kg/s … kg·m²/s.
    pub viscous_damping: Matrix6<f64>,
    /// Linear restoring C, N/m … N·m/rad.
    pub stiffness: Matrix6<f64>,
    /// Gravity, m/s².
    pub g_m_s2: f64,
}

/// The response of one sea: per component, the encounter frequency and the response
/// variance of each DOF.
#[derive(Clone, Debug, PartialEq)]
pub struct ResponseSpectrum {
    /// |ω_e| of each solved component, rad/s.
    pub encounter_rad_s: Vec<f64>,
    /// Elevation variance of each solved component, m².
    pub wave_variance_m2: Vec<f64>,
    /// Response variance of each solved component, per DOF (m², rad²).
    pub variance: Vec<[f64; 6]>,
    /// Elevation variance of the components met below [`MIN_ENCOUNTER_RAD_S`], m².
    pub skipped_variance_m2: f64,
}

impl ResponseSpectrum {
    /// The variance σ_d² of DOF `dof` (m², rad²).
    #[must_use]
    pub fn variance_of(&self, dof: usize) -> f64 {
        self.variance.iter().map(|v| v[dof]).sum()
    }

    /// The standard deviation σ_d of DOF `dof` (m, rad).
    #[must_use]
    pub fn std_of(&self, dof: usize) -> f64 {
        self.variance_of(dof).sqrt()
    }

    /// The share of σ_d² met at encounter frequencies within ±`fraction` of
    /// `centre_rad_s` (0 when the variance is zero).
    #[must_use]
    pub fn share_near(&self, dof: usize, centre_rad_s: f64, fraction: f64) -> f64 {
        let total = self.variance_of(dof);
        if total <= 0.0 {
            return 0.0;
        }
        let inside: f64 = self
            .encounter_rad_s
            .iter()
            .zip(&self.variance)
            .filter(|(w, _)| (**w - centre_rad_s).abs() <= fraction * centre_rad_s)
            .map(|(_, v)| v[dof])
            .sum();
        inside / total
    }

    /// The share of the elevation variance (the encounter spectrum's) met within
    /// ±`fraction` of `centre_rad_s`.
    #[must_use]
    pub fn wave_share_near(&self, centre_rad_s: f64, fraction: f64) -> f64 {
        let total: f64 = self.wave_variance_m2.iter().sum::<f64>() + self.skipped_variance_m2;
        if total <= 0.0 {
            return 0.0;
        }
        let inside: f64 = self
            .encounter_rad_s
            .iter()
            .zip(&self.wave_variance_m2)
            .filter(|(w, _)| (**w - centre_rad_s).abs() <= fraction * centre_rad_s)
            .map(|(_, v)| v)
            .sum();
        inside / total
    }
}

impl LinearSeakeeping {
    /// A(ω_e) and B(ω_e) + B_v (module docs): the data's on the radiating DOFs, at ω_e
    /// held within the table.
    ///
    /// # Errors
    /// [`HydroError::Interpolation`] for a radiation table that cannot be interpolated.
    pub fn radiation_matrices(
        &self,
        omega_e_rad_s: f64,
    ) -> Result<(Matrix6<f64>, Matrix6<f64>), HydroError> {
        let grid = &self.radiation.omega_rad_s;
        let (Some(&lo), Some(&hi)) = (grid.first(), grid.last()) else {
            return Err(HydroError::Interpolation(
                "radiation coefficients: no frequencies".to_string(),
            ));
        };
        let rad = radiation_at(&self.radiation, omega_e_rad_s.clamp(lo, hi))?;
        let mut added = self.added_mass;
        let mut damping = self.viscous_damping;
        for &i in &self.radiating_dofs {
            for &j in &self.radiating_dofs {
                added[(i, j)] = rad.added_mass[(i, j)];
                damping[(i, j)] += rad.damping[(i, j)];
            }
        }
        Ok((added, damping))
    }

    /// The excitation per unit amplitude X(ω, μ) (Froude–Krylov + diffraction), with the
    /// time domain's rules outside the table: held below its lowest frequency, zero above
    /// its highest; linear in ω and μ.
    ///
    /// # Errors
    /// [`HydroError::Interpolation`] for a table that cannot be interpolated.
    pub fn excitation(&self, omega_rad_s: f64, mu_rad: f64) -> Result<[Complex64; 6], HydroError> {
        let grid = &self.excitation.omega_rad_s;
        check_excitation(&self.excitation, ExcitationPart::Total)?;
        if omega_rad_s > grid[grid.len() - 1] {
            return Ok([Complex64::new(0.0, 0.0); 6]);
        }
        let frequency = GridBracket::frequency(grid, omega_rad_s.max(grid[0]))?;
        let heading = GridBracket::heading(&self.excitation.heading_rad, mu_rad)?;
        super::rao::excitation_between(
            &self.excitation,
            ExcitationPart::Total,
            &frequency,
            &heading,
        )
        .ok_or_else(|| HydroError::Interpolation("excitation: bracket outside the table".into()))
    }

    /// The encounter frequency ω_e = ω − ω² U cos μ / g, rad/s (signed).
    #[must_use]
    pub fn encounter_rad_s(&self, omega_rad_s: f64, speed_m_s: f64, mu_rad: f64) -> f64 {
        omega_rad_s - omega_rad_s * omega_rad_s * speed_m_s * mu_rad.cos() / self.g_m_s2
    }

    /// The motion RAO Ξ(ω, μ) per unit amplitude (m/m, rad/m) at absolute frequency
    /// `omega_rad_s`, speed `speed_m_s` and relative heading `mu_rad`, with the
    /// encounter frequency it is met at (signed, rad/s). The response of a wave the
    /// ship overtakes is returned as the conjugate problem at |ω_e| (its phasor rotates
    /// at |ω_e|).
    ///
    /// # Errors
    /// [`HydroError`] from the tables, or a singular system (|ω_e| too small).
    pub fn rao(
        &self,
        omega_rad_s: f64,
        speed_m_s: f64,
        mu_rad: f64,
    ) -> Result<([Complex64; 6], f64), HydroError> {
        let omega_e = self.encounter_rad_s(omega_rad_s, speed_m_s, mu_rad);
        let mut force = self.excitation(omega_rad_s, mu_rad)?;
        if omega_e < 0.0 {
            for f in &mut force {
                *f = f.conj();
            }
        }
        let w = omega_e.abs();
        let (added, damping) = self.radiation_matrices(w)?;
        let xi = motion_rao(&self.mass_rb, &added, &damping, &self.stiffness, &force, w)?;
        Ok((xi, omega_e))
    }

    /// The response spectrum of the sea `sea` met at speed `speed_m_s` (m/s) and
    /// relative heading `mu_rad` (module docs).
    ///
    /// # Errors
    /// [`HydroError`] from the tables or the solve.
    pub fn response(
        &self,
        sea: &SeaComponents,
        speed_m_s: f64,
        mu_rad: f64,
    ) -> Result<ResponseSpectrum, HydroError> {
        let mut out = ResponseSpectrum {
            encounter_rad_s: Vec::with_capacity(sea.omega_rad_s.len()),
            wave_variance_m2: Vec::with_capacity(sea.omega_rad_s.len()),
            variance: Vec::with_capacity(sea.omega_rad_s.len()),
            skipped_variance_m2: 0.0,
        };
        for (&omega, &v) in sea.omega_rad_s.iter().zip(&sea.variance_m2) {
            let omega_e = self.encounter_rad_s(omega, speed_m_s, mu_rad);
            if omega_e.abs() < MIN_ENCOUNTER_RAD_S {
                out.skipped_variance_m2 += v;
                continue;
            }
            let (xi, omega_e) = self.rao(omega, speed_m_s, mu_rad)?;
            out.encounter_rad_s.push(omega_e.abs());
            out.wave_variance_m2.push(v);
            out.variance
                .push(std::array::from_fn(|d| v * xi[d].norm_sqr()));
        }
        Ok(out)
    }

    /// The variance of the linear wave force of the sea `sea` met at speed `speed_m_s`
    /// (m/s) and relative heading `mu_rad`, per DOF: σ_X,d² = Σ_j v_j |X_d(ω_j, μ)|²
    /// (N², (N·m)²), with X the excitation per unit amplitude of
    /// [`LinearSeakeeping::excitation`] (Froude–Krylov + diffraction, the table's speed),
    /// and the part of it met at encounter frequencies |ω_e| within ±`fraction` of
    /// `centre_rad_s`: `(total, near)`. The force of each component oscillates at its
    /// |ω_e| (a wave the ship overtakes has the conjugate force, of the same modulus), so
    /// that `near` is the part that can drive a response resonant at `centre_rad_s`
    /// linearly; components met below [`MIN_ENCOUNTER_RAD_S`] count in `total` only.
    ///
    /// # Errors
    /// [`HydroError`] from the excitation table.
    pub fn excitation_variance(
        &self,
        sea: &SeaComponents,
        speed_m_s: f64,
        mu_rad: f64,
        centre_rad_s: f64,
        fraction: f64,
    ) -> Result<([f64; 6], [f64; 6]), HydroError> {
        let (mut total, mut near) = ([0.0; 6], [0.0; 6]);
        for (&omega, &v) in sea.omega_rad_s.iter().zip(&sea.variance_m2) {
            let force = self.excitation(omega, mu_rad)?;
            let omega_e = self.encounter_rad_s(omega, speed_m_s, mu_rad).abs();
            let inside = omega_e >= MIN_ENCOUNTER_RAD_S
                && (omega_e - centre_rad_s).abs() <= fraction * centre_rad_s;
            for d in 0..6 {
                let part = v * force[d].norm_sqr();
                total[d] += part;
                if inside {
                    near[d] += part;
                }
            }
        }
        Ok((total, near))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    /// A roll-only ship: every DOF but roll a stiff, heavy spring far from the band, roll
    /// (I + a) φ̈ + (b + b_v) φ̇ + c φ = Re[X e^{iωt}] with constant a, b and X.
    fn roll_oscillator(inertia: f64, added: f64, b_v: f64, c: f64, x: f64) -> LinearSeakeeping {
        let omega = vec![0.05, 0.5, 5.0];
        let mut a = Matrix6::zeros();
        a[(3, 3)] = added;
        let b = Matrix6::zeros();
        let heading = vec![0.0, FRAC_PI_2, PI, 1.5 * PI];
        let mut row = [Complex64::new(0.0, 0.0); 6];
        row[3] = Complex64::new(x, 0.0);
        let table = vec![vec![row; heading.len()]; omega.len()];
        let mut m = Matrix6::from_diagonal_element(1.0e12);
        m[(3, 3)] = inertia;
        let mut stiffness = Matrix6::from_diagonal_element(1.0e12);
        stiffness[(3, 3)] = c;
        let mut viscous = Matrix6::zeros();
        viscous[(3, 3)] = b_v;
        LinearSeakeeping {
            mass_rb: m,
            added_mass: a,
            radiating_dofs: vec![1, 2, 3, 4, 5],
            radiation: RadiationCoefficients {
                speed_m_s: 0.0,
                added_mass: vec![a; 3],
                damping: vec![b; 3],
                omega_rad_s: omega.clone(),
                added_mass_inf: None,
                added_mass_zero: None,
            },
            excitation: ExcitationForces {
                speed_m_s: 0.0,
                froude_krylov: Some(table.clone()),
                diffraction: table
                    .iter()
                    .map(|r| vec![[Complex64::new(0.0, 0.0); 6]; r.len()])
                    .collect(),
                omega_rad_s: omega,
                heading_rad: heading,
            },
            viscous_damping: viscous,
            stiffness,
            g_m_s2: 9.81,
        }
    }

    /// White noise S₀ (one-sided, m²s) on a band wide against the resonance: for
    /// H(ω) = X/(c − Iω² + i b ω), ∫₀^∞ |H|² dω = π X² / (2 b c) (S. H. Crandall,
    /// W. D. Mark, *Random Vibration in Mechanical Systems*, Academic Press 1963, §2.3),
    /// so σ² = π S₀ X² / (2 b c); for small ζ the response is a Lorentzian of half-width
    /// ζ ω_n about ω_n, and (2/π) atan(1) = 1/2 of σ² lies within ±ζ ω_n of ω_n.
    #[test]
    fn val_roll_oscillator_in_white_noise_matches_the_closed_form() {
        let (inertia, added, c, x): (f64, f64, f64, f64) = (2.0e9, 4.0e8, 3.0e8, 2.0e6);
        let omega_n: f64 = (c / (inertia + added)).sqrt();
        let zeta = 0.01;
        let b = 2.0 * zeta * omega_n * (inertia + added);
        let ship = roll_oscillator(inertia, added, b, c, x);
        let s0 = 0.4; // m²s
        let table = Spectrum::table(vec![0.06, 4.9], vec![s0, s0]).unwrap();
        let sea = SeaComponents::from_spectrum(&table, 0.06, 4.9, 200_001).unwrap();
        let r = ship.response(&sea, 0.0, FRAC_PI_2).unwrap();
        let exact = s0 * PI * x * x / (2.0 * b * c);
        // The band 0.06 … 4.9 rad/s misses the tails: below 0.06 |H|² ≈ (X/c)², above
        // 4.9 |H|² ≈ X²/(I ω²)²; both under 1e-3 of the total here.
        let tails = s0 * (x / c).powi(2) * 0.06
            + s0 * (x / (inertia + added)).powi(2) / (3.0 * 4.9f64.powi(3));
        assert!(
            (r.variance_of(3) - exact).abs() < tails + 1e-4 * exact,
            "{} vs {exact}",
            r.variance_of(3)
        );
        // Within ±ζω_n of ω_n: (2/π) atan(...) ≈ 1/2 of the variance for small ζ
        // (the half-power band of a lightly damped oscillator).
        let share = r.share_near(3, omega_n, zeta);
        assert!((share - 0.5).abs() < 0.02, "share {share}");
        // The other DOFs stay at rest.
        assert!(r.variance_of(1) < 1e-20 && r.variance_of(2) < 1e-20);
    }

    /// A narrow-band sea (one component of variance v at ω): σ² = v |H(ω)|² exactly, and
    /// all of it lies at ω_e; at forward speed the component is met at
    /// ω_e = ω − ω²U cos μ/g, and one overtaken (ω_e < 0) is met at |ω_e|.
    #[test]
    fn val_narrow_band_sea_and_the_encounter_map() {
        let (inertia, added, c, x): (f64, f64, f64, f64) = (2.0e9, 4.0e8, 3.0e8, 2.0e6);
        let omega_n: f64 = (c / (inertia + added)).sqrt();
        let b = 2.0 * 0.05 * omega_n * (inertia + added);
        let ship = roll_oscillator(inertia, added, b, c, x);
        let h2 = |w: f64| x * x / ((c - (inertia + added) * w * w).powi(2) + (b * w).powi(2));
        let one = |w: f64| SeaComponents {
            omega_rad_s: vec![w],
            variance_m2: vec![0.3],
        };
        let r = ship.response(&one(0.6), 0.0, FRAC_PI_2).unwrap();
        assert!((r.variance_of(3) - 0.3 * h2(0.6)).abs() < 1e-12 * 0.3 * h2(0.6));
        assert_eq!(r.share_near(3, 0.6, 0.01), 1.0);
        // Following seas at 8 m/s: ω = 0.6 is met at 0.6 − 0.36·8/9.81.
        let we = 0.6 - 0.36 * 8.0 / 9.81;
        let r = ship.response(&one(0.6), 8.0, 0.0).unwrap();
        assert!((r.encounter_rad_s[0] - we).abs() < 1e-12);
        assert!((r.variance_of(3) - 0.3 * h2(we)).abs() < 1e-9 * 0.3 * h2(we));
        // Overtaken: ω = 2 at 8 m/s following, ω_e = 2 − 32/9.81 < 0.
        let we: f64 = 2.0 - 4.0 * 8.0 / 9.81;
        let r = ship.response(&one(2.0), 8.0, 0.0).unwrap();
        assert!((r.encounter_rad_s[0] - we.abs()).abs() < 1e-12);
        assert!((r.variance_of(3) - 0.3 * h2(we.abs())).abs() < 1e-9 * 0.3 * h2(we.abs()));
        // Exactly at ω_e = 0 the component is left out and counted.
        let r = ship.response(&one(9.81 / 8.0), 8.0, 0.0).unwrap();
        assert!(r.variance.is_empty() && (r.skipped_variance_m2 - 0.3).abs() < 1e-15);
        // Above the excitation table no force (as the time domain): no response.
        let r = ship.response(&one(5.5), 0.0, FRAC_PI_2).unwrap();
        assert_eq!(r.variance_of(3), 0.0);
    }

    /// The force variance of a constant excitation X is X² Σ v_j; the part near a
    /// frequency holds the components met there: at zero speed ω_e = ω, at 8 m/s in
    /// following seas ω = 0.6 is met at 0.6 − 0.36·8/9.81 = 0.306 rad/s and ω = 2.0 is
    /// overtaken at |2 − 32/9.81| = 1.262 rad/s; above the table there is no force.
    #[test]
    fn val_excitation_variance_counts_the_components_met_in_the_band() {
        let x = 2.0e6;
        let ship = roll_oscillator(2.0e9, 4.0e8, 1.0e7, 3.0e8, x);
        let sea = SeaComponents {
            omega_rad_s: vec![0.31, 0.6, 2.0, 5.5],
            variance_m2: vec![0.1, 0.2, 0.3, 0.4],
        };
        let (total, near) = ship
            .excitation_variance(&sea, 0.0, FRAC_PI_2, 0.33, 0.10)
            .unwrap();
        let x2 = x * x;
        assert!((total[3] - 0.6 * x2).abs() < 1e-9 * x2, "{}", total[3]);
        assert!((near[3] - 0.1 * x2).abs() < 1e-9 * x2, "{}", near[3]);
        assert_eq!(total[2], 0.0);
        let (total, near) = ship
            .excitation_variance(&sea, 8.0, 0.0, 0.33, 0.10)
            .unwrap();
        assert!((total[3] - 0.6 * x2).abs() < 1e-9 * x2);
        // 0.31 is met at 0.31 − 0.0961·8/9.81 = 0.232 (outside), 0.6 at 0.306 (inside).
        assert!((near[3] - 0.2 * x2).abs() < 1e-9 * x2, "{}", near[3]);
        let (_, near) = ship
            .excitation_variance(&sea, 8.0, 0.0, 1.262, 0.01)
            .unwrap();
        assert!((near[3] - 0.3 * x2).abs() < 1e-9 * x2, "{}", near[3]);
    }

    /// A realisation's components carry a_j²/2 each: the elevation variance is the sum.
    #[test]
    fn inv_realisation_components_carry_half_the_squared_amplitude() {
        let s = Spectrum::jonswap(2.0, 6.0, 3.3).unwrap();
        let w = WaveComponents::irregular(
            &s,
            &crate::waves::realisation::RealisationOptions::default(),
            0.0,
            3,
            9.81,
        )
        .unwrap();
        let sea = SeaComponents::from_realisation(&w);
        let hs = 4.0 * sea.variance_m2().sqrt();
        assert!((hs - 2.0).abs() < 0.05, "Hs {hs}");
        let (lo, hi) = s.energy_band_rad_s();
        let mean = SeaComponents::from_spectrum(&s, lo, hi, 4001).unwrap();
        assert!((4.0 * mean.variance_m2().sqrt() - 2.0).abs() < 0.01);
        assert!(SeaComponents::from_spectrum(&s, 0.0, 1.0, 10).is_err());
        assert!(SeaComponents::from_spectrum(&s, 0.5, 1.0, 1).is_err());
    }
}
