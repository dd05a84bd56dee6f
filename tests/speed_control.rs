//! The speed governor ([`rollrisk::control::governor`]) in the ship's own model: the
//! seed turning circle keeps its 16.5 kn, a step of the commanded speed settles without
//! overshoot, the turn's feed-forward restores the surge force of straight running, and
//! the rate and its change stay within their limits.

use rollrisk::control::governor::TurnFeedForward;
use rollrisk::control::manoeuvre::ManoeuvreController;
use rollrisk::control::steering::SteeringGear;
use rollrisk::dynamics::simulate::{Controller, RunEnd};
use rollrisk::forces::Actuators;
use rollrisk::simulation::Simulation;
use rollrisk::state::State;
use rollrisk::units::{knots_to_m_s, m_s_to_knots};

use crate::common::{prepare_inline, ropax, run_config};

/// The least and the greatest of the means of `speed_kn` over consecutive windows of
/// `window` samples from sample `from` on.
fn window_means(speed_kn: &[f64], from: usize, window: usize) -> (f64, f64) {
    speed_kn[from..]
        .chunks_exact(window)
        .map(|c| c.iter().sum::<f64>() / c.len() as f64)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), m| {
            (lo.min(m), hi.max(m))
        })
}

const CALM_TURN: &str = "duration_s = 300.0\noutput_interval_s = 0.5\n\
    [manoeuvre]\ntype = \"turning_circle\"\nspeed_kn = 16.5\nrudder_deg = 35.0\n\
    side = \"starboard\"\nexecute_s = 60.0\n";

/// In calm water the 35° turning circle at 16.5 kn held by the governor keeps
/// 16.5 ± 0.5 kn at every output row (with the rate held it falls to about 9.5 kn);
/// the mean speed and rate of `summary.json` are those of the record.
#[test]
fn val_a_calm_turning_circle_with_speed_control_keeps_its_speed() {
    let dir = tempfile::tempdir().unwrap();
    let held = prepare_inline(dir.path(), CALM_TURN).run_to_end();
    let governed = prepare_inline(
        dir.path(),
        &format!("{CALM_TURN}[propulsion]\ncontrol = \"speed\"\n"),
    );
    let outcome = governed.run_to_end();
    assert_eq!(outcome.end, RunEnd::Completed);
    let speed = outcome.recording.speed_kn();
    let (lo, hi) = speed
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    let held_min = held
        .recording
        .speed_kn()
        .into_iter()
        .fold(f64::INFINITY, f64::min);
    eprintln!("governed speed {lo:.3}–{hi:.3} kn; held rate: least {held_min:.2} kn");
    assert!(lo >= 16.0 && hi <= 17.0, "{lo} – {hi} kn");
    assert!(held_min < 13.0, "the held rate loses speed: {held_min} kn");
    let p = &outcome.summary.propulsion;
    assert_eq!(p.control, "speed");
    assert_eq!(held.summary.propulsion.control, "rpm");
    let mean = speed.iter().sum::<f64>() / speed.len() as f64;
    assert!((p.mean_speed_kn - mean).abs() < 1e-9 && p.min_speed_kn == lo);
    // The turn needs more thrust than straight running: the rate rises.
    assert!(p.max_rpm > 1.1 * outcome.summary.propeller_rpm, "{p:?}");
}

