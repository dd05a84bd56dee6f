//! The classical fourth-order Runge–Kutta step, in one place.
//!
//! y₁ = y₀ + h/6 (k₁ + 2k₂ + 2k₃ + k₄), k₁ = f(y₀, t), k₂ = f(y₀ + h/2 k₁, t + h/2),
//! k₃ = f(y₀ + h/2 k₂, t + h/2), k₄ = f(y₀ + h k₃, t + h).

use std::ops::{Add, Mul};

use crate::error::ConfigError;

/// A fixed-step RK4 integrator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rk4 {
    dt_s: f64,
}

impl Rk4 {
    /// The largest step accepted, s: beyond it RK4 is unstable for the roll and heave
    /// modes of a ship (heave periods of 5–10 s) and no result would be worth having.
    pub const MAX_DT_S: f64 = 1.0;

    /// A step of `dt_s` seconds.
    ///
    /// # Errors
    /// [`ConfigError::OutOfRange`] (key `dt_s`) unless 0 < dt_s ≤ 1 s.
    pub fn new(dt_s: f64, source: &std::path::Path) -> Result<Self, ConfigError> {
        if dt_s.is_finite() && dt_s > 0.0 && dt_s <= Self::MAX_DT_S {
            Ok(Self { dt_s })
        } else {
            Err(ConfigError::out_of_range(
                source,
                "dt_s",
                dt_s,
                "in (0, 1] s",
            ))
        }
    }

    /// The step, s.
    #[must_use]
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// One step from `y` at time `t_s` of dy/dt = f(y, t).
    #[must_use]
    pub fn step<S, F>(&self, y: &S, t_s: f64, f: F) -> S
    where
        S: Copy + Add<Output = S> + Mul<f64, Output = S>,
        F: Fn(&S, f64) -> S,
    {
        let h = self.dt_s;
        let k1 = f(y, t_s);
        let k2 = f(&(*y + k1 * (0.5 * h)), t_s + 0.5 * h);
        let k3 = f(&(*y + k2 * (0.5 * h)), t_s + 0.5 * h);
        let k4 = f(&(*y + k3 * h), t_s + h);
        *y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::path::Path;

    #[test]
    fn val_fourth_order_convergence_on_exponential() {
        // dy/dt = y, y(0) = 1: the error at t = 1 falls 16-fold when h halves.
        let err = |h: f64| {
            let rk = Rk4::new(h, Path::new("t")).unwrap();
            let n = (1.0 / h).round() as usize;
            let mut y = 1.0f64;
            for k in 0..n {
                y = rk.step(&y, k as f64 * h, |y, _| *y);
            }
            (y - 1f64.exp()).abs()
        };
        let ratio = err(0.1) / err(0.05);
        assert_relative_eq!(ratio, 16.0, max_relative = 0.05);
    }

    #[test]
    fn rejects_bad_steps() {
        for dt in [0.0, -0.1, 2.0, f64::NAN] {
            let e = Rk4::new(dt, Path::new("run.toml")).unwrap_err().to_string();
            assert!(e.starts_with("run.toml: key `dt_s`"), "{e}");
            assert!(e.contains("in (0, 1] s"));
        }
    }
}
