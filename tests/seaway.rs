//! The full model in waves against the frequency domain, determinism and capsize.
//!
//! The linear checks run the time-domain simulator (non-linear sectional Froude–Krylov,
//! diffraction per component, the memory convolution of the FFT kernels, RK4) in a
//! regular wave of 0.1 m height and fit the steady-state harmonic of heave, roll and
//! pitch. The reference solves the same equations in the frequency domain from the
//! same data: the simulator's mass matrix, a(ω) − a∞ and b(ω) of the hydrodynamic data
//! (not of the kernels), the linearised rest of the model (stiffness, roll damping,
//! Coriolis terms at speed, kinematics) by central differences of the simulator's own
//! right-hand side without waves and memory about the mean state of the fit window
//! (at zero speed the free ship drifts slowly, and the terms of the model that are
//! quadratic in the velocities, the Coriolis terms above all, are linear in the motion
//! at that drift), and the strip theory's linear Froude–Krylov + diffraction
//! excitation at the encounter frequency.

use nalgebra::{DMatrix, DVector, Matrix6};
use rollrisk::config::simulation::Manoeuvre;
use rollrisk::control::manoeuvre::ManoeuvreController;
use rollrisk::control::steering::SteeringGear;
use rollrisk::dynamics::simulate::{RunEnd, Simulator};
use rollrisk::forces::Actuators;
use rollrisk::forces::seaway::{MEMORY_DOFS, SeawayModel, ShipForces};
use rollrisk::hydro::rao::{ExcitationPart, excitation_at, radiation_at};
use rollrisk::simulation::{Outcome, Simulation};
use rollrisk::state::State;
use rollrisk::waves::realisation::WaveComponents;
use rustfft::num_complex::Complex64;

use crate::common::prepare_inline;

/// Wave height of the linear checks, m.
const HEIGHT_M: f64 = 0.1;
/// Start-up ramp, run length and the final window of the harmonic fit, s.
const RAMP_S: f64 = 100.0;
const DURATION_S: f64 = 700.0;
const WINDOW_S: f64 = 250.0;

/// A prepared RoPax run in a regular wave at `speed_kn` with course keeping.
fn prepared(dir: &std::path::Path, speed_kn: f64) -> Simulation {
    prepare_inline(
        dir,
        &format!(
            "duration_s = {DURATION_S}\ndt_s = 0.05\nwave_ramp_s = {RAMP_S}\n\
             [manoeuvre]\ntype = \"course_keeping\"\nspeed_kn = {speed_kn}\n\
             [waves]\nspectrum = \"regular\"\nheight_m = {HEIGHT_M}\nperiod_s = 10.0\n\
             direction_deg = 180.0\n"
        ),
    )
}

fn model(p: &Simulation) -> &SeawayModel {
    &p.seaway.as_ref().expect("in waves").model
}

fn controller(p: &Simulation) -> ManoeuvreController {
    let gear = SteeringGear {
        angle_rad: 0.0,
        max_angle_rad: p.ship.rudder_max_rad,
        max_rate_rad_s: p.ship.rudder_rate_rad_s,
    };
    ManoeuvreController::new(
        Manoeuvre::CourseKeeping {
            kp: 2.0,
            kd_s: 20.0,
        },
        gear,
        p.propeller_rps,
        0.0,
    )
}

/// A simulator of `p`'s ship in `waves` (the ramp of `RAMP_S`).
fn simulator(p: &Simulation, waves: &WaveComponents, memory: bool) -> Simulator<ShipForces> {
    let mut m = model(p).clone();
    m.wave_ramp_s = RAMP_S;
    if !memory {
        m.kernels = None;
    }
    let sea = m.start_run(waves, p.config.dt_s).expect("run");
    let mut forces = ShipForces::in_waves(p.ship.forces.clone(), sea, &p.simulator.mass.added);
    if p.config.speed_m_s == 0.0 {
        // At zero speed the manoeuvring hull forces are quadratic in the wave-frequency
        // sway (|v| v lift and cross-flow drag): no linear part, no place in an RAO.
        forces.calm.manoeuvring = None;
    }
    Simulator {
        mass: p.simulator.mass.clone(),
        forces,
        rk4: p.simulator.rk4,
        capsize_roll_rad: 1.0,
    }
}

