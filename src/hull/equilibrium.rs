//! Free-floating equilibrium: the floating position at which a ship of given volume and
//! centre of gravity floats at rest in still water.
//!
//! The conditions, with B the centre of buoyancy and G the centre of gravity, both in
//! hull coordinates (x from the AP, y starboard, z above the baseline), and the
//! earth-aligned axes e_X (horizontal forward), e_Y (horizontal starboard) of
//! [`FloatingPosition::earth_axes`]:
//!
//! - ∇(T, θ, φ) = ∇_target (weight = buoyancy);
//! - (B − G) · e_X = 0 (no trimming moment: B on the vertical through G, longitudinally);
//! - (B − G) · e_Y = 0 (no heeling moment), solved only when the heel is free.
//!
//! Solved by Newton's method on (T, θ[, φ]) with a central-difference Jacobian, a step
//! limit and backtracking on the residual norm, the volume residual scaled to metres by
//! the waterplane area. The start comes from a bracketed one-dimensional solve of the
//! draught for the volume. Convergence: |∇ − ∇_target| ≤ 1e-9 ∇_target and levers
//! ≤ 1e-7 m are required; the iteration goes on towards 1e-13 and 1e-11 m (about
//! round-off), so results are usually far tighter.
//!
//! ## References
//! - E. V. Lewis (ed.), *Principles of Naval Architecture*, vol. I, SNAME 1988, ch. II §2
//!   (equilibrium of a floating body).

use super::Hull;
use super::hydrostatics::{Buoyancy, FloatingPosition, buoyancy, dot, waterplane};
use crate::error::HydrostaticsError;

/// Required relative accuracy of the volume, dimensionless.
pub const VOLUME_RTOL: f64 = 1e-9;
/// Required accuracy of the trimming and heeling levers, m.
pub const LEVER_TOL_M: f64 = 1e-7;
/// Volume accuracy aimed at (the iteration stops earlier only at round-off).
const VOLUME_RTOL_AIM: f64 = 1e-13;
/// Lever accuracy aimed at, m.
const LEVER_TOL_AIM_M: f64 = 1e-11;
/// Newton iterations before giving up; a converging solve takes 3–8.
const MAX_NEWTON_ITER: usize = 60;
/// Central-difference steps for the Jacobian: draught (m), trim (rad), heel (rad).
/// Small enough for second-order truncation to be negligible, large enough that
/// round-off (about 1e-12 relative) stays below 1e-6 of the derivatives.
const FD_STEP: [f64; 3] = [1e-6, 1e-7, 1e-6];
/// Largest Newton step: draught (m), trim (rad), heel (rad). Keeps the first steps
/// from a poor guess inside the hull.
const MAX_STEP: [f64; 3] = [2.0, 0.05, 0.15];

/// Immersed volume at draught `draught_m` (at `x_ref_m`) and trim `trim_rad`, upright, m³.
#[must_use]
pub fn volume_at_draught_m3(hull: &Hull, draught_m: f64, trim_rad: f64, x_ref_m: f64) -> f64 {
    buoyancy(
        hull,
        &FloatingPosition::new(draught_m, trim_rad, 0.0, x_ref_m),
    )
    .volume_m3
}

/// Displacement mass ρ ∇ at draught `draught_m` (at `x_ref_m`) and trim `trim_rad`,
/// upright, kg; for a ship whose mass is not given.
#[must_use]
pub fn displacement_kg(
    hull: &Hull,
    draught_m: f64,
    trim_rad: f64,
    x_ref_m: f64,
    rho_kg_m3: f64,
) -> f64 {
    rho_kg_m3 * volume_at_draught_m3(hull, draught_m, trim_rad, x_ref_m)
}

