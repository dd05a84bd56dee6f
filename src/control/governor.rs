//! The speed governor: the propeller rate that holds the speed through water, as the
//! seed's model test held the model's speed near its approach speed by hand.
//!
//! ## The law (sampled once per accepted step, held over the RK4 stages)
//! The governor sees the speed through water V = √(u² + v²) (body frame, m/s; no
//! current, so also the speed over ground) through a first-order log filter of time
//! constant T_f, and sets the rate of all propellers n (rev/s) by an I-P controller —
//! integral action on the error, proportional action on the measured speed only, so
//! that a step in the commanded speed r does not kick the rate:
//!
//! V_f ← V_f + (Δt/T_f)(V − V_f),
//! n_I ← n_I + K_i (r − V_f) Δt,
//! n_cmd = n_I − K_p (V_f − V₀),
//! n ← n + clamp(clamp(n_cmd, 0, n_max) − n, −ṅ_max Δt, +ṅ_max Δt),
//! n_I ← n + K_p (V_f − V₀)  (the integrator tracks the rate applied: no wind-up),
//!
//! with V₀ the approach speed and n_I(0) the self-propulsion rate at V₀, so that a
//! ship released at V₀ in calm water keeps exactly that rate.
//!
//! ## The gains, from the ship's surge dynamics
//! Linearised about straight running at V₀ with the self-propulsion rate n₀:
//! M δu̇ = −d δu + b δn, with M = m + a₁₁ (the run's mass matrix), the resistance
//! slope d = −∂X/∂u (resistance, the propellers' inflow and the hull, at n₀) and the
//! thrust slope b = ∂X/∂n (at V₀); both are central differences of the run's own
//! calm-water force model ([`SurgeDynamics::of`]). With the log filter the closed loop
//! from r is
//!
//! M T_f s³ + (M + d T_f) s² + (d + b K_p) s + b K_i = 0,
//!
//! and the three of T_f, K_p and K_i put all its poles at −ω_c (a triple real pole). The
//! speed then answers a step in r as (T_f s + 1) ω_c³/(s + ω_c)³ (the log's V_f as
//! ω_c³/(s + ω_c)³): y(x) = 1 − e^{−x}(1 + x + x²/2) + ω_c T_f x² e^{−x}/2 with
//! x = ω_c t, without overshoot in the linear range since ω_c T_f < 1:
//!
//! T_f = 1/(3ω_c − d/M), K_p = (3ω_c² M T_f − d)/b, K_i = ω_c³ M T_f / b.
//!
//! ω_c is Froude-scaled with the ship, ω_c = [`CLOSED_LOOP_RATE`] √(g/L_pp): 0.15 rad/s
//! (a 42 s period) for the 158 m RoPax, half its roll frequency (0.33 rad/s) and a fifth
//! of the seed sea's peak (0.83 rad/s). The choice weighs two errors. A resistance that
//! grows at F′ N/s is followed with the lag error F′/(b K_i) = F′/(ω_c³ M T_f) of the
//! type-1 loop: the onset of a 35° turn at 16.5 kn (F′ ≈ 20 kN/s) cost 0.8 kn with
//! ω_c = 0.10 rad/s and costs about 0.35 kn with 0.15 rad/s. The wave-frequency surge
//! reaches the rate through K_p and the log filter: in the seed sea (JONSWAP Hs 4.8 m)
//! the rate's standard deviation was 2.8 rpm at 0.10 rad/s, about twice that at
//! 0.15 rad/s.
//! When the plant is already faster than 3ω_c (d/M ≥ 3ω_c) or the thrust slope vanishes
//! (zero speed, no propellers) the governor holds the self-propulsion rate instead.
//!
//! Nothing is allocated; the result is a pure function of the states it is given.

use crate::forces::{Actuators, ForceModel};
use crate::ship::Ship;

/// ω_c √(L_pp/g): the governor's closed-loop rate, made dimensionless with the ship's
/// length (0.6: 0.15 rad/s for a 158 m ship; see the module documentation).
pub const CLOSED_LOOP_RATE: f64 = 0.6;

