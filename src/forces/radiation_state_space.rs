//! State-space radiation memory: the Cummins convolution replaced by a few complex
//! exponential states per kernel entry, fitted with the matrix-pencil method. A drop-in
//! alternative to [`RadiationMemory`] whose step cost does not depend on the memory length.
//!
//! The memory force is the one of [`crate::forces::radiation`],
//!
//! μ_i(t) = −Σ_j ∫₀^∞ k_ij(τ) ν_j(t − τ) dτ,
//!
//! body frame at the CG, i influenced and j radiating DOF (surge … yaw), ν in m/s and
//! rad/s, k_ij in kg/s² for two translations (N·m per rad/s per s and so on for the
//! rotations, as the DOFs require), μ in N or N·m. The kept (i, j) entries are exactly
//! those of [`RadiationMemory`] (its [`NEGLIGIBLE_KERNEL_FRACTION`] rule per unit class):
//! the constructor builds a [`RadiationMemory`] and reads its
//! [`pairs`](RadiationMemory::pairs), which also validates the kernels and the step.
//!
//! ## Fit
//! Each kept entry, sampled at the kernels' own step h_k on [0, T] (T =
//! [`RetardationKernels::memory_s`], samples k_m = k(m h_k), m = 0 … K − 1), is
//! approximated by a sum of complex exponentials
//!
//! k(t) ≈ Re Σ_r c_r e^{λ_r t},  Re λ_r < 0,
//!
//! λ_r in 1/s (rad/s in the imaginary part), c_r in the unit of k. The poles come from the
//! SVD (total least squares) matrix pencil of Hua & Sarkar (1990) with pencil parameter L:
//!
//! 1. The Hankel matrix Y_{q,l} = k_{q+l} (q = 0 … K − L − 1, l = 0 … L) of the samples
//!    scaled by their peak, and its right singular vectors V (computed as the eigenvectors
//!    of YᵀY), in descending order of the singular values.
//! 2. For a model order M, V′ holds the first M right singular vectors (columns); V′₁ is
//!    V′ without its last row, V′₂ without its first row. The eigenvalues z_r of the
//!    M × M matrix V′₁⁺ V′₂ (least squares) are the discrete poles, λ_r = ln z_r / h_k.
//! 3. Poles with |z| ≥ 1 (not decaying) are discarded, and of each conjugate pair only the
//!    one with Im z > 0 is kept: the real part of c e^{λt} already carries its conjugate.
//!    A pole with |Im z| ≤ [`REAL_POLE_FRACTION`] |z| counts as real (a real c); a
//!    negative real z gives Im λ = π/h_k, an oscillation at the samples' Nyquist
//!    frequency.
//! 4. The residues are refitted by linear least squares on all K samples: unknowns Re c_r
//!    and Im c_r, columns Re z_rᵐ and −Im z_rᵐ (Re c_r only for a real pole), plus one
//!    row, weighted by [`DC_WEIGHT`], that holds the fit's integral Re Σ_r (−c_r/λ_r)
//!    to the trapezoid integral of the samples: the zero-frequency damping b(0) − b∞,
//!    which the samples' fit alone leaves free and a turning ship feels.
//!
//! The order is the smallest M = 2, 4, 6, … ≤ [`MAX_ORDER`] (and ≤ L) whose fit has
//! max_m |k_fit(t_m) − k_m| ≤ `tolerance` · max_m |k_m|; the default tolerance is
//! [`DEFAULT_TOLERANCE`]. An entry that no order fits within the tolerance with the
//! zero-frequency row (a kernel cut off by a short memory length before it has decayed:
//! the RoPax's heave kernel at 30 s, still 0.3 % of its peak there) is fitted without
//! it ([`PairFit::zero_frequency_held`] says which). When no order meets the tolerance
//! either way the constructor fails, naming the entry.
//! [`StateSpaceMemory::fit_report`] gives each pair's order, state count and achieved
//! error.
//!
//! The exponentials continue beyond T instead of being cut off there as in the
//! convolution. T is where the kernels have decayed to [`MEMORY_TOLERANCE`] of their
//! peak, so the cut-off itself is negligible; but the fit is checked on [0, T] only, and
//! the tail of the fitted sum after T (which decays, Re λ < 0) is not: it is at most the
//! tolerance at t = T and, for the kernels in the tests, decays from there.
//!
//! ## States and their discretisation
//! Per pole r of entry (i, j) the complex state x_r(t) = ∫₀^∞ e^{λ_r τ} ν_j(t − τ) dτ
//! (m or rad: a weighted time integral of ν_j) obeys ẋ_r = λ_r x_r + ν_j(t), and
//! μ_i = −Σ_pairs Re Σ_r c_r x_r. With ν linear over the step h = Δt (the simulation
//! step), ν(t_n + s) = ν_n + (s/h)(ν_{n+1} − ν_n), the step is exact:
//!
//! x_{n+1} = e^{λh} x_n + α ν_n + β ν_{n+1},
//!
//! α = ∫₀^h e^{λ(h−s)} (1 − s/h) ds = (1 + (λh − 1) e^{λh}) / (λ² h),
//!
//! β = ∫₀^h e^{λ(h−s)} (s/h) ds = (e^{λh} − 1 − λh) / (λ² h),
//!
//! (α + β = (e^{λh} − 1)/λ, the zero-order-hold gain). For |λh| < [`SERIES_RADIUS`] the
//! closed forms lose digits to cancellation and the Taylor series
//! α = h Σ_k (k + 1) (λh)^k / (k + 2)!, β = h Σ_k (λh)^k / (k + 2)! (α → β → h/2 as λh → 0)
//! are used instead. The state is kept premultiplied by its residue, y_r = c_r x_r, and
//! with c_r α_r, c_r β_r precomputed.
//!
//! ## Same interface as the convolution
//! [`StateSpaceMemory::push`] with ν(t_n) completes the state x_n = p_n + β ν_n from its
//! lag part p_n = e^{λh} x_{n−1} + α ν_{n−1}, and computes the next lag part
//! p_{n+1} = e^{λh} x_n + α ν_n, which needs velocities up to ν_n only. Then, exactly as
//! in [`RadiationMemory`],
//!
//! μ_i(t_{n+1}) = H_{n+1,i} − Σ_j w0_ij ν_j(t_{n+1}),  H_{n+1,i} = −Σ_pairs Re Σ_r c_r p_{n+1,r},
//!
//! with the constant per-pair weight w0 = Re Σ_r c_r β_r in place of the convolution's
//! ½ Δt k(0) (w0 = ½ Δt k(0) + Δt²/6 k′(0) + O(Δt³)). H is the lag part
//! ([`history_force`](StateSpaceMemory::history_force)), and the stage treatments of
//! [`MemoryStages`](crate::forces::radiation::MemoryStages) apply unchanged: (1 − c) H_n + c H_{n+1} − w0 ν_stage for
//! [`MemoryStages::Interpolated`](crate::forces::radiation::MemoryStages::Interpolated). The history starts at rest (x = 0 before the first
//! push, so x_0 = β ν_0, the linear rise from rest at t_{−1} that the trapezoid
//! convolution also assumes).
//!
//! ## Cost
//! A push costs one complex multiply-add per state ([`StateSpaceMemory::n_states`]) and
//! there is no loop over lags: the cost does not depend on T/Δt. Poles, residues, decay
//! factors and states are flat vectors (structure of arrays) allocated in
//! [`StateSpaceMemory::new`]; nothing is allocated afterwards.
//!
//! ```
//! # use rollrisk::forces::radiation::{MemoryForce, MemoryStages};
//! # use rollrisk::forces::radiation_state_space::{StateSpaceMemory, DEFAULT_TOLERANCE};
//! # use rollrisk::hydro::retardation::RetardationKernels;
//! # use nalgebra::Matrix6;
//! # let mut values = vec![vec![0.0; 201]; 36];
//! # values[14] = (0..201)
//! #     .map(|m| 1.0e5 * (-0.5 * 0.05 * m as f64).exp() * (0.05 * m as f64).cos())
//! #     .collect();
//! # let kernels = RetardationKernels {
//! #     dt_s: 0.05, samples: 201, values, added_mass_inf: Matrix6::zeros(),
//! #     added_mass_inf_from_data: true, damping_inf: Matrix6::zeros(),
//! # };
//! let mut memory = StateSpaceMemory::new(&kernels, 0.05, DEFAULT_TOLERANCE)?;
//! assert_eq!(memory.fit_report()[0].order, 2); // one damped cosine: one complex pole
//! let nu_start = [0.0, 0.0, 0.1, 0.0, 0.0, 0.0];
//! memory.push(&nu_start); // ν(t_0)
//! let mu = memory.stage_force(MemoryStages::Interpolated, 0.5, &nu_start);
//! assert!(mu[2] < 0.0); // the memory force opposes the heave velocity
//! # Ok::<(), rollrisk::error::HydroError>(())
//! ```
//!
//! ## References
//! - Y. Hua and T. K. Sarkar, "Matrix pencil method for estimating parameters of
//!   exponentially damped/undamped sinusoids in noise", IEEE Trans. Acoustics, Speech and
//!   Signal Processing 38 (1990) 814–824 (the SVD, total-least-squares pencil).
//! - R. Taghipour, T. Perez and T. Moan, "Hybrid frequency–time domain models for dynamic
//!   response analysis of marine structures", Ocean Engineering 35 (2008) 685–705
//!   (state-space replacements of the radiation convolution).
//! - W. E. Cummins, "The impulse response function and ship motions", Schiffstechnik 9
//!   (1962) 101–109.
//!
//! [`NEGLIGIBLE_KERNEL_FRACTION`]: crate::forces::radiation::NEGLIGIBLE_KERNEL_FRACTION
//! [`MEMORY_TOLERANCE`]: crate::hydro::retardation::MEMORY_TOLERANCE