/// Draught (at `x_ref_m`) at which the hull at the given trim and heel displaces
/// `volume_m3`, m. ∇(T) is monotonic; a bisection-safeguarded Newton iteration on the
/// bracket of draughts from dry to fully immersed finds it to ~1e-13 relative.
///
/// # Errors
/// [`HydrostaticsError::NoEquilibrium`] when the volume is not positive or exceeds the
/// volume of the closed hull, or the angles are invalid;
/// [`HydrostaticsError::NotConverged`] if the iteration fails (not expected).
pub fn draught_for_volume_m(
    hull: &Hull,
    volume_m3: f64,
    trim_rad: f64,
    heel_rad: f64,
    x_ref_m: f64,
) -> Result<f64, HydrostaticsError> {
    draught_for_volume_from(hull, volume_m3, trim_rad, heel_rad, x_ref_m, None)
}

/// As [`draught_for_volume_m`], starting from `guess_m` when given.
fn draught_for_volume_from(
    hull: &Hull,
    volume_m3: f64,
    trim_rad: f64,
    heel_rad: f64,
    x_ref_m: f64,
    guess_m: Option<f64>,
) -> Result<f64, HydrostaticsError> {
    FloatingPosition::new(0.0, trim_rad, heel_rad, x_ref_m).validate()?;
    if !(volume_m3.is_finite() && volume_m3 > 0.0) {
        return Err(HydrostaticsError::NoEquilibrium(format!(
            "volume_m3 = {volume_m3}: must be finite and > 0"
        )));
    }
    // Vertex v is wet when T ≥ z − y tan φ + (x − x_ref) tan θ / cos φ.
    let (tp, cp, tt) = (heel_rad.tan(), heel_rad.cos(), trim_rad.tan());
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for s in &hull.sections {
        for &[y, z] in &s.polygon {
            let t = z - y * tp + (s.x_ap_m - x_ref_m) * tt / cp;
            lo = lo.min(t);
            hi = hi.max(t);
        }
    }
    let vol =
        |t: f64| buoyancy(hull, &FloatingPosition::new(t, trim_rad, heel_rad, x_ref_m)).volume_m3;
    let full = vol(hi);
    if volume_m3 > full {
        return Err(HydrostaticsError::NoEquilibrium(format!(
            "volume {volume_m3} m³ exceeds the closed hull's {full} m³ (trim {trim_rad} rad, heel {heel_rad} rad): the ship sinks"
        )));
    }
    let mut t = guess_m.unwrap_or(0.5 * (lo + hi)).clamp(lo, hi);
    let tol_v = VOLUME_RTOL_AIM * volume_m3;
    for _ in 0..200 {
        let f = vol(t) - volume_m3;
        if f.abs() <= tol_v {
            return Ok(t);
        }
        if f < 0.0 {
            lo = t;
        } else {
            hi = t;
        }
        if hi - lo <= 1e-13 * (1.0 + t.abs()) {
            return Ok(t);
        }
        let h = FD_STEP[0];
        let dv = (vol(t + h) - vol(t - h)) / (2.0 * h);
        let newton = t - f / dv;
        t = if dv > 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
    }
    Err(HydrostaticsError::NotConverged(format!(
        "draught for volume {volume_m3} m³ at trim {trim_rad} rad, heel {heel_rad} rad"
    )))
}

