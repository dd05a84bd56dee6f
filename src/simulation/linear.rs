//! The frequency-domain linear model of a run in waves, from the run's own data: the
//! reference of the time domain in small seas ([`crate::hydro::linear_response`],
//! tests/linear_irregular.rs, docs/linear-check.md).

use super::error::SimulationError;
use super::run::Simulation;
use crate::forces::froude_krylov::linear::hydrostatic_stiffness;
use crate::forces::seaway::radiating_dofs;
use crate::hydro::linear_response::LinearSeakeeping;

impl Simulation {
    /// The linear seakeeping model of this run ([`LinearSeakeeping`]), from what the
    /// time domain uses: the rigid-body mass M_RB = M − A and the added mass A of its
    /// mass matrix, the radiation coefficients and radiating DOFs of its wave model, its
    /// excitation table (Froude–Krylov + diffraction, at the run's approach speed), the
    /// linear damping of its calm-water forces in waves (roll 2ζω_φ(I_x + a₄₄); the
    /// heave and pitch stand-ins are off in waves) and the Jacobian of its calm-water
    /// hydrostatics at the equilibrium as the restoring.
    ///
    /// # Errors
    /// [`SimulationError::Run`] for a run without waves.
    pub fn linear_seakeeping(&self) -> Result<LinearSeakeeping, SimulationError> {
        let Some(sw) = &self.seaway else {
            return Err(SimulationError::Run {
                path: self.config.path.clone(),
                message: "the linear model needs a run in waves".to_string(),
            });
        };
        let mass = &self.simulator.mass;
        let calm = &self.simulator.forces.calm;
        let mut viscous = nalgebra::Matrix6::zeros();
        viscous[(2, 2)] = calm.damping.heave_linear_n_s_m;
        viscous[(3, 3)] = calm.damping.roll_linear_n_m_s;
        viscous[(4, 4)] = calm.damping.pitch_linear_n_m_s;
        Ok(LinearSeakeeping {
            mass_rb: mass.total - mass.added,
            added_mass: mass.added,
            radiating_dofs: radiating_dofs(&sw.model.radiation).to_vec(),
            radiation: (*sw.model.radiation).clone(),
            excitation: (*sw.model.excitation).clone(),
            viscous_damping: viscous,
            stiffness: hydrostatic_stiffness(
                &calm.hydrostatic,
                self.ship.equilibrium.z_g_m,
                self.ship.equilibrium.pitch_rad,
            ),
            g_m_s2: calm.hydrostatic.g_m_s2(),
        })
    }
}

/// Width of the heading bins of [`Simulation::linear_check`], degrees.
pub const HEADING_BIN_DEG: f64 = 2.0;

/// The recorded headings `mu_rad` (unwrapped) as bins of [`HEADING_BIN_DEG`]: the bin
/// centre (the mean heading of its samples), rad, and its share of the samples.
fn heading_bins(mu_rad: &[f64]) -> Vec<(f64, f64)> {
    let width = HEADING_BIN_DEG.to_radians();
    let mut bins: std::collections::BTreeMap<i64, (f64, usize)> = std::collections::BTreeMap::new();
    for &m in mu_rad {
        let e = bins.entry((m / width).floor() as i64).or_insert((0.0, 0));
        e.0 += m;
        e.1 += 1;
    }
    let n = mu_rad.len() as f64;
    bins.values()
        .map(|&(sum, count)| (sum / count as f64, count as f64 / n))
        .collect()
}

/// The variance of `record` (sampled every `dt_s` s, mean removed) at angular
/// frequencies within [`omega_lo_rad_s`, `omega_hi_rad_s`], rad/s: the sum of its
/// periodogram P_k = c_k |X_k|²/N² (X_k = Σ_n x_n e^{−2πikn/N}, ω_k = 2πk/(NΔt),
/// c_k = 2 but 1 at k = N/2) over the bins in the band. Untapered, so that the bands
/// partition the variance exactly (Parseval: Σ_k P_k = the record's variance) also for
/// a record whose level changes along it (a ship turning through headings); a taper
/// would weight the middle of the record. The price is the rectangular window's
/// leakage (side lobes falling as 1/k²), small at a band edge where the spectrum is
/// low. 0 for fewer than 2 samples.
fn band_variance(record: &[f64], dt_s: f64, omega_lo_rad_s: f64, omega_hi_rad_s: f64) -> f64 {
    use rustfft::num_complex::Complex64;
    let n = record.len();
    if n < 2 {
        return 0.0;
    }
    let mean = record.iter().sum::<f64>() / n as f64;
    let mut buffer: Vec<Complex64> = record
        .iter()
        .map(|&x| Complex64::new(x - mean, 0.0))
        .collect();
    rustfft::FftPlanner::new()
        .plan_fft_forward(n)
        .process(&mut buffer);
    let resolution = std::f64::consts::TAU / (n as f64 * dt_s);
    let scale = 1.0 / (n as f64 * n as f64);
    buffer
        .iter()
        .enumerate()
        .take(n / 2 + 1)
        .skip(1)
        .filter(|(k, _)| {
            let omega = *k as f64 * resolution;
            omega >= omega_lo_rad_s && omega <= omega_hi_rad_s
        })
        .map(|(k, x)| {
            let fold = if 2 * k == n { 1.0 } else { 2.0 };
            fold * scale * x.norm_sqr()
        })
        .sum()
}

