//! The roll of one run of a study and the reduction of a cell's runs (one speed ×
//! heading × sea state, its replicates) into exceedance probabilities and rates.
//!
//! ## Per run
//! Over the exposure (the record after the ramp-in): max |φ|, the standard deviation
//! σ_φ, the significant roll amplitude 2σ_φ (the mean of the highest third of the
//! amplitudes of a narrow-band Gaussian roll, whose amplitudes are Rayleigh
//! distributed) and, per threshold θ, the upcrossings of |φ| = θ: both sides,
//! φ crossing θ upwards and −φ crossing θ upwards.
//!
//! ## Per cell
//! - P(max |φ| ≥ θ within the exposure): k of n runs, with Clopper–Pearson limits
//!   ([`super::exceedance::clopper_pearson`]). A capsized run exceeds every threshold.
//! - The rate of |φ| upcrossings of θ: their total over the total exposure, per hour,
//!   with Garwood limits ([`super::exceedance::poisson_rate_interval`]).
//! - The expected maximum: the mean of the runs' max |φ| (a capsized run's is its last
//!   value, a lower bound).
//! - Peaks over threshold ([`super::extremes`]): the excursion peaks of φ beyond ±u of
//!   every run, pooled, with u the [`POT_QUANTILE`] quantile of the cell's excursion
//!   peaks beyond zero (the highest tenth of the roll amplitudes, the usual choice for
//!   ship motions); a generalised Pareto fit to their excesses, and for each threshold
//!   θ > u the extrapolated rate of |φ| peaks beyond θ per hour with its parametric
//!   bootstrap interval at the cell's confidence. One peak is counted per excursion
//!   beyond u, so within the data this rate estimates the upcrossing rate of θ; beyond
//!   the data it is the estimate the counts cannot give. Needs [`MIN_PEAKS`] peaks and
//!   a level of at least [`POT_MIN_LEVEL_DEG`].
//!   The excursions of one run are taken as independent (roll groups make the true
//!   interval somewhat wider).

use super::exceedance::{Interval, clopper_pearson, poisson_rate_interval, upcrossings};
use super::extremes::{
    GeneralisedPareto, MIN_PEAKS, TailRate, excursion_peaks, tail_rate, turning_points,
};

/// The quantile of a cell's excursion peaks that sets its peaks-over-threshold level.
pub const POT_QUANTILE: f64 = 0.9;

/// The lowest peaks-over-threshold level, degrees: a cell whose level would be lower
/// has no roll to speak of (a symmetric ship in exact head or following seas rolls by
/// round-off only) and gets no tail fit.
pub const POT_MIN_LEVEL_DEG: f64 = 0.05;

/// The roll of one run over its exposure.
#[derive(Clone, Debug, PartialEq)]
pub struct RunRoll {
    /// Largest |φ|, degrees.
    pub max_abs_roll_deg: f64,
    /// Standard deviation of φ about its mean, degrees.
    pub roll_std_deg: f64,
    /// Significant roll amplitude 2σ_φ, degrees.
    pub roll_sig_amp_deg: f64,
    /// Upcrossings of |φ| = θ per threshold, in the order of the thresholds.
    pub upcrossings: Vec<u64>,
    /// Whether the run capsized.
    pub capsized: bool,
    /// Exposure, s: the record's duration (to the capsize when it capsized).
    pub exposure_s: f64,
    /// The turning points of φ over the exposure, degrees
    /// ([`super::extremes::turning_points`]): every excursion peak beyond any level.
    pub extrema_deg: Vec<f64>,
}

