//! Summary statistics of a roll record.

use serde::{Deserialize, Serialize};

/// Sample statistics of a roll record, in degrees (output edge). Roll φ is positive
/// starboard down.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RollStats {
    /// Largest roll, degrees (most starboard-down).
    pub max_deg: f64,
    /// Smallest roll, degrees (most port-down, negative when the ship rolls to port).
    pub min_deg: f64,
    /// Largest |φ|, degrees.
    pub max_abs_deg: f64,
    /// Standard deviation about the mean, degrees: the population value
    /// √((1/N) Σ (φᵢ − φ̄)²), computed in two passes.
    pub std_deg: f64,
    /// Mean roll φ̄ = (1/N) Σ φᵢ, degrees (the mean heel).
    pub mean_deg: f64,
}

/// Statistics of the roll samples `roll_rad`, rad. The samples are weighted equally, so
/// the record should be uniformly sampled (as the simulator's output is).
///
/// Returns `None` for an empty record or one with a non-finite value (a diverged run
/// has no meaningful statistics; record its failure instead).
#[must_use]
pub fn roll_statistics(roll_rad: &[f64]) -> Option<RollStats> {
    if roll_rad.is_empty() || !roll_rad.iter().all(|v| v.is_finite()) {
        return None;
    }
    let n = roll_rad.len() as f64;
    let mean = roll_rad.iter().sum::<f64>() / n;
    let var = roll_rad.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let max = roll_rad.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = roll_rad.iter().copied().fold(f64::INFINITY, f64::min);
    Some(RollStats {
        max_deg: max.to_degrees(),
        min_deg: min.to_degrees(),
        max_abs_deg: max.abs().max(min.abs()).to_degrees(),
        std_deg: var.sqrt().to_degrees(),
        mean_deg: mean.to_degrees(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f64::consts::TAU;

    #[test]
    fn val_roll_statistics_of_a_biased_sine() {
        // φ = φ₀ + A sin(2π k / N) over whole periods: mean φ₀, std A/√2,
        // max φ₀ + A, min φ₀ − A (attained at k = N/4 and 3N/4).
        let (bias, amp, n) = (-0.05_f64, 0.2_f64, 400);
        let roll: Vec<f64> = (0..n)
            .map(|k| bias + amp * (TAU * k as f64 / n as f64).sin())
            .collect();
        let s = roll_statistics(&roll).unwrap();
        assert_relative_eq!(s.mean_deg, bias.to_degrees(), epsilon = 1e-12);
        assert_relative_eq!(s.std_deg, (amp / 2f64.sqrt()).to_degrees(), epsilon = 1e-10);
        assert_relative_eq!(s.max_deg, (bias + amp).to_degrees(), epsilon = 1e-10);
        assert_relative_eq!(s.min_deg, (bias - amp).to_degrees(), epsilon = 1e-10);
        assert_relative_eq!(s.max_abs_deg, (amp - bias).to_degrees(), epsilon = 1e-10);
    }

    #[test]
    fn roll_statistics_rejects_empty_and_non_finite() {
        assert!(roll_statistics(&[]).is_none());
        assert!(roll_statistics(&[0.1, f64::NAN]).is_none());
        let s = roll_statistics(&[0.1]).unwrap();
        assert_relative_eq!(s.std_deg, 0.0);
    }
}
