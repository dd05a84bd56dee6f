//! Peaks over threshold and the generalised Pareto tail: the extrapolated rate of roll
//! beyond the thresholds that a cell's runs reach too rarely to count.
//!
//! ## Model
//! The excesses y = x − u of the cluster peaks x over a threshold u follow, for u high
//! enough, the generalised Pareto distribution (Pickands 1975)
//! P(Y > y) = (1 + ξ y/σ)^{−1/ξ} (e^{−y/σ} for ξ = 0), scale σ > 0, shape ξ; roll
//! bounded by capsize gives ξ < 0 (a finite end point u − σ/ξ). With λ_u the rate of
//! peaks over u, the rate of peaks over a level a > u is λ_a = λ_u P(Y > a − u).
//!
//! ## Fit
//! Probability-weighted moments (Hosking & Wallis 1987, their k = −ξ): with the excesses
//! in ascending order y₁ ≤ … ≤ y_n, a₀ = ȳ and a₁ = (1/n) Σ (1 − p_j) y_j,
//! p_j = (j − 0.35)/n, σ = 2a₀a₁/(a₀ − 2a₁) and ξ = 2 − a₀/(a₀ − 2a₁). Closed form,
//! robust for the small samples of a cell, and less biased than maximum likelihood
//! below about 50 peaks (Hosking & Wallis 1987, Table 2); valid for ξ < 1/2.
//!
//! ## Interval
//! A parametric bootstrap: [`BOOTSTRAP_SAMPLES`] samples of the peak count (Poisson,
//! mean the observed count) and of the excesses (the fitted distribution), each refitted;
//! the (1 ∓ c)/2 quantiles of the extrapolated rate at confidence c. The generator is seeded by
//! the caller, so the interval is reproducible. Fewer than [`MIN_PEAKS`] peaks give no
//! fit.
//!
//! ## References
//! - J. Pickands, "Statistical inference using extreme order statistics", Ann. Statist.
//!   3 (1975) 119–131.
//! - J. R. M. Hosking, J. R. Wallis, "Parameter and quantile estimation for the
//!   generalized Pareto distribution", Technometrics 29 (1987) 339–349.

use rand::{RngExt, SeedableRng};
use rand_distr::{Distribution, Poisson};
use rand_pcg::Pcg64;

/// The fewest peaks over the threshold for a fit.
pub const MIN_PEAKS: usize = 20;

/// Bootstrap samples of the extrapolated rate's interval.
pub const BOOTSTRAP_SAMPLES: usize = 400;

/// A generalised Pareto distribution of excesses: P(Y > y) = (1 + ξy/σ)^{−1/ξ}.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GeneralisedPareto {
    /// Scale σ > 0, in the unit of the excesses.
    pub scale: f64,
    /// Shape ξ (dimensionless).
    pub shape: f64,
}

impl GeneralisedPareto {
    /// The probability-weighted-moment fit to `excesses` (all ≥ 0); `None` for fewer
    /// than two values, a negative or non-finite value, or moments outside the family.
    #[must_use]
    pub fn fit(excesses: &[f64]) -> Option<Self> {
        if excesses.len() < 2 || excesses.iter().any(|y| !(y.is_finite() && *y >= 0.0)) {
            return None;
        }
        let mut sorted = excesses.to_vec();
        sorted.sort_by(f64::total_cmp);
        let n = sorted.len() as f64;
        let a0 = sorted.iter().sum::<f64>() / n;
        let a1 = sorted
            .iter()
            .enumerate()
            .map(|(j, y)| (1.0 - (j as f64 + 1.0 - 0.35) / n) * y)
            .sum::<f64>()
            / n;
        let d = a0 - 2.0 * a1;
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let fit = Self {
            scale: 2.0 * a0 * a1 / d,
            shape: 2.0 - a0 / d,
        };
        (fit.scale > 0.0 && fit.scale.is_finite()).then_some(fit)
    }

    /// P(Y > y) for y ≥ 0 (zero beyond the end point −σ/ξ of a negative shape).
    #[must_use]
    pub fn survival(&self, y: f64) -> f64 {
        if y <= 0.0 {
            return 1.0;
        }
        if self.shape.abs() < 1e-12 {
            return (-y / self.scale).exp();
        }
        let base = 1.0 + self.shape * y / self.scale;
        if base <= 0.0 {
            0.0
        } else {
            base.powf(-1.0 / self.shape)
        }
    }

