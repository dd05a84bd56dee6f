//! Estimates of the constant added-mass matrix from the main dimensions and the hull.
//!
//! Used where the ship file gives no value, until the strip-theory a∞ replaces them:
//! - a₁₁ = 2.7 ρ ∇^{5/3} / L² (Söding 1982, as quoted by Brix 1993, §3.1);
//! - a₂₂ = −Y′ᵥ̇ ½ρL³, a₆₆ = −N′ᵣ̇ ½ρL⁵ and a₂₆ = a₆₂ = −½ (Y′ᵣ̇ + N′ᵥ̇) ½ρL⁴ from
//!   Clarke et al. (1983): Y′ᵥ̇ = −π(T/L)²(1 + 0.16 C_B B/T − 5.1 (B/L)²),
//!   Y′ᵣ̇ = −π(T/L)²(0.67 B/L − 0.0033 (B/T)²), N′ᵥ̇ = −π(T/L)²(1.1 B/L − 0.041 B/T),
//!   N′ᵣ̇ = −π(T/L)²(1/12 + 0.017 C_B B/T − 0.33 B/L); the cross term is symmetrised
//!   so that the added-mass Coriolis forces conserve energy;
//! - a₃₃ = κ Σ wᵢ ρ π bᵢ² / 8 and a₅₅ = κ Σ wᵢ ρ π bᵢ² / 8 xᵢ²: strips with the
//!   high-frequency added mass of a semicircle of the local waterline beam bᵢ
//!   (Newman 1977, §4.13), reduced by κ = 0.85 for three-dimensional end effects;
//! - a₄₄: a fraction (default 15 %) of the total roll inertia, the middle of the
//!   10–25 % usual for ships (Himeno 1981, §2).
//!
//! ## References
//! - D. Clarke, P. Gedling, G. Hine, Trans. RINA 125 (1983) 45–68.
//! - J. Brix (ed.), *Manoeuvring Technical Manual*, Seehafen 1993.
//! - J. N. Newman, *Marine Hydrodynamics*, MIT Press 1977.
//! - Y. Himeno, "Prediction of ship roll damping — state of the art", Univ. Michigan
//!   NAME report 239, 1981.

/// Three-dimensional reduction of the strip-theory heave and pitch added mass.
pub const END_EFFECT_FACTOR: f64 = 0.85;

/// Default fraction of the total roll inertia I_x + a₄₄ that is added inertia a₄₄.
pub const ROLL_ADDED_FRACTION: f64 = 0.15;

/// Main particulars the estimate needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MainParticulars {
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Waterline beam, m.
    pub beam_m: f64,
    /// Draught, m.
    pub draught_m: f64,
    /// Block coefficient.
    pub block_coefficient: f64,
    /// Displacement volume, m³.
    pub volume_m3: f64,
}

/// Estimated added masses (the diagonal plus the sway–yaw coupling).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct AddedMassEstimate {
    /// a₁₁, kg.
    pub a11_kg: f64,
    /// a₂₂, kg.
    pub a22_kg: f64,
    /// a₃₃, kg.
    pub a33_kg: f64,
    /// a₅₅, kg·m².
    pub a55_kg_m2: f64,
    /// a₆₆, kg·m².
    pub a66_kg_m2: f64,
    /// a₂₆ = a₆₂, kg·m.
    pub a26_kg_m: f64,
}

/// The estimate. `strips` are (body x, m; waterline beam, m; weight, m) of the hull
/// stations at the design waterline.
#[must_use]
pub fn estimate_added_mass(
    p: &MainParticulars,
    strips: &[(f64, f64, f64)],
    rho_kg_m3: f64,
) -> AddedMassEstimate {
    let (l, b, t, cb) = (p.lpp_m, p.beam_m, p.draught_m, p.block_coefficient);
    let k = std::f64::consts::PI * (t / l).powi(2);
    let q = 0.5 * rho_kg_m3;
    let yvdot = -k * (1.0 + 0.16 * cb * b / t - 5.1 * (b / l).powi(2));
    let yrdot = -k * (0.67 * b / l - 0.0033 * (b / t).powi(2));
    let nvdot = -k * (1.1 * b / l - 0.041 * b / t);
    let nrdot = -k * (1.0 / 12.0 + 0.017 * cb * b / t - 0.33 * b / l);
    let (mut a33, mut a55) = (0.0, 0.0);
    for &(x, beam, w) in strips {
        let a = w * rho_kg_m3 * std::f64::consts::PI * beam * beam / 8.0;
        a33 += a;
        a55 += a * x * x;
    }
    AddedMassEstimate {
        a11_kg: 2.7 * rho_kg_m3 * p.volume_m3.powf(5.0 / 3.0) / (l * l),
        a22_kg: -yvdot * q * l.powi(3),
        a33_kg: END_EFFECT_FACTOR * a33,
        a55_kg_m2: END_EFFECT_FACTOR * a55,
        a66_kg_m2: -nrdot * q * l.powi(5),
        a26_kg_m: -0.5 * (yrdot + nvdot) * q * l.powi(4),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn val_semicircle_strip_and_soeding() {
        // One strip 10 m long of beam 4 m: ρπ b²/8 · 10 = 1025·π·2·10 · κ.
        let p = MainParticulars {
            lpp_m: 100.0,
            beam_m: 4.0,
            draught_m: 2.0,
            block_coefficient: 0.6,
            volume_m3: 1000.0,
        };
        let e = estimate_added_mass(&p, &[(5.0, 4.0, 10.0)], 1025.0);
        assert_relative_eq!(
            e.a33_kg,
            0.85 * 1025.0 * std::f64::consts::PI * 2.0 * 10.0,
            max_relative = 1e-12
        );
        assert_relative_eq!(e.a55_kg_m2, e.a33_kg * 25.0, max_relative = 1e-12);
        assert_relative_eq!(
            e.a11_kg,
            2.7 * 1025.0 * 1000f64.powf(5.0 / 3.0) / 1.0e4,
            max_relative = 1e-12
        );
        assert!(e.a22_kg > 0.0 && e.a66_kg_m2 > 0.0);
    }
}