/// The state and rudder angle about which the frequency domain is linearised: the means
/// over the fit window of the time-domain run.
#[derive(Clone, Copy, Debug)]
struct OperatingPoint {
    /// Mean body velocities, heave, roll and pitch (earth X, Y and the yaw zero).
    state: State,
    rudder_rad: f64,
}

/// Time-domain complex amplitudes (per unit wave amplitude) of heave, roll and pitch at
/// the encounter frequency, the encounter frequency of the CG's mean motion, the
/// mean relative headings of [`HEADING_PARTS`] parts of the fit window and the mean
/// state over the window.
fn time_domain(
    p: &Simulation,
    omega: f64,
    direction_rad: f64,
) -> ([Complex64; 3], f64, Vec<f64>, OperatingPoint) {
    let g = p.ship.forces.hydrostatic.g_m_s2();
    let waves = WaveComponents::regular(
        HEIGHT_M,
        std::f64::consts::TAU / omega,
        direction_rad,
        0.0,
        g,
    )
    .expect("wave");
    let mut sim = simulator(p, &waves, true);
    let start = p.ship.initial_state(p.config.speed_m_s, 0.0, 0.0);
    let (mut t, mut z, mut roll, mut pitch, mut xi) = (vec![], vec![], vec![], vec![], vec![]);
    let (mut yaw, mut states, mut rudder) = (vec![], vec![], vec![]);
    let mut c = controller(p);
    let end = sim.run(start, DURATION_S, &mut c, |ts, s, a| {
        t.push(ts);
        states.push(*s);
        rudder.push(a.rudder_rad);
        z.push(s.eta[2]);
        roll.push(s.eta[3]);
        pitch.push(s.eta[4]);
        yaw.push(s.eta[5]);
        xi.push(s.eta[0] * direction_rad.cos() + s.eta[1] * direction_rad.sin());
    });
    assert_eq!(end, RunEnd::Completed);
    // ω_e from the CG's mean speed along the wave over the window: the wave phase at
    // the CG is ω t − k ξ_G(t).
    let k = omega * omega / g;
    let n = t.len();
    let first = t.iter().position(|&ts| ts >= t[n - 1] - WINDOW_S).unwrap();
    let along = (xi[n - 1] - xi[first]) / (t[n - 1] - t[first]);
    let omega_e = omega - k * along;
    // Reference the phase to the elevation at the CG: ζ_G = a cos(ω_e t − k ξ₀) with ξ₀
    // the intercept of the CG's mean track.
    let xi0 = xi[first] - along * t[first];
    let shift = Complex64::from_polar(1.0, k * xi0);
    let a = 0.5 * HEIGHT_M;
    let fit = |x: &[f64]| {
        let mean = x[first..].iter().sum::<f64>() / (n - first) as f64;
        let centred: Vec<f64> = x.iter().map(|v| v - mean).collect();
        crate::common::harmonic(&t, &centred, omega_e.abs(), WINDOW_S) * shift / a
    };
    let mut out = [fit(&z), fit(&roll), fit(&pitch)];
    if omega_e < 0.0 {
        for o in &mut out {
            *o = o.conj();
        }
    }
    // The relative heading over the window: the free ship at zero speed turns slowly
    // (by 1°–2° over a run), so the reference is averaged over the mean headings of
    // five equal parts of the window.
    let part = (n - first) / HEADING_PARTS;
    let headings = (0..HEADING_PARTS)
        .map(|q| {
            let seg = &yaw[first + q * part..first + (q + 1) * part];
            direction_rad - seg.iter().sum::<f64>() / seg.len() as f64
        })
        .collect();
    // The mean state over the window. At zero speed the free ship drifts slowly under
    // the model's second-order mean forces (in sway, up to about 1 cm/s by the end of
    // the run in beam seas), and the terms linear in the motion times that drift (the
    // Coriolis terms of the mass matrix, the rudder's cross flow) are part of the linear
    // dynamics about it.
    let count = (n - first) as f64;
    let mut state = State::default();
    for s in &states[first..] {
        state.nu += s.nu / count;
        for i in 2..5 {
            state.eta[i] += s.eta[i] / count;
        }
    }
    let rudder_rad = rudder[first..].iter().sum::<f64>() / count;
    (out, omega_e, headings, OperatingPoint { state, rudder_rad })
}