/// The roll of a run from its record `roll_rad` (rad, uniformly sampled every
/// `dt_s` seconds, the ramp-in already removed) and the thresholds `thresholds_deg`;
/// `None` for fewer than two samples, a non-finite sample or a non-positive step.
#[must_use]
pub fn run_roll(
    roll_rad: &[f64],
    dt_s: f64,
    thresholds_deg: &[f64],
    capsized: bool,
) -> Option<RunRoll> {
    if roll_rad.len() < 2 || dt_s.is_nan() || dt_s <= 0.0 {
        return None;
    }
    let stats = super::roll::roll_statistics(roll_rad)?;
    let roll_deg: Vec<f64> = roll_rad.iter().map(|r| r.to_degrees()).collect();
    let mirrored: Vec<f64> = roll_deg.iter().map(|r| -r).collect();
    let upcrossings = thresholds_deg
        .iter()
        .map(|&theta| upcrossings(&roll_deg, theta) + upcrossings(&mirrored, theta))
        .collect();
    Some(RunRoll {
        max_abs_roll_deg: stats.max_abs_deg,
        roll_std_deg: stats.std_deg,
        roll_sig_amp_deg: 2.0 * stats.std_deg,
        upcrossings,
        capsized,
        exposure_s: dt_s * (roll_rad.len() - 1) as f64,
        extrema_deg: turning_points(&roll_deg),
    })
}

/// A cell's statistics at one threshold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThresholdStats {
    /// The threshold θ, degrees.
    pub threshold_deg: f64,
    /// Runs with max |φ| ≥ θ (or capsized).
    pub exceeding_runs: u64,
    /// k/n.
    pub p_exceed: f64,
    /// Clopper–Pearson limits of `p_exceed`.
    pub p_interval: Interval,
    /// Total upcrossings of |φ| = θ.
    pub upcrossings: u64,
    /// Upcrossings per hour of exposure.
    pub rate_per_h: f64,
    /// Garwood limits of `rate_per_h`.
    pub rate_interval: Interval,
    /// The peaks-over-threshold rate of |φ| peaks beyond θ, per hour, with its
    /// bootstrap interval (`None` for θ at or below the cell's level u or too few
    /// peaks).
    pub pot_rate_per_h: Option<TailRate>,
}

/// A cell's peaks-over-threshold fit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CellTail {
    /// The level u, degrees.
    pub threshold_deg: f64,
    /// Excursion peaks beyond ±u.
    pub peaks: u64,
    /// The generalised Pareto fit to their excesses (degrees), `None` below
    /// [`MIN_PEAKS`] peaks or when the fit fails.
    pub fit: Option<GeneralisedPareto>,
}

/// A cell's statistics.
#[derive(Clone, Debug, PartialEq)]
pub struct CellStats {
    /// Runs.
    pub n_runs: u64,
    /// Capsized runs.
    pub capsized_runs: u64,
    /// Total exposure, s.
    pub exposure_s: f64,
    /// Per threshold, in the order given.
    pub thresholds: Vec<ThresholdStats>,
    /// Mean of the runs' max |φ|, degrees.
    pub expected_max_roll_deg: f64,
    /// The peaks-over-threshold fit (`None` when the runs kept no excursion).
    pub tail: Option<CellTail>,
}

/// The cell's peaks-over-threshold level and peaks (module docs); `None` without any
/// excursion or with a level below [`POT_MIN_LEVEL_DEG`].
fn cell_tail(runs: &[RunRoll]) -> Option<(CellTail, Vec<f64>)> {
    let mut amplitudes: Vec<f64> = runs
        .iter()
        .flat_map(|r| excursion_peaks(&r.extrema_deg, 0.0))
        .collect();
    if amplitudes.is_empty() {
        return None;
    }
    amplitudes.sort_by(f64::total_cmp);
    let at = (POT_QUANTILE * (amplitudes.len() - 1) as f64).round() as usize;
    let u = amplitudes[at.min(amplitudes.len() - 1)];
    if u < POT_MIN_LEVEL_DEG {
        return None;
    }
    let peaks: Vec<f64> = runs
        .iter()
        .flat_map(|r| excursion_peaks(&r.extrema_deg, u))
        .collect();
    let fit = if peaks.len() >= MIN_PEAKS {
        GeneralisedPareto::fit(&peaks.iter().map(|p| p - u).collect::<Vec<_>>())
    } else {
        None
    };
    Some((
        CellTail {
            threshold_deg: u,
            peaks: peaks.len() as u64,
            fit,
        },
        peaks,
    ))
}

