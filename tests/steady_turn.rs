//! The steady turn of the RoPax (configs/ropax.toml) with the seed's rudder
//! (configs/seed_turning_circle.toml: 16.5 kn, 35° to starboard), issue 21.
//!
//! - The roll period in the steady turn equals the straight-running roll-decay period of
//!   the engine within 3 %: measured on the free roll that a small roll-rate kick sets
//!   off in the steady turn (the kicked run less the unkicked one, so that only the free
//!   oscillation is left), by the zero crossings of
//!   [`rollrisk::stats::manoeuvre::decay_metrics`].
//! - The manoeuvring hull forces on the low-frequency velocities
//!   (`manoeuvring_velocity = "low_frequency"`) give the same steady turn in calm water
//!   as on the total velocities.
//! - The calm-water model and the wave model (`waves.spectrum = "none"` and a low swell)
//!   agree within 5 % on the tactical diameter, the speed loss and the steady heel.
//!
//! The calm-water checks run in debug (seconds); those with the wave model compute the
//! strip theory and are release-only.

use rollrisk::config::simulation::{Manoeuvre, Side};
use rollrisk::control::manoeuvre::ManoeuvreController;
use rollrisk::control::steering::SteeringGear;
use rollrisk::dynamics::simulate::RunEnd;
use rollrisk::simulation::Simulation;
use rollrisk::stats::manoeuvre::TurningMetrics;
use rollrisk::stats::manoeuvre::decay_metrics;

use crate::common::prepare_inline;

/// The turning circle of the seed case (16.5 kn, 35° starboard, execute at 60 s), for
/// `duration_s`, with the extra top-level keys `top` and the `[waves]` table `waves`
/// (empty: the calm-water model).
fn turning_circle(dir: &std::path::Path, top: &str, waves: &str, duration_s: f64) -> Simulation {
    prepare_inline(
        dir,
        &format!(
            "duration_s = {duration_s}\ndt_s = 0.05\noutput_interval_s = 0.5\n{top}\n\
             [manoeuvre]\ntype = \"turning_circle\"\nspeed_kn = 16.5\nrudder_deg = 35.0\n\
             side = \"starboard\"\nexecute_s = 60.0\n{waves}"
        ),
    )
}

/// The roll-decay period of the engine, straight ahead at 16.5 kn (roll decay from 5°,
/// the mean period of its cycles), s, with the model of `top` and `waves`.
fn straight_decay_period_s(dir: &std::path::Path, top: &str, waves: &str) -> f64 {
    let sim = prepare_inline(
        dir,
        &format!(
            "duration_s = 300.0\ndt_s = 0.05\noutput_interval_s = 0.1\n{top}\n\
             [manoeuvre]\ntype = \"roll_decay\"\nspeed_kn = 16.5\ninitial_roll_deg = 5.0\n{waves}"
        ),
    );
    let outcome = sim.run_to_end();
    let decay = outcome.summary.decay.expect("roll decay metrics");
    decay.natural_period_s
}

/// The roll period in the steady turn of `sim`: turn for `settle_s` (rudder from the
/// start), then continue 240 s twice, once with a roll-rate kick of 0.2°/s; the period of
/// the difference of the two roll records (the free roll about the steady turn), s.
fn steady_turn_roll_period_s(sim: &Simulation, settle_s: f64) -> f64 {
    let gear = SteeringGear {
        angle_rad: 0.0,
        max_angle_rad: sim.ship.rudder_max_rad,
        max_rate_rad_s: sim.ship.rudder_rate_rad_s,
    };
    let manoeuvre = Manoeuvre::TurningCircle {
        rudder_rad: 35f64.to_radians(),
        side: Side::Starboard,
        execute_s: 0.0,
    };
    let mut controller = ManoeuvreController::new(manoeuvre, gear, sim.propeller_rps, 0.0);
    let mut simulator = sim.simulator.clone();
    let start = sim.ship.initial_state(sim.config.speed_m_s, 0.0, 0.0);
    let mut last = start;
    let end = simulator.run(start, settle_s, &mut controller, |_, s, _| last = *s);
    assert_eq!(end, RunEnd::Completed);
    let continue_from = |kick_rad_s: f64| {
        let mut s = last;
        s.nu[3] += kick_rad_s;
        let (mut sim, mut c) = (simulator.clone(), controller.clone());
        let (mut t, mut roll) = (Vec::new(), Vec::new());
        sim.run(s, 240.0, &mut c, |ti, si, _| {
            t.push(ti);
            roll.push(si.eta[3]);
        });
        (t, roll)
    };
    let (t, base) = continue_from(0.0);
    let (_, kicked) = continue_from(0.2f64.to_radians());
    let free: Vec<f64> = kicked.iter().zip(&base).map(|(a, b)| a - b).collect();
    let decay = decay_metrics(&t, &free, 1e-3).expect("free roll cycles in the turn");
    decay.natural_period_s
}

fn metrics(sim: &Simulation) -> TurningMetrics {
    let outcome = sim.run_to_end();
    assert_eq!(outcome.end, RunEnd::Completed);
    outcome.summary.turning.expect("turning metrics")
}

