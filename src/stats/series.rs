//! Helpers shared by the statistics on sampled time series: validation, linear
//! interpolation, level crossings, the three-point parabolic vertex and time averages.
//!
//! Every helper is total: it returns `None` instead of panicking on a short, unsorted or
//! non-finite record.

/// `true` when every slice has the length of `t_s`, there are at least `min_len`
/// samples, `t_s` is strictly increasing and every value is finite.
#[must_use]
pub(crate) fn is_valid_record(t_s: &[f64], others: &[&[f64]], min_len: usize) -> bool {
    if t_s.len() < min_len || others.iter().any(|s| s.len() != t_s.len()) {
        return false;
    }
    if !t_s.iter().all(|v| v.is_finite()) || !t_s.windows(2).all(|w| w[1] > w[0]) {
        return false;
    }
    others.iter().all(|s| s.iter().all(|v| v.is_finite()))
}

/// Linear interpolation a (1 − f) + b f; exact at f = 0 and f = 1.
#[must_use]
pub(crate) fn lerp(a: f64, b: f64, f: f64) -> f64 {
    a * (1.0 - f) + b * f
}

/// A crossing of a level located between samples `i − 1` and `i`, at the fraction
/// `frac` ∈ (0, 1] of that interval (linear interpolation).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Crossing {
    /// Index of the first sample at or beyond the level.
    pub(crate) index: usize,
    /// Fraction of the interval [i − 1, i] at which the level is reached.
    pub(crate) frac: f64,
}

impl Crossing {
    /// The value of `series` at the crossing, linearly interpolated.
    #[must_use]
    pub(crate) fn at(&self, series: &[f64]) -> Option<f64> {
        let b = *series.get(self.index)?;
        if self.index == 0 {
            return Some(b);
        }
        let a = *series.get(self.index - 1)?;
        Some(lerp(a, b, self.frac))
    }
}

/// First upward crossing of `level` by `y` at or after sample `from`: the first index
/// `i ≥ from` with `y[i] ≥ level`, interpolated on [i − 1, i] when `y[i − 1] < level`
/// (otherwise, e.g. at the first sample, the crossing is at `i` itself, fraction 1).
#[must_use]
pub(crate) fn first_upcrossing(y: &[f64], level: f64, from: usize) -> Option<Crossing> {
    let i = (from..y.len()).find(|&i| y[i] >= level)?;
    let frac = match i.checked_sub(1).map(|j| y[j]) {
        // a < level ≤ b, so b − a > 0.
        Some(a) if a < level => (level - a) / (y[i] - a),
        _ => 1.0,
    };
    Some(Crossing { index: i, frac })
}

/// First downward crossing of `level` by `y` at or after sample `from`: the first
/// index `i ≥ from` with `y[i] ≤ level`, interpolated as in [`first_upcrossing`].
#[must_use]
pub(crate) fn first_downcrossing(y: &[f64], level: f64, from: usize) -> Option<Crossing> {
    let i = (from..y.len()).find(|&i| y[i] <= level)?;
    let frac = match i.checked_sub(1).map(|j| y[j]) {
        Some(a) if a > level => (a - level) / (a - y[i]),
        _ => 1.0,
    };
    Some(Crossing { index: i, frac })
}

/// Vertex (t, y) of the parabola through the three samples `i − 1, i, i + 1`
/// (non-uniform spacing allowed). With y = a τ² + b τ + y_i, τ = t − t_i,
/// h₁ = t_i − t_{i−1}, h₂ = t_{i+1} − t_i, d₁ = y_{i−1} − y_i, d₂ = y_{i+1} − y_i:
/// a = (h₂ d₁ + h₁ d₂) / (h₁ h₂ (h₁ + h₂)), b = (d₂ − a h₂²) / h₂, and the vertex is
/// τ* = −b / (2a), y* = y_i − b² / (4a).
///
/// Returns the discrete sample when `i` is at either end of the record, when the three
/// samples are collinear, or when the vertex would fall outside [t_{i−1}, t_{i+1}]
/// (the discrete sample is then not a local extremum).
#[must_use]
pub(crate) fn parabolic_vertex(t_s: &[f64], y: &[f64], i: usize) -> (f64, f64) {
    let (Some(&ti), Some(&yi)) = (t_s.get(i), y.get(i)) else {
        return (f64::NAN, f64::NAN);
    };
    if i == 0 || i + 1 >= t_s.len() || i + 1 >= y.len() {
        return (ti, yi);
    }
    let h1 = ti - t_s[i - 1];
    let h2 = t_s[i + 1] - ti;
    let d1 = y[i - 1] - yi;
    let d2 = y[i + 1] - yi;
    let a = (h2 * d1 + h1 * d2) / (h1 * h2 * (h1 + h2));
    if a == 0.0 || !a.is_finite() {
        return (ti, yi);
    }
    let b = (d2 - a * h2 * h2) / h2;
    let tau = -b / (2.0 * a);
    if !(-h1..=h2).contains(&tau) {
        return (ti, yi);
    }
    (ti + tau, yi - b * b / (4.0 * a))
}

