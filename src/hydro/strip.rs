//! Strip theory of the Salvesen–Tuck–Faltinsen (1970) type: the 6×6 added mass and
//! damping of the ship from two-dimensional section coefficients.
//!
//! Sections at body x (forward of the CG positive) carry 2D coefficients per unit length
//! in the engine's axes (y starboard, z down, roll starboard down), with roll taken
//! about the section's waterline point O, which lies at body depth z_O = KG − T below
//! the CG. They are moved to the CG first (sway at O is η₂ − z_O η₄):
//! a₂₄ᴳ = a₂₄ᴼ − z_O a₂₂, a₄₄ᴳ = a₄₄ᴼ − 2 z_O a₂₄ᴼ + z_O² a₂₂ (the same for b).
//!
//! With the vertical motion of a section η₃ − x η₅ and its lateral motion η₂ + x η₆
//! (both hold for the engine's axes as for STF's), the zero-speed integrals are
//! A₃₃ = ∫a₃₃, A₃₅ = A₅₃ = −∫x a₃₃, A₅₅ = ∫x² a₃₃, A₂₂ = ∫a₂₂, A₂₄ = ∫a₂₄,
//! A₂₆ = ∫x a₂₂, A₄₄ = ∫a₄₄, A₄₆ = ∫x a₂₄, A₆₆ = ∫x² a₂₂, and likewise for B. The
//! forward-speed terms at speed U (STF 1970, Table 1, without the transom end terms,
//! which this engine does not keep: the RoPax's immersed transom is 10 m² against a
//! midship section of 150 m²):
//! - A₃₅ = −∫x a₃₃ − (U/ω²) B₃₃⁰, B₃₅ = −∫x b₃₃ + U A₃₃⁰,
//!   A₅₃ = −∫x a₃₃ + (U/ω²) B₃₃⁰, B₅₃ = −∫x b₃₃ − U A₃₃⁰,
//! - A₅₅ = ∫x² a₃₃ + (U²/ω²) A₃₃⁰, B₅₅ = ∫x² b₃₃ + (U²/ω²) B₃₃⁰,
//! - A₂₆ = ∫x a₂₂ + (U/ω²) B₂₂⁰, B₂₆ = ∫x b₂₂ − U A₂₂⁰,
//!   A₆₂ = ∫x a₂₂ − (U/ω²) B₂₂⁰, B₆₂ = ∫x b₂₂ + U A₂₂⁰,
//! - A₄₆ = ∫x a₂₄ + (U/ω²) B₂₄⁰, B₄₆ = ∫x b₂₄ − U A₂₄⁰,
//!   A₆₄ = ∫x a₂₄ − (U/ω²) B₂₄⁰, B₆₄ = ∫x b₂₄ + U A₂₄⁰,
//! - A₆₆ = ∫x² a₂₂ + (U²/ω²) A₂₂⁰, B₆₆ = ∫x² b₂₂ + (U²/ω²) B₂₂⁰.
//!
//! Here the superscript 0 marks the zero-speed integrals ∫a, ∫b. The 2D coefficients
//! are evaluated at the encounter frequency ω (the caller passes ω_e). Surge is not a
//! strip-theory mode: a₁₁ is the estimate of [`super::estimate`] and b₁₁ = 0.
//!
//! ## References
//! - N. Salvesen, E. O. Tuck, O. Faltinsen, "Ship motions and sea loads", Trans. SNAME
//!   78 (1970) 250–287.
//! - J. M. J. Journée, W. W. Massie, *Offshore Hydromechanics*, TU Delft 2001, §6.3.

use nalgebra::Matrix6;

/// 2D coefficients of one section at one frequency, per unit length, engine axes, roll
/// about the section's waterline point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SectionCoefficients {
    /// Sway added mass, kg/m.
    pub a22: f64,
    /// Sway damping, kg/(m·s).
    pub b22: f64,
    /// Heave added mass, kg/m.
    pub a33: f64,
    /// Heave damping, kg/(m·s).
    pub b33: f64,
    /// Roll added inertia about the waterline point, kg·m²/m.
    pub a44: f64,
    /// Roll damping about the waterline point, kg·m²/(m·s).
    pub b44: f64,
    /// Sway–roll coupling a₂₄ = a₄₂ about the waterline point, kg·m/m.
    pub a24: f64,
    /// Sway–roll coupling damping, kg·m/(m·s).
    pub b24: f64,
}