fn print(label: &str, m: &TurningMetrics) {
    eprintln!(
        "{label}: tactical diameter {:.1} m, steady diameter {:.1} m, speed loss {:.1} %, \
         steady heel {:.2}°, steady speed {:.2} m/s",
        m.tactical_diameter_m,
        m.steady_turning_diameter_m,
        100.0 * m.speed_loss,
        m.steady_heel_deg,
        m.steady_speed_m_s
    );
}

fn assert_within(what: &str, a: f64, b: f64, tolerance: f64) {
    let rel = (a - b).abs() / b.abs();
    assert!(
        rel <= tolerance,
        "{what}: {a:.4} against {b:.4}, {rel:.3} apart"
    );
}

/// In calm water the roll period in the steady turn is the straight-running decay
/// period within 3 % (seed equations); the full added-mass Coriolis form is printed
/// beside it (it gave 22.7 s against 19.0 s in issue 21).
#[test]
fn val_calm_water_steady_turn_roll_period_is_the_decay_period() {
    let dir = tempfile::tempdir().unwrap();
    let straight = straight_decay_period_s(dir.path(), "", "");
    let sim = turning_circle(dir.path(), "", "", 600.0);
    let turn = steady_turn_roll_period_s(&sim, 600.0);
    let full = steady_turn_roll_period_s(
        &turning_circle(
            dir.path(),
            "equations_of_motion = \"full_added_mass_coriolis\"",
            "",
            600.0,
        ),
        600.0,
    );
    eprintln!(
        "calm water: straight decay period {straight:.2} s; steady turn {turn:.2} s (seed), \
         {full:.2} s (full added-mass Coriolis)"
    );
    assert_within("roll period in the steady turn", turn, straight, 0.03);
}

/// In calm water the manoeuvring forces on the low-frequency velocities give the same
/// steady turn as on the total velocities (the filter passes a steady state unchanged):
/// steady diameter, speed, heel and yaw rate within 1e-4. The tactical diameter is a
/// transient, which the filter's lag (2τ = 6 s) shortens by 2.2 % (566 m against
/// 579 m); it is held to the 5 % of the calm-against-wave-model check below.
#[test]
fn inv_low_frequency_manoeuvring_velocities_keep_the_calm_steady_turn() {
    let dir = tempfile::tempdir().unwrap();
    let low = metrics(&turning_circle(dir.path(), "", "", 900.0));
    let total = metrics(&turning_circle(
        dir.path(),
        "manoeuvring_velocity = \"total\"",
        "",
        900.0,
    ));
    print("calm, low-frequency velocities", &low);
    print("calm, total velocities", &total);
    for (what, a, b) in [
        (
            "steady diameter",
            low.steady_turning_diameter_m,
            total.steady_turning_diameter_m,
        ),
        ("steady speed", low.steady_speed_m_s, total.steady_speed_m_s),
        ("steady heel", low.steady_heel_deg, total.steady_heel_deg),
        (
            "steady yaw rate",
            low.steady_yaw_rate_deg_s,
            total.steady_yaw_rate_deg_s,
        ),
    ] {
        assert_within(what, a, b, 1e-4);
    }
    assert_within(
        "tactical diameter",
        low.tactical_diameter_m,
        total.tactical_diameter_m,
        0.05,
    );
}

/// The wave model in calm water (`spectrum = "none"`: a∞ and the memory, the
/// Froude–Krylov hydrostatics) and in a low swell (JONSWAP Hs 0.5 m, T1 10 s, from the
/// south) against the calm-water model: tactical diameter, speed loss and steady heel
/// within 5 %; and the roll period in the steady turn of the wave model within 3 % of
/// its straight-running decay period.
#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "release: cargo test --release --test main steady_turn"
)]
fn val_calm_and_wave_models_agree_in_the_steady_turn() {
    let dir = tempfile::tempdir().unwrap();
    let none = "[waves]\nspectrum = \"none\"\n";
    let swell = "[waves]\nspectrum = \"jonswap\"\nhs_m = 0.5\nt1_s = 10.0\n\
                 direction_deg = 0.0\ncomponents = 100\nseed = 3\n";
    let calm = metrics(&turning_circle(dir.path(), "", "", 1500.0));
    print("calm-water model", &calm);
    for (label, waves) in [
        ("wave model, no waves", none),
        ("wave model, low swell", swell),
    ] {
        let m = metrics(&turning_circle(dir.path(), "", waves, 1500.0));
        print(label, &m);
        assert_within(
            "tactical diameter",
            m.tactical_diameter_m,
            calm.tactical_diameter_m,
            0.05,
        );
        assert_within("speed loss", m.speed_loss, calm.speed_loss, 0.05);
        assert_within("steady heel", m.steady_heel_deg, calm.steady_heel_deg, 0.05);
    }
    let straight = straight_decay_period_s(dir.path(), "", none);
    let turn = steady_turn_roll_period_s(&turning_circle(dir.path(), "", none, 600.0), 600.0);
    eprintln!("wave model: straight decay period {straight:.2} s, steady turn {turn:.2} s");
    assert_within(
        "roll period in the steady turn (waves)",
        turn,
        straight,
        0.03,
    );
}