/// Parts of the fit window over which the heading is averaged.
const HEADING_PARTS: usize = 5;

/// The frequency-domain solution of the same model: x = (η, ν) linearised about
/// the operating point `op`, iω_e x̂ = J x̂ + [0; M⁻¹(F̂ − K̂(ω_e) ν̂)] with the memory transfer
/// function K̂(ω) = iω (a(ω) − a∞) + b(ω) on the radiating DOFs and F̂ the linear
/// Froude–Krylov + diffraction excitation per unit amplitude at the CG.
fn frequency_domain(
    p: &Simulation,
    op: &OperatingPoint,
    omega: f64,
    omega_e: f64,
    mu: f64,
) -> [Complex64; 3] {
    let mut force =
        excitation_at(&model(p).excitation, ExcitationPart::Total, omega, mu).expect("excitation");
    if omega_e < 0.0 {
        for f in &mut force {
            *f = f.conj();
        }
    }
    let x = frequency_response(p, op, omega_e.abs(), &force);
    [x[2], x[3], x[4]]
}

/// The frequency-domain response x̂ = (η̂, ν̂) of the model linearised about `op`
/// (see [`frequency_domain`]) to the force `force` (N, N·m, body axes at the CG) at the
/// encounter frequency `w` ≥ 0.
fn frequency_response(
    p: &Simulation,
    op: &OperatingPoint,
    w: f64,
    force: &[Complex64; 6],
) -> DVector<Complex64> {
    let sim = simulator(p, &WaveComponents::calm(), false);
    let actuators = Actuators {
        rudder_rad: op.rudder_rad,
        propeller_rps: p.propeller_rps,
    };
    let steady = &op.state;
    let rate = |x: &[f64; 12]| -> [f64; 12] {
        let mut s = *steady;
        for i in 0..6 {
            s.eta[i] = x[i];
            s.nu[i] = x[6 + i];
        }
        let r = sim.rate(&s, &actuators, 1.0e4);
        std::array::from_fn(|i| if i < 6 { r.eta[i] } else { r.nu[i - 6] })
    };
    let x0: [f64; 12] = std::array::from_fn(|i| {
        if i < 6 {
            steady.eta[i]
        } else {
            steady.nu[i - 6]
        }
    });
    let mut jac = DMatrix::<Complex64>::zeros(12, 12);
    for j in 0..12 {
        let h = if j < 6 {
            [1e-3, 1e-3, 1e-4, 1e-5, 1e-5, 1e-5][j]
        } else {
            1e-4
        };
        let (mut xp, mut xm) = (x0, x0);
        xp[j] += h;
        xm[j] -= h;
        let (fp, fm) = (rate(&xp), rate(&xm));
        for i in 0..12 {
            jac[(i, j)] = Complex64::new((fp[i] - fm[i]) / (2.0 * h), 0.0);
        }
    }
    let m = model(p);
    let rad = radiation_at(&m.radiation, w).expect("radiation");
    let a_inf = &sim.mass.added;
    let mut memory = Matrix6::<Complex64>::zeros();
    for &i in &MEMORY_DOFS {
        for &j in &MEMORY_DOFS {
            memory[(i, j)] = Complex64::new(
                rad.damping[(i, j)],
                w * (rad.added_mass[(i, j)] - a_inf[(i, j)]),
            );
        }
    }
    let minv = sim.mass.inverse.map(|v| Complex64::new(v, 0.0));
    let mut system = -jac;
    for i in 0..12 {
        system[(i, i)] += Complex64::new(0.0, w);
    }
    let coupling = minv * memory;
    for i in 0..6 {
        for j in 0..6 {
            system[(6 + i, 6 + j)] += coupling[(i, j)];
        }
    }
    let f = minv * nalgebra::Vector6::from_column_slice(force);
    let rhs = DVector::from_fn(12, |i, _| {
        if i < 6 {
            Complex64::new(0.0, 0.0)
        } else {
            f[i - 6]
        }
    });
    system.lu().solve(&rhs).expect("frequency-domain solve")
}