use nalgebra::{Cholesky, DMatrix, DVector, Schur, SymmetricEigen};
use rustfft::num_complex::Complex64;

use crate::error::HydroError;
use crate::forces::radiation::{KernelPair, LagForce, MemoryForce, RadiationMemory};
use crate::hydro::retardation::RetardationKernels;

/// Default fit tolerance: the max error of each fitted kernel over its samples, as a
/// fraction of that kernel's max |k|. 1 % is the accuracy of the kernels themselves in
/// the wave band (the round trip to b(ω) holds to 3 % of the entry's range, and the
/// convolution's resampling errs by up to 2 % at 5 rad/s, see
/// [`crate::forces::radiation`]).
pub const DEFAULT_TOLERANCE: f64 = 0.01;

/// Weight of the zero-frequency row in the residue fit, against one per sample: the
/// fitted kernel's integral ∫₀^∞ k dt (= b(0) − b∞, the damping the memory gives a
/// steady or slow motion: sway and yaw in a turn) is held to the trapezoid integral of
/// the samples that the convolution uses. Without it the RoPax's yaw kernel fitted to
/// 0.1 % of its peak gave 3.5e6 N·m·s of yaw damping at zero frequency where the
/// convolution gives −2e4, and the turning circles drifted apart.
pub const DC_WEIGHT: f64 = 1.0e3;

/// Largest model order M tried. The smooth kernels of the tests need order 2 to 4 at
/// 1 %; 40 leaves room for the ripple that truncated frequency data put into real
/// kernels, and the pencil's M × M eigenproblem stays trivial.
pub const MAX_ORDER: usize = 40;

/// Largest pencil parameter L. Hua & Sarkar recommend L between K/3 and K/2 against
/// noise; the kernels are deterministic, so L = K/3 capped at 200 keeps the Gram matrix
/// YᵀY (K L² flops) and its eigenvectors (≈ 10 L³) cheap, under 0.1 s for K = 1500,
/// while L stays far above the order.
pub const MAX_PENCIL_PARAMETER: usize = 200;

/// A discrete pole with |Im z| at most this fraction of |z| is treated as real: the
/// Schur decomposition returns real eigenvalues exactly, and a pair closer to the real
/// axis than this is numerically a pair of real poles.
pub const REAL_POLE_FRACTION: f64 = 1e-12;

/// Below this |λh| the hold weights α, β use their Taylor series: the closed forms
/// cancel to O(|λh|²) of their terms, losing about 2 log₁₀(1/|λh|) digits, while
/// [`SERIES_TERMS`] terms of the series err by under (0.1)^12/13! ≈ 1e-22 relative.
pub const SERIES_RADIUS: f64 = 0.1;

/// Terms of the α, β series (see [`SERIES_RADIUS`]).
pub const SERIES_TERMS: usize = 12;

/// Iteration cap of the eigen and Schur decompositions (nalgebra counts total
/// iterations; a few per eigenvalue are typical, 10 000 only stops a stall).
const MAX_ITERATIONS: usize = 10_000;

/// The fit of one kept kernel entry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairFit {
    /// The entry: influenced DOF i and radiating DOF j, 0-based (0 surge … 5 yaw).
    pub pair: KernelPair,
    /// Model order M of the matrix pencil (number of discrete poles before the unstable
    /// ones and the conjugate halves were dropped).
    pub order: usize,
    /// Complex states kept for this entry (poles with Im λ ≥ 0, |z| < 1).
    pub states: usize,
    /// Achieved max |k_fit − k| over the kernel samples, as a fraction of max |k|.
    pub max_error_fraction: f64,
    /// Whether the fit's zero-frequency damping was held to the samples' ([`DC_WEIGHT`]);
    /// false where the entry could not be fitted within the tolerance with it (or it
    /// was not asked for).
    pub zero_frequency_held: bool,
}

/// The fitted exponentials of one entry.
#[derive(Clone, Debug, PartialEq)]
struct EntryFit {
    order: usize,
    /// λ_r, 1/s.
    poles: Vec<Complex64>,
    /// c_r, unit of k.
    residues: Vec<Complex64>,
    max_error_fraction: f64,
}

