//! The second-order difference-frequency sway force and roll moment of the non-linear
//! Froude–Krylov + hydrostatic force (both paths) on a captive wall-sided box in a
//! bichromatic beam sea, against the closed form (docs/second-order-roll.md).
//!
//! ## The pressure the engine integrates
//! `forces::froude_krylov` (module docs; `PreparedWaves::scaled_pressure_head_m`, the
//! panel path; the sectional path's local field has the same form at the waterline):
//! Z down from the calm surface, θ_j = ω_j t − k_j ξ + ε_j,
//!
//! - Z ≥ 0: p/ρg = Z + Σ a_j e^{−k_j Z} cos θ_j (Airy, deep water, decay from the mean
//!   level, **not** the Wheeler-stretched pressure of `waves::kinematics`),
//! - Z < 0: p/ρg = Z + ζ (the hydrostatic extension into a crest),
//!
//! clipped at p = 0, integrated over the instantaneous wetted hull.
//!
//! ## The closed form on a wall-sided box
//! Box of length L, half beam b, draught D, held upright at its calm-water position, the
//! waves travelling to starboard (β = 90°, ship heading north, ξ = y). On the wall at
//! y = ±b, with ζ± = ζ(±b, t):
//!
//! - crest (ζ± > 0): ∫_{−ζ}^{0} (Z + ζ) dZ = ζ²/2 above the mean level;
//! - trough (ζ± < 0): the wall is dry down to Z* = −ζ(1 + O(ka)), and the Airy pressure
//!   there, ≈ Z + ζ, integrates to ∫_0^{Z*} (Z + ζ) dZ = −ζ²/2 that is removed.
//!
//! So on each wall, at second order in a, the force per unit length is ½ρgζ±², pointing
//! into the hull, acting at the calm waterline (its centroid ζ/3 from it is third
//! order). The bottom pressure and everything below the calm waterline are linear in a
//! (the Airy pressure is not stretched), so they add nothing at second order, and no
//! heave force arises. With the outward normals ∓y and K = y F_z − z F_y about the CG
//! (body z down; the calm waterline at body z = −z_G, z_G = D − KG the CG's depth
//! below it):
//!
//! F_y⁽²⁾ = ½ρgL (ζ₋² − ζ₊²),   K⁽²⁾ = z_G F_y⁽²⁾,   F_z⁽²⁾ = 0.
//!
//! For two components the part of ζ² at the difference frequency Δω = ω₁ − ω₂ is
//! a₁a₂ cos(Δω t − Δk y + Δε), Δk = k₁ − k₂ = (ω₁² − ω₂²)/g, Δε = ε₁ − ε₂, so
//!
//! F_y,Δ = −ρgL a₁a₂ sin(Δk b) sin(Δω t + Δε) = Re[i ρgL a₁a₂ sin(Δk b) e^{iΔε} e^{iΔωt}],
//!
//! and K_Δ = z_G F_y,Δ. It has no mean part for the incident wave (a beam sea drives a
//! wall-sided hull only through the phase difference of the two walls, sin(Δk b)).
//!
//! ## The test
//! The frequencies are chosen commensurate, ω₂ = nΔω, ω₁ = (n + 1)Δω with
//! Δω = 0.33 rad/s (the RoPax's ω_φ), so the force record is periodic in T = 2π/Δω and
//! the discrete Fourier coefficient at Δω of 256 samples over T is the Δω part of the
//! record exactly (up to aliasing of harmonics above 128Δω); first-order terms are at ω₁
//! and ω₂. The record's Δω part per a₁a₂ is Q(s) = Q₂ + s Q₃ + O(s²) at amplitude scale
//! s: besides the second-order Q₂ of the closed form, the clipping is not analytic —
//! in a crest the wall carries exactly ζ²/2 above the mean level, in a trough
//! ζ²/(2(1 − ζ_k)), ζ_k = Σ a_j k_j cos θ_j (the Airy decay below the mean level) — so a
//! crest–trough asymmetry ½ ζ² ζ_k H(−ζ), cubic in a but with a Δω part (its mean over a
//! wave varies with the group envelope), adds a relative O(ka): 1–2 % at the amplitudes
//! here (printed), of the model, not an error. The test separates the orders by
//! Richardson in the wave scale (`force_scaled`), Q₂ = 2 Q(½) − Q(1), leaving O((ka)²)
//! ≈ 1e-3; sectional and panel paths must give the closed form's complex amplitude
//! within 0.5 % of its magnitude for sway and roll (measured: ≤ 0.05 %), and a heave
//! part below 0.5 % of the sway part (measured: 0).

