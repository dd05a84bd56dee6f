//! Roll damping by Ikeda's component method (the *original* formulation, not the
//! regression of Kawahara et al.): friction, eddy making, hull lift, wave making and
//! bilge keels, each an **equivalent linear** roll damping coefficient B_X(ω, φ_a, U),
//! N·m·s/rad, about the centre of gravity G, for harmonic roll φ = φ_a cos ωt at forward
//! speed U (the energy dissipated per cycle equals that of B_X φ̇).
//!
//! Notation (Ikeda; ITTC 2011): L = Lpp, B the waterline beam, d the draught, C_B, C_m
//! block and midship coefficients, S the wetted surface, ρ, ν, g the water's density,
//! kinematic viscosity and gravity; **OG the distance from the still waterline O down to
//! G, positive when G is below the waterline** (OG = d − KG). Per section: B_s, d_s, its
//! area coefficient σ_s = A_s/(B_s d_s), H₀ = B_s/(2 d_s), and its Lewis form
//! ([`LewisSection`]). Non-dimensional values, as the literature plots them:
//! B̂ = B/(ρ ∇ B²) √(B/(2g)), ω̂ = ω √(B/(2g)).
//!
//! **Friction** (Kato's formula with Ikeda's speed correction; Himeno 1981 §4.1, ITTC
//! 2011 §2.2.3):
//! B_F0 = 0.787 ρ S r_f² √(ων) [1 + 0.00814 (r_f² φ_a² ω/ν)^0.386],
//! r_f = [(0.887 + 0.145 C_B) S/L − 2 OG]/π (the mean distance of the wetted surface
//! from G; it grows as G rises), B_F = B_F0 (1 + 4.1 U/(ω L)).
//!
//! **Eddy making** (Ikeda, Himeno & Tanaka 1978; ITTC 2011 §2.2.4), per unit length
//! B′_E0 = (4/3π) ρ d_s⁴ ω φ_a C_R with
//! C_R = (r_max/d_s)² C_P [(1 − f₁R/d_s)(1 − OG/d_s − f₁R/d_s) + f₂(H₀ − f₁R/d_s)²],
//! f₁ = ½[1 + tanh(20σ − 14)], f₂ = ½[1 − cos πσ] − 1.5[1 − e^{−5(1−σ)}] sin²πσ,
//! C_P = ½[0.87 e^{−γ} − 4 e^{−0.187γ} + 3],
//! γ = √π f₃ [r_max + 2M/H √(A² + B²)] / [2 d_s (1 − OG/d_s) √(H₀′σ′)],
//! f₃ = 1 + 4 e^{−1.65·10⁵ (1−σ)²}, H₀′ = H₀/(1 − OG/d_s), σ′ = (σ − OG/d_s)/(1 − OG/d_s),
//! r_max, ψ the largest distance of the Lewis contour from O and its parameter, and
//! A, B, H the Lewis functions at ψ ([`LewisSection::eddy_coefficient`]); R the bilge
//! radius. C_R < 0 (fine sections, where the formula extrapolates) is taken as 0. B_E0
//! is the integral over the immersed stations; at speed (Ikeda's reduction)
//! B_E = B_E0 (0.04K)²/(1 + (0.04K)²), K = ωL/U.
//!
//! **Lift** (Ikeda; Himeno 1981 §4.3, ITTC 2011 §2.2.2):
//! B_L = (ρ/2) S_L U k_N l_O l_R [1 − 1.4 OG/l_R + 0.7 OG²/(l_O l_R)], S_L = L d,
//! k_N = 2πd/L + κ(4.1 B/L − 0.045), l_O = 0.3d, l_R = 0.5d,
//! κ = 0 for C_m ≤ 0.92, 0.1 for C_m ≤ 0.97, 0.3 above.
//!
//! **Wave** (the zero-speed radiation damping B_W0(ω) comes from the caller — in this
//! engine the strip theory's b₄₄(ω) about G, [`super::strip`]; Ikeda's speed
//! correction, Himeno 1981 §4.2, ITTC 2011 §2.2.1):
//! B_W/B_W0 = ½{A₂ + 1 + (A₂ − 1) tanh[20(τ − 0.3)] + (2A₁ − A₂ − 1) e^{−150(τ−0.25)²}},
//! τ = ωU/g, ξ_d = ω²d/g, A₁ = 1 + ξ_d^{−1.2} e^{−2ξ_d}, A₂ = 0.5 + ξ_d^{−1} e^{−2ξ_d},
//! divided by its value at τ = 0 (so that B_W(0) = B_W0 exactly; a change of 0.14 % for
//! the RoPax, [`wave_speed_factor`]).
//!
//! **Bilge keels** (Ikeda, Komatsu, Himeno & Tanaka 1976; ITTC 2011 §2.2.5.1), from the
//! section at the keels' centre, keels of length l_BK and breadth b_BK on each side at
//! the bilge's 45° point: r = d √[(H₀ − 0.293R/d)² + (1 − OG/d − 0.293R/d)²] its distance
//! from G, f = 1 + 0.3 e^{−160(1−σ)} the velocity increase at the bilge;
//! normal force B_BKN = (8/3π) ρ r³ l_BK b_BK ω φ_a f² C_D,
//! C_D = 22.5 b_BK/(π r φ_a f) + 2.4; hull pressure
//! B_BKH = (4/3π) ρ r² d² ω φ_a f² l_BK (−A₀ C_P⁻ + B₀ C_P⁺), C_P⁺ = 1.2,
//! C_P⁻ = −22.5 b_BK/(π r f φ_a) − 1.2, with the pressure-distribution integrals A₀, B₀
//! of [`bilge_keel_damping`]. Their speed dependence is neglected (Ikeda: small; the keels'
//! own lift and wave parts are not included).
//!
//! **Validity** (Himeno 1981; Kawahara et al. 2011 give the ranges of the data behind
//! the method): conventional displacement hulls, C_B 0.5–0.85, B/d 2.5–4.5,
//! C_m 0.9–0.99, OG/d −1.5…0.2, ω̂ ≤ 1, roll amplitudes up to about 30°, Froude numbers
//! up to about 0.3. The wave correction is fitted for ξ_d of about 0.2–1; at the low
//! roll frequencies of large ships (ξ_d < 0.1) A₁, A₂ grow without bound and the factor
//! reaches 10–20: [`wave_speed_factor`] is used as written, but the reports show it.
//!
//! References:
//! - Y. Himeno, *Prediction of ship roll damping — state of the art*, Univ. of Michigan,
//!   Dept. of Naval Architecture and Marine Engineering, Report 239 (1981).
//! - Y. Ikeda, Y. Himeno, N. Tanaka, *A prediction method for ship roll damping*, Univ.
//!   of Osaka Prefecture, Dept. of Naval Architecture, Report 00405 (1978).
//! - ITTC Recommended Procedure 7.5-02-07-04.5, *Numerical estimation of roll damping*
//!   (2011).
//! - Y. Kawahara, K. Maekawa, Y. Ikeda, *A simple prediction formula of roll damping of
//!   conventional cargo ships on the basis of Ikeda's method and its limitation*, in
//!   Contemporary Ideas on Ship Stability and Capsizing in Waves, Springer (2011)
//!   465–486 (the validation figure of tests/roll_damping.rs).