/// A run's roll compared with its frequency-domain linear estimate
/// ([`Simulation::linear_check`]). Angles in degrees, shares as fractions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearCheck {
    /// Time-domain roll standard deviation over the record after the transient, deg.
    pub roll_std_deg: f64,
    /// The linear estimate for the run's own realisation (Σ a_j²/2 |Ξ₄|²), deg.
    pub linear_roll_std_deg: f64,
    /// The linear estimate for the spectrum over the realisation's band (the mean over
    /// seeds), deg.
    pub linear_roll_std_mean_deg: f64,
    /// Share of the time-domain roll variance within ±`band` of ω_φ (periodogram,
    /// [`crate::stats::spectral::band_variance_share`]).
    pub roll_share_near_resonance: f64,
    /// The same share from the untapered periodogram (the exact partition of the
    /// variance, `band_variance`): every part of the record weighted alike, where the
    /// Hann taper of `roll_share_near_resonance` weights its middle (a turning ship's
    /// resonant roll at the start of the record counts here in full).
    pub roll_share_near_resonance_untapered: f64,
    /// The same share of the linear estimate for the realisation.
    pub linear_roll_share_near_resonance: f64,
    /// Share of the realisation's elevation variance met within ±`band` of ω_φ.
    pub wave_share_near_resonance: f64,
    /// Time-domain sway velocity standard deviation, m/s, and its linear estimate.
    pub sway_velocity_std_m_s: [f64; 2],
    /// Time-domain heave standard deviation, m, and its linear estimate.
    pub heave_std_m: [f64; 2],
    /// The natural roll frequency ω_φ = 2π/T_φ of the mass matrix in waves, rad/s.
    pub roll_frequency_rad_s: f64,
    /// Mean and range of the relative heading μ over the record, deg.
    pub heading_deg: [f64; 3],
    /// Mean speed through the water over the record, m/s.
    pub speed_m_s: f64,
    /// The wave-frequency band, rad/s: the lowest and highest encounter frequency |ω_e|
    /// at which the realisation's components are met over the recorded headings (at
    /// zero speed the components' own frequencies). A linear model responds only
    /// there; what the time domain has outside it (a slowly varying heel, roll at ω_φ
    /// from difference-frequency moments, the drift) is not linear in the amplitude.
    pub wave_band_rad_s: [f64; 2],
    /// Roll std within the wave-frequency band, deg: the time domain's (untapered
    /// periodogram, exact partition of the variance) and the linear estimate's.
    pub roll_std_in_wave_band_deg: [f64; 2],
    /// Roll std of the time domain below the wave-frequency band, deg (the linear
    /// estimate has none there).
    pub roll_std_below_wave_band_deg: f64,
    /// Sway velocity std within the wave-frequency band, m/s: time domain, linear.
    pub sway_velocity_std_in_wave_band_m_s: [f64; 2],
    /// Sway velocity std of the time domain below the wave-frequency band, m/s (the
    /// drift of the free ship, which has no sway restoring).
    pub sway_velocity_std_below_wave_band_m_s: f64,
    /// Heave std within the wave-frequency band, m: time domain, linear.
    pub heave_std_in_wave_band_m: [f64; 2],
}