/// Why no order met the tolerance.
#[derive(Clone, Copy, Debug, PartialEq)]
struct FitFailure {
    /// Smallest max error fraction over the orders tried (infinite if none gave a fit).
    best_error: f64,
    /// The order that achieved it (0 if none).
    best_order: usize,
    /// The largest order tried.
    max_order: usize,
}

/// The hold weights (α, β) of one step h (s) for the pole λ (1/s): the exact response of
/// ẋ = λx + ν to ν linear over the step, x_{n+1} = e^{λh} x_n + α ν_n + β ν_{n+1}.
#[must_use]
fn hold_weights(pole: Complex64, step_s: f64) -> (Complex64, Complex64) {
    let z = pole * step_s;
    if z.norm() < SERIES_RADIUS {
        // α/h = Σ (k + 1) z^k / (k + 2)!, β/h = Σ z^k / (k + 2)!.
        let mut alpha = Complex64::new(0.0, 0.0);
        let mut beta = Complex64::new(0.0, 0.0);
        let mut term = Complex64::new(0.5, 0.0); // z^k / (k + 2)! at k = 0
        for k in 0..SERIES_TERMS {
            alpha += term * (k + 1) as f64;
            beta += term;
            term = term * z / (k + 3) as f64;
        }
        (alpha * step_s, beta * step_s)
    } else {
        let e = z.exp();
        let denominator = pole * z; // λ² h
        let one = Complex64::new(1.0, 0.0);
        (
            (one + (z - one) * e) / denominator,
            (e - one - z) / denominator,
        )
    }
}

/// Least-squares solution of `a x = b` (a of full column rank) by Householder QR.
///
/// `None` when R has a zero on its diagonal (a rank-deficient `a`).
fn least_squares(a: DMatrix<f64>, b: DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.ncols();
    let qr = a.qr();
    let mut qtb = b;
    qr.q_tr_mul(&mut qtb);
    qr.r().solve_upper_triangular(&qtb.rows(0, n).into_owned())
}

/// The stable poles λ (1/s, Im λ ≥ 0) of order `order` from the right singular vectors
/// `v` (columns, descending singular values) of the Hankel matrix, at sample step
/// `step_s`. `None` when a decomposition fails (V′₁ᵀV′₁ singular, or no convergence).
fn pencil_poles(v: &DMatrix<f64>, order: usize, step_s: f64) -> Option<Vec<Complex64>> {
    let rows = v.nrows(); // L + 1
    let leading = v.columns(0, order);
    let v1 = leading.rows(0, rows - 1).into_owned();
    let v2 = leading.rows(1, rows - 1).into_owned();
    // V′₁ has nearly orthonormal columns (those of V′ without one row), so the normal
    // equations V′₁ᵀV′₁ X = V′₁ᵀV′₂ are as well conditioned as the problem.
    let shift = Cholesky::new(v1.transpose() * &v1)?.solve(&(v1.transpose() * v2));
    let schur = Schur::try_new(shift, f64::EPSILON, MAX_ITERATIONS)?;
    let poles = schur
        .complex_eigenvalues()
        .iter()
        .filter_map(|&z| {
            let z = if z.im.abs() <= REAL_POLE_FRACTION * z.norm() {
                Complex64::new(z.re, 0.0)
            } else {
                z
            };
            // Decaying, not identically zero, and the upper half of each conjugate pair
            // (z.im ≥ 0, so a negative real z gives Im λ = π/h).
            (z.norm() < 1.0 && z.norm() > 0.0 && z.im >= 0.0).then(|| z.ln() / step_s)
        })
        .collect();
    Some(poles)
}

/// Residues c_r of k_m ≈ Re Σ c_r e^{λ_r m h} by linear least squares on `samples`
/// (already scaled), and the max |error| over the samples.
fn fit_residues(
    samples: &[f64],
    poles: &[Complex64],
    step_s: f64,
    dc_weight: f64,
) -> Option<(Vec<Complex64>, f64)> {
    // A real discrete pole (λ real, or Im λ = π/h from a negative z) has a real residue.
    let real: Vec<bool> = poles
        .iter()
        .map(|p| {
            let z = (p * step_s).exp();
            z.im.abs() <= REAL_POLE_FRACTION * z.norm()
        })
        .collect();
    let unknowns: usize = real.iter().map(|&r| if r { 1 } else { 2 }).sum();
    let k = samples.len();
    let powers = |m: usize, pole: Complex64| (pole * (m as f64 * step_s)).exp();
    // Rows 0 … K − 1: the samples; row K: the zero-frequency constraint (module docs).
    let mut design = DMatrix::<f64>::zeros(k + 1, unknowns);
    let mut column = 0;
    for (pole, &is_real) in poles.iter().zip(&real) {
        // ∫₀^∞ Re(c e^{λt}) dt = Re(−c/λ) = −Re c Re(1/λ) + Im c Im(1/λ), in samples
        // (divided by the step), weighted.
        let inverse = pole.inv() / step_s;
        design[(k, column)] = -dc_weight * inverse.re;
        column += 1;
        if !is_real {
            design[(k, column)] = dc_weight * inverse.im;
            column += 1;
        }
    }
    let trapezoid = samples.iter().sum::<f64>()
        - 0.5 * (samples.first().copied().unwrap_or(0.0) + samples.last().copied().unwrap_or(0.0));
    for m in 0..k {
        let mut column = 0;
        for (pole, &is_real) in poles.iter().zip(&real) {
            let zm = powers(m, *pole);
            design[(m, column)] = zm.re;
            column += 1;
            if !is_real {
                design[(m, column)] = -zm.im;
                column += 1;
            }
        }
    }
    let mut rhs = DMatrix::from_column_slice(k + 1, 1, &[samples, &[0.0]].concat());
    rhs[(k, 0)] = dc_weight * trapezoid;
    let solution = least_squares(design.clone(), rhs)?;
    let mut residues = Vec::with_capacity(poles.len());
    let mut column = 0;
    for &is_real in &real {
        if is_real {
            residues.push(Complex64::new(solution[(column, 0)], 0.0));
            column += 1;
        } else {
            residues.push(Complex64::new(
                solution[(column, 0)],
                solution[(column + 1, 0)],
            ));
            column += 2;
        }
    }
    let fitted: DVector<f64> = design.rows(0, k) * solution.column(0);
    let error = fitted
        .iter()
        .zip(samples)
        .fold(0.0f64, |e, (f, s)| e.max((f - s).abs()));
    Some((residues, error))
}