/// One compared case: ω, wave direction (degrees), ω_e, time- and frequency-domain
/// amplitudes of heave, roll and pitch.
type Case = (f64, f64, f64, [Complex64; 3], [Complex64; 3]);

/// Compare time and frequency domain over `omegas` × `directions` (the ship heads
/// north, so μ = direction). A DOF counts where its reference amplitude is at least
/// `significant` of its largest over the cases; returns the worst relative complex
/// difference per DOF.
fn compare(p: &Simulation, omegas: &[f64], directions_deg: &[f64], significant: f64) -> [f64; 3] {
    let names = ["heave", "roll", "pitch"];
    let mut cases: Vec<Case> = Vec::new();
    for &omega in omegas {
        for &d in directions_deg {
            let mu = d.to_radians();
            let (td, omega_e, headings, op) = time_domain(p, omega, mu);
            // The fit gives the window's mean complex amplitude: the reference is the mean
            // of the frequency-domain solution over the window's headings.
            let mut fd = [Complex64::new(0.0, 0.0); 3];
            for &h in &headings {
                let x = frequency_domain(p, &op, omega, omega_e, h);
                for m in 0..3 {
                    fd[m] += x[m] / headings.len() as f64;
                }
            }
            eprintln!(
                "ω {omega:.2} μ {d:5.1}°: μ over the window {:.2}° … {:.2}°",
                headings[0].to_degrees(),
                headings[headings.len() - 1].to_degrees()
            );
            cases.push((omega, d, omega_e, td, fd));
        }
    }
    let global: [f64; 3] =
        std::array::from_fn(|m| cases.iter().map(|c| c.4[m].norm()).fold(0.0, f64::max));
    let mut worst = [0.0f64; 3];
    for (omega, d, omega_e, td, fd) in &cases {
        for m in 0..3 {
            let rel = (td[m] - fd[m]).norm() / fd[m].norm();
            let counted = fd[m].norm() >= significant * global[m];
            eprintln!(
                "ω {omega:.2} μ {d:5.1}° ω_e {omega_e:.3} {}: time {:.4e} frequency {:.4e} ∠Δ {:+.3} rad, difference {:.2} %{}",
                names[m],
                td[m].norm(),
                fd[m].norm(),
                (td[m] / fd[m]).arg(),
                100.0 * rel,
                if counted { "" } else { " (small, not counted)" }
            );
            if counted {
                worst[m] = worst[m].max(rel);
            }
        }
    }
    worst
}

/// THE LINEAR CONSISTENCY TEST at zero speed: five frequencies (the roll resonance
/// 2π/19 s, heave and pitch resonance near 0.7 rad/s, the seed sea's peak near
/// 0.9 rad/s) and three headings; heave, roll and pitch within 3 % wherever they are at
/// least 10 % of their largest value. Measured worst: heave 2.4 % (ω 1 rad/s, beam
/// seas, where the ship drifts at 3 cm/s), roll 1.3 %, pitch 1.5 %. Before the
/// linearisation about the window's mean state it was roll 3.3 % low at resonance (the
/// terms linear in the motion times the drift were missing from the reference), and with the strip theory's 15° heading grid heave and pitch
/// 5–10 % off in oblique short waves (the linear interpolation in heading of the
/// excitation, in both domains, while the ship turns off the grid's headings).
#[test]
fn val_zero_speed_regular_waves_match_the_frequency_domain() {
    let dir = tempfile::tempdir().unwrap();
    let p = prepared(dir.path(), 0.0);
    let omegas = [std::f64::consts::TAU / 19.0, 0.5, 0.7, 0.85, 1.0];
    let worst = compare(&p, &omegas, &[45.0, 90.0, 150.0], 0.1);
    eprintln!(
        "zero speed, worst: heave {:.2} %, roll {:.2} %, pitch {:.2} %",
        100.0 * worst[0],
        100.0 * worst[1],
        100.0 * worst[2]
    );
    for (m, w) in worst.iter().enumerate() {
        assert!(*w < 0.03, "DOF {m}: {:.2} %", 100.0 * w);
    }
}

