//! Viscous roll damping and linear stand-in damping of heave and pitch.
//!
//! Roll, two laws (`damping.roll_model` of the ship file):
//! - `linear` (the default, the seed paper's equation (5), fourth line, plus an optional
//!   quadratic term): K = −2 ζ ω_φ (I_x + a₄₄) p − B_q p |p|, with ω_φ = 2π / T_φ the
//!   natural roll frequency; nothing depends on speed or amplitude.
//! - `ikeda`: K = −B₁(U) p − B₂(U) p |p| with U = max(u, 0) the instantaneous speed
//!   through the water, the coefficients from Ikeda's components
//!   ([`crate::hydro::ikeda`]) evaluated once per ship at ω_φ ([`IkedaRollDamping`]).
//!   This differs from the seed paper, which uses the linear 2 ζ ω_φ (I_x + a₄₄) p with
//!   one ζ for every speed and amplitude. Harmonic roll φ_a cos ω_φt under this law
//!   dissipates per cycle what the equivalent linear damping
//!   B_eq(φ_a, U) = B₁(U) + (8/3π) ω_φ φ_a B₂(U) does, and
//!   ζ_eq(φ_a, U) = B_eq / (2 ω_φ (I_x + a₄₄)).
//!
//! Heave and pitch: until the radiation memory (the hydrodynamics issue) supplies the
//! wave damping, a linear damping of a fraction ζ of critical, −2 ζ_k ω_k M_kk ν_k,
//! keeps transients from ringing forever. The ω_k come from the hydrostatic stiffness
//! and the mass matrix diagonal; set ζ_k = 0 to switch it off.

use std::f64::consts::PI;

use super::Force6;
use crate::hull::Hull;
use crate::hydro::ikeda::{
    BilgeKeels, IkedaComponents, IkedaParticulars, IkedaShip, eddy_speed_factor, wave_speed_factor,
};
use nalgebra::Vector6;

/// Linear and quadratic damping coefficients.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Damping {
    /// Linear roll damping coefficient 2 ζ ω_φ (I_x + a₄₄), N·m·s/rad.
    pub roll_linear_n_m_s: f64,
    /// Quadratic roll damping B_q, N·m·s²/rad².
    pub roll_quadratic_n_m_s2: f64,
    /// Linear heave damping, N·s/m.
    pub heave_linear_n_s_m: f64,
    /// Linear pitch damping, N·m·s/rad.
    pub pitch_linear_n_m_s: f64,
    /// Ikeda's speed-dependent roll law; when set it replaces `roll_linear_n_m_s` and
    /// `roll_quadratic_n_m_s2` (which then hold its zero-speed B₁, B₂ for reference).
    pub roll_ikeda: Option<IkedaRollDamping>,
}

impl Damping {
    /// The damping force at body velocities ν.
    #[must_use]
    pub fn force(&self, nu: &Vector6<f64>) -> Force6 {
        let (w, p, q) = (nu[2], nu[3], nu[4]);
        let (b1, b2) = self.roll_coefficients(nu[0]);
        let mut f = Force6::ZERO;
        f.force_n.z = -self.heave_linear_n_s_m * w;
        f.moment_n_m.x = -b1 * p - b2 * p * p.abs();
        f.moment_n_m.y = -self.pitch_linear_n_m_s * q;
        f
    }

    /// The roll coefficients (B₁ in N·m·s/rad, B₂ in N·m·s²/rad²) at surge velocity
    /// `u_m_s` (Ikeda's law at U = max(u, 0); the constant ones of the linear law).
    #[must_use]
    pub fn roll_coefficients(&self, u_m_s: f64) -> (f64, f64) {
        match &self.roll_ikeda {
            Some(ik) => ik.coefficients(u_m_s.max(0.0)),
            None => (self.roll_linear_n_m_s, self.roll_quadratic_n_m_s2),
        }
    }

