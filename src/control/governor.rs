//! The speed governor: the propeller rate that holds the speed through water, as the
//! seed's model test held the model's speed near its approach speed by hand.
//!
//! ## The law (sampled once per accepted step, held over the RK4 stages)
//! The governor sees the speed through water V = √(u² + v²) and the body velocities
//! u, v, r (body frame, m/s and rad/s; no current, so V is also the speed over ground)
//! through first-order log filters of time constant T_f, and sets the rate of all
//! propellers n (rev/s) by an I-P controller — integral action on the error,
//! proportional action on the measured speed only, so that a step in the commanded
//! speed r does not kick the rate — plus a model-based feed-forward Δn_ff of the surge
//! force that a manoeuvre takes:
//!
//! V_f ← V_f + (Δt/T_f)(V − V_f),  (u_f, v_f, r_f) likewise,
//! n_I ← n_I + K_i (r − V_f) Δt,
//! n_cmd = n_I − K_p (V_f − V₀) + Δn_ff(u_f, v_f, r_f, δ, n),
//! n ← n + clamp(clamp(n_cmd, 0, n_max) − n, −ṅ_max Δt, +ṅ_max Δt),
//! n_I ← clamp(n_cmd, 0, n_max) + K_p (V_f − V₀) − Δn_ff  (the integrator tracks the
//! bounded command: no wind-up at 0 or n_max),
//!
//! with V₀ the approach speed, δ the rudder angle over the step, n the rate of the
//! last step, and n_I(0) the self-propulsion rate at V₀, so that a ship released at V₀
//! in calm water keeps exactly that rate.
//!
//! ## The feed-forward ([`TurnFeedForward`])
//! A real speed pilot knows its ship: in a turn the rudder drag, the drift (the hull
//! meets the water at u < V) and the centripetal term of the equations of motion take
//! surge force that straight running at the same speed does not. With the ship's own
//! calm-water force model X(u, v, r; δ, n) (resistance, propellers, rudders, hull;
//! upright and level, [`CalmWaterForces::without_hydrostatics`], the hull forces on
//! the filtered velocities) and the surge component F_C,x of the run's
//! Coriolis–centripetal terms ((m + a₂₂) v r in the seed's equations,
//! [`MassMatrix::coriolis_force`]), the feed-forward is the rate that gives the turning
//! ship at the rate n the surge force of straight running at its speed V = √(u² + v²)
//! and the rate n − Δn_ff:
//!
//! X(V, 0, 0; 0, n − Δn_ff) = X(u, v, r; δ, n) + F_C,x(u, v, r)   (Newton's method).
//!
//! The integrator thus holds the rate of straight running. It is exactly zero in straight running (v = r = δ = 0), so the straight-line law and
//! its step response below are those of the I-P controller alone; in a turn the I-P
//! loop then sees the plant of straight running, and only the model's errors and the
//! waves are left to its integral action. What it cannot see is V = u / cos β itself:
//! the drift angle β overshoots at the onset of a turn (15.7° before settling at
//! 12.4° for the RoPax at 35°), and V with it, which leaves ±0.25 kn in calm water.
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
//! of the seed sea's peak (0.83 rad/s). A resistance that grows at F′ N/s is followed
//! with the lag error F′/(b K_i) = F′/(ω_c³ M T_f) of the type-1 loop; the feed-forward
//! removes the part of F′ the calm-water model knows. When the plant is already faster
//! than 3ω_c (d/M ≥ 3ω_c) or the thrust slope vanishes (zero speed, no propellers) the
//! governor holds the self-propulsion rate instead.
//!
//! The rate limit ṅ_max is not tracked by the integrator: in the seed sea the rate's
//! wave-frequency motion (about 6 rpm at 0.8 rad/s) meets the 5 rpm/s limit a fifth of
//! the time, and tracking the rate applied there replaced the integral action by the
//! clipping (the mean speed then drifted by 0.05 kn and one-minute means reached
//! 17.46 kn, table below). A ramp held at the rate limit (a turn's 56 rpm take 11 s)
//! winds the integrator up by no more than the error over that ramp.
//!
//! ## Why this law: what was measured
//! The 35° starboard turn at 16.5 kn of the RoPax (release binary; calm water: the
//! governed case of tests/speed_control.rs, speed range over the whole 300 s run; the
//! seed case `configs/seed_turning_circle.toml`, JONSWAP Hs 4.8 m, 1800 s, seeds 1–5:
//! the range of the one-minute means of V from the execute to the end over the five
//! seeds, the rate's standard deviation about its 20 s running mean — its
//! wave-frequency part — per seed, and the highest rate):
//!
//! | law                                         | calm, kn    | one-minute means, kn | rate std, rpm | max, rpm |
//! |---------------------------------------------|-------------|----------------------|---------------|----------|
//! | I-P, ω_c = 0.15 rad/s, rate tracked          | 15.83–16.57 | 16.13–16.76          | 6.6–7.3       | 216      |
//! | I-P, ω_c = 0.22 rad/s, rate tracked          | 16.11–16.54 | 16.08–16.85          | 7.7–8.3       | 216      |
//! | I-P + one-step feed-forward, 0.15, tracked   | 16.24–16.63 | 16.21–16.88          | 5.6–6.5       | 218      |
//! | I-P + one-step feed-forward, 0.22, tracked   | 16.29–16.61 | 16.16–16.76          | 7.2–7.5       | 221      |
//! | I-P + feed-forward, 0.15, rate tracked       | 16.31–16.65 | 16.25–17.46          | 5.6–5.8       | 218      |
//! | **I-P + feed-forward, 0.15 (this law)**      | 16.31–16.65 | 16.02–16.79          | 6.1–6.7       | 231      |
//!
//! ("one-step": Δn_ff a single Newton step from n with the turning ship's slope, which
//! falls short of the force balance by 8 % in the steady turn; "rate tracked": the
//! integrator reset to the rate applied, rate limit included.) In calm water the I-P
//! law alone loses 0.68 kn at the onset of the turn; the feed-forward halves the worst
//! deviation at the same ω_c, and a faster loop gains little on top of it while the
//! rate's wave-frequency motion grows with ω_c. A longer filter on the feed-forward's
//! velocities (10 s, seed 1) cut the rate's std by a tenth but let the one-minute
//! means fall to 16.10 kn. In the seed sea seeds 1–4 keep 16.28–16.64 kn; the widest
//! seed (5) falls to 16.02 kn at 1200 s, a minute after a wave group at μ ≈ 355°–265°
//! had pushed the rate down from 231 rpm: the wave-group surge at one-minute scales is
//! what a 42 s loop cannot remove, and what is left of the ±0.5 kn band.
//! Over seeds 1–20 (results/seed_turning_circle/README.md) 18 seeds keep their
//! one-minute means within 16.5 ± 0.5 kn; seed 13 falls to 15.85 kn and seed 10 rises
//! to 17.12 kn (a wave-group surge in following seas). The faster loop with this
//! feed-forward (ω_c 0.22 rad/s, `CLOSED_LOOP_RATE` 0.88) kept those two seeds within
//! 16.33–16.62 kn but not the whole set: over seeds 1–20 it gave 14.99–16.82 kn, its
//! rate reaching the 237 rpm maximum in the largest rolls (37–40°), with a
//! wave-frequency rate std of 7.3–8.6 rpm against 6.1–6.7.
//!
//! Nothing is allocated in the step (the feed-forward's force model is shared behind
//! an [`Arc`], set up once per run); the result is a pure function of the states it is
//! given and of the governor's own filter and integrator, the same for any thread count.