/// The same check at 16.5 kn in head (μ 180°) and following (μ 0°) seas, within 5 %
/// against the frequency-domain solution at the encounter frequency.
#[test]
fn val_forward_speed_head_and_following_seas_match_the_frequency_domain() {
    let dir = tempfile::tempdir().unwrap();
    let p = prepared(dir.path(), 16.5);
    let head = compare(&p, &[0.4, 0.55, 0.7], &[180.0], 0.1);
    let following = compare(&p, &[0.35, 0.45, 0.55], &[0.0], 0.1);
    eprintln!(
        "16.5 kn, worst: head heave {:.2} % pitch {:.2} %; following heave {:.2} % pitch {:.2} %",
        100.0 * head[0],
        100.0 * head[2],
        100.0 * following[0],
        100.0 * following[2]
    );
    for w in [head[0], head[2], following[0], following[2]] {
        assert!(w < 0.05, "{:.2} %", 100.0 * w);
    }
}

/// The same seed gives a bit-identical time series; another seed gives another one.
#[test]
fn inv_same_seed_same_series_other_seed_differs() {
    let dir = tempfile::tempdir().unwrap();
    let p = prepare_inline(
        dir.path(),
        "duration_s = 60.0\n[manoeuvre]\ntype = \"free\"\n\
         [waves]\nspectrum = \"jonswap\"\nhs_m = 4.8\nt1_s = 5.9\ndirection_deg = 60.0\nseed = 7\n",
    );
    let a = p.run_to_end();
    let b = p.run_to_end();
    assert_eq!(a.recording, b.recording, "same seed, same series");
    assert_eq!(a.recording.len(), 121);
    // Seed 8 of the same sea, through the run's own model.
    let setup = p.seaway.as_ref().unwrap();
    let rollrisk::config::sea::SeaState::Irregular { .. } = &p.config.seaway.as_ref().unwrap().sea
    else {
        panic!("irregular sea expected");
    };
    let g = p.ship.forces.hydrostatic.g_m_s2();
    let other = p
        .config
        .seaway
        .as_ref()
        .unwrap()
        .sea
        .components_with_seed(8, g)
        .unwrap();
    assert_ne!(other.phase_rad, setup.waves.phase_rad);
    let mut sim = Simulator {
        mass: p.simulator.mass.clone(),
        forces: ShipForces::in_waves(
            p.ship.forces.clone(),
            setup.model.start_run(&other, p.config.dt_s).unwrap(),
            &p.simulator.mass.added,
        ),
        rk4: p.simulator.rk4,
        capsize_roll_rad: p.config.capsize_roll_rad,
    };
    let mut heave = Vec::new();
    let mut c = controller(&p);
    sim.run(
        p.ship.initial_state(0.0, 0.0, 0.0),
        60.0,
        &mut c,
        |_, s, _| heave.push(s.eta[2]),
    );
    let base: Vec<f64> = a.recording.eta_column(2);
    let differs = heave
        .iter()
        .step_by(10)
        .zip(&base)
        .filter(|(x, y)| (*x - *y).abs() > 1e-3)
        .count();
    assert!(
        differs > 50,
        "another seed must give another series ({differs} of 121 samples differ)"
    );
}

