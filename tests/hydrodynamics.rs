//! Strip theory of the reference RoPax and its retardation kernels.

use nalgebra::Matrix6;
use rollrisk::hydro::retardation::{KernelOptions, RetardationKernels};
use rollrisk::hydro::strip::StripModel;

use crate::common::ropax;

type StripData = (
    rollrisk::ship::Ship,
    StripModel,
    rollrisk::hydro::coefficients::RadiationCoefficients,
);

/// The RoPax strip coefficients at zero speed on the engine's default band, 0.05 to
/// 5 rad/s by 0.05 (sway and yaw damping of the flat end sections are still a quarter
/// of their peak at 2.5 rad/s, so the band must reach well past the wave range for the
/// kernels). Computed once for all tests.
fn ropax_strip() -> &'static StripData {
    static DATA: std::sync::OnceLock<StripData> = std::sync::OnceLock::new();
    DATA.get_or_init(compute_ropax_strip)
}

fn compute_ropax_strip() -> StripData {
    let ship = ropax();
    let model = crate::common::strip_model(&ship);
    let omega: Vec<f64> = (0..100).map(|i| 0.05 + 0.05 * f64::from(i)).collect();
    let a11 = ship.mass_matrix.added[(0, 0)];
    let coeffs = model.radiation(&omega, 0.0, a11).unwrap();
    (ship, model, coeffs)
}

/// Physical checks of the RoPax strip coefficients at zero speed: a and b symmetric
/// (reciprocity), b_ii ≥ 0 (radiated energy), heave damping falling towards the high
/// end, and a33 tending to the infinite-frequency value from above.
#[test]
fn inv_ropax_strip_coefficients_are_physical() {
    let (_, model, c) = ropax_strip();
    for (k, (a, b)) in c.added_mass.iter().zip(&c.damping).enumerate() {
        let w = c.omega_rad_s[k];
        assert!(
            (a - a.transpose()).norm() <= 0.02 * a.norm(),
            "a not symmetric at ω = {w}"
        );
        assert!(
            (b - b.transpose()).norm() <= 0.05 * b.norm().max(1.0),
            "b not symmetric at ω = {w}"
        );
        for i in 1..6 {
            assert!(b[(i, i)] >= -1e-6 * b.norm(), "b[{i}{i}] < 0 at ω = {w}");
        }
    }
    let b33: Vec<f64> = c.damping.iter().map(|b| b[(2, 2)]).collect();
    let peak = b33.iter().copied().fold(0.0, f64::max);
    // Heave damping vanishes at both ends: b33 ∝ ω as ω → 0 (the radiated wave amplitude
    // ratio goes as KB) and decays with e^{−2KT} at high frequency.
    for w in [0.005, 8.0] {
        let (_, b) = rollrisk::hydro::strip::strip_matrices(&model.strips(w).unwrap(), w, 0.0);
        assert!(
            b[(2, 2)] < 0.05 * peak,
            "b33({w}) = {:.3e} of peak {peak:.3e}",
            b[(2, 2)]
        );
    }
    let a_inf = c.added_mass_inf.unwrap();
    let a33_last = c.added_mass[c.added_mass.len() - 1][(2, 2)];
    assert!(
        (a33_last - a_inf[(2, 2)]).abs() < 0.1 * a_inf[(2, 2)],
        "{a33_last} vs {}",
        a_inf[(2, 2)]
    );
    eprintln!(
        "RoPax strip: a33∞ = {:.4e} kg ({:.2} m), b33 peak {peak:.4e} kg/s",
        a_inf[(2, 2)],
        a_inf[(2, 2)] / 1.411e7
    );
}

/// Kernel round trip for the RoPax strip data: b(ω) and a(ω) rebuilt from each kernel
/// (cosine and sine transforms, with the strip theory's own a∞) match the input within
/// 3 % of the entry's largest value over the input band.
#[test]
fn val_ropax_strip_kernel_round_trip() {
    let (_, _, c) = ropax_strip();
    let k = RetardationKernels::compute(c, Matrix6::zeros(), KernelOptions::default()).unwrap();
    let r = k.reconstruct(&c.omega_rad_s);
    for (i, j) in [
        (1, 1),
        (2, 2),
        (3, 3),
        (4, 4),
        (5, 5),
        (1, 3),
        (2, 4),
        (1, 5),
    ] {
        let b_max = c
            .damping
            .iter()
            .map(|m| m[(i, j)].abs())
            .fold(0.0, f64::max);
        let a_max = c
            .added_mass
            .iter()
            .map(|m| m[(i, j)].abs())
            .fold(0.0, f64::max);
        let mut worst_b = 0.0f64;
        let mut worst_a = 0.0f64;
        for (n, _) in c.omega_rad_s.iter().enumerate() {
            worst_b = worst_b.max((r.damping[n][(i, j)] - c.damping[n][(i, j)]).abs() / b_max);
            worst_a =
                worst_a.max((r.added_mass[n][(i, j)] - c.added_mass[n][(i, j)]).abs() / a_max);
        }
        eprintln!(
            "kernel ({},{}) round trip: b {:.2} %, a {:.2} % of the entry's max; memory {:.0} s",
            i + 1,
            j + 1,
            100.0 * worst_b,
            100.0 * worst_a,
            k.memory_s()
        );
        assert!(worst_b < 0.03, "b{}{}: {worst_b}", i + 1, j + 1);
        assert!(worst_a < 0.03, "a{}{}: {worst_a}", i + 1, j + 1);
    }
}