use std::sync::Arc;

use nalgebra::Vector6;

use crate::config::options::ManoeuvringVelocity;
use crate::dynamics::mass_matrix::MassMatrix;
use crate::forces::calm_water::CalmWaterForces;
use crate::forces::{Actuators, ForceModel};
use crate::ship::Ship;
use crate::state::State;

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

/// The surge-force feed-forward of a manoeuvre (module documentation, "The
/// feed-forward"): the ship's own calm-water forces and the run's equations of motion.
#[derive(Clone, Debug)]
pub struct TurnFeedForward {
    /// The calm-water forces, their manoeuvring hull forces on the velocities given
    /// (the governor's filtered u, v, r).
    forces: Arc<CalmWaterForces>,
    /// The run's mass matrix and Coriolis–centripetal terms.
    mass: MassMatrix,
}

impl TurnFeedForward {
    /// The feed-forward of `forces` (a copy, its hull forces on the total velocities)
    /// and the run's mass matrix `mass`.
    #[must_use]
    pub fn new(forces: &CalmWaterForces, mass: &MassMatrix) -> Self {
        let mut forces = forces.clone();
        forces.set_manoeuvring_velocity(ManoeuvringVelocity::Total);
        Self {
            forces: Arc::new(forces),
            mass: mass.clone(),
        }
    }