/// The seed turning circle (JONSWAP Hs 4.8 m, 1800 s) with the governor of its file:
/// the one-minute means of the speed through water stay within 16.5 ± 0.5 kn from the
/// execute to the end (seeds 1–5 with the feed-forward law: 16.02–16.79 kn; seed 1, the
/// file's, 16.32–16.64 kn).
#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "release: cargo test --release --test main speed_control"
)]
fn val_the_seed_turning_circle_keeps_16_5_kn_through_the_turn() {
    let (_, outcome) = run_config("configs/seed_turning_circle.toml");
    assert_eq!(outcome.summary.propulsion.control, "speed");
    assert_eq!(outcome.end, RunEnd::Completed);
    let rec = &outcome.recording;
    let speed = rec.speed_kn();
    let execute = rec.t_s.partition_point(|&t| t < 120.0);
    let window = (60.0 / (rec.t_s[1] - rec.t_s[0])).round() as usize;
    let (lo, hi) = window_means(&speed, execute, window);
    let s = &outcome.summary.propulsion;
    eprintln!(
        "one-minute means {lo:.3}–{hi:.3} kn; instantaneous {:.2}–{:.2} kn, mean {:.3} kn, \
         mean {:.1} rpm, max {:.1} rpm",
        s.min_speed_kn, s.max_speed_kn, s.mean_speed_kn, s.mean_rpm, s.max_rpm
    );
    assert!(lo >= 16.0 && hi <= 17.0, "{lo} – {hi} kn");
}

/// The turn's feed-forward of the RoPax: exactly zero in straight running, and in a
/// steady 35° turn at 16.5 kn (drift 12.4°, r = 1.65°/s, 175 rpm, as the governed
/// calm turn runs) the ship running straight at the same speed and the rate n − Δn
/// meets the net surge force of the turning ship at n, X(V, 0, 0; 0, n − Δn) =
/// X(u, v, r; δ, n) + F_C,x, to 10⁻⁶ of the surge force the turn takes; that force is
/// positive and the turn asks for more than a quarter of the rate (the governed calm
/// turn runs at 175 of 119 rpm).
#[test]
fn val_the_feed_forward_restores_the_surge_force_of_straight_running() {
    let ship = ropax();
    let ff = TurnFeedForward::new(&ship.forces, &ship.mass_matrix);
    let speed = knots_to_m_s(16.5);
    let n = 175.0 / 60.0;
    assert_eq!(ff.rate_rps(speed, 0.0, 0.0, 0.0, n), 0.0);
    let drift = 12.4f64.to_radians();
    let (u, v, r, rudder) = (
        speed * drift.cos(),
        -speed * drift.sin(),
        1.65f64.to_radians(),
        35f64.to_radians(),
    );
    let turning = ff.surge_force_n(u, v, r, rudder, n);
    let deficit = ff.surge_force_n(speed, 0.0, 0.0, 0.0, n) - turning;
    let dn = ff.rate_rps(u, v, r, rudder, n);
    let residual = ff.surge_force_n(speed, 0.0, 0.0, 0.0, n - dn) - turning;
    eprintln!(
        "deficit {:.1} kN, feed-forward {:.1} rpm, residual {:.2e} N",
        deficit / 1e3,
        60.0 * dn,
        residual
    );
    assert!(
        deficit > 0.0 && dn > n / 4.0,
        "{deficit} N, {dn} of {n} rev/s"
    );
    assert!(
        residual.abs() <= 1e-6 * deficit,
        "{residual} of {deficit} N"
    );
}

/// A controller that changes the governor's commanded speed at `step_s`.
struct Stepped {
    inner: ManoeuvreController,
    step_s: f64,
    target_m_s: f64,
}

impl Controller for Stepped {
    fn actuators(&mut self, t_s: f64, dt_s: f64, state: &State) -> Actuators {
        if t_s >= self.step_s
            && let Some(g) = self.inner.governor_mut()
        {
            g.target_m_s = self.target_m_s;
        }
        self.inner.actuators(t_s, dt_s, state)
    }
}

/// Run `p` straight ahead with its governor's command stepped to `target_kn` at 30 s:
/// (t, speed in knots, rate in rpm) every step.
fn stepped_run(p: &Simulation, target_kn: f64, duration_s: f64) -> Vec<(f64, f64, f64)> {
    let gear = SteeringGear {
        angle_rad: 0.0,
        max_angle_rad: p.ship.rudder_max_rad,
        max_rate_rad_s: p.ship.rudder_rate_rad_s,
    };
    let mut controller = Stepped {
        inner: ManoeuvreController::new(p.config.manoeuvre, gear, p.propeller_rps, 0.0)
            .with_governor(p.governor.clone()),
        step_s: 30.0,
        target_m_s: knots_to_m_s(target_kn),
    };
    let mut simulator = p.simulator.clone();
    let mut out = Vec::new();
    let end = simulator.run(
        p.ship.initial_state(p.config.speed_m_s, 0.0, 0.0),
        duration_s,
        &mut controller,
        |t, s, a| {
            out.push((
                t,
                m_s_to_knots(s.nu[0].hypot(s.nu[1])),
                60.0 * a.propeller_rps,
            ))
        },
    );
    assert_eq!(end, RunEnd::Completed);
    out
}