use std::f64::consts::PI;

use crate::hull::Hull;

/// Lewis form of a section: the conformal map
/// y = M[(1 + a₁) sin ψ − a₃ sin 3ψ], z = M[(1 − a₁) cos ψ + a₃ cos 3ψ]
/// (y to starboard, z down from the waterline O, ψ from the keel ψ = 0 to the waterline
/// ψ = π/2) with the section's beam, draught and area.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LewisSection {
    /// Waterline beam B_s, m.
    pub beam_m: f64,
    /// Draught d_s, m.
    pub draught_m: f64,
    /// Area coefficient σ = A/(B_s d_s) as fitted (clamped into the range of Lewis forms).
    pub area_coefficient: f64,
    /// Lewis coefficient a₁.
    pub a1: f64,
    /// Lewis coefficient a₃.
    pub a3: f64,
    /// Scale M = B_s / (2 (1 + a₁ + a₃)), m.
    pub scale_m: f64,
}

impl LewisSection {
    /// The Lewis form of beam `beam_m`, draught `draught_m` and area coefficient `sigma`
    /// (von Kerczek & Tuck): C₁ = (3 + 4σ/π) + (1 − 4σ/π)((H₀ − 1)/(H₀ + 1))²,
    /// a₃ = (−C₁ + 3 + √(9 − 2C₁))/C₁, a₁ = (1 + a₃)(H₀ − 1)/(H₀ + 1). σ is clamped to
    /// [0.1, 1] and to C₁ ≤ 4.5, where the map stays real. `None` for a non-positive
    /// beam or draught.
    #[must_use]
    pub fn new(beam_m: f64, draught_m: f64, sigma: f64) -> Option<Self> {
        if !(beam_m > 0.0 && draught_m > 0.0 && sigma.is_finite()) {
            return None;
        }
        let h0 = beam_m / (2.0 * draught_m);
        let q = ((h0 - 1.0) / (h0 + 1.0)).powi(2);
        // C₁ is linear in σ: C₁ = 3 + q + (4σ/π)(1 − q); C₁ ≤ 4.5 ⇔ σ ≤ π(1.5 − q)/(4(1 − q)).
        let sigma_max = if q < 1.0 {
            (PI * (1.5 - q) / (4.0 * (1.0 - q))).min(1.0)
        } else {
            1.0
        };
        let sigma = sigma.clamp(0.1, sigma_max);
        let c1 = (3.0 + 4.0 * sigma / PI) + (1.0 - 4.0 * sigma / PI) * q;
        let a3 = (-c1 + 3.0 + (9.0 - 2.0 * c1).max(0.0).sqrt()) / c1;
        let a1 = (1.0 + a3) * (h0 - 1.0) / (h0 + 1.0);
        Some(Self {
            beam_m,
            draught_m,
            area_coefficient: sigma,
            a1,
            a3,
            scale_m: beam_m / (2.0 * (1.0 + a1 + a3)),
        })
    }