use rustfft::num_complex::Complex64;

use rollrisk::config::ship::ShipConfig;
use rollrisk::forces::froude_krylov::WaveForce;
use rollrisk::forces::froude_krylov::panel::{PanelFroudeKrylov, PanelOptions};
use rollrisk::forces::froude_krylov::sectional::SectionalFroudeKrylov;
use rollrisk::ship::Ship;
use rollrisk::waves::realisation::WaveComponents;

/// Box length, beam, draught, deck height and KG, m: RoPax-like in section (b = 12 m,
/// CG 3 m above the waterline), so that Δk b ≈ 1 and the lever is of the RoPax's sign.
const LENGTH_M: f64 = 30.0;
const HALF_BEAM_M: f64 = 12.0;
const DRAUGHT_M: f64 = 6.0;
const DEPTH_M: f64 = 15.0;
const KG_M: f64 = 9.0;

/// A wall-sided box: seven rectangular stations 5 m apart (constant added masses given:
/// they do not enter the captive force, and the estimates do not suit so short a box).
fn box_ship(dir: &std::path::Path) -> Ship {
    let mut csv = String::from("x_m,z_m,half_breadth_m\n");
    for i in 0..7 {
        let x = 5.0 * f64::from(i);
        csv += &format!("{x},0,0\n{x},0,{HALF_BEAM_M}\n{x},{DEPTH_M},{HALF_BEAM_M}\n");
    }
    std::fs::write(dir.join("box.csv"), csv).unwrap();
    let text = format!(
        r#"name = "wall-sided box"
[hull]
offsets = "box.csv"
lpp_m = {LENGTH_M}
draught_m = {DRAUGHT_M}
closed_at_m = {DEPTH_M}
[mass]
lcg_m = {lcg}
kg_m = {KG_M}
kxx_m = 8.0
kyy_m = 8.0
kzz_m = 8.0
[added_mass]
a11_kg = 2.0e5
a22_kg = 4.0e6
a33_kg = 8.0e6
a44_kg_m2 = 5.0e7
a55_kg_m2 = 3.0e8
a66_kg_m2 = 3.0e8
[resistance]
method = "ct_table"
ct = [[0.0, 0.004], [1.0, 0.004]]
[propellers]
count = 1
diameter_m = 3.0
kt = [0.4, -0.3]
wake_fraction = 0.1
thrust_deduction = 0.1
x_ap_m = 1.0
z_bl_m = 2.0
[rudders]
count = 1
area_m2 = 5.0
span_m = 3.0
x_ap_m = 0.5
z_bl_m = 2.0
"#,
        lcg = 0.5 * LENGTH_M
    );
    let path = dir.join("box.toml");
    std::fs::write(&path, text).unwrap();
    Ship::from_config(&ShipConfig::from_file(&path).unwrap()).unwrap()
}

/// The force of a path at time t (s) and wave scale s: body axes, about the CG.
type ForceAt<'a> = dyn Fn(f64, f64) -> [f64; 6] + 'a;

/// Samples per difference-frequency period.
const SAMPLES: usize = 256;

/// The complex amplitude X at Δω of the periodic record f(t_n), t_n = nT/N, with
/// f ≈ Re[X e^{iΔωt}]: X = (2/N) Σ f(t_n) e^{−iΔω t_n}.
fn at_difference_frequency(f: &[[f64; 6]], dof: usize) -> Complex64 {
    let n = f.len() as f64;
    f.iter()
        .enumerate()
        .map(|(i, v)| {
            let phase = -std::f64::consts::TAU * i as f64 / n;
            Complex64::from_polar(2.0 * v[dof] / n, phase)
        })
        .sum()
}