/// Fit one kernel entry (samples at `step_s`) with the smallest order meeting
/// `tolerance` (module docs).
fn fit_entry(
    samples: &[f64],
    step_s: f64,
    tolerance: f64,
    dc_weight: f64,
) -> Result<EntryFit, FitFailure> {
    let peak = samples.iter().fold(0.0f64, |m, k| m.max(k.abs()));
    let k = samples.len();
    let pencil = (k / 3).min(MAX_PENCIL_PARAMETER);
    let max_order = MAX_ORDER.min(pencil);
    let mut failure = FitFailure {
        best_error: f64::INFINITY,
        best_order: 0,
        max_order,
    };
    if max_order < 2 || !(peak > 0.0 && peak.is_finite()) {
        return Err(failure);
    }
    let scaled: Vec<f64> = samples.iter().map(|s| s / peak).collect();
    // The right singular vectors of the Hankel matrix Y are the eigenvectors of YᵀY,
    // sorted by descending eigenvalue σ². (nalgebra's SVD loses accuracy on matrices with
    // clustered or tiny singular values, dimforge/nalgebra#1172, which a pencil of a
    // nearly exact exponential sum always has: it recovered two damped cosines only to
    // 1e-3 where the symmetric eigensolver recovers them to 1e-12. The
    // Gram matrix squares the condition number, which only blurs singular values below
    // 1e-8 of the largest: components far below any useful tolerance.)
    let hankel = DMatrix::from_fn(k - pencil, pencil + 1, |q, l| scaled[q + l]);
    let gram = hankel.transpose() * &hankel;
    let Some(eigen) = SymmetricEigen::try_new(gram, f64::EPSILON, MAX_ITERATIONS) else {
        return Err(failure);
    };
    let mut by_size: Vec<usize> = (0..=pencil).collect();
    by_size.sort_by(|&a, &b| eigen.eigenvalues[b].total_cmp(&eigen.eigenvalues[a]));
    let v = DMatrix::from_fn(pencil + 1, max_order, |l, c| {
        eigen.eigenvectors[(l, by_size[c])]
    });
    for order in (2..=max_order).step_by(2) {
        let Some(poles) = pencil_poles(&v, order, step_s).filter(|p| !p.is_empty()) else {
            continue;
        };
        let Some((residues, error)) = fit_residues(&scaled, &poles, step_s, dc_weight) else {
            continue;
        };
        if error < failure.best_error {
            failure.best_error = error;
            failure.best_order = order;
        }
        if error <= tolerance {
            return Ok(EntryFit {
                order,
                poles,
                residues: residues.iter().map(|c| c * peak).collect(),
                max_error_fraction: error,
            });
        }
    }
    Err(failure)
}

/// The state-space radiation memory of one run: fitted exponentials (read-only) and their
/// states (owned by the run).
#[derive(Clone, Debug, PartialEq)]
pub struct StateSpaceMemory {
    /// Simulation step Δt, s.
    dt_s: f64,
    /// The interval T the kernels were fitted on, s.
    memory_s: f64,
    /// The kept (i, j) pairs as in [`RadiationMemory`], w0 per pair (the weight of the
    /// current velocity, the analog of the convolution's ½ Δt k(0)) and the lag parts
    /// H_n, H_{n+1}.
    lags: LagForce,
    /// The fit of each pair.
    fits: Vec<PairFit>,
    /// States of pair p at `offsets[p] .. offsets[p + 1]`.
    offsets: Vec<usize>,
    /// λ_r per state, 1/s.
    poles: Vec<Complex64>,
    /// c_r per state, unit of k.
    residues: Vec<Complex64>,
    /// e^{λ_r Δt} per state.
    decay: Vec<Complex64>,
    /// c_r α_r per state (weight of ν_n in the step to t_{n+1}), unit of k times s.
    lag_gain: Vec<Complex64>,
    /// c_r β_r per state (weight of ν_{n+1}), unit of k times s.
    now_gain: Vec<Complex64>,
    /// Per state, c_r p_r: the lag part of the scaled state at the next time t_{n+1}.
    lag_states: Vec<Complex64>,
}

impl StateSpaceMemory {
    /// Fit every kept kernel entry of `kernels` with complex exponentials to `tolerance`
    /// (a fraction of each entry's max |k|; [`DEFAULT_TOLERANCE`] is 1 %), discretise
    /// them at the simulation step `dt_s` (s) and allocate the states (at rest) once.
    ///
    /// # Errors
    /// [`HydroError::Kernel`] when `tolerance` is not finite and in (0, 1); when
    /// [`RadiationMemory::new`] rejects `kernels` or `dt_s`; when no order up to
    /// [`MAX_ORDER`] fits an entry within `tolerance` (the message names the entry with
    /// 1-based DOF numbers, the best error achieved and the tolerance).
    pub fn new(
        kernels: &RetardationKernels,
        dt_s: f64,
        tolerance: f64,
    ) -> Result<Self, HydroError> {
        Self::with_zero_frequency(kernels, dt_s, tolerance, true)
    }

    /// [`StateSpaceMemory::new`], with (`hold_zero_frequency`) or without the
    /// zero-frequency row of the residue fit ([`DC_WEIGHT`]): without it a kernel that is
    /// exactly a sum of exponentials is recovered exactly (the samples' trapezoid integral
    /// differs from the sum's integral by the rule's O(h²) error and the tail beyond T).
    ///
    /// # Errors
    /// As [`StateSpaceMemory::new`].
    pub fn with_zero_frequency(
        kernels: &RetardationKernels,
        dt_s: f64,
        tolerance: f64,
        hold_zero_frequency: bool,
    ) -> Result<Self, HydroError> {
        let dc_weight = if hold_zero_frequency { DC_WEIGHT } else { 0.0 };
        if !(tolerance.is_finite() && tolerance > 0.0 && tolerance < 1.0) {
            return Err(HydroError::Kernel(format!(
                "state-space radiation memory tolerance {tolerance}: must be finite and in \
                 (0, 1) (a fraction of each kernel's max |k|; default {DEFAULT_TOLERANCE})"
            )));
        }
        let pairs = RadiationMemory::new(kernels, dt_s)?.pairs().to_vec();
        let mut fits = Vec::with_capacity(pairs.len());
        let mut offsets = Vec::with_capacity(pairs.len() + 1);
        let mut poles = Vec::new();
        let mut residues = Vec::new();
        offsets.push(0);
        for pair in &pairs {
            let (i, j) = (pair.influenced, pair.radiating);
            // The zero-frequency row first; where no order meets the tolerance with it
            // (a kernel cut off at a short memory length before it has decayed: the
            // samples' integral is then not that of any decaying sum), without it.
            let samples = kernels.entry(i, j);
            let held = fit_entry(samples, kernels.dt_s, tolerance, dc_weight);
            let zero_frequency_held = dc_weight > 0.0 && held.is_ok();
            let fit = held
                .or_else(|f| {
                    if dc_weight > 0.0 {
                        fit_entry(samples, kernels.dt_s, tolerance, 0.0)
                    } else {
                        Err(f)
                    }
                })
                .map_err(|f| {
                    HydroError::Kernel(format!(
                        "state-space fit of kernel entry ({}, {}): no order up to {} fits within \
                     the tolerance {tolerance:.3e} of max |k|; best max error {:.3e} (order \
                     {}); raise the tolerance or use the convolution memory",
                        i + 1,
                        j + 1,
                        f.max_order,
                        f.best_error,
                        f.best_order
                    ))
                })?;
            fits.push(PairFit {
                pair: *pair,
                order: fit.order,
                states: fit.poles.len(),
                max_error_fraction: fit.max_error_fraction,
                zero_frequency_held,
            });
            poles.extend_from_slice(&fit.poles);
            residues.extend_from_slice(&fit.residues);
            offsets.push(poles.len());
        }
        let mut decay = Vec::with_capacity(poles.len());
        let mut lag_gain = Vec::with_capacity(poles.len());
        let mut now_gain = Vec::with_capacity(poles.len());
        for (pole, c) in poles.iter().zip(&residues) {
            let (alpha, beta) = hold_weights(*pole, dt_s);
            decay.push((pole * dt_s).exp());
            lag_gain.push(c * alpha);
            now_gain.push(c * beta);
        }
        let lag_zero_weights = offsets
            .windows(2)
            .map(|w| now_gain[w[0]..w[1]].iter().map(|g| g.re).sum())
            .collect();
        let n_states = poles.len();
        Ok(StateSpaceMemory {
            dt_s,
            memory_s: kernels.memory_s(),
            lags: LagForce::new(pairs, lag_zero_weights),
            fits,
            offsets,
            poles,
            residues,
            decay,
            lag_gain,
            now_gain,
            lag_states: vec![Complex64::new(0.0, 0.0); n_states],
        })
    }