/// The linearised surge dynamics of a ship in straight running at one speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurgeDynamics {
    /// Speed of the linearisation V₀, m/s.
    pub speed_m_s: f64,
    /// Self-propulsion rate at V₀, rev/s.
    pub rate_rps: f64,
    /// Surge mass M = m + a₁₁, kg.
    pub mass_kg: f64,
    /// Resistance slope d = −∂X/∂u at (V₀, n₀), N·s/m.
    pub resistance_slope_n_s_m: f64,
    /// Thrust slope b = ∂X/∂n at (V₀, n₀), N·s (N per rev/s).
    pub thrust_slope_n_s: f64,
}

impl SurgeDynamics {
    /// The surge dynamics of `ship` at `speed_m_s` with surge mass `mass_kg` (the
    /// run's M₁₁): the self-propulsion rate and central differences of its calm-water
    /// surge force X(u, n) in straight, upright running (steps 10⁻³ V₀ and 10⁻³ n₀).
    #[must_use]
    pub fn of(ship: &Ship, speed_m_s: f64, mass_kg: f64) -> Self {
        let rate_rps = ship.self_propulsion_rps(speed_m_s);
        let surge = |u: f64, n: f64| {
            let state = ship.initial_state(u, 0.0, 0.0);
            let a = Actuators {
                rudder_rad: 0.0,
                propeller_rps: n,
            };
            ship.forces.evaluate(&state, &a, 0.0).force_n.x
        };
        let (du, dn) = (1e-3 * speed_m_s, 1e-3 * rate_rps);
        let (resistance, thrust) = if du > 0.0 && dn > 0.0 {
            (
                -(surge(speed_m_s + du, rate_rps) - surge(speed_m_s - du, rate_rps)) / (2.0 * du),
                (surge(speed_m_s, rate_rps + dn) - surge(speed_m_s, rate_rps - dn)) / (2.0 * dn),
            )
        } else {
            (0.0, 0.0)
        };
        Self {
            speed_m_s,
            rate_rps,
            mass_kg,
            resistance_slope_n_s_m: resistance,
            thrust_slope_n_s: thrust,
        }
    }
}

/// The governor's gains (module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GovernorGains {
    /// Closed-loop rate ω_c, rad/s.
    pub closed_loop_rad_s: f64,
    /// Log filter time constant T_f, s.
    pub filter_s: f64,
    /// Proportional gain K_p on the filtered speed, (rev/s) per (m/s).
    pub kp_rps_per_m_s: f64,
    /// Integral gain K_i, (rev/s) per m.
    pub ki_rps_per_m: f64,
}

impl GovernorGains {
    /// The triple-pole gains for `plant` at the closed-loop rate `omega_rad_s`, or
    /// `None` when the plant cannot be governed so (zero thrust slope, or d/M ≥ 3ω_c).
    #[must_use]
    pub fn triple_pole(plant: &SurgeDynamics, omega_rad_s: f64) -> Option<Self> {
        let (m, d, b) = (
            plant.mass_kg,
            plant.resistance_slope_n_s_m,
            plant.thrust_slope_n_s,
        );
        let inverse_filter = 3.0 * omega_rad_s - d / m;
        if !(b > 0.0 && m > 0.0 && omega_rad_s > 0.0 && inverse_filter > 0.0) {
            return None;
        }
        let filter_s = 1.0 / inverse_filter;
        Some(Self {
            closed_loop_rad_s: omega_rad_s,
            filter_s,
            kp_rps_per_m_s: ((3.0 * omega_rad_s.powi(2) * m * filter_s - d) / b).max(0.0),
            ki_rps_per_m: omega_rad_s.powi(3) * m * filter_s / b,
        })
    }
}

/// The limits of the propeller rate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RateLimits {
    /// Largest rate n_max, rev/s.
    pub max_rps: f64,
    /// Largest change of the rate ṅ_max, rev/s².
    pub max_rate_rps_s: f64,
}

