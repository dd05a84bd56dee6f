//! The diffraction force at the speed the ship makes ([`rollrisk::forces::diffraction`]):
//! the strip theory's excitation tabulated at several speeds and interpolated at the
//! instantaneous surge speed, against the table itself, a direct computation at the
//! speed in between, and a run in a regular wave.

use rollrisk::config::simulation::Manoeuvre;
use rollrisk::control::manoeuvre::ManoeuvreController;
use rollrisk::control::steering::SteeringGear;
use rollrisk::dynamics::simulate::{RunEnd, Simulator};
use rollrisk::forces::diffraction::{DiffractionForce, ExcitationBySpeed};
use rollrisk::forces::seaway::ShipForces;
use rollrisk::hydro::coefficients::ExcitationForces;
use rollrisk::simulation::Simulation;
use rollrisk::units::knots_to_m_s;
use rollrisk::waves::realisation::WaveComponents;

use crate::common::{prepare_inline, ropax, strip_model};

/// The approach speed of the checks, m/s (16.5 kn).
fn approach() -> f64 {
    knots_to_m_s(16.5)
}

/// Strip-theory excitation of the RoPax at `speeds` (radiation at zero speed) on a
/// coarse grid: 0.3–1.5 rad/s by 0.1, headings 0–180° by 30°.
fn tables(speeds: &[f64]) -> Vec<ExcitationForces> {
    let ship = ropax();
    let omega: Vec<f64> = (3..=15).map(|i| 0.1 * f64::from(i)).collect();
    let headings: Vec<f64> = (0..=6)
        .map(|i| (30.0 * f64::from(i)).to_radians())
        .collect();
    strip_model(&ship)
        .hydrodynamics_at_speeds(
            &omega,
            &headings,
            0.0,
            speeds,
            ship.mass_matrix.added[(0, 0)],
        )
        .expect("strip theory")
        .1
}

/// One wave of unit amplitude at `omega` travelling north with the phase `phase`.
fn one_wave(omega: f64, phase: f64) -> WaveComponents {
    WaveComponents {
        omega_rad_s: vec![omega],
        wavenumber_per_m: vec![omega * omega / 9.81],
        amplitude_m: vec![1.0],
        phase_rad: vec![phase],
        direction_rad: 0.0,
    }
}

/// (Re X_D, Im X_D) of every DOF at `speed` on a ship at the origin at t = 0 heading so
/// that μ = `mu_deg`, through the force of the wave of phase 0 and of phase π/2.
fn transfer(tables: &ExcitationBySpeed, omega: f64, mu_deg: f64, speed: f64) -> [[f64; 2]; 6] {
    let yaw = -mu_deg.to_radians();
    let re = DiffractionForce::at_speeds(tables, &one_wave(omega, 0.0))
        .unwrap()
        .force_at(0.0, 0.0, yaw, speed, 0.0);
    let im = DiffractionForce::at_speeds(tables, &one_wave(omega, std::f64::consts::FRAC_PI_2))
        .unwrap()
        .force_at(0.0, 0.0, yaw, speed, 0.0);
    std::array::from_fn(|d| [re[d], -im[d]])
}

const OMEGAS: [f64; 4] = [0.45, 0.7, 0.95, 1.2];
const HEADINGS_DEG: [f64; 5] = [15.0, 45.0, 75.0, 120.0, 160.0];