impl Simulation {
    /// Compare the recorded roll of `outcome` (this run's) after `transient_s` seconds
    /// with the linear estimate ([`Simulation::linear_seakeeping`]) at the run's approach
    /// speed over the recorded relative headings (the variances at each heading of
    /// `HEADING_BIN_DEG` bins weighted by the time spent in the bin: a free ship at
    /// zero speed turns slowly); the shares are within ±`band_fraction` of ω_φ.
    ///
    /// # Errors
    /// [`SimulationError::Run`] for a run without an irregular sea, a record shorter than
    /// four samples after the transient, or a linear model that cannot be solved.
    pub fn linear_check(
        &self,
        outcome: &super::Outcome,
        transient_s: f64,
        band_fraction: f64,
    ) -> Result<LinearCheck, SimulationError> {
        use crate::config::sea::SeaState;
        use crate::hydro::linear_response::SeaComponents;
        let fail = |message: String| SimulationError::Run {
            path: self.config.path.clone(),
            message,
        };
        let linear = self.linear_seakeeping()?;
        let (Some(sw), Some(sc)) = (&self.seaway, &self.config.seaway) else {
            return Err(fail("the linear check needs a run in waves".into()));
        };
        let SeaState::Irregular { spectrum, .. } = &sc.sea else {
            return Err(fail("the linear check needs an irregular sea".into()));
        };
        let rec = &outcome.recording;
        let from = rec.t_s.partition_point(|&t| t < transient_s);
        let n = rec.t_s.len().saturating_sub(from);
        if n < 4 {
            return Err(fail(format!(
                "the record has {n} samples after {transient_s} s: need at least 4"
            )));
        }
        let dt = (rec.t_s[rec.t_s.len() - 1] - rec.t_s[from]) / (n - 1) as f64;
        let series =
            |f: &dyn Fn(usize) -> f64| -> Vec<f64> { (from..rec.t_s.len()).map(f).collect() };
        let std = |x: &[f64]| {
            let m = x.iter().sum::<f64>() / x.len() as f64;
            (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / x.len() as f64).sqrt()
        };
        let roll = series(&|i| rec.eta[i][3]);
        let sway_velocity = series(&|i| rec.nu[i][1]);
        let heave = series(&|i| rec.eta[i][2]);
        // The relative heading about its mean (unwrapped around the first sample).
        let heading = |i: usize| rec.heading_rad[i].unwrap_or(f64::NAN);
        let mu0 = heading(from);
        if !mu0.is_finite() {
            return Err(fail("the record has no wave heading".to_string()));
        }
        let mu = series(&|i| {
            mu0 + (heading(i) - mu0 + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI
        });
        let mu_mean = mu.iter().sum::<f64>() / n as f64;
        let (mu_lo, mu_hi) = mu
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        let speed = series(&|i| rec.nu[i][0].hypot(rec.nu[i][1]));
        let speed_mean = speed.iter().sum::<f64>() / n as f64;
        let omega_roll = std::f64::consts::TAU
            / sw.seaway_roll_period_s
                .ok_or_else(|| fail("the ship has no roll period (GM ≤ 0)".to_string()))?;
        let u = self.config.speed_m_s;
        // The linear estimate over the recorded headings: the response variance at each
        // heading bin weighted by the time spent in it (quasi-static in μ, the free ship
        // at zero speed turns slowly).
        let bins = heading_bins(&mu);
        let solve = |sea: &SeaComponents| -> Result<[f64; 7], SimulationError> {
            let mut acc = [0.0, 0.0, 0.0, 0.0, 0.0, f64::INFINITY, 0.0];
            for &(mu_bin, weight) in &bins {
                let r = linear
                    .response(sea, u, mu_bin)
                    .map_err(|e| fail(format!("linear response: {e}")))?;
                let roll = r.variance_of(3);
                let sway_velocity: f64 = r
                    .encounter_rad_s
                    .iter()
                    .zip(&r.variance)
                    .map(|(w, v)| w * w * v[1])
                    .sum();
                acc[0] += weight * roll;
                acc[1] += weight * roll * r.share_near(3, omega_roll, band_fraction);
                acc[2] += weight * r.wave_share_near(omega_roll, band_fraction);
                acc[3] += weight * sway_velocity;
                acc[4] += weight * r.variance_of(2);
                for &w in &r.encounter_rad_s {
                    acc[5] = acc[5].min(w);
                    acc[6] = acc[6].max(w);
                }
            }
            Ok(acc)
        };
        let own = solve(&SeaComponents::from_realisation(&sw.waves))?;
        let (lo, hi) = (
            sw.waves
                .omega_rad_s
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min),
            sw.waves.omega_rad_s.iter().copied().fold(0.0, f64::max),
        );
        let mean = solve(
            &SeaComponents::from_spectrum(spectrum, lo, hi, 4001)
                .map_err(|e| fail(e.to_string()))?,
        )?;
        let share = crate::stats::spectral::band_variance_share(
            &roll,
            dt,
            (1.0 - band_fraction) * omega_roll,
            (1.0 + band_fraction) * omega_roll,
        )
        .unwrap_or(f64::NAN);
        let band = [own[5], own[6]];
        let part = |x: &[f64], lo: f64, hi: f64| band_variance(x, dt, lo, hi);
        Ok(LinearCheck {
            roll_std_deg: std(&roll).to_degrees(),
            linear_roll_std_deg: own[0].sqrt().to_degrees(),
            linear_roll_std_mean_deg: mean[0].sqrt().to_degrees(),
            roll_share_near_resonance: share,
            roll_share_near_resonance_untapered: {
                let total = part(&roll, 0.0, f64::INFINITY);
                if total > 0.0 {
                    part(
                        &roll,
                        (1.0 - band_fraction) * omega_roll,
                        (1.0 + band_fraction) * omega_roll,
                    ) / total
                } else {
                    f64::NAN
                }
            },
            linear_roll_share_near_resonance: if own[0] > 0.0 { own[1] / own[0] } else { 0.0 },
            wave_share_near_resonance: own[2],
            sway_velocity_std_m_s: [std(&sway_velocity), own[3].sqrt()],
            heave_std_m: [std(&heave), own[4].sqrt()],
            roll_frequency_rad_s: omega_roll,
            heading_deg: [mu_mean.to_degrees(), mu_lo.to_degrees(), mu_hi.to_degrees()],
            speed_m_s: speed_mean,
            wave_band_rad_s: band,
            roll_std_in_wave_band_deg: [
                part(&roll, band[0], band[1]).sqrt().to_degrees(),
                own[0].sqrt().to_degrees(),
            ],
            roll_std_below_wave_band_deg: part(&roll, 0.0, band[0]).sqrt().to_degrees(),
            sway_velocity_std_in_wave_band_m_s: [
                part(&sway_velocity, band[0], band[1]).sqrt(),
                own[3].sqrt(),
            ],
            sway_velocity_std_below_wave_band_m_s: part(&sway_velocity, 0.0, band[0]).sqrt(),
            heave_std_in_wave_band_m: [part(&heave, band[0], band[1]).sqrt(), own[4].sqrt()],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::band_variance;

    /// Two sines on periodogram bins, amplitudes 1 and 2 at 0.3 and 0.9 rad/s: the
    /// bands hold a²/2 = 0.5 and 2.0, and the bands together the record's variance
    /// (Parseval).
    #[test]
    fn val_band_variance_partitions_the_variance() {
        let (dt, n) = (0.5, 4000);
        let bin = std::f64::consts::TAU / (f64::from(n) * dt);
        let (w1, w2) = ((0.3 / bin).round() * bin, (0.9 / bin).round() * bin);
        let x: Vec<f64> = (0..n)
            .map(|i| {
                let t = f64::from(i) * dt;
                (w1 * t).sin() + 2.0 * (w2 * t + 1.0).cos() + 5.0
            })
            .collect();
        let low = band_variance(&x, dt, 0.0, 0.6);
        let high = band_variance(&x, dt, 0.6, 10.0);
        assert!((low - 0.5).abs() < 1e-9, "{low}");
        assert!((high - 2.0).abs() < 1e-9, "{high}");
        let m = x.iter().sum::<f64>() / x.len() as f64;
        let var = x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / x.len() as f64;
        assert!(
            (low + high - var).abs() < 1e-9 * var,
            "{} vs {var}",
            low + high
        );
    }

    /// A record whose wave-frequency level changes along it (amplitude 3 in the first
    /// fifth, 1 after, at 0.9 rad/s) over a steady sine of amplitude 1 at 0.3 rad/s: the
    /// wave band holds the time average (0.2 · 9 + 0.8 · 1)/2 = 1.3 and the band below
    /// it 0.5, within the leakage of the step (1.295 and 0.504). The share of a
    /// Hann-tapered periodogram, which weights the middle of the record, times the
    /// variance 1.80 would give the wave band 0.95 instead.
    #[test]
    fn val_band_variance_of_a_record_whose_level_changes() {
        let (dt, n) = (0.5, 4000);
        let x: Vec<f64> = (0..n)
            .map(|i| {
                let t = f64::from(i) * dt;
                let a = if i < n / 5 { 3.0 } else { 1.0 };
                (0.3 * t).sin() + a * (0.9 * t).sin()
            })
            .collect();
        let wave = band_variance(&x, dt, 0.6, 1.5);
        let below = band_variance(&x, dt, 0.0, 0.6);
        assert!((wave - 1.3).abs() < 0.02 * 1.3, "{wave}");
        assert!((below - 0.5).abs() < 0.02 * 0.5, "{below}");
        assert_eq!(band_variance(&x[..1], dt, 0.0, 1.0), 0.0);
    }
}