/// Time average (1/(t_end − t_start)) ∫ y dt by the trapezoidal rule over the samples
/// `range`; the plain mean when the range holds a single sample.
#[must_use]
pub(crate) fn time_mean(t_s: &[f64], y: &[f64], range: std::ops::Range<usize>) -> Option<f64> {
    let t = t_s.get(range.clone())?;
    let v = y.get(range)?;
    match t.len() {
        0 => None,
        1 => Some(v[0]),
        _ => {
            let integral: f64 = t
                .windows(2)
                .zip(v.windows(2))
                .map(|(tw, vw)| 0.5 * (vw[0] + vw[1]) * (tw[1] - tw[0]))
                .sum();
            Some(integral / (t[t.len() - 1] - t[0]))
        }
    }
}

/// Least-squares straight line y = c₀ + c₁ x; returns (c₀, c₁). `None` when fewer than
/// two points or all x are equal.
#[must_use]
pub(crate) fn linear_fit(x: &[f64], y: &[f64]) -> Option<(f64, f64)> {
    if x.len() != y.len() || x.len() < 2 {
        return None;
    }
    let n = x.len() as f64;
    let x_mean = x.iter().sum::<f64>() / n;
    let y_mean = y.iter().sum::<f64>() / n;
    let sxx: f64 = x.iter().map(|&xi| (xi - x_mean).powi(2)).sum();
    let sxy: f64 = x
        .iter()
        .zip(y)
        .map(|(&xi, &yi)| (xi - x_mean) * (yi - y_mean))
        .sum();
    if sxx <= 0.0 || !sxx.is_finite() {
        return None;
    }
    let slope = sxy / sxx;
    Some((y_mean - slope * x_mean, slope))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn val_parabolic_vertex_exact_on_a_parabola_with_uneven_spacing() {
        // y = 2 − 3 (t − 1.3)², sampled at uneven times around the vertex.
        let t = [0.9, 1.2, 1.6];
        let y: Vec<f64> = t
            .iter()
            .map(|&t| 2.0 - 3.0 * (t - 1.3_f64).powi(2))
            .collect();
        let (tv, yv) = parabolic_vertex(&t, &y, 1);
        assert_relative_eq!(tv, 1.3, epsilon = 1e-12);
        assert_relative_eq!(yv, 2.0, epsilon = 1e-12);
    }

    #[test]
    fn parabolic_vertex_falls_back_at_the_ends_and_on_a_line() {
        let t = [0.0, 1.0, 2.0];
        let y = [0.0, 1.0, 2.0];
        assert_relative_eq!(parabolic_vertex(&t, &y, 1).1, 1.0);
        assert_relative_eq!(parabolic_vertex(&t, &y, 0).1, 0.0);
        assert_relative_eq!(parabolic_vertex(&t, &y, 2).1, 2.0);
        assert!(parabolic_vertex(&t, &y, 7).0.is_nan());
    }

    #[test]
    fn crossings_interpolate_linearly() {
        let y = [0.0, 1.0, 3.0, 1.0];
        let up = first_upcrossing(&y, 2.0, 0).unwrap();
        assert_eq!(up.index, 2);
        assert_relative_eq!(up.frac, 0.5);
        let down = first_downcrossing(&y, 2.0, 2).unwrap();
        assert_eq!(down.index, 3);
        assert_relative_eq!(down.frac, 0.5);
        assert!(first_upcrossing(&y, 5.0, 0).is_none());
    }

    #[test]
    fn record_validation() {
        assert!(is_valid_record(&[0.0, 1.0], &[&[1.0, 2.0]], 2));
        assert!(!is_valid_record(&[0.0, 1.0], &[&[1.0]], 2));
        assert!(!is_valid_record(&[1.0, 1.0], &[], 2));
        assert!(!is_valid_record(&[0.0, 1.0], &[&[1.0, f64::NAN]], 2));
        assert!(!is_valid_record(&[0.0], &[], 2));
    }

    #[test]
    fn val_time_mean_and_linear_fit() {
        let t = [0.0, 1.0, 3.0];
        let y = [0.0, 1.0, 3.0];
        // ∫ t dt over [0, 3] / 3 = 1.5
        assert_relative_eq!(time_mean(&t, &y, 0..3).unwrap(), 1.5, epsilon = 1e-12);
        let (c0, c1) = linear_fit(&[0.0, 1.0, 2.0], &[1.0, 3.0, 5.0]).unwrap();
        assert_relative_eq!(c0, 1.0, epsilon = 1e-12);
        assert_relative_eq!(c1, 2.0, epsilon = 1e-12);
        assert!(linear_fit(&[1.0, 1.0], &[0.0, 1.0]).is_none());
    }
}