impl SectionCoefficients {
    /// The coefficients with roll about the CG, for a waterline point O at body depth
    /// `z_o_m` (positive when O is below the CG).
    #[must_use]
    pub fn about_cg(&self, z_o_m: f64) -> Self {
        let z = z_o_m;
        Self {
            a24: self.a24 - z * self.a22,
            b24: self.b24 - z * self.b22,
            a44: self.a44 - 2.0 * z * self.a24 + z * z * self.a22,
            b44: self.b44 - 2.0 * z * self.b24 + z * z * self.b22,
            ..*self
        }
    }
}

/// One strip: its body x, its integration weight and its 2D coefficients (about the CG).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Strip {
    /// Body x, m.
    pub x_m: f64,
    /// Integration weight along x, m.
    pub weight_m: f64,
    /// 2D coefficients with roll about the CG.
    pub coefficients: SectionCoefficients,
}

/// The 6×6 added mass and damping (without surge) at frequency `omega_rad_s` and
/// forward speed `speed_m_s`, from strips whose coefficients were evaluated at that
/// frequency.
#[must_use]
pub fn strip_matrices(
    strips: &[Strip],
    omega_rad_s: f64,
    speed_m_s: f64,
) -> (Matrix6<f64>, Matrix6<f64>) {
    let mut a = Matrix6::zeros();
    let mut b = Matrix6::zeros();
    // Zero-speed integrals ∫f, ∫x f, ∫x² f for each 2D coefficient.
    let mut sums = [[0.0f64; 3]; 8];
    for s in strips {
        let c = s.coefficients;
        let values = [c.a22, c.b22, c.a33, c.b33, c.a44, c.b44, c.a24, c.b24];
        for (k, v) in values.iter().enumerate() {
            sums[k][0] += s.weight_m * v;
            sums[k][1] += s.weight_m * v * s.x_m;
            sums[k][2] += s.weight_m * v * s.x_m * s.x_m;
        }
    }
    let [a22, b22, a33, b33, a44, b44, a24, b24] = sums;
    let u = speed_m_s;
    let uw = u / (omega_rad_s * omega_rad_s);
    let uw2 = u * uw;
    // Heave and pitch.
    a[(2, 2)] = a33[0];
    b[(2, 2)] = b33[0];
    a[(2, 4)] = -a33[1] - uw * b33[0];
    b[(2, 4)] = -b33[1] + u * a33[0];
    a[(4, 2)] = -a33[1] + uw * b33[0];
    b[(4, 2)] = -b33[1] - u * a33[0];
    a[(4, 4)] = a33[2] + uw2 * a33[0];
    b[(4, 4)] = b33[2] + uw2 * b33[0];
    // Sway, roll and yaw.
    a[(1, 1)] = a22[0];
    b[(1, 1)] = b22[0];
    a[(1, 3)] = a24[0];
    a[(3, 1)] = a24[0];
    b[(1, 3)] = b24[0];
    b[(3, 1)] = b24[0];
    a[(3, 3)] = a44[0];
    b[(3, 3)] = b44[0];
    a[(1, 5)] = a22[1] + uw * b22[0];
    b[(1, 5)] = b22[1] - u * a22[0];
    a[(5, 1)] = a22[1] - uw * b22[0];
    b[(5, 1)] = b22[1] + u * a22[0];
    a[(3, 5)] = a24[1] + uw * b24[0];
    b[(3, 5)] = b24[1] - u * a24[0];
    a[(5, 3)] = a24[1] - uw * b24[0];
    b[(5, 3)] = b24[1] + u * a24[0];
    a[(5, 5)] = a22[2] + uw2 * a22[0];
    b[(5, 5)] = b22[2] + uw2 * b22[0];
    (a, b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn uniform_strips(n: usize, length: f64, c: SectionCoefficients) -> Vec<Strip> {
        let dx = length / n as f64;
        (0..n)
            .map(|i| Strip {
                x_m: -0.5 * length + (i as f64 + 0.5) * dx,
                weight_m: dx,
                coefficients: c,
            })
            .collect()
    }

    #[test]
    fn val_prismatic_body_integrals() {
        // A prism of length L with uniform 2D coefficients: A₃₃ = a L, A₃₅ = 0 (about the
        // middle), A₅₅ = a L³/12 (midpoint rule: L³/12 − L dx²/12).
        let c = SectionCoefficients {
            a22: 2.0,
            b22: 1.0,
            a33: 3.0,
            b33: 0.5,
            a44: 7.0,
            b44: 0.1,
            a24: -0.4,
            b24: 0.05,
        };
        let (l, n) = (100.0, 1000);
        let (a, b) = strip_matrices(&uniform_strips(n, l, c), 1.0, 0.0);
        let dx = l / n as f64;
        assert_relative_eq!(a[(2, 2)], 3.0 * l, max_relative = 1e-12);
        assert!(a[(2, 4)].abs() < 1e-9);
        assert_relative_eq!(
            a[(4, 4)],
            3.0 * (l.powi(3) / 12.0 - l * dx * dx / 12.0),
            max_relative = 1e-9
        );
        assert_relative_eq!(
            b[(5, 5)],
            1.0 * (l.powi(3) / 12.0 - l * dx * dx / 12.0),
            max_relative = 1e-9
        );
        assert_relative_eq!(a[(1, 3)], -0.4 * l, max_relative = 1e-12);
        // Zero speed: symmetric.
        assert!((a - a.transpose()).norm() < 1e-9 * a.norm());
        assert!((b - b.transpose()).norm() < 1e-9 * b.norm());
    }

    #[test]
    fn inv_speed_terms_follow_stf_structure() {
        // At speed, A₃₅ − A₅₃ = −2 (U/ω²) B₃₃ and B₃₅ − B₅₃ = 2 U A₃₃ (STF Table 1).
        let c = SectionCoefficients {
            a33: 3.0,
            b33: 0.5,
            a22: 2.0,
            b22: 1.0,
            ..Default::default()
        };
        let strips = uniform_strips(100, 50.0, c);
        let (w, u) = (0.8, 6.0);
        let (a, b) = strip_matrices(&strips, w, u);
        assert_relative_eq!(
            a[(2, 4)] - a[(4, 2)],
            -2.0 * u / (w * w) * b[(2, 2)],
            max_relative = 1e-12
        );
        assert_relative_eq!(
            b[(2, 4)] - b[(4, 2)],
            2.0 * u * a[(2, 2)],
            max_relative = 1e-12
        );
        assert_relative_eq!(
            a[(1, 5)] - a[(5, 1)],
            2.0 * u / (w * w) * b[(1, 1)],
            max_relative = 1e-12
        );
    }

    #[test]
    fn inv_roll_transfer_to_cg_is_a_rigid_motion() {
        // Moving the roll axis down by z and back gives the original coefficients, and
        // a44 about the new axis equals the energy of the motion y = −z φ of O.
        let c = SectionCoefficients {
            a22: 2.0,
            a44: 7.0,
            a24: -0.4,
            b22: 1.0,
            b44: 3.0,
            b24: 0.2,
            ..Default::default()
        };
        let there = c.about_cg(4.0);
        let back = there.about_cg(-4.0);
        assert_relative_eq!(back.a44, c.a44, max_relative = 1e-12);
        assert_relative_eq!(back.a24, c.a24, max_relative = 1e-12);
        assert_relative_eq!(
            there.a44,
            7.0 + 2.0 * 4.0 * 0.4 + 16.0 * 2.0,
            max_relative = 1e-12
        );
    }
}

/// The strip model of a hull: one prepared Frank section per immersed station.
#[derive(Clone, Debug)]
pub struct StripModel {
    sections: Vec<(f64, f64, super::frank::FrankSection)>,
    /// Depth of the CG below the waterline in the sections' axes (z down), m.
    cg_depth_m: f64,
    /// Stations left out (dry or too shallow), by x from the AP.
    pub skipped_x_ap_m: Vec<f64>,
}

/// Segments per half section for the close-fit method: the convergence study of
/// [`super::frank`] shows errors of about 1 % at 32 segments, halving with each doubling.
pub const SEGMENTS_PER_SECTION: usize = 24;

/// Sections immersed less than this fraction of the draught are left out: their
/// contribution is below the method's accuracy and their contours degenerate.
const MIN_IMMERSION_FRACTION: f64 = 0.05;

impl StripModel {
    /// Prepare the sections of `hull` at `draught_m` (even keel), for a CG at `lcg_m`
    /// from the AP and `kg_m` above the baseline.
    ///
    /// # Errors
    /// [`HydroError::Strip`](crate::error::HydroError::Strip) when fewer than three stations are immersed or a section
    /// cannot be prepared.
    pub fn new(
        hull: &crate::hull::Hull,
        draught_m: f64,
        lcg_m: f64,
        kg_m: f64,
        options: super::frank::FrankOptions,
    ) -> Result<Self, crate::error::HydroError> {
        use super::frank::{FrankSection, SectionContour};
        let err = |m: String| crate::error::HydroError::Strip(m);
        let mut sections = Vec::new();
        let mut skipped = Vec::new();
        for s in &hull.sections {
            let keel = s.half_breadths.first().map_or(f64::INFINITY, |p| p[0]);
            if draught_m - keel < MIN_IMMERSION_FRACTION * draught_m {
                skipped.push(s.x_ap_m);
                continue;
            }
            let contour = SectionContour::from_hull_section(s, draught_m)
                .map_err(|e| err(e.to_string()))?
                .refined(SEGMENTS_PER_SECTION);
            let frank = FrankSection::new(&contour, options).map_err(|e| err(e.to_string()))?;
            sections.push((s.x_ap_m - lcg_m, s.weight_m, frank));
        }
        if sections.len() < 3 {
            return Err(err(format!(
                "only {} stations are immersed at draught {draught_m} m",
                sections.len()
            )));
        }
        Ok(Self {
            sections,
            cg_depth_m: draught_m - kg_m,
            skipped_x_ap_m: skipped,
        })
    }

    fn to_strip(&self, x_m: f64, weight_m: f64, c: &super::frank::SectionCoefficients) -> Strip {
        let g = c.with_roll_axis(self.cg_depth_m);
        let (a, b) = (&g.added_mass, &g.damping);
        // Frank's 3×3 order is (sway, heave, roll).
        Strip {
            x_m,
            weight_m,
            coefficients: SectionCoefficients {
                a22: a[(0, 0)],
                b22: b[(0, 0)],
                a33: a[(1, 1)],
                b33: b[(1, 1)],
                a44: a[(2, 2)],
                b44: b[(2, 2)],
                a24: 0.5 * (a[(0, 2)] + a[(2, 0)]),
                b24: 0.5 * (b[(0, 2)] + b[(2, 0)]),
            },
        }
    }

    /// Strips at frequency `omega_rad_s` (with roll about the CG).
    ///
    /// # Errors
    /// [`HydroError::Strip`](crate::error::HydroError::Strip) when a section's linear system is singular.
    pub fn strips(&self, omega_rad_s: f64) -> Result<Vec<Strip>, crate::error::HydroError> {
        self.sections
            .iter()
            .map(|(x, w, f)| {
                let c = f
                    .coefficients(omega_rad_s)
                    .map_err(|e| crate::error::HydroError::Strip(e.to_string()))?;
                Ok(self.to_strip(*x, *w, &c))
            })
            .collect()
    }

    /// The zero-speed infinite-frequency added mass (the a∞ of the mass matrix), with
    /// `a11_kg` in surge.
    ///
    /// # Errors
    /// [`HydroError::Strip`](crate::error::HydroError::Strip) when a section fails.
    pub fn added_mass_inf(&self, a11_kg: f64) -> Result<Matrix6<f64>, crate::error::HydroError> {
        let strips: Vec<Strip> = self
            .sections
            .iter()
            .map(|(x, w, f)| {
                let c = f
                    .infinite_frequency()
                    .map_err(|e| crate::error::HydroError::Strip(e.to_string()))?;
                Ok(self.to_strip(*x, *w, &c))
            })
            .collect::<Result<_, crate::error::HydroError>>()?;
        // ω → ∞: the speed terms vanish; any finite ω with U = 0 gives the same sums.
        let (mut a, _) = strip_matrices(&strips, 1.0, 0.0);
        a[(0, 0)] = a11_kg;
        Ok(a)
    }

    /// The stations as the excitation needs them (contours and roll axis at the CG).
    #[must_use]
    pub fn excitation_stations(&self) -> Vec<super::strip_excitation::ExcitationStation> {
        self.sections
            .iter()
            .map(|(x, w, f)| super::strip_excitation::ExcitationStation {
                x_m: *x,
                weight_m: *w,
                panels: f.panels(),
                roll_axis_z_m: self.cg_depth_m,
            })
            .collect()
    }

    /// Radiation coefficients and wave excitation together, from one set of section
    /// solutions over `omega_rad_s`: the radiation as [`StripModel::radiation`] (the grid
    /// read as encounter frequencies), the excitation at the wave frequencies
    /// `omega_rad_s` × relative headings `headings_rad` at `speed_m_s`
    /// ([`super::strip_excitation`]). The diffraction needs the radiation potentials at
    /// each encounter frequency ω_e = ω − ω²U cos μ/g: they are interpolated linearly in
    /// |ω_e| between the grid's solutions (at U = 0 the grid itself), held at the grid's
    /// ends outside it (below the first point f^D ∝ ω_e → 0; above the last, the
    /// excitation has decayed with e^{−kT}), and conjugated for ω_e < 0.
    ///
    /// # Errors
    /// [`HydroError::Strip`](crate::error::HydroError::Strip) when a section fails or the
    /// grid is empty.
    pub fn hydrodynamics(
        &self,
        omega_rad_s: &[f64],
        headings_rad: &[f64],
        speed_m_s: f64,
        a11_kg: f64,
    ) -> Result<
        (
            super::coefficients::RadiationCoefficients,
            super::coefficients::ExcitationForces,
        ),
        crate::error::HydroError,
    > {
        self.hydrodynamics_at(omega_rad_s, headings_rad, speed_m_s, speed_m_s, a11_kg)
    }

    /// As [`StripModel::hydrodynamics`], with the radiation at `radiation_speed_m_s`
    /// and the excitation at `excitation_speed_m_s` from the same section solutions
    /// (the simulation in waves takes its radiation at zero speed and its excitation
    /// at the approach speed, [`crate::forces::seaway`]).
    ///
    /// # Errors
    /// As [`StripModel::hydrodynamics`].
    pub fn hydrodynamics_at(
        &self,
        omega_rad_s: &[f64],
        headings_rad: &[f64],
        radiation_speed_m_s: f64,
        excitation_speed_m_s: f64,
        a11_kg: f64,
    ) -> Result<
        (
            super::coefficients::RadiationCoefficients,
            super::coefficients::ExcitationForces,
        ),
        crate::error::HydroError,
    > {
        let (radiation, mut excitation) = self.hydrodynamics_at_speeds(
            omega_rad_s,
            headings_rad,
            radiation_speed_m_s,
            &[excitation_speed_m_s],
            a11_kg,
        )?;
        Ok((radiation, excitation.remove(0)))
    }

    /// As [`StripModel::hydrodynamics_at`], with the excitation at each of the speeds
    /// `excitation_speeds_m_s` (in their order) from the same section solutions (the
    /// diffraction force at the instantaneous speed, [`crate::forces::diffraction`]).
    ///
    /// # Errors
    /// As [`StripModel::hydrodynamics`].
    pub fn hydrodynamics_at_speeds(
        &self,
        omega_rad_s: &[f64],
        headings_rad: &[f64],
        radiation_speed_m_s: f64,
        excitation_speeds_m_s: &[f64],
        a11_kg: f64,
    ) -> Result<
        (
            super::coefficients::RadiationCoefficients,
            Vec<super::coefficients::ExcitationForces>,
        ),
        crate::error::HydroError,
    > {
        use super::strip_excitation::{ContourWave, ContourWavenumber, mirrored_diffraction};
        use rayon::prelude::*;
        use rustfft::num_complex::Complex64;
        let err = |e: super::frank::FrankError| crate::error::HydroError::Strip(e.to_string());
        if omega_rad_s.is_empty() || omega_rad_s.windows(2).any(|w| w[1] <= w[0]) {
            return Err(crate::error::HydroError::Strip(
                "the frequency grid must be non-empty and strictly increasing".to_string(),
            ));
        }
        // solutions[frequency][station]
        let solutions: Vec<Vec<_>> = omega_rad_s
            .par_iter()
            .map(|&w| {
                self.sections
                    .iter()
                    .map(|(_, _, f)| f.solution(w).map_err(err))
                    .collect::<Result<Vec<_>, _>>()
            })
            .collect::<Result<_, _>>()?;
        let matrices = omega_rad_s
            .iter()
            .zip(&solutions)
            .map(|(&w, sol)| {
                let strips: Vec<Strip> = self
                    .sections
                    .iter()
                    .zip(sol)
                    .map(|((x, wt, _), (c, _))| self.to_strip(*x, *wt, c))
                    .collect();
                strip_matrices(&strips, w, radiation_speed_m_s)
            })
            .collect();
        let radiation =
            self.radiation_coefficients(omega_rad_s, radiation_speed_m_s, a11_kg, matrices)?;
        let stations = self.excitation_stations();
        let (rho, g) = {
            let o = self.sections[0].2.options();
            (o.rho_kg_m3, o.g_m_s2)
        };
        type Pair = ([Complex64; 6], [Complex64; 6]);
        // The section integrals depend on the heading through |sin μ| only (the port side
        // by the mirror image) and, for the diffraction, on the encounter frequency: they
        // are computed once per frequency for each distinct pair, and only the phase
        // along the ship is formed per heading.
        let same = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + a.abs());
        // per_frequency[frequency][speed][heading]
        let per_frequency: Vec<Vec<Vec<Pair>>> = omega_rad_s
            .par_iter()
            .map(|&w| {
                let k = w * w / g;
                let at_k: Vec<ContourWavenumber> = stations
                    .iter()
                    .map(|st| ContourWavenumber::new(&st.panels, st.roll_axis_z_m, k))
                    .collect();
                // Per distinct |sin μ|: the stations' integrals, and the diffraction
                // already formed for (|ω_e|, conjugate) pairs.
                let mut waves: Vec<(f64, Vec<ContourWave>)> = Vec::new();
                let mut diffraction: Vec<(usize, f64, bool, Vec<[Complex64; 3]>)> = Vec::new();
                excitation_speeds_m_s
                    .iter()
                    .map(|&speed_m_s| {
                        headings_rad
                            .iter()
                            .map(|&mu| {
                                let (s, c) = mu.sin_cos();
                                let s_abs = s.abs();
                                let omega_e = w - k * speed_m_s * c;
                                let held = omega_e
                                    .abs()
                                    .clamp(omega_rad_s[0], omega_rad_s[omega_rad_s.len() - 1]);
                                let conjugate = omega_e < 0.0;
                                let fk = match waves.iter().position(|e| same(e.0, s_abs)) {
                                    Some(i) => i,
                                    None => {
                                        waves.push((
                                            s_abs,
                                            at_k.iter().map(|c| c.at(s_abs)).collect(),
                                        ));
                                        waves.len() - 1
                                    }
                                };
                                let found = diffraction
                                    .iter()
                                    .position(|e| e.0 == fk && same(e.1, held) && e.2 == conjugate);
                                let di = match found {
                                    Some(i) => i,
                                    None => {
                                        let b =
                                            super::rao::GridBracket::frequency(omega_rad_s, held)
                                                .map_err(|e| {
                                                crate::error::HydroError::Strip(e.to_string())
                                            })?;
                                        let (lo, hi, t) = (b.lower(), b.upper(), b.upper_weight());
                                        let d: Vec<[Complex64; 3]> = waves[fk]
                                            .1
                                            .iter()
                                            .enumerate()
                                            .map(|(n, wave)| {
                                                let at = |f: usize| {
                                                    wave.diffraction(&solutions[f][n].1, conjugate)
                                                };
                                                if t <= 0.0 {
                                                    at(lo)
                                                } else if t >= 1.0 {
                                                    at(hi)
                                                } else {
                                                    let (d_lo, d_hi) = (at(lo), at(hi));
                                                    std::array::from_fn(|m| {
                                                        d_lo[m] * (1.0 - t) + d_hi[m] * t
                                                    })
                                                }
                                            })
                                            .collect();
                                        diffraction.push((fk, held, conjugate, d));
                                        diffraction.len() - 1
                                    }
                                };
                                let integrals: Vec<_> = waves[fk]
                                    .1
                                    .iter()
                                    .zip(&diffraction[di].3)
                                    .map(|(f, d)| {
                                        if s < 0.0 {
                                            (f.integrals.mirrored(), mirrored_diffraction(d))
                                        } else {
                                            (f.integrals, *d)
                                        }
                                    })
                                    .collect();
                                Ok(super::strip_excitation::ship_excitation(
                                    &stations, &integrals, w, mu, speed_m_s, rho, g,
                                ))
                            })
                            .collect::<Result<Vec<Pair>, crate::error::HydroError>>()
                    })
                    .collect::<Result<Vec<Vec<Pair>>, crate::error::HydroError>>()
            })
            .collect::<Result<_, _>>()?;
        let excitation = excitation_speeds_m_s
            .iter()
            .enumerate()
            .map(|(v, &speed_m_s)| {
                let (froude_krylov, diffraction) = per_frequency
                    .iter()
                    .map(|row| row[v].iter().copied().unzip::<_, _, Vec<_>, Vec<_>>())
                    .unzip();
                super::coefficients::ExcitationForces {
                    speed_m_s,
                    omega_rad_s: omega_rad_s.to_vec(),
                    heading_rad: headings_rad.to_vec(),
                    froude_krylov: Some(froude_krylov),
                    diffraction,
                }
            })
            .collect();
        Ok((radiation, excitation))
    }

    /// Radiation coefficients over `omega_rad_s` (encounter frequencies) at forward
    /// speed `speed_m_s`, frequencies in parallel (rayon); surge added mass `a11_kg`.
    ///
    /// # Errors
    /// [`HydroError::Strip`](crate::error::HydroError::Strip) when a section fails.
    pub fn radiation(
        &self,
        omega_rad_s: &[f64],
        speed_m_s: f64,
        a11_kg: f64,
    ) -> Result<super::coefficients::RadiationCoefficients, crate::error::HydroError> {
        use rayon::prelude::*;
        let matrices = omega_rad_s
            .par_iter()
            .map(|&w| Ok(strip_matrices(&self.strips(w)?, w, speed_m_s)))
            .collect::<Result<_, crate::error::HydroError>>()?;
        self.radiation_coefficients(omega_rad_s, speed_m_s, a11_kg, matrices)
    }

    /// The radiation data from the 6×6 (a, b) per frequency, with `a11_kg` in surge and
    /// the strip a∞.
    fn radiation_coefficients(
        &self,
        omega_rad_s: &[f64],
        speed_m_s: f64,
        a11_kg: f64,
        matrices: Vec<(Matrix6<f64>, Matrix6<f64>)>,
    ) -> Result<super::coefficients::RadiationCoefficients, crate::error::HydroError> {
        let (added_mass, damping) = matrices
            .into_iter()
            .map(|(mut a, b)| {
                a[(0, 0)] = a11_kg;
                (a, b)
            })
            .unzip();
        Ok(super::coefficients::RadiationCoefficients {
            speed_m_s,
            omega_rad_s: omega_rad_s.to_vec(),
            added_mass,
            damping,
            added_mass_inf: Some(self.added_mass_inf(a11_kg)?),
            added_mass_zero: None,
        })
    }
}