    /// The net surge force of the calm-water model with the centripetal terms,
    /// X(u, v, r; δ, n) + F_C,x(u, v, r), N (body frame, upright, level, at the CG),
    /// at body velocities (u, v, r) in m/s, m/s, rad/s, rudder δ rad and rate n rev/s.
    #[must_use]
    pub fn surge_force_n(&self, u: f64, v: f64, r: f64, rudder_rad: f64, rate_rps: f64) -> f64 {
        let nu = Vector6::new(u, v, 0.0, 0.0, 0.0, r);
        let state = State {
            eta: Vector6::zeros(),
            nu,
        };
        let actuators = Actuators {
            rudder_rad,
            propeller_rps: rate_rps,
        };
        self.forces
            .without_hydrostatics(&state, &actuators, 0.0)
            .force_n
            .x
            + self.mass.coriolis_force(&nu)[0]
    }

    /// The rate the manoeuvre adds at the rate n, rev/s: Δn = n − n_s with n_s the rate
    /// at which the ship running straight at its speed V = √(u² + v²) meets the net surge
    /// force of the manoeuvring ship at n,
    ///
    /// X(V, 0, 0; 0, n_s) = X(u, v, r; δ, n) + F_C,x(u, v, r),
    ///
    /// solved by Newton's method from n_s = n (at most [`NEWTON_ITERATIONS`], the slope a
    /// central difference of step 10⁻³ n; n_s ≥ 0). Exactly zero in straight running,
    /// and zero where the straight slope is not positive (no propellers, n ≤ 0).
    #[must_use]
    pub fn rate_rps(&self, u: f64, v: f64, r: f64, rudder_rad: f64, rate_rps: f64) -> f64 {
        let dn = 1e-3 * rate_rps;
        if dn <= 0.0 {
            return 0.0;
        }
        let speed = u.hypot(v);
        let turning = self.surge_force_n(u, v, r, rudder_rad, rate_rps);
        let straight = |n: f64| self.surge_force_n(speed, 0.0, 0.0, 0.0, n);
        let mut straight_rps = rate_rps;
        for _ in 0..NEWTON_ITERATIONS {
            let slope = (straight(straight_rps + dn) - straight(straight_rps - dn)) / (2.0 * dn);
            if slope <= 0.0 {
                return 0.0;
            }
            let step = (straight(straight_rps) - turning) / slope;
            straight_rps -= step;
            if step.abs() <= 1e-12 * rate_rps {
                break;
            }
        }
        rate_rps - straight_rps.max(0.0)
    }
}