    /// Half-beam to draught ratio H₀ = B_s/(2 d_s).
    #[must_use]
    pub fn h0(&self) -> f64 {
        self.beam_m / (2.0 * self.draught_m)
    }

    /// Distance of the contour point ψ from O, m.
    #[must_use]
    pub fn radius_m(&self, psi: f64) -> f64 {
        let (a1, a3) = (self.a1, self.a3);
        let y = (1.0 + a1) * psi.sin() - a3 * (3.0 * psi).sin();
        let z = (1.0 - a1) * psi.cos() + a3 * (3.0 * psi).cos();
        self.scale_m * y.hypot(z)
    }

    /// The largest distance r_max of the contour from O and its ψ, over ψ ∈ [0, π/2]
    /// (a 90-interval scan refined by golden-section search; the closed form of ITTC's
    /// ψ₂ = ½ arccos(a₁(1 + a₃)/(4a₃)) has no root when the maximum is at an end).
    #[must_use]
    pub fn max_radius(&self) -> (f64, f64) {
        let n = 90;
        let step = 0.5 * PI / n as f64;
        let mut best = (0.0, self.radius_m(0.0));
        for i in 1..=n {
            let psi = i as f64 * step;
            let r = self.radius_m(psi);
            if r > best.1 {
                best = (psi, r);
            }
        }
        let (mut lo, mut hi) = ((best.0 - step).max(0.0), (best.0 + step).min(0.5 * PI));
        let phi = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..60 {
            let m1 = hi - phi * (hi - lo);
            let m2 = lo + phi * (hi - lo);
            if self.radius_m(m1) < self.radius_m(m2) {
                lo = m1;
            } else {
                hi = m2;
            }
        }
        let psi = 0.5 * (lo + hi);
        let r = self.radius_m(psi);
        if r >= best.1 { (psi, r) } else { best }
    }

    /// Bilge radius of a section with a circular bilge of the same area coefficient,
    /// R = √(2 B_s d_s (1 − σ)/(4 − π)) (the area lost at two corners is 2R²(1 − π/4)),
    /// at most min(d_s, B_s/2), m.
    #[must_use]
    pub fn bilge_radius_m(&self) -> f64 {
        let (b, d, s) = (self.beam_m, self.draught_m, self.area_coefficient);
        (2.0 * b * d * (1.0 - s).max(0.0) / (4.0 - PI))
            .sqrt()
            .min(d)
            .min(0.5 * b)
    }