    /// This damping for a run in waves, whose radiation memory already carries the
    /// zero-speed wave damping B_W0(ω): Ikeda's law then keeps only the speed
    /// correction (B_W(U)/B_W0 − 1) B_W0 of its wave part (the linear law is unchanged).
    #[must_use]
    pub fn with_wave_radiation_from_memory(mut self) -> Self {
        if let Some(ik) = &mut self.roll_ikeda {
            ik.wave_in_radiation_memory = true;
        }
        self
    }

    /// The roll damping actually used, as equivalent linear damping ratios at the
    /// amplitudes [`REPORT_AMPLITUDES_DEG`] and speed `speed_m_s`, for natural roll
    /// frequency `omega_rad_s` and total roll inertia `inertia_kg_m2` (I_x + a₄₄).
    /// For Ikeda's law the wave part is counted whole (B_W(U), as in calm water).
    #[must_use]
    pub fn roll_summary(
        &self,
        speed_m_s: f64,
        omega_rad_s: f64,
        inertia_kg_m2: f64,
    ) -> RollDampingSummary {
        let (b1, b2) = match &self.roll_ikeda {
            Some(ik) => ik.calm_water().coefficients(speed_m_s.max(0.0)),
            None => (self.roll_linear_n_m_s, self.roll_quadratic_n_m_s2),
        };
        let critical = 2.0 * omega_rad_s * inertia_kg_m2;
        RollDampingSummary {
            model: if self.roll_ikeda.is_some() {
                "ikeda"
            } else {
                "linear"
            },
            speed_kn: crate::units::m_s_to_knots(speed_m_s),
            zeta_eq: REPORT_AMPLITUDES_DEG
                .iter()
                .map(|&a| ZetaAtAmplitude {
                    amplitude_deg: a,
                    zeta: (b1 + 8.0 / (3.0 * PI) * omega_rad_s * a.to_radians() * b2) / critical,
                })
                .collect(),
        }
    }

    /// The linear coefficient 2 ζ ω (inertia) for a damping ratio ζ of a mode with
    /// natural frequency ω and total inertia.
    #[must_use]
    pub fn linear_from_ratio(zeta: f64, omega_rad_s: f64, inertia: f64) -> f64 {
        2.0 * zeta * omega_rad_s * inertia
    }
}

/// Roll amplitudes at which the reports give ζ_eq, degrees.
pub const REPORT_AMPLITUDES_DEG: [f64; 3] = [5.0, 10.0, 20.0];

/// ζ_eq at one amplitude.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ZetaAtAmplitude {
    /// Roll amplitude φ_a, degrees.
    pub amplitude_deg: f64,
    /// ζ_eq(φ_a, U) = B_eq / (2 ω_φ (I_x + a₄₄)).
    pub zeta: f64,
}

/// The roll damping a run used (`summary.json`'s `roll_damping`).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct RollDampingSummary {
    /// `linear` or `ikeda`.
    pub model: &'static str,
    /// The speed of the ζ_eq values (the approach speed), knots.
    pub speed_kn: f64,
    /// ζ_eq at 5°, 10° and 20°.
    pub zeta_eq: Vec<ZetaAtAmplitude>,
}

/// Roll amplitudes over which the friction and bilge-keel components are fitted by
/// B₁ + (8/3π) ω φ_a B₂, degrees (2°, 3°, …, 30°).
const FIT_AMPLITUDES_DEG: std::ops::RangeInclusive<u32> = 2..=30;