/// The most Newton iterations of [`TurnFeedForward::rate_rps`] (from the rate itself the
/// quadratic thrust converges to 10⁻⁹ in four for a feed-forward of half the rate).
pub const NEWTON_ITERATIONS: usize = 6;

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
#[derive(Clone, Debug)]
pub struct SpeedGovernor {
    /// Commanded speed through water r, m/s (the approach speed unless changed).
    pub target_m_s: f64,
    approach_m_s: f64,
    gains: GovernorGains,
    limits: RateLimits,
    feed_forward: Option<TurnFeedForward>,
    filtered_m_s: f64,
    /// The log-filtered body velocities (u, v, r) of the feed-forward, m/s, m/s, rad/s.
    filtered_velocity: [f64; 3],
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
            feed_forward: None,
            filtered_m_s: plant.speed_m_s,
            filtered_velocity: [plant.speed_m_s, 0.0, 0.0],
            integral_rps: rate,
            rate_rps: rate,
        })
    }

    /// The governor of `ship` at `speed_m_s` in the run whose mass matrix is `mass` (its
    /// M₁₁ the surge mass, its Coriolis–centripetal terms those of the feed-forward),
    /// its closed-loop rate ω_c = [`CLOSED_LOOP_RATE`] √(g/L_pp), with the feed-forward
    /// of the ship's calm-water forces ([`TurnFeedForward`]).
    #[must_use]
    pub fn for_ship(
        ship: &Ship,
        speed_m_s: f64,
        mass: &MassMatrix,
        limits: RateLimits,
    ) -> Option<Self> {
        let g = ship.forces.hydrostatic.g_m_s2();
        let omega = CLOSED_LOOP_RATE * (g / ship.lpp_m).sqrt();
        let plant = SurgeDynamics::of(ship, speed_m_s, mass.total[(0, 0)]);
        Self::new(&plant, omega, limits)
            .map(|g| g.with_feed_forward(Some(TurnFeedForward::new(&ship.forces, mass))))
    }

    /// This governor with the feed-forward `feed_forward` (`None`: the I-P law alone).
    #[must_use]
    pub fn with_feed_forward(mut self, feed_forward: Option<TurnFeedForward>) -> Self {
        self.feed_forward = feed_forward;
        self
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

    /// Advance by one step `dt_s` on the body velocities of `state` (the speed through
    /// water √(u² + v²), and u, v, r for the feed-forward) with the rudder at
    /// `rudder_rad` over the step, and return the rate to hold over the step, rev/s.
    pub fn rate(&mut self, state: &State, rudder_rad: f64, dt_s: f64) -> f64 {
        let g = &self.gains;
        let nu = &state.nu;
        // The exact discrete first-order filter would be 1 − e^{−Δt/T_f}; the explicit
        // step is its first-order form, stable for Δt < 2 T_f (T_f ≥ 1/(3ω_c) ≫ Δt).
        let gain = (dt_s / g.filter_s).min(1.0);
        self.filtered_m_s += gain * (nu[0].hypot(nu[1]) - self.filtered_m_s);
        for (f, x) in self.filtered_velocity.iter_mut().zip([nu[0], nu[1], nu[5]]) {
            *f += gain * (x - *f);
        }
        let proportional = g.kp_rps_per_m_s * (self.filtered_m_s - self.approach_m_s);
        let feed_forward = self.feed_forward.as_ref().map_or(0.0, |f| {
            let [u, v, r] = self.filtered_velocity;
            f.rate_rps(u, v, r, rudder_rad, self.rate_rps)
        });
        self.integral_rps += g.ki_rps_per_m * (self.target_m_s - self.filtered_m_s) * dt_s;
        let wanted =
            (self.integral_rps - proportional + feed_forward).clamp(0.0, self.limits.max_rps);
        let step = self.limits.max_rate_rps_s * dt_s;
        self.rate_rps += (wanted - self.rate_rps).clamp(-step, step);
        self.integral_rps = wanted + proportional - feed_forward;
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

    /// Upright straight running at surge velocity `u`.
    fn moving(u: f64) -> State {
        let mut s = State::default();
        s.nu[0] = u;
        s
    }

    fn simulate(g: &mut SpeedGovernor, p: &SurgeDynamics, seconds: f64, dt: f64) -> Vec<f64> {
        let mut u = p.speed_m_s;
        let steps = (seconds / dt) as usize;
        (0..steps)
            .map(|_| {
                let n = g.rate(&moving(u), 0.0, dt);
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
            let n = g.rate(&moving(u), 0.0, dt);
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
        let n = g.rate(&moving(u), 0.0, dt);
        assert!(n < limits.max_rps, "{n}");
    }
}