    /// Ikeda's eddy-making coefficient C_R of the section for a roll axis `og_m` below
    /// the waterline (module docs); 0 where the formula gives a negative value.
    #[must_use]
    pub fn eddy_coefficient(&self, og_m: f64) -> f64 {
        let (a1, a3, m) = (self.a1, self.a3, self.scale_m);
        let d = self.draught_m;
        let sigma = self.area_coefficient;
        let h0 = self.h0();
        let (psi, r_max) = self.max_radius();
        let a = -2.0 * a3 * (5.0 * psi).cos()
            + a1 * (1.0 - a3) * (3.0 * psi).cos()
            + ((6.0 - 3.0 * a1) * a3 * a3 + (a1 * a1 - 3.0 * a1) * a3 + a1 * a1) * psi.cos();
        let b = -2.0 * a3 * (5.0 * psi).sin()
            + a1 * (1.0 - a3) * (3.0 * psi).sin()
            + ((6.0 + 3.0 * a1) * a3 * a3 + (3.0 * a1 + a1 * a1) * a3 + a1 * a1) * psi.sin();
        let h = 1.0 + a1 * a1 + 9.0 * a3 * a3 + 2.0 * a1 * (1.0 - 3.0 * a3) * (2.0 * psi).cos()
            - 6.0 * a3 * (4.0 * psi).cos();
        let f3 = 1.0 + 4.0 * (-1.65e5 * (1.0 - sigma).powi(2)).exp();
        let og_d = og_m / d;
        let h0p = h0 / (1.0 - og_d);
        let sigma_p = (sigma - og_d) / (1.0 - og_d);
        let gamma = PI.sqrt() * f3 * (r_max + 2.0 * m / h * a.hypot(b))
            / (2.0 * d * (1.0 - og_d) * (h0p * sigma_p).max(1e-12).sqrt());
        let cp = 0.5 * (0.87 * (-gamma).exp() - 4.0 * (-0.187 * gamma).exp() + 3.0);
        let f1 = 0.5 * (1.0 + (20.0 * sigma - 14.0).tanh());
        let f2 = 0.5 * (1.0 - (PI * sigma).cos())
            - 1.5 * (1.0 - (-5.0 * (1.0 - sigma)).exp()) * (PI * sigma).sin().powi(2);
        let rd = f1 * self.bilge_radius_m() / d;
        let c_r =
            (r_max / d).powi(2) * cp * ((1.0 - rd) * (1.0 - og_d - rd) + f2 * (h0 - rd).powi(2));
        c_r.max(0.0)
    }
}

/// Bilge keels: one on each side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BilgeKeels {
    /// Length l_BK of each keel, m.
    pub length_m: f64,
    /// Breadth b_BK (height normal to the hull), m.
    pub breadth_m: f64,
    /// x of the keels' centre from the AP, m.
    pub x_ap_m: f64,
}

/// Normal-force and hull-pressure parts (B_BKN, B_BKH) of the bilge-keel damping,
/// N·m·s/rad, of keels of length `length_m` and breadth `breadth_m` on a section
/// `section` with the roll axis `og_m` below its waterline, at ω, φ_a (module docs).
/// The pressure integrals (ITTC 2011 eq. 2.34): with m₁ = R/d, m₂ = OG/d,
/// m₃ = 1 − m₁ − m₂, m₄ = H₀ − m₁, the extent of the negative pressure
/// S₀ = 0.3π f r φ_a + 1.95 b_BK,
/// m₅ = [0.414H₀ + 0.0651m₁² − (0.382H₀ + 0.0106)m₁]/[(H₀ − 0.215m₁)(1 − 0.215m₁)],
/// m₆ = [0.414H₀ + 0.0651m₁² − (0.382 + 0.0106H₀)m₁]/[(H₀ − 0.215m₁)(1 − 0.215m₁)],
/// m₇ = S₀/d − 0.25πm₁, m₈ = m₇ + 0.414m₁ when S₀ > πR/4, else m₇ = 0,
/// m₈ = 1.414m₁(1 − cos(S₀/R)); A₀ = (m₃ + m₄)m₈ − m₇²,
/// B₀ = m₄³/(3(H₀ − 0.215m₁)) + (1 − m₁)²(2m₃ − m₂)/(6(1 − 0.215m₁)) + m₁(m₃m₅ + m₄m₆).
#[must_use]
pub fn bilge_keel_damping(
    section: &LewisSection,
    og_m: f64,
    length_m: f64,
    breadth_m: f64,
    omega_rad_s: f64,
    amplitude_rad: f64,
    rho_kg_m3: f64,
) -> (f64, f64) {
    let d = section.draught_m;
    let h0 = section.h0();
    let sigma = section.area_coefficient;
    let big_r = section.bilge_radius_m();
    let (w, phi, b) = (omega_rad_s, amplitude_rad.max(1e-6), breadth_m);
    let r = d
        * ((h0 - 0.293 * big_r / d).powi(2) + (1.0 - og_m / d - 0.293 * big_r / d).powi(2)).sqrt();
    let f = 1.0 + 0.3 * (-160.0 * (1.0 - sigma)).exp();
    let kc_term = 22.5 * b / (PI * r * phi * f);
    let c_d = kc_term + 2.4;
    let normal = 8.0 / (3.0 * PI) * rho_kg_m3 * r.powi(3) * length_m * b * w * phi * f * f * c_d;
    let s0 = 0.3 * PI * f * r * phi + 1.95 * b;
    let m1 = big_r / d;
    let m2 = og_m / d;
    let m3 = 1.0 - m1 - m2;
    let m4 = h0 - m1;
    let den = (h0 - 0.215 * m1) * (1.0 - 0.215 * m1);
    let m5 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 * h0 + 0.0106) * m1) / den;
    let m6 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 + 0.0106 * h0) * m1) / den;
    let (m7, m8) = if s0 > 0.25 * PI * big_r {
        let m7 = s0 / d - 0.25 * PI * m1;
        (m7, m7 + 0.414 * m1)
    } else {
        (0.0, 1.414 * m1 * (1.0 - (s0 / big_r.max(1e-9)).cos()))
    };
    let a0 = (m3 + m4) * m8 - m7 * m7;
    let b0 = m4.powi(3) / (3.0 * (h0 - 0.215 * m1))
        + (1.0 - m1).powi(2) * (2.0 * m3 - m2) / (6.0 * (1.0 - 0.215 * m1))
        + m1 * (m3 * m5 + m4 * m6);
    let cp_minus = -kc_term - 1.2;
    let cp_plus = 1.2;
    let hull_pressure = 4.0 / (3.0 * PI)
        * rho_kg_m3
        * r
        * r
        * d
        * d
        * w
        * phi
        * f
        * f
        * length_m
        * (-a0 * cp_minus + b0 * cp_plus);
    (normal, hull_pressure)
}