/// A steep resonant beam sea (H 20 m, T 19 s = the roll period) rolls the RoPax past
/// the run's capsize angle: the run ends cleanly with the flag and the time, the summary
/// says so. The angle is set to 30° here: the RoPax's GZ hardens up to 40° (GZ/φ grows),
/// and with the seed's equations of motion its largest roll in this sea is 34°
/// (44° at H 28 m, T 18 s), short of the default 50°.
#[test]
fn inv_capsize_ends_the_run_with_flag_and_time() {
    let dir = tempfile::tempdir().unwrap();
    let p = prepare_inline(
        dir.path(),
        "duration_s = 600.0\nwave_ramp_s = 40.0\ncapsize_roll_deg = 30.0\n\
         [manoeuvre]\ntype = \"free\"\n\
         [waves]\nspectrum = \"regular\"\nheight_m = 20.0\nperiod_s = 19.0\ndirection_deg = 90.0\n",
    );
    let o = p.run_to_end();
    match o.end {
        RunEnd::Capsized { t_s } => {
            assert!(t_s > 0.0 && t_s < 600.0, "{t_s}");
            assert_eq!(o.summary.end_time_s, t_s);
            assert_eq!(o.summary.end, "capsized");
            eprintln!("{}: at {t_s} s", o.summary.end);
        }
        RunEnd::Completed | RunEnd::Interrupted { .. } | RunEnd::Diverged { .. } => {
            panic!("expected a capsize, roll max {:?}", o.summary.roll)
        }
    }
    // The command writes the capsized run like any other, and the same run.
    let out = dir.path().join("out");
    let written = assert_cmd::cargo::cargo_bin_cmd!("rollrisk")
        .arg("simulate")
        .arg(&p.config.path)
        .arg("--out")
        .arg(&out)
        .arg("--quiet")
        .output()
        .unwrap();
    assert!(
        written.status.success(),
        "{}",
        String::from_utf8_lossy(&written.stderr)
    );
    assert!(out.join("timeseries.parquet").is_file());
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["end"], o.summary.end.as_str());
    let end_time_s = summary["end_time_s"].as_f64().unwrap();
    assert!(
        (end_time_s - o.summary.end_time_s).abs() < 1e-9,
        "{end_time_s}"
    );
}

/// THE SEED CASE (`configs/seed_turning_circle.toml`, the paper's model test at full
/// scale): the roll resonates in the stern-quartering part of the turn — its peak roll
/// between 8° and 25° and its roll period within 15 % of 19 s — and the steady heel is
/// outward (to port in a starboard turn).
/// The seed case with the convolution memory, run once for the tests that read it.
fn seed_case() -> &'static Outcome {
    static SEED: std::sync::OnceLock<Outcome> = std::sync::OnceLock::new();
    SEED.get_or_init(|| crate::common::run_config("configs/seed_turning_circle.toml").1)
}

#[test]
fn val_seed_turning_circle_rolls_in_stern_quartering_seas() {
    let o = seed_case();
    assert_eq!(o.end, RunEnd::Completed);
    let s = &o.summary;
    let sq = s
        .roll_by_heading
        .iter()
        .find(|r| r.sector == "stern_quartering")
        .expect("sector");
    let peak = sq.max_abs_roll_deg.unwrap();
    let period = sq.roll_period_s.unwrap();
    let heel = s.turning.as_ref().unwrap().steady_heel_deg;
    eprintln!(
        "stern quartering: {:.0} s, peak roll {peak:.1}°, period {period:.1} s over {} cycles; steady heel {heel:.1}°; whole run max |roll| {:.1}°",
        sq.time_s,
        sq.roll_cycles,
        s.roll.as_ref().unwrap().max_abs_deg
    );
    assert!((8.0..=25.0).contains(&peak), "{peak}");
    assert!((period / 19.0 - 1.0).abs() < 0.15, "{period}");
    assert!(heel < 0.0, "outward heel to port: {heel}");
}

/// The mass matrix in waves: a∞ replaces the radiating DOFs' constants, surge keeps its
/// own, and I_x + a₄₄(ω_φ) is the total roll inertia of the 19 s roll period.
#[test]
fn inv_seaway_mass_matrix_keeps_the_roll_period() {
    let ship = crate::common::ropax();
    let mut a_inf = Matrix6::zeros();
    for (i, v) in [0.0, 9.0e6, 1.8e7, 2.5e8, 2.2e10, 1.7e10]
        .iter()
        .enumerate()
    {
        a_inf[(i, i)] = *v;
    }
    a_inf[(2, 4)] = 3.0e7;
    a_inf[(4, 2)] = 3.0e7;
    let a44_roll = 3.1e8;
    let m = ship.seaway_mass_matrix(&a_inf, a44_roll).unwrap();
    assert_eq!(m.added[(0, 0)], ship.mass_matrix.added[(0, 0)]);
    for i in 1..6 {
        assert_eq!(m.added[(i, i)], a_inf[(i, i)]);
    }
    assert_eq!(m.added[(2, 4)], 3.0e7);
    let total = m.inertia_kg_m2[(0, 0)] + a44_roll;
    assert!((total / ship.roll_inertia_total_kg_m2 - 1.0).abs() < 1e-12);
    // An a₄₄ beyond the total roll inertia leaves no positive I_x.
    assert!(
        ship.seaway_mass_matrix(&a_inf, 2.0 * ship.roll_inertia_total_kg_m2)
            .is_err()
    );
}