/// The speed governor of one run (module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedGovernor {
    /// Commanded speed through water r, m/s (the approach speed unless changed).
    pub target_m_s: f64,
    approach_m_s: f64,
    gains: GovernorGains,
    limits: RateLimits,
    filtered_m_s: f64,
    integral_rps: f64,
    rate_rps: f64,
}

impl SpeedGovernor {
    /// A governor holding the approach speed `plant.speed_m_s`, starting from the
    /// self-propulsion rate with the log at the approach speed; `None` when the plant
    /// cannot be governed ([`GovernorGains::triple_pole`]).
    #[must_use]
    pub fn new(plant: &SurgeDynamics, omega_rad_s: f64, limits: RateLimits) -> Option<Self> {
        let gains = GovernorGains::triple_pole(plant, omega_rad_s)?;
        let rate = plant.rate_rps.min(limits.max_rps);
        Some(Self {
            target_m_s: plant.speed_m_s,
            approach_m_s: plant.speed_m_s,
            gains,
            limits,
            filtered_m_s: plant.speed_m_s,
            integral_rps: rate,
            rate_rps: rate,
        })
    }

    /// The governor of `ship` at `speed_m_s` with surge mass `mass_kg`, its closed-loop
    /// rate ω_c = [`CLOSED_LOOP_RATE`] √(g/L_pp).
    #[must_use]
    pub fn for_ship(ship: &Ship, speed_m_s: f64, mass_kg: f64, limits: RateLimits) -> Option<Self> {
        let g = ship.forces.hydrostatic.g_m_s2();
        let omega = CLOSED_LOOP_RATE * (g / ship.lpp_m).sqrt();
        Self::new(&SurgeDynamics::of(ship, speed_m_s, mass_kg), omega, limits)
    }

    /// The gains.
    #[must_use]
    pub fn gains(&self) -> GovernorGains {
        self.gains
    }

    /// The rate limits.
    #[must_use]
    pub fn limits(&self) -> RateLimits {
        self.limits
    }

    /// The rate now, rev/s.
    #[must_use]
    pub fn rate_rps(&self) -> f64 {
        self.rate_rps
    }