/// Ikeda's speed correction of the wave damping, B_W(U)/B_W0 (module docs), for roll
/// frequency `omega_rad_s`, speed `speed_m_s` and draught `draught_m`, divided by its
/// value at U = 0 so that it is exactly 1 at rest (the formula as published gives
/// 1 + ½(2A₁ − A₂ − 1)e^{−9.375} + O(e^{−12}) there: 1.0014 for the RoPax's ξ_d = 0.068,
/// 1.00005 for ξ_d = 0.4).
#[must_use]
pub fn wave_speed_factor(omega_rad_s: f64, speed_m_s: f64, draught_m: f64, g_m_s2: f64) -> f64 {
    let tau = omega_rad_s * speed_m_s.abs() / g_m_s2;
    let xi = (omega_rad_s * omega_rad_s * draught_m / g_m_s2).max(1e-6);
    let e = (-2.0 * xi).exp();
    let a1 = 1.0 + xi.powf(-1.2) * e;
    let a2 = 0.5 + e / xi;
    let ikeda = |tau: f64| {
        0.5 * (a2
            + 1.0
            + (a2 - 1.0) * (20.0 * (tau - 0.3)).tanh()
            + (2.0 * a1 - a2 - 1.0) * (-150.0 * (tau - 0.25).powi(2)).exp())
    };
    ikeda(tau) / ikeda(0.0)
}

/// Ikeda's reduction of the eddy damping with speed,
/// B_E/B_E0 = (0.04K)²/(1 + (0.04K)²) with K = ωL/U, written as
/// (0.04ωL)²/(U² + (0.04ωL)²) so that it is 1 at U = 0.
#[must_use]
pub fn eddy_speed_factor(omega_rad_s: f64, speed_m_s: f64, lpp_m: f64) -> f64 {
    let k = (0.04 * omega_rad_s * lpp_m).powi(2);
    if k == 0.0 {
        return if speed_m_s == 0.0 { 1.0 } else { 0.0 };
    }
    k / (speed_m_s * speed_m_s + k)
}

/// The factor B̂/B = √(B/(2g))/(ρ ∇ B²) that makes a roll damping coefficient
/// non-dimensional as Ikeda and Himeno plot it, 1/(N·m·s).
#[must_use]
pub fn nondimensional_factor(rho_kg_m3: f64, volume_m3: f64, beam_m: f64, g_m_s2: f64) -> f64 {
    (beam_m / (2.0 * g_m_s2)).sqrt() / (rho_kg_m3 * volume_m3 * beam_m * beam_m)
}

/// The equivalent linear roll damping coefficients of Ikeda's components at one
/// (ω, φ_a, U), about G, N·m·s/rad.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct IkedaComponents {
    /// Friction B_F.
    pub friction: f64,
    /// Eddy making B_E.
    pub eddy: f64,
    /// Hull lift B_L.
    pub lift: f64,
    /// Wave making B_W.
    pub wave: f64,
    /// Bilge keels, normal force B_BKN.
    pub bilge_keel_normal: f64,
    /// Bilge keels, hull pressure B_BKH.
    pub bilge_keel_hull_pressure: f64,
}