/// At every tabulated speed the interpolated force is that of the table of that speed
/// alone, to the bit; between two speeds each part lies between those of its neighbours.
#[test]
fn inv_the_force_at_a_tabulated_speed_is_the_table_and_between_lies_between() {
    let u = approach();
    let speeds = [0.0, 0.5 * u, u];
    let all = tables(&speeds);
    let by_speed = ExcitationBySpeed::new(all.clone()).unwrap();
    let waves = WaveComponents {
        omega_rad_s: vec![0.4, 0.62, 0.9, 1.3],
        wavenumber_per_m: [0.4f64, 0.62, 0.9, 1.3]
            .iter()
            .map(|w| w * w / 9.81)
            .collect(),
        amplitude_m: vec![0.5, 1.0, 0.7, 0.2],
        phase_rad: vec![0.1, 2.0, 4.0, 5.5],
        direction_rad: 0.3,
    };
    let interpolated = DiffractionForce::at_speeds(&by_speed, &waves).unwrap();
    for (k, table) in all.iter().enumerate() {
        let alone = DiffractionForce::new(table, &waves).unwrap();
        for (x, y, yaw, t) in [
            (0.0, 0.0, 0.2, 0.0),
            (120.0, -40.0, 2.5, 37.3),
            (-5.0, 3.0, 5.0, 600.1),
        ] {
            let a = interpolated.force_at(x, y, yaw, speeds[k], t);
            let b = alone.force(x, y, yaw, t);
            assert_eq!(
                a.map(f64::to_bits),
                b.map(f64::to_bits),
                "speed {}",
                speeds[k]
            );
        }
    }
    let mid = 0.3 * u;
    for &omega in &OMEGAS {
        for &mu in &HEADINGS_DEG {
            let (lo, at, hi) = (
                transfer(&by_speed, omega, mu, 0.0),
                transfer(&by_speed, omega, mu, mid),
                transfer(&by_speed, omega, mu, 0.5 * u),
            );
            for d in 0..6 {
                for part in 0..2 {
                    let (a, b) = (lo[d][part].min(hi[d][part]), lo[d][part].max(hi[d][part]));
                    let slack = 1e-12 * (a.abs() + b.abs());
                    let x = at[d][part];
                    assert!(
                        x >= a - slack && x <= b + slack,
                        "ω {omega} μ {mu} dof {d}: {x} not in [{a}, {b}]"
                    );
                }
            }
        }
    }
    // Outside the table: held at its end speeds.
    let above = transfer(&by_speed, 0.7, 45.0, 1.5 * u);
    assert_eq!(above, transfer(&by_speed, 0.7, 45.0, u));
}

/// The interpolated excitation at 0.3 U converges on the direct strip computation at
/// that speed as the speed grid over [0, U] is refined (spacings U, U/2, U/4, U/8): the
/// largest error over four frequencies, five headings and the six DOFs, each relative
/// to that DOF's largest |X_D| there, falls at every refinement and ends below 1 %.
#[test]
fn val_the_interpolated_excitation_converges_on_the_direct_computation() {
    let u = approach();
    let mid = 0.3 * u;
    let direct = ExcitationBySpeed::new(tables(&[mid])).unwrap();
    let reference: Vec<[[f64; 2]; 6]> = OMEGAS
        .iter()
        .flat_map(|&w| HEADINGS_DEG.iter().map(move |&m| (w, m)))
        .map(|(w, m)| transfer(&direct, w, m, mid))
        .collect();
    let scale: [f64; 6] = std::array::from_fn(|d| {
        reference
            .iter()
            .map(|x| x[d][0].hypot(x[d][1]))
            .fold(0.0, f64::max)
    });
    let mut errors = Vec::new();
    for intervals in [1, 2, 4, 8] {
        let speeds: Vec<f64> = (0..=intervals)
            .map(|i| u * f64::from(i) / f64::from(intervals))
            .collect();
        let by_speed = ExcitationBySpeed::new(tables(&speeds)).unwrap();
        let mut worst = 0.0f64;
        for (i, (w, m)) in OMEGAS
            .iter()
            .flat_map(|&w| HEADINGS_DEG.iter().map(move |&m| (w, m)))
            .enumerate()
        {
            let x = transfer(&by_speed, w, m, mid);
            for d in 0..6 {
                let e = (x[d][0] - reference[i][d][0]).hypot(x[d][1] - reference[i][d][1]);
                worst = worst.max(e / scale[d]);
            }
        }
        errors.push(worst);
    }
    eprintln!("largest relative error at spacings U, U/2, U/4, U/8: {errors:?}");
    for w in errors.windows(2) {
        assert!(w[1] < w[0], "{errors:?}");
    }
    assert!(errors[3] < 0.01, "{errors:?}");
}