/// The closed form (module docs) matched by both paths for three frequency pairs.
#[test]
fn val_difference_frequency_roll_moment_of_a_box_is_the_waterline_term() {
    let dir = tempfile::tempdir().unwrap();
    let ship = box_ship(dir.path());
    let hull = ship.wetted_hull().unwrap();
    let (rho_g, g) = (hull.rho_g_n_m3(), hull.g_m_s2());
    let (z_g_earth, pitch) = hull.equilibrium();
    // The calm-water equilibrium of the box: CG at D − KG below the surface, no trim.
    let z_g = DRAUGHT_M - KG_M;
    assert!(
        (z_g_earth - z_g).abs() < 1e-3 && pitch.abs() < 1e-6,
        "{z_g_earth} {pitch}"
    );
    let sectional = SectionalFroudeKrylov::new(&hull);
    let panel = PanelFroudeKrylov::new(&hull, PanelOptions::default()).unwrap();
    let rest = hull.equilibrium_state(0.0);
    let d_omega = 0.33;
    let period = std::f64::consts::TAU / d_omega;
    let (a1, a2) = (0.15, 0.10);
    for (n, eps1, eps2) in [(2.0, 0.3, 1.4), (3.0, 2.0, 0.1), (4.0, 4.0, 5.5)] {
        let (w1, w2) = ((n + 1.0) * d_omega, n * d_omega);
        let waves = WaveComponents {
            omega_rad_s: vec![w1, w2],
            wavenumber_per_m: vec![w1 * w1 / g, w2 * w2 / g],
            amplitude_m: vec![a1, a2],
            phase_rad: vec![eps1, eps2],
            direction_rad: std::f64::consts::FRAC_PI_2,
        };
        let dk = (w1 * w1 - w2 * w2) / g;
        let sway = Complex64::new(0.0, rho_g * LENGTH_M * a1 * a2 * (dk * HALF_BEAM_M).sin())
            * Complex64::from_polar(1.0, eps1 - eps2);
        let roll = sway * z_g;
        let sect_run = sectional.prepare_waves(&waves).unwrap();
        let panel_run = panel.prepare_waves(&waves).unwrap();
        let times: Vec<f64> = (0..SAMPLES)
            .map(|i| period * i as f64 / SAMPLES as f64)
            .collect();
        // The Δω amplitudes of sway, heave and roll per a₁a₂ at amplitude scale s.
        let per_a1a2 = |force: &ForceAt<'_>, scale: f64| -> [Complex64; 3] {
            let record: Vec<[f64; 6]> = times.iter().map(|&t| force(t, scale)).collect();
            [1, 2, 3].map(|d| at_difference_frequency(&record, d) / (a1 * a2 * scale * scale))
        };
        let sect = |t: f64, s: f64| {
            sectional
                .force_scaled(&rest, &sect_run, t, s)
                .to_vector()
                .into()
        };
        let pan = |t: f64, s: f64| {
            panel
                .force_scaled(&rest, &panel_run, t, s)
                .to_vector()
                .into()
        };
        let paths: [(&str, &ForceAt<'_>); 2] = [("sectional", &sect), ("panel", &pan)];
        for (name, force) in paths {
            // Q(s) = Q₂ + s Q₃ + O(s²): the second-order coefficient by Richardson,
            // Q₂ = 2 Q(½) − Q(1).
            let full = per_a1a2(force, 1.0);
            let half = per_a1a2(force, 0.5);
            let q: [Complex64; 3] = std::array::from_fn(|i| 2.0 * half[i] - full[i]);
            let (y, z, k) = (q[0] * a1 * a2, q[1] * a1 * a2, q[2] * a1 * a2);
            let (ey, ek) = (
                (y - sway).norm() / sway.norm(),
                (k - roll).norm() / roll.norm(),
            );
            let raw = full[2] * a1 * a2;
            eprintln!(
                "ω₁ {w1:.2} ω₂ {w2:.2} {name}: Y {:.2} N ∠{:+.3} (closed form {:.2} ∠{:+.3}, \
                 error {:.3} %), K {:.1} N·m (closed form {:.1}, error {:.3} %), |Z| {:.2} N; \
                 at a₁ {a1} m, a₂ {a2} m the record's K is {:.1} N·m ({:+.2} %: the third-order \
                 crest–trough term)",
                y.norm(),
                y.arg(),
                sway.norm(),
                sway.arg(),
                100.0 * ey,
                k.norm(),
                roll.norm(),
                100.0 * ek,
                z.norm(),
                raw.norm(),
                100.0 * (raw.norm() / roll.norm() - 1.0)
            );
            assert!(ey < 5e-3, "{name} ω₁ {w1}: sway {y} vs {sway}");
            assert!(ek < 5e-3, "{name} ω₁ {w1}: roll {k} vs {roll}");
            assert!(z.norm() < 5e-3 * sway.norm(), "{name} ω₁ {w1}: heave {z}");
        }
    }
}