impl IkedaComponents {
    /// The sum B_eq, N·m·s/rad.
    #[must_use]
    pub fn total(&self) -> f64 {
        self.friction
            + self.eddy
            + self.lift
            + self.wave
            + self.bilge_keel_normal
            + self.bilge_keel_hull_pressure
    }
}

/// One immersed station as the eddy component sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkedaStation {
    /// x from the AP, m.
    pub x_ap_m: f64,
    /// Integration weight along x, m.
    pub weight_m: f64,
    /// Its Lewis form at the draught.
    pub lewis: LewisSection,
    /// Ikeda's C_R for the ship's roll axis.
    pub eddy_coefficient: f64,
}

/// The per-ship precomputation of Ikeda's method: main particulars, the stations'
/// Lewis forms and eddy coefficients, the bilge keels' section. Evaluate with
/// [`IkedaShip::components`].
#[derive(Clone, Debug, PartialEq)]
pub struct IkedaShip {
    /// Lpp, m.
    pub lpp_m: f64,
    /// Waterline beam, m.
    pub beam_m: f64,
    /// Draught, m.
    pub draught_m: f64,
    /// Block coefficient.
    pub block_coefficient: f64,
    /// Midship section coefficient.
    pub midship_coefficient: f64,
    /// Wetted surface S, m².
    pub wetted_surface_m2: f64,
    /// OG = d − KG: the roll axis G below the still waterline (negative when G is above
    /// it), m.
    pub og_m: f64,
    /// Water density, kg/m³.
    pub rho_kg_m3: f64,
    /// Kinematic viscosity, m²/s.
    pub nu_m2_s: f64,
    /// Gravity, m/s².
    pub g_m_s2: f64,
    /// The immersed stations (deeper than 5 % of d).
    pub stations: Vec<IkedaStation>,
    /// Bilge keels and the Lewis form of the section at their centre.
    pub bilge_keels: Option<(BilgeKeels, LewisSection)>,
}

/// Main particulars and water of [`IkedaShip::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkedaParticulars {
    /// Lpp, m.
    pub lpp_m: f64,
    /// Waterline beam, m.
    pub beam_m: f64,
    /// Draught (even keel), m.
    pub draught_m: f64,
    /// Block coefficient.
    pub block_coefficient: f64,
    /// Wetted surface, m².
    pub wetted_surface_m2: f64,
    /// KG above the baseline, m.
    pub kg_m: f64,
    /// Water density, kg/m³.
    pub rho_kg_m3: f64,
    /// Kinematic viscosity, m²/s.
    pub nu_m2_s: f64,
    /// Gravity, m/s².
    pub g_m_s2: f64,
}

/// Beam, draught and area of a hull station cut at `draught_m` (trapezoids along its
/// half-breadth polyline), or `None` when it is not immersed.
fn station_form(polyline: &[[f64; 2]], draught_m: f64) -> Option<(f64, f64, f64)> {
    let keel = polyline.first()?[0];
    if keel >= draught_m {
        return None;
    }
    let mut area_half = 0.0;
    let mut beam_half = 0.0;
    for w in polyline.windows(2) {
        let ([z0, y0], [z1, y1]) = (w[0], w[1]);
        if z0 >= draught_m {
            break;
        }
        let (z1c, y1c) = if z1 > draught_m && z1 > z0 {
            (draught_m, y0 + (y1 - y0) * (draught_m - z0) / (z1 - z0))
        } else {
            (z1, y1)
        };
        area_half += 0.5 * (y0 + y1c) * (z1c - z0);
        beam_half = y1c;
    }
    Some((2.0 * beam_half, draught_m - keel, 2.0 * area_half))
}