/// A RoPax run in waves: course keeping at `speed_kn` in a regular wave of 1 m and 9 s
/// travelling to `direction_deg` (the ship heads north).
fn regular(dir: &std::path::Path, speed_kn: f64) -> Simulation {
    prepare_inline(
        dir,
        &format!(
            "duration_s = 500.0\ndt_s = 0.05\nwave_ramp_s = 60.0\n\
             [manoeuvre]\ntype = \"course_keeping\"\nspeed_kn = {speed_kn}\n\
             [waves]\nspectrum = \"regular\"\nheight_m = 1.0\nperiod_s = 9.0\n\
             direction_deg = 120.0\n"
        ),
    )
}

/// Roll, heave and pitch standard deviations over the last 200 s of 500 s of the ship of
/// `speed_of` (its speed, rate and calm-water forces) in the wave model `tables_of`,
/// the diffraction table of several speeds or (`frozen`) that of its approach speed only.
fn response(speed_of: &Simulation, tables_of: &Simulation, frozen: bool) -> [f64; 3] {
    let sw = tables_of.seaway.as_ref().unwrap();
    let mut model = sw.model.clone();
    if frozen {
        model.excitation_by_speed = None;
    }
    let sea = model.start_run(&sw.waves, 0.05).unwrap();
    let mut simulator = Simulator {
        mass: speed_of.simulator.mass.clone(),
        forces: ShipForces::in_waves(
            speed_of.ship.forces.clone(),
            sea,
            &speed_of.simulator.mass.added,
        ),
        rk4: speed_of.simulator.rk4,
        capsize_roll_rad: 1.0,
    };
    let gear = SteeringGear {
        angle_rad: 0.0,
        max_angle_rad: speed_of.ship.rudder_max_rad,
        max_rate_rad_s: speed_of.ship.rudder_rate_rad_s,
    };
    let mut controller = ManoeuvreController::new(
        Manoeuvre::CourseKeeping {
            kp: 2.0,
            kd_s: 20.0,
        },
        gear,
        speed_of.propeller_rps,
        0.0,
    );
    let mut kept: Vec<[f64; 3]> = Vec::new();
    let end = simulator.run(
        speed_of
            .ship
            .initial_state(speed_of.config.speed_m_s, 0.0, 0.0),
        500.0,
        &mut controller,
        |t, s, _| {
            if t >= 300.0 {
                kept.push([s.eta[3], s.eta[2], s.eta[4]]);
            }
        },
    );
    assert_eq!(end, RunEnd::Completed);
    std::array::from_fn(|d| {
        let mean = kept.iter().map(|x| x[d]).sum::<f64>() / kept.len() as f64;
        (kept.iter().map(|x| (x[d] - mean).powi(2)).sum::<f64>() / kept.len() as f64).sqrt()
    })
}

/// In a regular bow-quartering wave, a ship running at 11 kn in the wave model of a
/// 16.5 kn approach responds as in the model built at 11 kn (within 1 % in roll, heave
/// and pitch) and not as with the 16.5 kn table alone (the frozen table's difference,
/// printed, is several times larger).
#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "release: cargo test --release --test main diffraction_speed"
)]
fn val_the_response_at_another_speed_follows_that_speeds_table() {
    let dir = tempfile::tempdir().unwrap();
    let fast = regular(dir.path(), 16.5);
    let slow = regular(dir.path(), 11.0);
    let reference = response(&slow, &slow, false);
    let interpolated = response(&slow, &fast, false);
    let frozen = response(&slow, &fast, true);
    let relative = |x: [f64; 3]| -> [f64; 3] {
        std::array::from_fn(|d| (x[d] - reference[d]).abs() / reference[d])
    };
    let (a, b) = (relative(interpolated), relative(frozen));
    eprintln!(
        "roll, heave, pitch std at 11 kn: own table {reference:?}; relative difference \
         of the 16.5 kn model interpolated {a:?}, frozen at 16.5 kn {b:?}"
    );
    for d in 0..3 {
        assert!(a[d] < 0.01, "{a:?}");
    }
    assert!(b.iter().copied().fold(0.0, f64::max) > 3.0 * a.iter().copied().fold(0.0, f64::max));
}