    /// The simulation step Δt the states are discretised at, s.
    #[must_use]
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// The interval T the kernels were fitted on (the kernels' memory length), s. The
    /// exponentials themselves continue beyond it (module docs).
    #[must_use]
    pub fn memory_s(&self) -> f64 {
        self.memory_s
    }

    /// The kept kernel entries, in row-major order (the same as [`RadiationMemory`]'s).
    #[must_use]
    pub fn pairs(&self) -> &[KernelPair] {
        self.lags.pairs()
    }

    /// Total number of complex states over all pairs (the cost of a push).
    #[must_use]
    pub fn n_states(&self) -> usize {
        self.poles.len()
    }

    /// The fit of each kept pair, in the order of [`StateSpaceMemory::pairs`].
    #[must_use]
    pub fn fit_report(&self) -> &[PairFit] {
        &self.fits
    }

    /// The poles λ_r (1/s, Im λ ≥ 0) of pair `pair_index` (into
    /// [`StateSpaceMemory::pairs`]); empty for an index out of range.
    #[must_use]
    pub fn poles(&self, pair_index: usize) -> &[Complex64] {
        self.pair_range(pair_index).map_or(&[], |r| &self.poles[r])
    }

    /// The residues c_r (unit of k) of pair `pair_index`, matching
    /// [`StateSpaceMemory::poles`]: k(t) ≈ Re Σ_r c_r e^{λ_r t}.
    #[must_use]
    pub fn residues(&self, pair_index: usize) -> &[Complex64] {
        self.pair_range(pair_index)
            .map_or(&[], |r| &self.residues[r])
    }

    fn pair_range(&self, pair_index: usize) -> Option<std::ops::Range<usize>> {
        let start = *self.offsets.get(pair_index)?;
        let end = *self.offsets.get(pair_index + 1)?;
        Some(start..end)
    }

    /// Forget the history: the ship at rest before the next push (a new run).
    pub fn reset(&mut self) {
        self.lag_states
            .iter_mut()
            .for_each(|s| *s = Complex64::new(0.0, 0.0));
        self.lags.reset();
    }

    /// Record the perturbation velocity ν(t_n) (m/s, rad/s, body frame) of the step just
    /// accepted: H_n becomes the lag part at t_n and H_{n+1} is computed for the stages of
    /// the next step. Costs one complex multiply-add per state, whatever the memory
    /// length; allocates nothing.
    pub fn push(&mut self, velocity: &[f64; 6]) {
        let mut next = [0.0; 6];
        for (p, pair) in self.lags.pairs().iter().enumerate() {
            let v = velocity[pair.radiating];
            let range = self.offsets[p]..self.offsets[p + 1];
            let mut lag = 0.0;
            for (((state, decay), lag_gain), now_gain) in self.lag_states[range.clone()]
                .iter_mut()
                .zip(&self.decay[range.clone()])
                .zip(&self.lag_gain[range.clone()])
                .zip(&self.now_gain[range])
            {
                // c x_n = c p_n + c β ν_n, then c p_{n+1} = e^{λΔt} c x_n + c α ν_n.
                let completed = *state + now_gain * v;
                *state = decay * completed + lag_gain * v;
                lag += state.re;
            }
            next[pair.influenced] -= lag;
        }
        self.lags.advance(velocity, next);
    }
}