impl IkedaShip {
    /// The precomputation for `hull` at the particulars `p` with optional bilge keels.
    /// Stations immersed less than 5 % of the draught are left out (as in the strip
    /// theory); the keels' section is the station nearest to their centre, the midship
    /// coefficient that of the station nearest to Lpp/2.
    #[must_use]
    pub fn new(hull: &Hull, p: &IkedaParticulars, bilge_keels: Option<BilgeKeels>) -> Self {
        let d = p.draught_m;
        let og = d - p.kg_m;
        let mut stations = Vec::new();
        for s in &hull.sections {
            let Some((b, ds, area)) = station_form(&s.half_breadths, d) else {
                continue;
            };
            if ds < 0.05 * d || b <= 0.0 {
                continue;
            }
            let Some(lewis) = LewisSection::new(b, ds, area / (b * ds)) else {
                continue;
            };
            // The roll axis lies OG below the waterline for every station.
            stations.push(IkedaStation {
                x_ap_m: s.x_ap_m,
                weight_m: s.weight_m,
                lewis,
                eddy_coefficient: lewis.eddy_coefficient(og),
            });
        }
        let midship_coefficient = hull
            .sections
            .iter()
            .min_by(|a, b| {
                (a.x_ap_m - 0.5 * p.lpp_m)
                    .abs()
                    .total_cmp(&(b.x_ap_m - 0.5 * p.lpp_m).abs())
            })
            .and_then(|s| station_form(&s.half_breadths, d))
            .map_or(1.0, |(b, ds, area)| area / (b * ds));
        let bilge_keels = bilge_keels.and_then(|k| {
            stations
                .iter()
                .min_by(|a, b| {
                    (a.x_ap_m - k.x_ap_m)
                        .abs()
                        .total_cmp(&(b.x_ap_m - k.x_ap_m).abs())
                })
                .map(|s| (k, s.lewis))
        });
        Self {
            lpp_m: p.lpp_m,
            beam_m: p.beam_m,
            draught_m: d,
            block_coefficient: p.block_coefficient,
            midship_coefficient,
            wetted_surface_m2: p.wetted_surface_m2,
            og_m: og,
            rho_kg_m3: p.rho_kg_m3,
            nu_m2_s: p.nu_m2_s,
            g_m_s2: p.g_m_s2,
            stations,
            bilge_keels,
        }
    }

    /// Kato's mean radius r_f = [(0.887 + 0.145 C_B) S/L − 2 OG]/π, m.
    #[must_use]
    pub fn friction_radius_m(&self) -> f64 {
        ((0.887 + 0.145 * self.block_coefficient) * self.wetted_surface_m2 / self.lpp_m
            - 2.0 * self.og_m)
            / PI
    }

    /// Friction B_F(ω, φ_a, U), N·m·s/rad.
    #[must_use]
    pub fn friction(&self, omega_rad_s: f64, amplitude_rad: f64, speed_m_s: f64) -> f64 {
        let (w, nu) = (omega_rad_s, self.nu_m2_s);
        let r = self.friction_radius_m();
        let turbulent = 0.00814 * (r * r * amplitude_rad * amplitude_rad * w / nu).powf(0.386);
        let b0 = 0.787
            * self.rho_kg_m3
            * self.wetted_surface_m2
            * r
            * r
            * (w * nu).sqrt()
            * (1.0 + turbulent);
        b0 * (1.0 + 4.1 * speed_m_s.abs() / (w * self.lpp_m))
    }

    /// The quadratic coefficient of the zero-speed eddy damping,
    /// B_E0/((8/3π) ω φ_a) = ½ ρ ∫ d_s⁴ C_R dx, N·m·s²/rad².
    #[must_use]
    pub fn eddy_quadratic_zero_speed(&self) -> f64 {
        0.5 * self.rho_kg_m3
            * self
                .stations
                .iter()
                .map(|s| s.weight_m * s.lewis.draught_m.powi(4) * s.eddy_coefficient)
                .sum::<f64>()
    }

    /// Eddy B_E(ω, φ_a, U), N·m·s/rad.
    #[must_use]
    pub fn eddy(&self, omega_rad_s: f64, amplitude_rad: f64, speed_m_s: f64) -> f64 {
        8.0 / (3.0 * PI)
            * omega_rad_s
            * amplitude_rad
            * self.eddy_quadratic_zero_speed()
            * eddy_speed_factor(omega_rad_s, speed_m_s, self.lpp_m)
    }

    /// Lift B_L(U), N·m·s/rad.
    #[must_use]
    pub fn lift(&self, speed_m_s: f64) -> f64 {
        let (l, b, d, og) = (self.lpp_m, self.beam_m, self.draught_m, self.og_m);
        let cm = self.midship_coefficient;
        let kappa = if cm <= 0.92 {
            0.0
        } else if cm <= 0.97 {
            0.1
        } else {
            0.3
        };
        let k_n = 2.0 * PI * d / l + kappa * (4.1 * b / l - 0.045);
        let (l_o, l_r) = (0.3 * d, 0.5 * d);
        0.5 * self.rho_kg_m3
            * l
            * d
            * speed_m_s.abs()
            * k_n
            * l_o
            * l_r
            * (1.0 - 1.4 * og / l_r + 0.7 * og * og / (l_o * l_r))
    }