/// The equilibrium floating position of a ship of immersed volume `volume_m3` with its
/// centre of gravity at (`lcg_m` from the AP, `tcg_m` to starboard, `kg_m` above the
/// baseline), hull frame; draught measured at `x_ref_m`.
///
/// With `tcg_m` = 0 the heel is held at zero (an equilibrium of the symmetric hull,
/// unstable if GM < 0) and draught and trim are solved. Otherwise the heel is free too,
/// started from tan φ = TCG/GM₀; with GM₀ ≤ 0 (an angle of loll) the solver may find
/// either side or fail.
///
/// # Errors
/// [`HydrostaticsError::NoEquilibrium`] for a volume the hull cannot carry (or
/// non-finite inputs), [`HydrostaticsError::NotConverged`] when Newton stalls above the
/// tolerances.
pub fn equilibrium(
    hull: &Hull,
    volume_m3: f64,
    lcg_m: f64,
    tcg_m: f64,
    kg_m: f64,
    x_ref_m: f64,
) -> Result<FloatingPosition, HydrostaticsError> {
    check_centre(lcg_m, tcg_m, kg_m)?;
    let g = [lcg_m, tcg_m, kg_m];
    let (upright, _) = solve_at_heel(hull, volume_m3, g, 0.0, None, x_ref_m)?;
    if tcg_m == 0.0 {
        return Ok(upright);
    }
    // Start the heel from the initial stability, then solve all three.
    let wp = waterplane(hull, &upright);
    let b = buoyancy(hull, &upright);
    let kb = b.centre_hull_m().map_or(0.0, |c| c[2]);
    let gm0 = kb + wp.i_t_m4 / b.volume_m3 - kg_m;
    let phi0 = if gm0 > 0.0 {
        (tcg_m / gm0).atan().clamp(-1.0, 1.0)
    } else {
        0.2f64.copysign(tcg_m)
    };
    let (guess, _) = solve_at_heel(hull, volume_m3, g, phi0, Some(upright), x_ref_m)?;
    let scale = volume_scale(hull, &guess, volume_m3);
    let residual = |x: &[f64; 3]| {
        let pos = FloatingPosition::new(x[0], x[1], x[2], x_ref_m);
        let r = residuals(hull, &pos, volume_m3, g, scale);
        [r[0], r[1], r[2]]
    };
    let x0 = [guess.draught_m, guess.trim_rad, guess.heel_rad];
    let x = newton(residual, x0, |x| {
        converged(hull, &FloatingPosition::new(x[0], x[1], x[2], x_ref_m), volume_m3, g, true)
    })
    .map_err(|x| {
        HydrostaticsError::NotConverged(format!(
            "equilibrium for volume {volume_m3} m³, G = ({lcg_m}, {tcg_m}, {kg_m}) m: stalled at draught {} m, trim {} rad, heel {} rad",
            x[0], x[1], x[2]
        ))
    })?;
    Ok(FloatingPosition::new(x[0], x[1], x[2], x_ref_m))
}

/// Draught and trim at a fixed heel such that ∇ = `volume_m3` and (B − G)·e_X = 0.
/// `guess` (a nearby solution) speeds it up and keeps it on the right branch.
pub(crate) fn solve_at_heel(
    hull: &Hull,
    volume_m3: f64,
    g_hull_m: [f64; 3],
    heel_rad: f64,
    guess: Option<FloatingPosition>,
    x_ref_m: f64,
) -> Result<(FloatingPosition, Buoyancy), HydrostaticsError> {
    let trim0 = guess.map_or(0.0, |p| p.trim_rad);
    let t0 = draught_for_volume_from(
        hull,
        volume_m3,
        trim0,
        heel_rad,
        x_ref_m,
        guess.map(|p| p.draught_m),
    )?;
    let start = FloatingPosition::new(t0, trim0, heel_rad, x_ref_m);
    let scale = volume_scale(hull, &start, volume_m3);
    let residual = |x: &[f64; 2]| {
        let pos = FloatingPosition::new(x[0], x[1], heel_rad, x_ref_m);
        let r = residuals(hull, &pos, volume_m3, g_hull_m, scale);
        [r[0], r[1]]
    };
    let x = newton(residual, [t0, trim0], |x| {
        converged(
            hull,
            &FloatingPosition::new(x[0], x[1], heel_rad, x_ref_m),
            volume_m3,
            g_hull_m,
            false,
        )
    })
    .map_err(|x| {
        HydrostaticsError::NotConverged(format!(
            "draught and trim for volume {volume_m3} m³ at heel {heel_rad} rad: stalled at draught {} m, trim {} rad",
            x[0], x[1]
        ))
    })?;
    let pos = FloatingPosition::new(x[0], x[1], heel_rad, x_ref_m);
    Ok((pos, buoyancy(hull, &pos)))
}