/// Ikeda's roll damping reduced, at the natural roll frequency ω_φ, to the time-domain
/// law K = −B₁(U) p − B₂(U) p|p| (module docs), with closed-form speed dependence so
/// that the time step allocates nothing:
///
/// B₁(U) = B_F1 (1 + 4.1U/(ω_φL)) + (B_L/U) U + B_W0 c_W(U) + B_BK1,
/// B₂(U) = B_F2 (1 + 4.1U/(ω_φL)) + B_E2 c_E(U) + B_BK2,
///
/// c_W the wave speed factor, c_E the eddy reduction ([`crate::hydro::ikeda`]). Eddy
/// making is exactly quadratic (B_E2 = B_E0/((8/3π)ω_φφ_a)); the bilge keels' normal
/// force is exactly linear plus quadratic (the C_D = 22.5 b/(π r φ_a f) + 2.4 of its
/// drag); friction (B_F0 ∝ 1 + 0.00814 (r_f² φ_a² ω/ν)^0.386) and the keels' hull
/// pressure are fitted by least squares as B₁ + (8/3π) ω_φ φ_a B₂ over φ_a = 2°…30°.
/// Lift and wave making are linear.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct IkedaRollDamping {
    /// ω_φ, rad/s.
    pub roll_frequency_rad_s: f64,
    /// Lpp, m.
    pub lpp_m: f64,
    /// Draught (for ξ_d of the wave correction), m.
    pub draught_m: f64,
    /// Gravity, m/s².
    pub g_m_s2: f64,
    /// B_F1 at U = 0, N·m·s/rad.
    pub friction_linear_n_m_s: f64,
    /// B_F2 at U = 0, N·m·s²/rad².
    pub friction_quadratic_n_m_s2: f64,
    /// B_E2 at U = 0, N·m·s²/rad².
    pub eddy_quadratic_n_m_s2: f64,
    /// B_L/U, N·s.
    pub lift_n_s: f64,
    /// B_W0(ω_φ), N·m·s/rad.
    pub wave_zero_speed_n_m_s: f64,
    /// B_BK1, N·m·s/rad.
    pub bilge_keel_linear_n_m_s: f64,
    /// B_BK2, N·m·s²/rad².
    pub bilge_keel_quadratic_n_m_s2: f64,
    /// `true` in waves: the radiation memory carries B_W0, this law only the speed
    /// correction of the wave part.
    pub wave_in_radiation_memory: bool,
}