    /// A draw by the inverse distribution function from a uniform `u` in [0, 1):
    /// y = σ/ξ ((1 − u)^{−ξ} − 1).
    #[must_use]
    pub fn quantile(&self, u: f64) -> f64 {
        if self.shape.abs() < 1e-12 {
            -self.scale * (-u).ln_1p()
        } else {
            self.scale / self.shape * ((1.0 - u).powf(-self.shape) - 1.0)
        }
    }
}

/// The peak of every cluster of `values` above `threshold` (a run of consecutive
/// samples above it), in order.
#[must_use]
pub fn cluster_peaks(values: &[f64], threshold: f64) -> Vec<f64> {
    let mut peaks = Vec::new();
    let mut current: Option<f64> = None;
    for &v in values {
        if v > threshold {
            current = Some(current.map_or(v, |m| m.max(v)));
        } else if let Some(m) = current.take() {
            peaks.push(m);
        }
    }
    peaks.extend(current);
    peaks
}

/// The turning points of `values`: the first and last samples and every sample where
/// the series is not strictly monotone through (its local maxima and minima, plateaus
/// kept whole). Between two consecutive turning points the series is strictly monotone,
/// so the clusters above any level are those of the turning points:
/// `cluster_peaks(&turning_points(x), u) == cluster_peaks(x, u)` for every `u` (a run's
/// roll is kept this way, a few hundred values instead of tens of thousands, and any
/// cell threshold can be chosen afterwards).
#[must_use]
pub fn turning_points(values: &[f64]) -> Vec<f64> {
    let n = values.len();
    let mut out = Vec::new();
    for (i, &v) in values.iter().enumerate() {
        let interior_monotone =
            i > 0 && i + 1 < n && (v - values[i - 1]) * (values[i + 1] - v) > 0.0;
        if !interior_monotone {
            out.push(v);
        }
    }
    out
}

/// The peaks of the excursions of `values` beyond ±`level` on both sides: the cluster
/// peaks of x above `level` and of −x above `level` (as positive magnitudes), in that
/// order. For roll these are the |φ| peaks whose upcrossings of a level θ ≥ `level` the
/// exceedance rates count.
#[must_use]
pub fn excursion_peaks(values: &[f64], level: f64) -> Vec<f64> {
    let mirrored: Vec<f64> = values.iter().map(|v| -v).collect();
    let mut peaks = cluster_peaks(values, level);
    peaks.extend(cluster_peaks(&mirrored, level));
    peaks
}

/// The peaks-over-threshold estimate of the rate of peaks beyond a level.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TailRate {
    /// The fitted excess distribution over the threshold.
    pub fit: GeneralisedPareto,
    /// Rate of peaks beyond the level, per unit of the exposure's time.
    pub rate: f64,
    /// Bootstrap limits of the rate at the requested confidence.
    pub lower: f64,
    /// See `lower`.
    pub upper: f64,
}