/// Draught at fixed trim and heel for the volume, with its buoyancy.
pub(crate) fn solve_fixed_trim(
    hull: &Hull,
    volume_m3: f64,
    trim_rad: f64,
    heel_rad: f64,
    guess_m: Option<f64>,
    x_ref_m: f64,
) -> Result<(FloatingPosition, Buoyancy), HydrostaticsError> {
    let t = draught_for_volume_from(hull, volume_m3, trim_rad, heel_rad, x_ref_m, guess_m)?;
    let pos = FloatingPosition::new(t, trim_rad, heel_rad, x_ref_m);
    Ok((pos, buoyancy(hull, &pos)))
}

pub(crate) fn check_centre(lcg_m: f64, tcg_m: f64, kg_m: f64) -> Result<(), HydrostaticsError> {
    for (name, v) in [("lcg_m", lcg_m), ("tcg_m", tcg_m), ("kg_m", kg_m)] {
        if !v.is_finite() {
            return Err(HydrostaticsError::NoEquilibrium(format!(
                "centre of gravity `{name}` = {v}: must be finite"
            )));
        }
    }
    Ok(())
}

/// Waterplane area used to express the volume residual in metres of draught, m².
fn volume_scale(hull: &Hull, pos: &FloatingPosition, volume_m3: f64) -> f64 {
    let a = waterplane(hull, pos).area_m2;
    if a > 0.0 { a } else { volume_m3.cbrt().powi(2) }
}

/// [(∇ − ∇_t)/A_scale, (B − G)·e_X, (B − G)·e_Y], m.
fn residuals(
    hull: &Hull,
    pos: &FloatingPosition,
    volume_m3: f64,
    g: [f64; 3],
    scale_m2: f64,
) -> [f64; 3] {
    let b = buoyancy(hull, pos);
    let r0 = (b.volume_m3 - volume_m3) / scale_m2;
    match b.centre_hull_m() {
        Some(c) => {
            let axes = pos.earth_axes();
            let bg = [c[0] - g[0], c[1] - g[1], c[2] - g[2]];
            [r0, dot(bg, axes.forward), dot(bg, axes.starboard)]
        }
        None => [r0, 0.0, 0.0],
    }
}

/// Whether `pos` meets the aim (`Some(true)`), only the required tolerances
/// (`Some(false)`), or neither (`None`).
fn converged(
    hull: &Hull,
    pos: &FloatingPosition,
    volume_m3: f64,
    g: [f64; 3],
    heel_free: bool,
) -> Option<bool> {
    let r = residuals(hull, pos, volume_m3, g, 1.0);
    let lever = if heel_free {
        r[1].abs().max(r[2].abs())
    } else {
        r[1].abs()
    };
    let dv = r[0].abs();
    if dv <= VOLUME_RTOL_AIM * volume_m3 && lever <= LEVER_TOL_AIM_M {
        Some(true)
    } else if dv <= VOLUME_RTOL * volume_m3 && lever <= LEVER_TOL_M {
        Some(false)
    } else {
        None
    }
}

/// Newton's method with a central-difference Jacobian, a step limit and backtracking.
/// Stops at the aim of `converged`, or when no step reduces the residual any more; the
/// result is `Ok` when the required tolerances hold, `Err(last x)` otherwise.
fn newton<const N: usize>(
    mut f: impl FnMut(&[f64; N]) -> [f64; N],
    x0: [f64; N],
    converged: impl Fn(&[f64; N]) -> Option<bool>,
) -> Result<[f64; N], [f64; N]> {
    let norm = |r: &[f64; N]| r.iter().map(|v| v * v).sum::<f64>().sqrt();
    let mut x = x0;
    let mut r = f(&x);
    for _ in 0..MAX_NEWTON_ITER {
        if converged(&x) == Some(true) {
            return Ok(x);
        }
        let mut jac = [[0.0; N]; N];
        for j in 0..N {
            let h = FD_STEP[j];
            let (mut xp, mut xm) = (x, x);
            xp[j] += h;
            xm[j] -= h;
            let (rp, rm) = (f(&xp), f(&xm));
            for i in 0..N {
                jac[i][j] = (rp[i] - rm[i]) / (2.0 * h);
            }
        }
        let Some(mut dx) = solve_linear(jac, r.map(|v| -v)) else {
            break;
        };
        let limit = (0..N)
            .map(|j| MAX_STEP[j] / dx[j].abs().max(f64::MIN_POSITIVE))
            .fold(1.0f64, f64::min);
        dx.iter_mut().for_each(|d| *d *= limit);
        let r_norm = norm(&r);
        let mut improved = false;
        let mut alpha = 1.0;
        for _ in 0..12 {
            let mut xt = x;
            for j in 0..N {
                xt[j] += alpha * dx[j];
            }
            let rt = f(&xt);
            if norm(&rt) < r_norm {
                x = xt;
                r = rt;
                improved = true;
                break;
            }
            alpha *= 0.5;
        }
        if !improved {
            break;
        }
    }
    match converged(&x) {
        Some(_) => Ok(x),
        None => Err(x),
    }
}