/// Least-squares (B₁, B₂) of B(φ_a) ≈ B₁ + c φ_a B₂ over the fit amplitudes.
fn fit_linear_quadratic(c: f64, b_of_amplitude: impl Fn(f64) -> f64) -> (f64, f64) {
    let (mut n, mut sx, mut sxx, mut sy, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for deg in FIT_AMPLITUDES_DEG {
        let a = f64::from(deg).to_radians();
        let (x, y) = (c * a, b_of_amplitude(a));
        n += 1.0;
        sx += x;
        sxx += x * x;
        sy += y;
        sxy += x * y;
    }
    let slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    ((sy - slope * sx) / n, slope)
}

impl IkedaRollDamping {
    /// The law of `ship` at the natural roll frequency `omega_rad_s`, with the zero-speed
    /// wave damping `wave_zero_speed_n_m_s` = B_W0(ω_φ).
    #[must_use]
    pub fn new(ship: &IkedaShip, omega_rad_s: f64, wave_zero_speed_n_m_s: f64) -> Self {
        let w = omega_rad_s;
        let c = 8.0 / (3.0 * PI) * w;
        let (f1, f2) = fit_linear_quadratic(c, |a| ship.friction(w, a, 0.0));
        let (k1, k2) = fit_linear_quadratic(c, |a| {
            let (n, h) = ship.bilge_keel(w, a);
            n + h
        });
        Self {
            roll_frequency_rad_s: w,
            lpp_m: ship.lpp_m,
            draught_m: ship.draught_m,
            g_m_s2: ship.g_m_s2,
            friction_linear_n_m_s: f1,
            friction_quadratic_n_m_s2: f2,
            eddy_quadratic_n_m_s2: ship.eddy_quadratic_zero_speed(),
            lift_n_s: ship.lift(1.0),
            wave_zero_speed_n_m_s,
            bilge_keel_linear_n_m_s: k1,
            bilge_keel_quadratic_n_m_s2: k2,
            wave_in_radiation_memory: false,
        }
    }

    /// The same law with the wave part counted whole (as in calm water).
    #[must_use]
    pub fn calm_water(&self) -> Self {
        Self {
            wave_in_radiation_memory: false,
            ..*self
        }
    }

    /// (B₁(U), B₂(U)) at speed `speed_m_s` ≥ 0.
    #[must_use]
    pub fn coefficients(&self, speed_m_s: f64) -> (f64, f64) {
        let (w, u) = (self.roll_frequency_rad_s, speed_m_s);
        let friction = 1.0 + 4.1 * u / (w * self.lpp_m);
        let wave_factor = wave_speed_factor(w, u, self.draught_m, self.g_m_s2);
        let wave = if self.wave_in_radiation_memory {
            (wave_factor - 1.0) * self.wave_zero_speed_n_m_s
        } else {
            wave_factor * self.wave_zero_speed_n_m_s
        };
        let b1 = self.friction_linear_n_m_s * friction
            + self.lift_n_s * u
            + wave
            + self.bilge_keel_linear_n_m_s;
        let b2 = self.friction_quadratic_n_m_s2 * friction
            + self.eddy_quadratic_n_m_s2 * eddy_speed_factor(w, u, self.lpp_m)
            + self.bilge_keel_quadratic_n_m_s2;
        (b1, b2)
    }

    /// B_eq(φ_a, U) = B₁(U) + (8/3π) ω_φ φ_a B₂(U), N·m·s/rad.
    #[must_use]
    pub fn equivalent_linear(&self, amplitude_rad: f64, speed_m_s: f64) -> f64 {
        let (b1, b2) = self.coefficients(speed_m_s);
        b1 + 8.0 / (3.0 * PI) * self.roll_frequency_rad_s * amplitude_rad * b2
    }
}

/// Ikeda's method for one ship: the precomputation, B_W0(ω_φ) from the built-in strip
/// theory, and the time-domain law.
#[derive(Clone, Debug, PartialEq)]
pub struct IkedaSetup {
    /// The per-ship precomputation.
    pub ship: IkedaShip,
    /// ω_φ, rad/s.
    pub roll_frequency_rad_s: f64,
    /// B_W0(ω_φ): the strip theory's zero-speed b₄₄ about G, N·m·s/rad.
    pub wave_zero_speed_n_m_s: f64,
    /// The time-domain law.
    pub law: IkedaRollDamping,
}

impl IkedaSetup {
    /// Ikeda's method for `hull` with particulars `p`, the CG at `lcg_m` from the AP,
    /// optional bilge keels, at the natural roll frequency `omega_rad_s`. B_W0 is the
    /// zero-speed strip-theory b₄₄(ω_φ) about G ([`crate::hydro::strip`]).
    ///
    /// # Errors
    /// [`crate::error::HydroError`] when the strip sections cannot be solved.
    pub fn new(
        hull: &Hull,
        p: &IkedaParticulars,
        lcg_m: f64,
        bilge_keels: Option<BilgeKeels>,
        omega_rad_s: f64,
    ) -> Result<Self, crate::error::HydroError> {
        use crate::hydro::frank::FrankOptions;
        use crate::hydro::strip::{StripModel, strip_matrices};
        let ship = IkedaShip::new(hull, p, bilge_keels);
        let options = FrankOptions {
            rho_kg_m3: p.rho_kg_m3,
            g_m_s2: p.g_m_s2,
            ..FrankOptions::default()
        };
        let strips =
            StripModel::new(hull, p.draught_m, lcg_m, p.kg_m, options)?.strips(omega_rad_s)?;
        let (_, b) = strip_matrices(&strips, omega_rad_s, 0.0);
        let wave_zero_speed_n_m_s = b[(3, 3)];
        let law = IkedaRollDamping::new(&ship, omega_rad_s, wave_zero_speed_n_m_s);
        Ok(Self {
            ship,
            roll_frequency_rad_s: omega_rad_s,
            wave_zero_speed_n_m_s,
            law,
        })
    }

    /// The components at ω_φ, amplitude `amplitude_rad` and speed `speed_m_s`
    /// (the full Ikeda values, before the reduction to B₁, B₂).
    #[must_use]
    pub fn components(&self, amplitude_rad: f64, speed_m_s: f64) -> IkedaComponents {
        self.ship.components(
            self.roll_frequency_rad_s,
            amplitude_rad,
            speed_m_s,
            self.wave_zero_speed_n_m_s,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn inv_damping_dissipates() {
        let d = Damping {
            roll_linear_n_m_s: 2.0,
            roll_quadratic_n_m_s2: 3.0,
            heave_linear_n_s_m: 1.0,
            pitch_linear_n_m_s: 4.0,
            roll_ikeda: None,
        };
        let nu = Vector6::new(1.0, 2.0, -0.5, 0.3, -0.2, 0.1);
        let power = d.force(&nu).to_vector().dot(&nu);
        assert!(power < 0.0);
        assert_relative_eq!(d.force(&nu).moment_n_m.x, -2.0 * 0.3 - 3.0 * 0.09);
        assert_relative_eq!(Damping::linear_from_ratio(0.1, 2.0, 5.0), 2.0);
    }

    /// The least-squares split is exact for data of the form B₁ + c φ_a B₂.
    #[test]
    fn inv_fit_is_exact_for_linear_plus_quadratic_data() {
        let c = 8.0 / (3.0 * PI) * 0.4;
        let (b1, b2) = fit_linear_quadratic(c, |a| 3.0e6 + c * a * 7.0e7);
        assert_relative_eq!(b1, 3.0e6, max_relative = 1e-9);
        assert_relative_eq!(b2, 7.0e7, max_relative = 1e-9);
    }

    /// Ikeda's law: lift and friction grow with speed, eddy falls; in waves (radiation
    /// memory) the wave part is only the speed correction, 0 at rest; the force is
    /// −B₁ p − B₂ p|p| at the surge velocity's speed, and astern counts as at rest.
    #[test]
    fn inv_ikeda_law_speed_terms_and_wave_memory() {
        let law = IkedaRollDamping {
            roll_frequency_rad_s: 0.33,
            lpp_m: 158.0,
            draught_m: 6.1,
            g_m_s2: 9.81,
            friction_linear_n_m_s: 1.0e6,
            friction_quadratic_n_m_s2: 1.0e5,
            eddy_quadratic_n_m_s2: 2.0e9,
            lift_n_s: 7.0e6,
            wave_zero_speed_n_m_s: 3.0e6,
            bilge_keel_linear_n_m_s: 0.0,
            bilge_keel_quadratic_n_m_s2: 0.0,
            wave_in_radiation_memory: false,
        };
        let (b1, b2) = law.coefficients(0.0);
        assert_relative_eq!(b1, 1.0e6 + 3.0e6, max_relative = 1e-12);
        assert_relative_eq!(b2, 1.0e5 + 2.0e9, max_relative = 1e-12);
        let (b1u, b2u) = law.coefficients(8.0);
        assert!(b1u > b1 + 7.0e6 * 8.0 * 0.99 && b2u < 0.2 * b2);
        let d = Damping {
            roll_ikeda: Some(law),
            ..Damping::default()
        }
        .with_wave_radiation_from_memory();
        let (m1, _) = d.roll_coefficients(0.0);
        assert_relative_eq!(m1, 1.0e6, max_relative = 1e-12);
        assert_eq!(d.roll_coefficients(-2.0), d.roll_coefficients(0.0));
        let nu = Vector6::new(8.0, 0.0, 0.0, 0.05, 0.0, 0.0);
        let (c1, c2) = d.roll_coefficients(8.0);
        assert_relative_eq!(d.force(&nu).moment_n_m.x, -c1 * 0.05 - c2 * 0.0025);
    }
}