    /// Bilge keels (B_BKN, B_BKH) at (ω, φ_a), N·m·s/rad; zeros without keels.
    #[must_use]
    pub fn bilge_keel(&self, omega_rad_s: f64, amplitude_rad: f64) -> (f64, f64) {
        self.bilge_keels.map_or((0.0, 0.0), |(k, section)| {
            // The roll axis relative to that section's waterline is the ship's OG.
            bilge_keel_damping(
                &section,
                self.og_m,
                k.length_m,
                k.breadth_m,
                omega_rad_s,
                amplitude_rad,
                self.rho_kg_m3,
            )
        })
    }

    /// All components at (ω, φ_a, U), with the zero-speed wave damping
    /// `wave_zero_speed` = B_W0(ω) (N·m·s/rad) from the radiation data.
    #[must_use]
    pub fn components(
        &self,
        omega_rad_s: f64,
        amplitude_rad: f64,
        speed_m_s: f64,
        wave_zero_speed: f64,
    ) -> IkedaComponents {
        let (bk_n, bk_h) = self.bilge_keel(omega_rad_s, amplitude_rad);
        IkedaComponents {
            friction: self.friction(omega_rad_s, amplitude_rad, speed_m_s),
            eddy: self.eddy(omega_rad_s, amplitude_rad, speed_m_s),
            lift: self.lift(speed_m_s),
            wave: wave_zero_speed
                * wave_speed_factor(omega_rad_s, speed_m_s, self.draught_m, self.g_m_s2),
            bilge_keel_normal: bk_n,
            bilge_keel_hull_pressure: bk_h,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// A Lewis form reproduces the beam, the draught and the area it was fitted to:
    /// B/2 at ψ = π/2, d at ψ = 0, and the area of the map ½∮(y dz − z dy).
    #[test]
    fn val_lewis_form_reproduces_beam_draught_area() {
        for &(b, d, s) in &[(25.0, 6.1, 0.98), (16.0, 8.0, 0.8), (10.0, 5.0, 0.6)] {
            let l = LewisSection::new(b, d, s).unwrap();
            assert_relative_eq!(l.radius_m(0.5 * PI), 0.5 * b, max_relative = 1e-12);
            assert_relative_eq!(l.radius_m(0.0), d, max_relative = 1e-12);
            // Area of the half section by the trapezoidal rule on the contour.
            let n = 4000;
            let pt = |psi: f64| {
                let y = l.scale_m * ((1.0 + l.a1) * psi.sin() - l.a3 * (3.0 * psi).sin());
                let z = l.scale_m * ((1.0 - l.a1) * psi.cos() + l.a3 * (3.0 * psi).cos());
                (y, z)
            };
            let mut area = 0.0;
            for i in 0..n {
                let (y0, z0) = pt(0.5 * PI * i as f64 / n as f64);
                let (y1, z1) = pt(0.5 * PI * (i + 1) as f64 / n as f64);
                area += 0.5 * (y0 * z1 - y1 * z0);
            }
            assert_relative_eq!(2.0 * area.abs(), s * b * d, max_relative = 1e-5);
        }
    }

    /// The bilge radius of a circular-bilge section returns its area coefficient.
    #[test]
    fn val_bilge_radius_matches_area_coefficient() {
        let (b, d) = (20.0, 8.0);
        let r: f64 = 2.0;
        let sigma = 1.0 - 2.0 * r * r * (1.0 - PI / 4.0) / (b * d);
        let l = LewisSection::new(b, d, sigma).unwrap();
        assert_relative_eq!(l.bilge_radius_m(), r, max_relative = 1e-12);
    }

    /// Analytic limits: no lift at rest, wave factor 1 at rest, the eddy reduction
    /// (0.04K)²/(1+(0.04K)²) → 0 as U grows (and ½ at K = 25).
    #[test]
    fn inv_speed_limits() {
        assert_eq!(wave_speed_factor(0.33, 0.0, 6.1, 9.81), 1.0);
        assert_eq!(wave_speed_factor(1.0, 0.0, 3.0, 9.81), 1.0);
        assert_relative_eq!(eddy_speed_factor(0.5, 0.0, 100.0), 1.0);
        // K = ωL/U = 25 ⇒ 0.04 K = 1 ⇒ ½.
        assert_relative_eq!(eddy_speed_factor(0.5, 0.5 * 100.0 / 25.0, 100.0), 0.5);
        assert!(eddy_speed_factor(0.3, 20.0, 158.0) < 0.03);
        let f = |u: f64| eddy_speed_factor(0.3, u, 158.0);
        assert!(f(2.0) > f(4.0) && f(4.0) > f(8.0));
    }
}