    /// Advance by one step `dt_s` on the speed through water `speed_m_s` and return the
    /// rate to hold over the step, rev/s.
    pub fn rate(&mut self, speed_m_s: f64, dt_s: f64) -> f64 {
        let g = &self.gains;
        // The exact discrete first-order filter would be 1 − e^{−Δt/T_f}; the explicit
        // step is its first-order form, stable for Δt < 2 T_f (T_f ≥ 1/(3ω_c) ≫ Δt).
        self.filtered_m_s += (dt_s / g.filter_s).min(1.0) * (speed_m_s - self.filtered_m_s);
        let proportional = g.kp_rps_per_m_s * (self.filtered_m_s - self.approach_m_s);
        self.integral_rps += g.ki_rps_per_m * (self.target_m_s - self.filtered_m_s) * dt_s;
        let wanted = (self.integral_rps - proportional).clamp(0.0, self.limits.max_rps);
        let step = self.limits.max_rate_rps_s * dt_s;
        self.rate_rps += (wanted - self.rate_rps).clamp(-step, step);
        self.integral_rps = self.rate_rps + proportional;
        self.rate_rps
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A first-order plant M u̇ = −d (u − V₀) + b (n − n₀): with the plant exact the
    /// closed loop is the designed one.
    fn plant() -> SurgeDynamics {
        SurgeDynamics {
            speed_m_s: 8.0,
            rate_rps: 2.0,
            mass_kg: 1.5e7,
            resistance_slope_n_s_m: 1.5e5,
            thrust_slope_n_s: 3.0e5,
        }
    }

    fn simulate(g: &mut SpeedGovernor, p: &SurgeDynamics, seconds: f64, dt: f64) -> Vec<f64> {
        let mut u = p.speed_m_s;
        let steps = (seconds / dt) as usize;
        (0..steps)
            .map(|_| {
                let n = g.rate(u, dt);
                let force = -p.resistance_slope_n_s_m * (u - p.speed_m_s)
                    + p.thrust_slope_n_s * (n - p.rate_rps);
                u += dt * force / p.mass_kg;
                u
            })
            .collect()
    }

    /// The characteristic polynomial of the designed loop is (s + ω_c)³.
    #[test]
    fn val_the_gains_put_a_triple_pole_at_the_closed_loop_rate() {
        let p = plant();
        let w = 0.1;
        let g = GovernorGains::triple_pole(&p, w).unwrap();
        let (m, d, b) = (p.mass_kg, p.resistance_slope_n_s_m, p.thrust_slope_n_s);
        let lead = m * g.filter_s;
        let coefficients = [
            (m + d * g.filter_s) / lead,
            (d + b * g.kp_rps_per_m_s) / lead,
            b * g.ki_rps_per_m / lead,
        ];
        let want = [3.0 * w, 3.0 * w * w, w * w * w];
        for (c, w) in coefficients.iter().zip(want) {
            assert!((c - w).abs() <= 1e-12 * w, "{c} vs {w}");
        }
        assert!(
            GovernorGains::triple_pole(
                &SurgeDynamics {
                    thrust_slope_n_s: 0.0,
                    ..p
                },
                w
            )
            .is_none()
        );
    }

    /// A step of the commanded speed on the linear plant: no overshoot beyond
    /// round-off, the response of the triple pole with the log's zero,
    /// 1 − (1 + x + x²/2) e^{−x} + ω_c T_f x² e^{−x}/2 (x = ω_c t).
    #[test]
    fn val_a_step_on_the_linear_plant_follows_the_triple_pole() {
        let p = plant();
        let limits = RateLimits {
            max_rps: 100.0,
            max_rate_rps_s: 100.0,
        };
        let w = 0.1;
        let mut g = SpeedGovernor::new(&p, w, limits).unwrap();
        g.target_m_s = p.speed_m_s + 0.1;
        let dt = 0.01;
        let u = simulate(&mut g, &p, 200.0, dt);
        let peak = u.iter().fold(f64::MIN, |a, &b| a.max(b)) - p.speed_m_s;
        assert!(peak <= 0.1 * (1.0 + 1e-3), "overshoot {peak}");
        for t in [20.0, 50.0, 100.0] {
            let x: f64 = w * t;
            let lead = w * g.gains().filter_s * 0.5 * x * x * (-x).exp();
            let want = 0.1 * (1.0 - (1.0 + x + 0.5 * x * x) * (-x).exp() + lead);
            let got = u[(t / dt) as usize - 1] - p.speed_m_s;
            assert!(
                (got - want).abs() < 2e-3 * 0.1 + 1e-4,
                "t {t}: {got} vs {want}"
            );
        }
    }

    /// The rate never exceeds its maximum nor changes faster than its rate limit.
    #[test]
    fn inv_the_rate_and_its_change_stay_within_the_limits() {
        let p = plant();
        let limits = RateLimits {
            max_rps: 2.5,
            max_rate_rps_s: 0.01,
        };
        let mut g = SpeedGovernor::new(&p, 0.1, limits).unwrap();
        g.target_m_s = 12.0;
        let dt = 0.05;
        let mut u = p.speed_m_s;
        let mut last = g.rate_rps();
        let mut reached = false;
        for _ in 0..20_000 {
            let n = g.rate(u, dt);
            assert!(n <= limits.max_rps && n >= 0.0, "{n}");
            assert!(
                (n - last).abs() <= limits.max_rate_rps_s * dt * (1.0 + 1e-12),
                "{n} {last}"
            );
            reached |= n == limits.max_rps;
            last = n;
            u += dt
                * (-p.resistance_slope_n_s_m * (u - p.speed_m_s)
                    + p.thrust_slope_n_s * (n - p.rate_rps))
                / p.mass_kg;
        }
        assert!(reached, "the maximum was never reached");
        // Back to the approach speed: no wind-up, the rate leaves the maximum at once.
        g.target_m_s = p.speed_m_s;
        let n = g.rate(u, dt);
        assert!(n < limits.max_rps, "{n}");
    }
}