/// Solve J dx = rhs by Gaussian elimination with partial pivoting; `None` if singular.
fn solve_linear<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> Option<[f64; N]> {
    for col in 0..N {
        let pivot = (col..N).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if !(a[pivot][col].abs() > 0.0 && a[pivot][col].is_finite()) {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let pivot_row = a[col];
        for row in col + 1..N {
            let m = a[row][col] / pivot_row[col];
            for (v, p) in a[row][col..].iter_mut().zip(&pivot_row[col..]) {
                *v -= m * p;
            }
            b[row] -= m * b[col];
        }
    }
    let mut x = [0.0; N];
    for row in (0..N).rev() {
        let s: f64 = (row + 1..N).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - s) / a[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hull::hydrostatics::test_support::box_hull;
    use approx::assert_relative_eq;

    #[test]
    fn solve_linear_3x3() {
        let a = [[2.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 4.0]];
        let x = solve_linear(a, [3.0, 5.0, 5.0]).unwrap();
        for (v, want) in x.iter().zip([1.0, 1.0, 1.0]) {
            assert_relative_eq!(*v, want, epsilon = 1e-14);
        }
        assert!(solve_linear([[1.0, 2.0], [2.0, 4.0]], [1.0, 1.0]).is_none());
    }

    #[test]
    fn val_box_draught_for_volume() {
        let hull = box_hull(100.0, 20.0, 12.0, 5);
        let t = draught_for_volume_m(&hull, 100.0 * 20.0 * 4.25, 0.0, 0.0, 50.0).unwrap();
        assert_relative_eq!(t, 4.25, max_relative = 1e-12);
        assert_relative_eq!(
            displacement_kg(&hull, 4.25, 0.0, 50.0, 1025.0),
            1025.0 * 8500.0,
            max_relative = 1e-12
        );
    }

    #[test]
    fn too_heavy_and_bad_inputs_are_errors() {
        let hull = box_hull(100.0, 20.0, 12.0, 5);
        let e = equilibrium(&hull, 30_000.0, 50.0, 0.0, 5.0, 50.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("exceeds the closed hull's 24000"), "{e}");
        let e = equilibrium(&hull, -1.0, 50.0, 0.0, 5.0, 50.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("volume_m3 = -1: must be finite and > 0"), "{e}");
        let e = equilibrium(&hull, 8000.0, f64::NAN, 0.0, 5.0, 50.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("`lcg_m` = NaN"), "{e}");
    }

    #[test]
    fn val_box_trim_from_lcg_shift() {
        // G 1 m aft of the box's mid-length: the box trims by the stern (bow up,
        // θ > 0) until B is on the vertical through G.
        let hull = box_hull(100.0, 20.0, 12.0, 21);
        let pos = equilibrium(&hull, 8000.0, 49.0, 0.0, 6.0, 50.0).unwrap();
        let b = buoyancy(&hull, &pos);
        assert_relative_eq!(b.volume_m3, 8000.0, max_relative = 1e-12);
        let c = b.centre_hull_m().unwrap();
        let e = pos.earth_axes();
        let bg = [c[0] - 49.0, c[1], c[2] - 6.0];
        assert!(dot(bg, e.forward).abs() < 1e-9);
        assert!(pos.trim_rad > 0.0, "G aft: stern down, bow up");
    }
}