/// The rate of peaks beyond `level` from the `peaks` over `threshold` seen in the total
/// `exposure` (λ_u = count/exposure times the fitted tail), with its two-sided bootstrap
/// interval at `confidence` from the generator seeded by `seed`; `None` for fewer than
/// [`MIN_PEAKS`] peaks, a level not above the threshold, a non-positive exposure, a
/// level outside (0, 1) or a failed fit.
#[must_use]
pub fn tail_rate(
    peaks: &[f64],
    threshold: f64,
    level: f64,
    exposure: f64,
    confidence: f64,
    seed: u64,
) -> Option<TailRate> {
    if peaks.len() < MIN_PEAKS
        || level <= threshold
        || exposure.is_nan()
        || exposure <= 0.0
        || !(confidence > 0.0 && confidence < 1.0)
    {
        return None;
    }
    let excesses: Vec<f64> = peaks.iter().map(|p| p - threshold).collect();
    let fit = GeneralisedPareto::fit(&excesses)?;
    let beyond = level - threshold;
    let count = peaks.len() as f64;
    let rate = count / exposure * fit.survival(beyond);
    let mut rng = Pcg64::seed_from_u64(seed);
    let poisson = Poisson::new(count).ok()?;
    let mut rates: Vec<f64> = (0..BOOTSTRAP_SAMPLES)
        .filter_map(|_| {
            let n = poisson.sample(&mut rng) as usize;
            let sample: Vec<f64> = (0..n.max(2))
                .map(|_| fit.quantile(rng.random::<f64>()))
                .collect();
            let refit = GeneralisedPareto::fit(&sample)?;
            Some(n as f64 / exposure * refit.survival(beyond))
        })
        .collect();
    if rates.len() < BOOTSTRAP_SAMPLES / 2 {
        return None;
    }
    rates.sort_by(f64::total_cmp);
    let at = |q: f64| rates[((q * (rates.len() - 1) as f64).round() as usize).min(rates.len() - 1)];
    Some(TailRate {
        fit,
        rate,
        lower: at((1.0 - confidence) / 2.0),
        upper: at((1.0 + confidence) / 2.0),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn sample(dist: GeneralisedPareto, n: usize, seed: u64) -> Vec<f64> {
        let mut rng = Pcg64::seed_from_u64(seed);
        (0..n).map(|_| dist.quantile(rng.random::<f64>())).collect()
    }

    /// Synthetic data from known distributions (heavy tail ξ = 0.2, exponential ξ = 0,
    /// bounded ξ = −0.3): the fit recovers σ within 3 % and ξ within 0.03 on 20 000
    /// draws (the PWM standard errors there are about 1 % and 0.01).
    #[test]
    fn val_generalised_pareto_fit_recovers_known_parameters() {
        for (shape, scale) in [(0.2, 2.0), (0.0, 1.5), (-0.3, 3.0)] {
            let truth = GeneralisedPareto { scale, shape };
            let fit = GeneralisedPareto::fit(&sample(truth, 20_000, 11)).unwrap();
            assert_relative_eq!(fit.scale, scale, max_relative = 0.03);
            assert!(
                (fit.shape - shape).abs() < 0.03,
                "ξ {} vs {shape}",
                fit.shape
            );
        }
    }

    /// The extrapolated rate against the true one for data with a known tail: 200
    /// peaks over the threshold in 100 h of a ξ = −0.2, σ = 2° distribution; the true
    /// rate beyond 5° above the threshold is 2/h · (1 − 0.2·5/2)^{5}; the estimate lies
    /// within its bootstrap interval, which is finite and ordered.
    #[test]
    fn val_tail_rate_brackets_the_true_rate() {
        let truth = GeneralisedPareto {
            scale: 2.0,
            shape: -0.2,
        };
        let threshold = 10.0;
        let peaks: Vec<f64> = sample(truth, 200, 5)
            .iter()
            .map(|y| y + threshold)
            .collect();
        let exact = 2.0 * truth.survival(5.0);
        assert_relative_eq!(exact, 2.0 * 0.5f64.powi(5), max_relative = 1e-12);
        let t = tail_rate(&peaks, threshold, threshold + 5.0, 100.0, 0.95, 1).unwrap();
        assert!(t.lower <= t.rate && t.rate <= t.upper);
        assert!(t.lower <= exact && exact <= t.upper, "{t:?} vs {exact}");
        // Reproducible.
        assert_eq!(
            t,
            tail_rate(&peaks, threshold, threshold + 5.0, 100.0, 0.95, 1).unwrap()
        );
        assert!(tail_rate(&peaks[..10], threshold, threshold + 5.0, 100.0, 0.95, 1).is_none());
    }

    proptest::proptest! {
        /// The clusters of the turning points are those of the whole series, at any
        /// level (what lets a run keep only its turning points).
        #[test]
        fn inv_turning_points_keep_every_cluster(
            values in proptest::collection::vec(-5.0f64..5.0, 0..200),
            level in -5.0f64..5.0,
            plateau in 0usize..50,
        ) {
            let mut values = values;
            // A plateau somewhere, to exercise equal neighbours.
            if values.len() > plateau + 3 {
                let v = values[plateau];
                values[plateau + 1] = v;
                values[plateau + 2] = v;
            }
            let tp = turning_points(&values);
            proptest::prop_assert_eq!(cluster_peaks(&tp, level), cluster_peaks(&values, level));
            proptest::prop_assert_eq!(excursion_peaks(&tp, level), excursion_peaks(&values, level));
            proptest::prop_assert!(tp.len() <= values.len());
        }
    }

    /// A sine keeps only its crests and troughs (and the end samples).
    #[test]
    fn inv_turning_points_of_a_sine_are_its_crests_and_troughs() {
        let v: Vec<f64> = (0..=400)
            .map(|i| (std::f64::consts::TAU * i as f64 / 100.0 + 0.1).sin())
            .collect();
        let tp = turning_points(&v);
        // 4 periods: 4 crests, 4 troughs, 2 ends.
        assert_eq!(tp.len(), 10);
        assert!(tp[1..9].iter().all(|x| x.abs() > 0.99));
    }

    #[test]
    fn inv_cluster_peaks_take_one_peak_per_excursion() {
        let v = [0.0, 2.0, 3.0, 1.0, 0.0, 4.0, 0.0, 5.0, 6.0];
        assert_eq!(cluster_peaks(&v, 0.5), vec![3.0, 4.0, 6.0]);
        assert!(cluster_peaks(&v, 10.0).is_empty());
    }
}