/// Reduce the `runs` of a cell at the thresholds `thresholds_deg` (the ones the runs
/// counted, same order) with two-sided intervals at `confidence`, the bootstrap of the
/// peaks-over-threshold rates seeded by `seed` (threshold i uses `seed + i`); `None`
/// for no runs, runs that counted another number of thresholds, no exposure, or a level
/// outside (0, 1).
#[must_use]
pub fn reduce_cell(
    runs: &[RunRoll],
    thresholds_deg: &[f64],
    confidence: f64,
    seed: u64,
) -> Option<CellStats> {
    if runs.is_empty()
        || runs
            .iter()
            .any(|r| r.upcrossings.len() != thresholds_deg.len())
    {
        return None;
    }
    let n = runs.len() as u64;
    let exposure_s: f64 = runs.iter().map(|r| r.exposure_s).sum();
    let hours = exposure_s / 3600.0;
    let tail = cell_tail(runs);
    let thresholds = thresholds_deg
        .iter()
        .enumerate()
        .map(|(i, &theta)| {
            let k = runs
                .iter()
                .filter(|r| r.capsized || r.max_abs_roll_deg >= theta)
                .count() as u64;
            let count: u64 = runs.iter().map(|r| r.upcrossings[i]).sum();
            Some(ThresholdStats {
                threshold_deg: theta,
                exceeding_runs: k,
                p_exceed: k as f64 / n as f64,
                p_interval: clopper_pearson(k, n, confidence)?,
                upcrossings: count,
                rate_per_h: count as f64 / hours,
                rate_interval: poisson_rate_interval(count, hours, confidence)?,
                pot_rate_per_h: tail.as_ref().and_then(|(t, peaks)| {
                    tail_rate(
                        peaks,
                        t.threshold_deg,
                        theta,
                        hours,
                        confidence,
                        seed.wrapping_add(i as u64),
                    )
                }),
            })
        })
        .collect::<Option<Vec<_>>>()?;
    Some(CellStats {
        n_runs: n,
        capsized_runs: runs.iter().filter(|r| r.capsized).count() as u64,
        exposure_s,
        thresholds,
        expected_max_roll_deg: runs.iter().map(|r| r.max_abs_roll_deg).sum::<f64>() / n as f64,
        tail: tail.map(|(t, _)| t),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f64::consts::TAU;

    /// A sine of amplitude A over whole periods: max |φ| = A, σ = A/√2, and each period
    /// crosses |φ| = θ < A upwards twice (once on each side).
    #[test]
    fn val_run_roll_of_a_sine() {
        let (amp_deg, period_s, dt, periods) = (12.0f64, 20.0, 0.05, 30);
        let n = (periods as f64 * period_s / dt) as usize + 1;
        let roll: Vec<f64> = (0..n)
            .map(|i| amp_deg.to_radians() * (TAU * (i as f64 * dt) / period_s + 0.3).sin())
            .collect();
        let r = run_roll(&roll, dt, &[5.0, 11.0, 15.0], false).unwrap();
        assert_relative_eq!(r.max_abs_roll_deg, amp_deg, max_relative = 1e-4);
        assert_relative_eq!(r.roll_std_deg, amp_deg / 2f64.sqrt(), max_relative = 1e-3);
        assert_relative_eq!(r.roll_sig_amp_deg, 2.0 * r.roll_std_deg);
        assert_eq!(r.upcrossings, vec![2 * periods, 2 * periods, 0]);
        assert_relative_eq!(
            r.exposure_s,
            periods as f64 * period_s,
            max_relative = 1e-12
        );
        assert!(run_roll(&roll[..1], dt, &[5.0], false).is_none());
    }

    /// Counts by hand: four runs, one capsized; the interval is the Clopper–Pearson one
    /// of the same (k, n) and the rate the count over the exposure.
    #[test]
    fn inv_reduce_cell_counts_runs_and_crossings() {
        let run = |max: f64, crossings: [u64; 2], capsized: bool| RunRoll {
            max_abs_roll_deg: max,
            roll_std_deg: 1.0,
            roll_sig_amp_deg: 2.0,
            upcrossings: crossings.to_vec(),
            capsized,
            exposure_s: 1800.0,
            extrema_deg: vec![0.0, max, -max / 2.0, 0.0],
        };
        let runs = [
            run(8.0, [0, 0], false),
            run(12.0, [3, 0], false),
            run(26.0, [9, 2], false),
            run(14.0, [4, 1], true),
        ];
        let c = reduce_cell(&runs, &[10.0, 25.0], 0.95, 1).unwrap();
        assert_eq!((c.n_runs, c.capsized_runs), (4, 1));
        assert_relative_eq!(c.exposure_s, 7200.0);
        let (t10, t25) = (c.thresholds[0], c.thresholds[1]);
        assert_eq!((t10.exceeding_runs, t25.exceeding_runs), (3, 2));
        assert_eq!(t10.p_interval, clopper_pearson(3, 4, 0.95).unwrap());
        assert_eq!(t10.upcrossings, 16);
        assert_relative_eq!(t10.rate_per_h, 16.0 / 2.0);
        assert_eq!(
            t25.rate_interval,
            poisson_rate_interval(3, 2.0, 0.95).unwrap()
        );
        assert_relative_eq!(c.expected_max_roll_deg, 15.0);
        assert!(reduce_cell(&[], &[10.0], 0.95, 1).is_none());
        // Round-off roll (a symmetric ship in head seas) gets no tail fit.
        let still: Vec<RunRoll> = (0..4)
            .map(|k| RunRoll {
                extrema_deg: (0..100).map(|i| 1e-15 * f64::from(i % 3 + k)).collect(),
                ..run(1e-13, [0, 0], false)
            })
            .collect();
        assert!(
            reduce_cell(&still, &[10.0, 25.0], 0.95, 1)
                .unwrap()
                .tail
                .is_none()
        );
        assert!(reduce_cell(&runs, &[10.0], 0.95, 1).is_none());
    }

    /// Peaks over threshold against closed forms. A Gaussian roll (σ = 3°, 200
    /// components over 0.2–1.0 rad/s, 160 runs of 1800 s: 80 h) has |φ| upcrossing
    /// rates 2 ν₀ exp(−θ²/2σ²) with ν₀ = √(m₂/m₀)/2π (Rice 1945), and at high levels
    /// its excursion heights over u follow the Rayleigh-like survival
    /// S(y) = exp(−(2uy + y²)/2σ²). The probability-weighted-moment fit converges to the
    /// GPD with a₀ = ∫S dy and a₁ = ½∫S² dy (E[Y(1 − F(Y))] = ½∫S²), which is not that
    /// tail: the model error is computed here, not tolerated blindly. Checked: the
    /// level u is the 90 % quantile of the amplitudes (Rayleigh: σ√(2 ln 10) = 2.146 σ);
    /// the fitted shape within 0.05 of the limit's; the limit's rates at 3 σ and 3.5 σ
    /// within 25 % of Rice's (the model error; printed); the estimates within 20 % of the
    /// limit's (about 2 standard errors: some 600 and 140 peaks beyond, in clusters of
    /// about two); at 3 σ, where the runs count enough crossings, the estimate within
    /// 10 % of the counted rate (the same quantity by a second method); no extrapolated
    /// rate at 2 σ < u.
    #[test]
    fn val_peaks_over_threshold_rate_of_a_gaussian_roll_against_rice() {
        use rand::{RngExt, SeedableRng};
        let sigma_deg = 3.0f64;
        let (n_comp, w_lo, w_hi) = (200usize, 0.2f64, 1.0f64);
        let amp = sigma_deg.to_radians() * (2.0 / n_comp as f64).sqrt();
        let omegas: Vec<f64> = (0..n_comp)
            .map(|k| w_lo + (w_hi - w_lo) * (k as f64 + 0.5) / n_comp as f64)
            .collect();
        let m0 = n_comp as f64 * amp * amp / 2.0;
        let m2: f64 = omegas.iter().map(|w| w * w * amp * amp / 2.0).sum();
        let nu0_per_h = (m2 / m0).sqrt() / TAU * 3600.0;
        let (dt, samples) = (0.1, 18_001usize);
        let step: Vec<(f64, f64)> = omegas
            .iter()
            .map(|w| ((w * dt).cos(), (w * dt).sin()))
            .collect();
        let mut rng = rand_pcg::Pcg64::seed_from_u64(17);
        let thresholds = [2.0 * sigma_deg, 3.0 * sigma_deg, 3.5 * sigma_deg];
        let runs: Vec<RunRoll> = (0..160)
            .map(|_| {
                // Each component's phasor e^{i(ωt + ε)}, advanced by e^{iωΔt}.
                let mut phasors: Vec<(f64, f64)> = (0..n_comp)
                    .map(|_| {
                        let e = TAU * rng.random::<f64>();
                        (e.cos(), e.sin())
                    })
                    .collect();
                let roll: Vec<f64> = (0..samples)
                    .map(|_| {
                        let value = amp * phasors.iter().map(|p| p.0).sum::<f64>();
                        for (p, r) in phasors.iter_mut().zip(&step) {
                            *p = (p.0 * r.0 - p.1 * r.1, p.0 * r.1 + p.1 * r.0);
                        }
                        value
                    })
                    .collect();
                run_roll(&roll, dt, &thresholds, false).unwrap()
            })
            .collect();
        let c = reduce_cell(&runs, &thresholds, 0.95, 3).unwrap();
        let tail = c.tail.unwrap();
        let u = tail.threshold_deg;
        assert!(
            (u / sigma_deg - (2.0 * 10f64.ln()).sqrt()).abs() < 0.05,
            "u = {u}"
        );
        assert!(c.thresholds[0].pot_rate_per_h.is_none(), "2σ is below u");
        // The limit of the PWM fit for the Rayleigh excesses over u (trapezoids).
        let survival = |y: f64| (-(2.0 * u * y + y * y) / (2.0 * sigma_deg * sigma_deg)).exp();
        let (h, n) = (1e-3, 20_000);
        let integral = |f: &dyn Fn(f64) -> f64| {
            (0..=n)
                .map(|i| f(i as f64 * h) * if i == 0 || i == n { 0.5 } else { 1.0 })
                .sum::<f64>()
                * h
        };
        let a0 = integral(&survival);
        let a1 = 0.5 * integral(&|y| survival(y).powi(2));
        let limit = GeneralisedPareto {
            scale: 2.0 * a0 * a1 / (a0 - 2.0 * a1),
            shape: 2.0 - a0 / (a0 - 2.0 * a1),
        };
        let fit = tail.fit.unwrap();
        println!(
            "u = {u:.3}° ({:.3} σ), {} peaks; fit {fit:?}, limit {limit:?}",
            u / sigma_deg,
            tail.peaks
        );
        assert!(
            (fit.shape - limit.shape).abs() < 0.05,
            "{fit:?} vs {limit:?}"
        );
        let rate_over_u = 2.0 * nu0_per_h * (-(u / sigma_deg).powi(2) / 2.0).exp();
        for t in &c.thresholds[1..] {
            let theta = t.threshold_deg;
            let rice = 2.0 * nu0_per_h * (-(theta / sigma_deg).powi(2) / 2.0).exp();
            let expected = rate_over_u * limit.survival(theta - u);
            let pot = t.pot_rate_per_h.unwrap();
            println!(
                "θ = {theta:.1}°: Rice {rice:.3}/h, counted {:.3}/h, POT {:.3}/h [{:.3}, {:.3}], PWM limit {expected:.3}/h",
                t.rate_per_h, pot.rate, pot.lower, pot.upper
            );
            assert!(pot.lower <= pot.rate && pot.rate <= pot.upper);
            assert!(
                (pot.rate / expected - 1.0).abs() < 0.20,
                "{pot:?} vs {expected}"
            );
            assert!((expected / rice - 1.0).abs() < 0.25, "{expected} vs {rice}");
        }
        let at_3_sigma = &c.thresholds[1];
        let pot = at_3_sigma.pot_rate_per_h.unwrap().rate;
        assert!(
            (pot / at_3_sigma.rate_per_h - 1.0).abs() < 0.10,
            "{pot} vs {}",
            at_3_sigma.rate_per_h
        );
    }
}