impl MemoryForce for StateSpaceMemory {
    fn lags(&self) -> &LagForce {
        &self.lags
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::forces::radiation::MemoryStages;
    use crate::hydro::coefficients::RadiationCoefficients;
    use crate::hydro::retardation::KernelOptions;
    use nalgebra::Matrix6;
    use std::sync::Arc;

    /// One entry (i, j) with the kernel k(t) = A e^{−αt}(1 − αt): b(ω) = 2Aαω²/(α² + ω²)²
    /// and a(ω) − a∞ = −A(ω² − α²)/(α² + ω²)² (see hydro::retardation), a∞ = 0.
    #[derive(Clone, Copy)]
    struct AnalyticEntry {
        i: usize,
        j: usize,
        amp: f64,
        alpha: f64,
    }

    impl AnalyticEntry {
        fn damping(&self, w: f64) -> f64 {
            let s = self.alpha * self.alpha + w * w;
            2.0 * self.amp * self.alpha * w * w / (s * s)
        }
        fn added_mass_minus_inf(&self, w: f64) -> f64 {
            let s = self.alpha * self.alpha + w * w;
            -self.amp * (w * w - self.alpha * self.alpha) / (s * s)
        }
    }

    /// Kernels computed by `hydro::retardation` (FFT of the tabulated damping, at its own
    /// step) from analytic coefficients on a non-uniform grid of 0.05 … 8 rad/s.
    fn analytic_kernels(entries: &[AnalyticEntry]) -> Arc<RetardationKernels> {
        let omega: Vec<f64> = (0..80)
            .map(|i| 0.05 * (1.07f64).powi(i))
            .filter(|w| *w <= 8.0)
            .collect();
        let matrix = |w: f64, f: fn(&AnalyticEntry, f64) -> f64| {
            let mut m = Matrix6::zeros();
            for e in entries {
                m[(e.i, e.j)] = f(e, w);
            }
            m
        };
        let coefficients = RadiationCoefficients {
            speed_m_s: 0.0,
            omega_rad_s: omega.clone(),
            added_mass: omega
                .iter()
                .map(|&w| matrix(w, AnalyticEntry::added_mass_minus_inf))
                .collect(),
            damping: omega
                .iter()
                .map(|&w| matrix(w, AnalyticEntry::damping))
                .collect(),
            added_mass_inf: Some(Matrix6::zeros()),
            added_mass_zero: None,
        };
        RetardationKernels::compute(&coefficients, Matrix6::zeros(), KernelOptions::default())
            .unwrap()
    }

    const HEAVE: AnalyticEntry = AnalyticEntry {
        i: 2,
        j: 2,
        amp: 2.0e6,
        alpha: 0.5,
    };

    /// Sway, heave, roll and the sway–roll couplings: all four unit classes.
    fn ship_entries() -> Vec<AnalyticEntry> {
        let entry = |i, j, amp, alpha| AnalyticEntry { i, j, amp, alpha };
        vec![
            entry(1, 1, 1.5e6, 0.7),
            entry(2, 2, 2.0e6, 0.5),
            entry(3, 3, 4.0e8, 0.3),
            entry(1, 3, 2.0e7, 0.4),
            entry(3, 1, 2.0e7, 0.4),
        ]
    }

    fn report(memory: &StateSpaceMemory) {
        for fit in memory.fit_report() {
            println!(
                "entry ({}, {}): order {}, {} states, max error {:.3e} of max |k|",
                fit.pair.influenced + 1,
                fit.pair.radiating + 1,
                fit.order,
                fit.states,
                fit.max_error_fraction
            );
        }
    }

    /// The exact hold weights are integrals of e^{λ(h − s)} against the two hat functions
    /// of the step; composite Simpson with 20 000 intervals integrates them to far below
    /// the 1e-12 tolerance for |λh| up to 8 (relative error ≈ (λh / 20 000)⁴ / 180). The
    /// poles cover the series branch (|λh| < 0.1), its boundary, and fast ones.
    #[test]
    fn val_hold_weights_match_quadrature() {
        let simpson = |f: &dyn Fn(f64) -> Complex64, h: f64| {
            let n = 20_000;
            let dx = h / n as f64;
            let mut sum = f(0.0) + f(h);
            for q in 1..n {
                sum += f(q as f64 * dx) * if q % 2 == 1 { 4.0 } else { 2.0 };
            }
            sum * dx / 3.0
        };
        for h in [0.05, 0.5] {
            for pole in [
                Complex64::new(-1e-4, 0.0),
                Complex64::new(-0.01, 0.3),
                Complex64::new(-0.3, 0.9),
                Complex64::new(-0.1 / h, 0.0),
                Complex64::new(-0.0999 / h, 0.0),
                Complex64::new(-0.1001 / h, 0.0),
                Complex64::new(-2.0, 15.0),
                Complex64::new(-3.0 / h, 4.0 / h),
            ] {
                let (alpha, beta) = hold_weights(pole, h);
                let kernel = |s: f64| (pole * (h - s)).exp();
                let alpha_q = simpson(&|s| kernel(s) * (1.0 - s / h), h);
                let beta_q = simpson(&|s| kernel(s) * (s / h), h);
                for (got, exact, name) in [(alpha, alpha_q, "α"), (beta, beta_q, "β")] {
                    assert!(
                        (got - exact).norm() < 1e-12 * exact.norm(),
                        "λ {pole}, h {h}: {name} {got} vs quadrature {exact}"
                    );
                }
                // α + β is the zero-order-hold gain; its closed form is itself accurate to
                // 1e-12 only where e^{λh} − 1 does not cancel.
                if (pole * h).norm() >= 0.01 {
                    let zero_order_hold = ((pole * h).exp() - 1.0) / pole;
                    assert!(
                        (alpha + beta - zero_order_hold).norm() < 1e-12 * zero_order_hold.norm()
                    );
                }
            }
        }
    }

    /// A kernel that is exactly two damped cosines, k = Re Σ c_r e^{λ_r t}, is recovered at
    /// order 4 (two complex states), and a one-cosine coupling at order 2. Driven by a
    /// piecewise-linear heave velocity with its corners on the simulation grid (Δt = 0.04 s,
    /// not the kernel step of 0.05 s), the discretisation is exact, so the memory force
    /// equals the closed form μ(t) = −Σ_b s_b Re Σ_r c_r (e^{λu} − 1 − λu)/λ², u = t − t_b,
    /// of ν(t) = Σ_b s_b (t − t_b)₊, to round-off.
    #[test]
    fn val_two_damped_cosines_are_recovered() {
        let heave = [
            (Complex64::new(-0.4, 0.9), Complex64::from_polar(1.0e6, 0.3)),
            (
                Complex64::new(-1.5, 3.0),
                Complex64::from_polar(4.0e5, -1.0),
            ),
        ];
        let pitch_heave = [(
            Complex64::new(-0.6, 1.3),
            Complex64::from_polar(3.0e7, -0.4),
        )];
        let evaluate = |terms: &[(Complex64, Complex64)], t: f64| -> f64 {
            terms.iter().map(|(l, c)| (c * (l * t).exp()).re).sum()
        };
        let kernel = |i: usize, j: usize, t: f64| match (i, j) {
            (2, 2) => evaluate(&heave, t),
            (4, 2) => evaluate(&pitch_heave, t),
            _ => 0.0,
        };
        let kernels = RetardationKernels::from_fn(0.05, 401, kernel);
        let dt_s = 0.04;
        let mut memory =
            StateSpaceMemory::with_zero_frequency(&kernels, dt_s, DEFAULT_TOLERANCE, false)
                .unwrap();
        // With the zero-frequency row the fit's integral is the samples' trapezoid one.
        let held = StateSpaceMemory::new(&kernels, dt_s, DEFAULT_TOLERANCE).unwrap();
        for (p, (i, j)) in [(2, 2), (4, 2)].into_iter().enumerate() {
            let samples = kernels.entry(i, j);
            let trapezoid = 0.05
                * (samples.iter().sum::<f64>() - 0.5 * (samples[0] + samples[samples.len() - 1]));
            let integral: f64 = held
                .poles(p)
                .iter()
                .zip(held.residues(p))
                .map(|(l, c)| (-c / l).re)
                .sum();
            assert!(
                (integral - trapezoid).abs() < 1e-6 * trapezoid.abs(),
                "({i}, {j}): ∫ fit {integral} vs trapezoid {trapezoid}"
            );
        }
        report(&memory);
        let fits = memory.fit_report();
        assert_eq!(fits.len(), 2);
        assert_eq!((fits[0].pair.influenced, fits[0].pair.radiating), (2, 2));
        assert_eq!((fits[0].order, fits[0].states), (4, 2));
        assert_eq!((fits[1].pair.influenced, fits[1].pair.radiating), (4, 2));
        assert_eq!((fits[1].order, fits[1].states), (2, 1));
        assert_eq!(memory.n_states(), 3);
        for (p, truth) in [(0, &heave[..]), (1, &pitch_heave[..])] {
            assert!(fits[p].max_error_fraction < 1e-10, "{:?}", fits[p]);
            let mut got: Vec<(Complex64, Complex64)> = memory
                .poles(p)
                .iter()
                .copied()
                .zip(memory.residues(p).iter().copied())
                .collect();
            got.sort_by(|a, b| a.0.im.total_cmp(&b.0.im));
            for ((l, c), (l_true, c_true)) in got.iter().zip(truth) {
                assert!(
                    (l - l_true).norm() < 1e-8 * l_true.norm(),
                    "{l} vs {l_true}"
                );
                assert!(
                    (c - c_true).norm() < 1e-8 * c_true.norm(),
                    "{c} vs {c_true}"
                );
            }
        }

        let corners = [(0.0, 1.0), (2.0, -2.0), (6.0, 2.0), (8.0, -1.0)];
        let velocity = |t: f64| -> [f64; 6] {
            let mut nu = [0.0; 6];
            nu[2] = corners.iter().map(|(tb, s)| s * (t - tb).max(0.0)).sum();
            nu
        };
        let ramp_response = |terms: &[(Complex64, Complex64)], u: f64| -> f64 {
            terms
                .iter()
                .map(|(l, c)| (c * ((l * u).exp() - 1.0 - l * u) / (l * l)).re)
                .sum()
        };
        let exact = |t: f64| -> [f64; 6] {
            let mut mu = [0.0; 6];
            for (tb, s) in corners {
                if t > tb {
                    mu[2] -= s * ramp_response(&heave, t - tb);
                    mu[4] -= s * ramp_response(&pitch_heave, t - tb);
                }
            }
            mu
        };
        let steps = 750; // 30 s: the force has decayed after the velocity stops at 8 s.
        let scale: [f64; 6] = std::array::from_fn(|i| {
            (0..steps).fold(1e-300f64, |m, n| m.max(exact(n as f64 * dt_s)[i].abs()))
        });
        let mut worst = 0.0f64;
        for n in 0..steps {
            let t = n as f64 * dt_s;
            if n > 0 {
                // Before the push: the end of the step, from the stage interface.
                let ahead = memory.force_within_step(1.0, &velocity(t));
                for i in [2, 4] {
                    worst = worst.max((ahead[i] - exact(t)[i]).abs() / scale[i]);
                }
            }
            memory.push(&velocity(t));
            let mu = memory.frozen_force();
            for i in [2, 4] {
                worst = worst.max((mu[i] - exact(t)[i]).abs() / scale[i]);
            }
            for i in [0, 1, 3, 5] {
                assert_eq!(mu[i], 0.0);
            }
        }
        println!("worst force error {worst:.3e} of max |μ|");
        assert!(worst < 1e-8, "worst force error {worst:.3e} of max |μ|");
    }

    /// Against the trapezoid convolution: kernels computed from analytic sway, heave, roll
    /// and sway–roll damping, both memories driven by the same smooth multi-sine velocity
    /// in all six DOFs for 2000 steps of 0.05 s (100 s, several memory lengths). The
    /// fitted kernels err by at most the tolerance of their peak; the forces agree within
    /// 3 × tolerance of each DOF's max |μ|.
    #[test]
    fn val_matches_convolution_for_multisine_velocity() {
        let kernels = analytic_kernels(&ship_entries());
        let dt_s = 0.05;
        let tolerance = DEFAULT_TOLERANCE;
        let mut state_space = StateSpaceMemory::new(&kernels, dt_s, tolerance).unwrap();
        let mut convolution = RadiationMemory::new(&kernels, dt_s).unwrap();
        report(&state_space);
        println!(
            "kernel step {:.4} s, T {:.2} s, {} lags vs {} states",
            kernels.dt_s,
            kernels.memory_s(),
            convolution.n_lags(),
            state_space.n_states()
        );
        assert_eq!(state_space.pairs(), convolution.pairs());
        assert_eq!(state_space.pairs().len(), 5);
        // The fit holds on the samples of [0, T]; beyond T the fitted sums keep decaying
        // (checked out to 3T), so cutting the convolution at T and not the exponentials
        // costs less than the tolerance.
        let memory_s = kernels.memory_s();
        for (p, fit) in state_space.fit_report().iter().enumerate() {
            assert!(fit.max_error_fraction <= tolerance, "{fit:?}");
            let peak = kernels
                .entry(fit.pair.influenced, fit.pair.radiating)
                .iter()
                .fold(0.0f64, |m, k| m.max(k.abs()));
            let tail = (0..=200)
                .map(|q| {
                    let t = memory_s * (1.0 + q as f64 / 100.0);
                    let k: f64 = state_space
                        .poles(p)
                        .iter()
                        .zip(state_space.residues(p))
                        .map(|(l, c)| (c * (l * t).exp()).re)
                        .sum();
                    k.abs()
                })
                .fold(0.0f64, f64::max);
            println!(
                "{fit:?}: max |k_fit| after T {:.3e} of max |k|",
                tail / peak
            );
            assert!(tail <= tolerance * peak, "{fit:?}: tail {tail} of {peak}");
        }
        let omegas = [0.35, 0.62, 0.9, 1.3, 2.1];
        let velocity = |t: f64| -> [f64; 6] {
            let ramp = (t / 10.0).min(1.0);
            std::array::from_fn(|j| {
                let amp = if j >= 3 { 0.05 } else { 0.5 };
                ramp * omegas
                    .iter()
                    .enumerate()
                    .map(|(k, w)| {
                        let phase = (1.7 * ((j + 1) * (k + 1)) as f64) % std::f64::consts::TAU;
                        amp / (k + 1) as f64 * (w * t + phase).sin()
                    })
                    .sum::<f64>()
            })
        };
        let steps = 2000;
        let mut worst = [0.0f64; 6];
        let mut scale = [0.0f64; 6];
        for n in 0..steps {
            let t = n as f64 * dt_s;
            let nu = velocity(t);
            state_space.push(&nu);
            convolution.push(&nu);
            let next = velocity(t + dt_s);
            let mid: [f64; 6] = std::array::from_fn(|j| 0.5 * (nu[j] + next[j]));
            for (a, b) in [
                (state_space.frozen_force(), convolution.frozen_force()),
                (
                    state_space.stage_force(MemoryStages::Interpolated, 0.5, &mid),
                    convolution.stage_force(MemoryStages::Interpolated, 0.5, &mid),
                ),
            ] {
                for i in 0..6 {
                    worst[i] = worst[i].max((a[i] - b[i]).abs());
                    scale[i] = scale[i].max(b[i].abs());
                }
            }
        }
        for i in 0..6 {
            println!(
                "dof {}: max |μ| {:.4e}, max difference {:.3e} of it",
                i + 1,
                scale[i],
                worst[i] / scale[i].max(1e-300)
            );
            if scale[i] > 0.0 {
                assert!(
                    worst[i] <= 3.0 * tolerance * scale[i],
                    "dof {}: difference {} of max |μ| {}",
                    i + 1,
                    worst[i],
                    scale[i]
                );
            } else {
                assert_eq!(worst[i], 0.0);
            }
        }
    }

    /// A harmonic heave velocity ν₃ = cos ωt, driven for longer than the memory, gives in
    /// steady state μ₃ = −[(b(ω) − b∞) cos ωt − ω (a(ω) − a∞) sin ωt], with the analytic
    /// a(ω), b(ω) the kernel was computed from (as the convolution's
    /// `val_harmonic_steady_state_matches_frequency_domain`).
    #[test]
    fn val_harmonic_steady_state_matches_frequency_domain() {
        let kernels = analytic_kernels(&[HEAVE]);
        let dt_s = 0.05;
        let mut memory = StateSpaceMemory::new(&kernels, dt_s, DEFAULT_TOLERANCE).unwrap();
        report(&memory);
        let settle = (kernels.memory_s() / dt_s).ceil() as usize;
        for &w in &[0.3, 0.6, 1.0, 2.0, 4.0] {
            memory.reset();
            let b = HEAVE.damping(w);
            let a_minus_inf = HEAVE.added_mass_minus_inf(w);
            let amplitude = b.hypot(w * a_minus_inf);
            let period_steps = (std::f64::consts::TAU / w / dt_s).ceil() as usize;
            let mut worst = 0.0f64;
            for n in 0..settle + 2 * period_steps {
                let t = n as f64 * dt_s;
                let mut nu = [0.0; 6];
                nu[2] = (w * t).cos();
                memory.push(&nu);
                if n > settle + period_steps {
                    let exact = -(b * (w * t).cos() - w * a_minus_inf * (w * t).sin());
                    worst = worst.max((memory.frozen_force()[2] - exact).abs());
                }
            }
            println!(
                "ω = {w} rad/s: |memory force| {amplitude:.4e} N, worst error {:.3} %",
                100.0 * worst / amplitude
            );
            assert!(
                worst < 0.01 * amplitude,
                "ω {w}: error {worst} of amplitude {amplitude}"
            );
        }
    }

    /// The interface is the convolution's: the current-velocity term is linear in the
    /// velocity with the weights w0, the interpolated stage at c = 0 is `force`, at c = 1
    /// with ν(t_{n+1}) it is what `frozen_force` gives after pushing ν(t_{n+1}), and the lag
    /// part moves from H_{n+1} to H_n on a push.
    #[test]
    fn inv_stage_forces_follow_the_convolution_interface() {
        let kernels = analytic_kernels(&ship_entries());
        let mut memory = StateSpaceMemory::new(&kernels, 0.05, DEFAULT_TOLERANCE).unwrap();
        let velocity = |n: usize| -> [f64; 6] {
            std::array::from_fn(|j| (0.3 * (j + 1) as f64 * n as f64 * 0.05 + j as f64).sin())
        };
        for n in 0..300 {
            memory.push(&velocity(n));
        }
        let stage = [0.3, -0.2, 0.7, 0.05, -0.01, 0.02];
        let next = velocity(300);
        let scale = memory
            .frozen_force()
            .iter()
            .fold(1.0f64, |m, f| m.max(f.abs()));
        let close = |a: [f64; 6], b: [f64; 6], what: &str| {
            for i in 0..6 {
                assert!(
                    (a[i] - b[i]).abs() <= 1e-12 * scale,
                    "{what} dof {i}: {a:?} vs {b:?}"
                );
            }
        };
        close(
            memory.stage_force(MemoryStages::Interpolated, 0.0, &stage),
            memory.force(&stage),
            "c = 0",
        );
        close(
            memory.stage_force(MemoryStages::StageVelocity, 0.5, &stage),
            memory.force(&stage),
            "stage velocity",
        );
        close(
            memory.stage_force(MemoryStages::Frozen, 0.5, &stage),
            memory.force(&velocity(299)),
            "frozen",
        );
        let lag_part = memory.history_force();
        let zero = memory.force(&[0.0; 6]);
        close(zero, lag_part, "lag part");
        let doubled = memory.force(&stage.map(|v| 2.0 * v));
        let single = memory.force(&stage);
        close(
            std::array::from_fn(|i| doubled[i] - single[i]),
            std::array::from_fn(|i| single[i] - zero[i]),
            "linear in the velocity",
        );
        let at_end = memory.force_within_step(1.0, &next);
        let ahead = memory.force_within_step(1.0, &[0.0; 6]);
        memory.push(&next);
        close(memory.frozen_force(), at_end, "c = 1");
        close(memory.history_force(), ahead, "H_{n+1} → H_n");
    }

    /// At rest the memory force is zero; after a non-zero past, `reset` restores the
    /// fresh memory exactly (same forces for the same pushes), and a long rest lets the
    /// force decay (the states are stable).
    #[test]
    fn inv_zero_velocity_gives_zero_force_and_reset_restarts() {
        let kernels = analytic_kernels(&ship_entries());
        let fresh = StateSpaceMemory::new(&kernels, 0.05, DEFAULT_TOLERANCE).unwrap();
        let mut memory = fresh.clone();
        assert_eq!(memory.frozen_force(), [0.0; 6]);
        for _ in 0..10 {
            memory.push(&[0.0; 6]);
        }
        assert_eq!(memory.frozen_force(), [0.0; 6]);
        assert_eq!(memory.history_force(), [0.0; 6]);
        let wave = |n: usize| [1.0, -2.0, 0.5, 0.1, -0.3, 0.02].map(|v| v * (0.1 * n as f64).sin());
        for n in 0..200 {
            memory.push(&wave(n));
        }
        let peak = memory
            .frozen_force()
            .iter()
            .fold(0.0f64, |m, f| m.max(f.abs()));
        assert!(peak > 1.0);
        for _ in 0..(200.0 / 0.05) as usize {
            memory.push(&[0.0; 6]);
        }
        assert!(memory.frozen_force().iter().all(|f| f.abs() < 1e-6 * peak));
        memory.reset();
        assert_eq!(memory, fresh);
        let mut again = fresh.clone();
        for n in 0..50 {
            memory.push(&wave(n));
            again.push(&wave(n));
            assert_eq!(memory.frozen_force(), again.frozen_force());
        }
    }

    #[test]
    fn unreachable_tolerance_names_the_entry() {
        let kernels = analytic_kernels(&[HEAVE]);
        let e = StateSpaceMemory::new(&kernels, 0.05, 1e-9).unwrap_err();
        let message = e.to_string();
        println!("{message}");
        assert!(
            message.contains("state-space fit of kernel entry (3, 3): no order up to 40 fits")
                && message.contains("tolerance 1.000e-9 of max |k|; best max error"),
            "{message}"
        );
    }

    #[test]
    fn rejects_bad_tolerances_steps_and_kernels() {
        let kernels = analytic_kernels(&[HEAVE]);
        for tolerance in [0.0, -0.01, 1.0, f64::NAN, f64::INFINITY] {
            let e = StateSpaceMemory::new(&kernels, 0.05, tolerance).unwrap_err();
            assert!(
                e.to_string().contains("must be finite and in (0, 1)"),
                "{tolerance}: {e}"
            );
        }
        let e = StateSpaceMemory::new(&kernels, -0.05, DEFAULT_TOLERANCE).unwrap_err();
        assert!(e.to_string().contains("must be finite and in (0, "), "{e}");
        let mut short = (*kernels).clone();
        short.values.pop();
        let e = StateSpaceMemory::new(&short, 0.05, DEFAULT_TOLERANCE).unwrap_err();
        assert!(e.to_string().contains("got 35 entries"), "{e}");
        // Too few samples for any pencil of order 2.
        let tiny =
            RetardationKernels::from_fn(0.05, 5, |i, j, t| if i == j { (-t).exp() } else { 0.0 });
        let e = StateSpaceMemory::new(&tiny, 0.05, DEFAULT_TOLERANCE).unwrap_err();
        assert!(
            e.to_string().contains("entry (1, 1): no order up to"),
            "{e}"
        );
    }
}