const STRAIGHT: &str = "duration_s = 10.0\ndt_s = 0.05\n[manoeuvre]\n\
    type = \"course_keeping\"\nspeed_kn = 16.5\n[propulsion]\ncontrol = \"speed\"\n";

/// Steps of ±1 kn in calm water settle on the new speed without overshooting it by
/// more than 2 % of the step (the linear design has none; the bound leaves room for the
/// curvature of the resistance and thrust), within 2 % of the step 150 s after it (the
/// triple pole at ω_c = 0.15 rad/s needs 7.5/ω_c ≈ 50 s in the linear range).
#[test]
fn val_a_step_of_the_commanded_speed_settles_without_overshoot() {
    let dir = tempfile::tempdir().unwrap();
    let p = prepare_inline(dir.path(), STRAIGHT);
    for step_kn in [1.0, -1.0] {
        let target = 16.5 + step_kn;
        let run = stepped_run(&p, target, 250.0);
        let beyond = run
            .iter()
            .map(|&(_, v, _)| (v - target) * step_kn.signum())
            .fold(f64::NEG_INFINITY, f64::max);
        let settled = run
            .iter()
            .filter(|r| r.0 >= 180.0)
            .map(|&(_, v, _)| (v - target).abs())
            .fold(0.0, f64::max);
        eprintln!(
            "step {step_kn:+} kn: overshoot {:.4} kn, error after 150 s {:.4} kn",
            beyond.max(0.0),
            settled
        );
        assert!(beyond <= 0.02 * step_kn.abs(), "overshoot {beyond} kn");
        assert!(settled <= 0.02 * step_kn.abs(), "error {settled} kn");
    }
}

/// With a low maximum rate (105 % of the self-propulsion rate) and a slow rate limit
/// (0.5 rpm/s) a turn asks for more than the limits allow: the rate recorded at every
/// step reaches its maximum and never exceeds it nor changes faster than the limit.
#[test]
fn inv_the_governor_keeps_to_the_rpm_limit_and_the_rate_limit() {
    let dir = tempfile::tempdir().unwrap();
    let held = prepare_inline(dir.path(), CALM_TURN);
    let max_rpm = 1.05 * 60.0 * held.propeller_rps;
    let body = CALM_TURN.replace("output_interval_s = 0.5", "output_interval_s = 0.05")
        + &format!(
            "[propulsion]\ncontrol = \"speed\"\nmax_rpm = {max_rpm}\nrpm_rate_limit_rpm_s = 0.5\n"
        );
    let outcome = prepare_inline(dir.path(), &body).run_to_end();
    let rpm: Vec<f64> = outcome
        .recording
        .propeller_rps
        .iter()
        .map(|n| 60.0 * n)
        .collect();
    let dt = 0.05;
    let fastest = rpm
        .windows(2)
        .map(|w| (w[1] - w[0]).abs() / dt)
        .fold(0.0, f64::max);
    let highest = rpm.iter().copied().fold(0.0, f64::max);
    eprintln!("highest {highest:.3} of {max_rpm:.3} rpm, fastest change {fastest:.4} rpm/s");
    assert!(highest <= max_rpm * (1.0 + 1e-12), "{highest}");
    assert!(
        (highest - max_rpm).abs() < 1e-9 * max_rpm,
        "never at the maximum"
    );
    assert!(fastest <= 0.5 * (1.0 + 1e-9), "{fastest} rpm/s");
}
