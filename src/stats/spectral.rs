//! The share of a record's variance in a band of frequencies, from its periodogram.
//!
//! For a record x_n, n = 0 … N − 1, sampled every Δt, mean removed and tapered by the
//! Hann window w_n = sin²(π n / N), the periodogram P_k = |Σ_n w_n x_n e^{−2πikn/N}|²
//! at ω_k = 2π k / (N Δt), k = 1 … ⌊N/2⌋, estimates the spectrum up to a constant
//! factor; the share of the variance within [ω_lo, ω_hi] is
//! Σ_{ω_k ∈ band} P_k / Σ_k P_k (the factor cancels). The window trades resolution
//! (a main lobe of ±2 bins, ±4π/(NΔt) rad/s) for leakage far below the rectangular
//! window's (side lobes −31 dB, falling as 1/k³), so that a band on the low-energy
//! flank of a spectrum is not filled from its peak.
//!
//! Reference: P. D. Welch, "The use of fast Fourier transform for the estimation of
//! power spectra", IEEE Trans. Audio Electroacoustics 15 (2), 1967, 70–73; F. J.
//! Harris, "On the use of windows for harmonic analysis with the discrete Fourier
//! transform", Proc. IEEE 66 (1), 1978, 51–83 (the Hann window).

use rustfft::FftPlanner;
use rustfft::num_complex::Complex64;

/// The share of the variance of `record` (sampled every `dt_s` seconds) at angular
/// frequencies within [`omega_lo_rad_s`, `omega_hi_rad_s`] (module docs); `None` for
/// fewer than 4 samples, a non-finite sample or step, or a record without variance.
#[must_use]
pub fn band_variance_share(
    record: &[f64],
    dt_s: f64,
    omega_lo_rad_s: f64,
    omega_hi_rad_s: f64,
) -> Option<f64> {
    let n = record.len();
    if n < 4 || !(dt_s.is_finite() && dt_s > 0.0) || record.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let mean = record.iter().sum::<f64>() / n as f64;
    let mut buffer: Vec<Complex64> = record
        .iter()
        .enumerate()
        .map(|(i, &x)| {
            let w = (std::f64::consts::PI * i as f64 / n as f64).sin().powi(2);
            Complex64::new(w * (x - mean), 0.0)
        })
        .collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buffer);
    let resolution = std::f64::consts::TAU / (n as f64 * dt_s);
    let (mut total, mut inside) = (0.0, 0.0);
    for (k, x) in buffer.iter().enumerate().take(n / 2 + 1).skip(1) {
        let p = x.norm_sqr();
        total += p;
        let omega = k as f64 * resolution;
        if omega >= omega_lo_rad_s && omega <= omega_hi_rad_s {
            inside += p;
        }
    }
    (total > 0.0).then(|| inside / total)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two sines of amplitudes 1 and 2 at 0.3 and 0.9 rad/s: 1/5 of the variance is
    /// near 0.3 rad/s, 4/5 near 0.9 rad/s, within the window's leakage.
    #[test]
    fn val_two_sines_split_as_their_squared_amplitudes() {
        let dt = 0.5;
        let x: Vec<f64> = (0..8000)
            .map(|i| {
                let t = i as f64 * dt;
                (0.3 * t).sin() + 2.0 * (0.9 * t + 1.0).cos() + 5.0
            })
            .collect();
        let low = band_variance_share(&x, dt, 0.27, 0.33).unwrap();
        let high = band_variance_share(&x, dt, 0.81, 0.99).unwrap();
        assert!((low - 0.2).abs() < 2e-3, "{low}");
        assert!((high - 0.8).abs() < 2e-3, "{high}");
        assert!(band_variance_share(&x, dt, 0.4, 0.7).unwrap() < 1e-4);
        assert_eq!(band_variance_share(&[1.0; 10], dt, 0.1, 1.0), None);
        assert_eq!(band_variance_share(&x[..3], dt, 0.1, 1.0), None);
    }
}