/// The roll records of two runs of `body` (a simulation file without its ship line), the
/// convolution memory and `memory_model = "state_space"`: (convolution, state space,
/// the state-space model's number of states).
fn roll_with_both_memories(body: &str) -> (Vec<f64>, Vec<f64>, usize) {
    let dir = tempfile::tempdir().expect("temp dir");
    let with_state_space: String = body
        .lines()
        .filter(|l| !l.starts_with("ship ="))
        .map(|l| {
            if l.starts_with("output_interval_s") {
                format!("{l}\nmemory_model = \"state_space\"\n")
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let p = prepare_inline(dir.path(), &with_state_space);
    let states = p
        .seaway
        .as_ref()
        .and_then(|s| s.model.state_space.as_ref())
        .expect("state-space memory")
        .n_states();
    let state_space = p.run_to_end();
    assert_eq!(state_space.end, RunEnd::Completed);
    let plain: String = body
        .lines()
        .filter(|l| !l.starts_with("ship ="))
        .map(|l| format!("{l}\n"))
        .collect();
    let convolution = &prepare_inline(dir.path(), &plain).run_to_end();
    let roll =
        |o: &Outcome| -> Vec<f64> { o.recording.eta.iter().map(|e| e[3].to_degrees()).collect() };
    (roll(convolution), roll(&state_space), states)
}

/// Standard deviation about the mean of `r`.
fn std_about_mean(r: &[f64]) -> f64 {
    let mean = r.iter().sum::<f64>() / r.len() as f64;
    (r.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / r.len() as f64).sqrt()
}

/// The largest pointwise difference of two records.
fn largest_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

/// The state-space radiation memory against the convolution (issue 6), on a straight
/// course where two runs can be compared sample by sample: the standard run's case
/// (`configs/bench_standard.toml`: course keeping at 16.5 kn in the seed sea, waves from
/// 45° off the stern) over 600 s — the significant roll amplitude 2σ_φ within 1 % of the
/// convolution's and the records within 0.5° of each other at every sample.
/// Not the seed turning circle any more: a turning ship in steep irregular seas amplifies
/// any small difference in its track (measured with the seed's equations of motion and
/// the speed governor: 7° apart before 500 s, 40° later, whole-run σ 5.947° vs 5.402°,
/// peaks 31.0° vs 24.5°), so there the comparison measures the separation of two tracks,
/// not the memory; before the seed's equations of motion the seed case's whole-run σ
/// agreed within 1 %, the bound this test held on it then.
#[test]
fn val_state_space_memory_matches_the_convolution() {
    let text = std::fs::read_to_string(crate::common::repo("configs/bench_standard.toml"))
        .expect("standard run");
    let body = text.replace("duration_s = 1800.0", "duration_s = 600.0");
    assert_ne!(body, text, "the standard run's duration line");
    let (a, b, states) = roll_with_both_memories(&body);
    assert_eq!(a.len(), b.len());
    let (sa, sb) = (2.0 * std_about_mean(&a), 2.0 * std_about_mean(&b));
    let worst = largest_difference(&a, &b);
    eprintln!(
        "course keeping, convolution vs state space ({states} states): 2σ {sa:.4}° vs {sb:.4}°, \
         max |Δφ| {worst:.4}°"
    );
    assert!(
        (sb / sa - 1.0).abs() < 0.01,
        "significant roll amplitude {sa}° vs {sb}°"
    );
    assert!(worst < 0.5, "max |Δφ| {worst}°");
}
