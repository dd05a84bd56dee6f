//! Small numerical helpers shared by the force models.

/// Piecewise-linear interpolation in a table sorted by `xs`, held constant beyond the
/// ends (a resistance curve is not extrapolated past its data). A NaN `x` (the state
/// of a diverging run) gives NaN, which the run's divergence check then reports.
#[must_use]
pub fn interp_clamped(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len().min(ys.len());
    if n == 0 {
        return 0.0;
    }
    if x.is_nan() {
        return f64::NAN;
    }
    if x <= xs[0] {
        return ys[0];
    }
    if x >= xs[n - 1] {
        return ys[n - 1];
    }
    // First index with xs[i] > x; 1 ≤ i ≤ n − 1 here.
    let i = xs[..n].partition_point(|&v| v <= x);
    let (x0, x1, y0, y1) = (xs[i - 1], xs[i], ys[i - 1], ys[i]);
    y0 + (y1 - y0) * (x - x0) / (x1 - x0)
}

/// Horner evaluation of c₀ + c₁ x + c₂ x² + …
#[must_use]
pub fn polynomial(coefficients: &[f64], x: f64) -> f64 {
    coefficients.iter().rev().fold(0.0, |acc, &c| acc * x + c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn interpolates_and_clamps() {
        let xs = [0.0, 1.0, 3.0];
        let ys = [1.0, 3.0, 7.0];
        assert_relative_eq!(interp_clamped(&xs, &ys, 2.0), 5.0);
        assert_relative_eq!(interp_clamped(&xs, &ys, 1.0), 3.0);
        assert_relative_eq!(interp_clamped(&xs, &ys, -1.0), 1.0);
        // A diverged state: NaN out, no out-of-range index.
        assert!(interp_clamped(&xs, &ys, f64::NAN).is_nan());
        assert_relative_eq!(interp_clamped(&xs, &ys, 9.0), 7.0);
        assert_relative_eq!(polynomial(&[1.0, 2.0, 3.0], 2.0), 17.0);
    }
}
