//! Surge radiation of imported data: when the data give a₁₁(ω), b₁₁(ω) and the surge
//! couplings (WAMIT-format sets such as the Capytaine box barge of
//! `tests/data/capytaine_box`), surge radiates like the other DOFs: a∞ of surge and its
//! couplings (a₁₅ …, moved to the CG by the importer) sit in the mass matrix and the
//! kernels k₁ⱼ, kᵢ₁ in the memory. The built-in strip theory has no surge radiation and
//! keeps the constant estimate a₁₁.

use std::path::{Path, PathBuf};

use std::sync::Arc;

use nalgebra::Matrix6;
use rollrisk::config::ship::ShipConfig;
use rollrisk::dynamics::mass_matrix::MassMatrix;
use rollrisk::forces::seaway::{ShipForces, seakeeping_kernels};
use rollrisk::hydro::coefficients::HydroData;
use rollrisk::hydro::rao::{ExcitationPart, excitation_at, motion_rao};
use rollrisk::hydro::source::{FloatingBody, hydro_data};
use rollrisk::ship::Ship;
use rollrisk::simulation::Simulation;
use rustfft::num_complex::Complex64;

use crate::mirror_symmetry::{strip_box, wamit_box};

/// Head seas, ω = 1.2 rad/s (λ = 43 m), 0.1 m height, zero speed, free.
const OMEGA_RAD_S: f64 = 1.2;
const DURATION_S: f64 = 300.0;
const WINDOW_S: f64 = 100.0;

fn head_sea_run(ship: &Path) -> PathBuf {
    let path = ship.with_file_name("head.toml");
    std::fs::write(
        &path,
        format!(
            "ship = \"{}\"\nduration_s = {DURATION_S}\ndt_s = 0.05\noutput_interval_s = 0.25\n\
             wave_ramp_s = 30.0\n[manoeuvre]\ntype = \"free\"\n\
             [waves]\nspectrum = \"regular\"\nheight_m = 0.1\nperiod_s = {}\n\
             direction_deg = 180.0\n",
            ship.display(),
            std::f64::consts::TAU / OMEGA_RAD_S
        ),
    )
    .unwrap();
    path
}

fn data_of(ship_path: &Path) -> (Ship, HydroData) {
    let cfg = ShipConfig::from_file(ship_path).unwrap();
    let ship = Ship::from_config(&cfg).unwrap();
    let data = hydro_data(&cfg, &FloatingBody::from(&ship), 0.0).unwrap();
    (ship, data)
}

fn kernels_of(p: &Simulation) -> &rollrisk::hydro::retardation::RetardationKernels {
    p.seaway.as_ref().unwrap().model.kernels.as_deref().unwrap()
}

/// The box barge's mass matrix in waves holds the imported a∞ of surge and its
/// couplings (symmetrised, as the mass matrix is), not the estimate
/// a₁₁ = 2.7ρ∇^{5/3}/L², and the memory keeps the surge kernels.
#[test]
fn val_wamit_box_mass_matrix_holds_the_imported_surge_added_mass() {
    let dir = tempfile::tempdir().unwrap();
    let ship_path = wamit_box(dir.path());
    let (ship, data) = data_of(&ship_path);
    let a_inf = data.radiation.added_mass_inf.unwrap();
    let a_inf = (a_inf + a_inf.transpose()) * 0.5;
    let p = Simulation::from_file(&head_sea_run(&ship_path)).unwrap();
    let added = p.simulator.mass.added;
    let scale = a_inf[(0, 0)];
    // The data differ from the estimate a₁₁ = 2.7ρ∇^{5/3}/L² (the ship's own mass matrix
    // now carries the data's a∞ too, so the estimate is formed here), and have a
    // surge–pitch coupling.
    let estimate = 2.7 * 1025.0 * ship.volume_m3.powf(5.0 / 3.0) / ship.lpp_m.powi(2);
    assert!(
        (estimate - scale).abs() > 0.1 * scale,
        "{estimate} vs {scale}"
    );
    assert!((ship.mass_matrix.added[(0, 0)] - scale).abs() <= 1e-9 * scale);
    assert!(a_inf[(0, 4)].abs() > 0.01 * scale);
    for j in 0..6 {
        for (a, b) in [(0, j), (j, 0)] {
            assert!(
                (added[(a, b)] - a_inf[(a, b)]).abs() <= 1e-12 * scale,
                "a{}{}: mass matrix {} vs data {}",
                a + 1,
                b + 1,
                added[(a, b)],
                a_inf[(a, b)]
            );
        }
    }
    let k = kernels_of(&p);
    for (i, j) in [(0, 0), (0, 4), (4, 0)] {
        assert!(
            k.entry(i, j).iter().any(|v| *v != 0.0),
            "k{}{} dropped",
            i + 1,
            j + 1
        );
    }
}

/// The built-in strip theory gives no surge radiation: a₁₁ stays the constant estimate,
/// the surge kernels are zero.
#[test]
fn inv_strip_surge_keeps_the_constant_estimate() {
    let dir = tempfile::tempdir().unwrap();
    let ship_path = strip_box(dir.path());
    let (ship, _) = data_of(&ship_path);
    let p = Simulation::from_file(&head_sea_run(&ship_path)).unwrap();
    for j in 0..6 {
        assert_eq!(
            p.simulator.mass.added[(0, j)],
            ship.mass_matrix.added[(0, j)],
            "a1{}",
            j + 1
        );
    }
    let k = kernels_of(&p);
    for j in 0..6 {
        assert!(k.entry(0, j).iter().all(|v| *v == 0.0));
        assert!(k.entry(j, 0).iter().all(|v| *v == 0.0));
    }
}

/// `p` with surge taken out of the radiation as before imported surge radiation was
/// used: a₁₁ and the surge couplings of the mass matrix back to the constant estimates
/// of `ship`, the surge kernels zero.
fn without_surge_radiation(p: &Simulation, ship: &Ship) -> Simulation {
    let mut q = p.clone();
    let mut added = p.simulator.mass.added;
    for j in 0..6 {
        added[(0, j)] = ship.mass_matrix.added[(0, j)];
        added[(j, 0)] = ship.mass_matrix.added[(j, 0)];
    }
    let m = &p.simulator.mass;
    q.simulator.mass = MassMatrix::new(m.mass_kg, m.inertia_kg_m2, added).unwrap();
    let setup = q.seaway.as_mut().unwrap();
    setup.model.kernels = Some(Arc::new(seakeeping_kernels(kernels_of(p))));
    setup.model.state_space = None;
    let sea = setup.model.start_run(&setup.waves, p.config.dt_s).unwrap();
    q.simulator.forces = ShipForces::in_waves(p.ship.forces.clone(), sea, &added);
    q
}

/// Surge and pitch phasors of a head-sea run (earth X and pitch angle: small motions,
/// so body and earth axes agree to first order), with the phases referred to the wave at
/// the mean X over the fit window: the free ship drifts, and in head seas (travel
/// direction 180°) the wave at the CG is ζ = a cos(ωt + kX).
fn surge_and_pitch(p: &Simulation) -> [Complex64; 2] {
    let outcome = p.run_to_end();
    let rec = &outcome.recording;
    let t_end = rec.t_s[rec.t_s.len() - 1];
    let window: Vec<f64> = (0..rec.t_s.len())
        .filter(|&i| rec.t_s[i] >= t_end - WINDOW_S)
        .map(|i| rec.eta[i][0])
        .collect();
    let x_mean_m = window.iter().sum::<f64>() / window.len() as f64;
    let k = OMEGA_RAD_S * OMEGA_RAD_S / 9.81;
    let back = Complex64::from_polar(1.0, -k * x_mean_m);
    let series = |d: usize| rec.eta.iter().map(|e| e[d]).collect::<Vec<_>>();
    [0, 4].map(|d| crate::common::harmonic(&rec.t_s, &series(d), OMEGA_RAD_S, WINDOW_S) * back)
}

/// The box barge in regular head seas at zero speed, time domain against the frequency
/// domain [−ω²(M + a(ω)) + iω b(ω) + C] ξ = X(ω, 180°) of the same coefficients: the
/// simulator's rigid-body mass, the a(ω), b(ω) of its kernels (the fixture's band is too
/// short for the kernels to give the data's a(ω) back, `val_capytaine_box_kernel_round_trip`),
/// the data's hydrostatic stiffness and excitation, ξ per 0.05 m amplitude.
///
/// - Surge: within 3 % (amplitude and phase). With the estimated constant a₁₁ and no
///   surge memory it was 16 % low.
/// - Pitch: the time domain's pitch sits 6–8 % below this frequency domain with or
///   without surge radiation (its own non-linear Froude–Krylov and hydrostatic pitch
///   moments, not this item), so the check is on what surge radiation does to pitch:
///   the ratio of the pitch with and without the surge row and column (a₁₅, b₁₅ …),
///   0.87 (−13 %) in the frequency domain, is matched by the time domain within 3 %
///   (2.1 % measured; without surge radiation the ratio is 1).
#[test]
fn val_wamit_box_head_sea_surge_and_pitch_match_the_frequency_domain() {
    let dir = tempfile::tempdir().unwrap();
    let ship_path = wamit_box(dir.path());
    let (ship, data) = data_of(&ship_path);
    let p = Simulation::from_file(&head_sea_run(&ship_path)).unwrap();
    let rb: Matrix6<f64> = p.simulator.mass.total - p.simulator.mass.added;
    let c = data.hydrostatic_stiffness.unwrap();
    let exc = data.excitation.as_ref().unwrap().around_the_circle();
    let x = excitation_at(
        &exc,
        ExcitationPart::Total,
        OMEGA_RAD_S,
        std::f64::consts::PI,
    )
    .unwrap();
    let rebuilt = kernels_of(&p).reconstruct(&[OMEGA_RAD_S]);
    let (a, b) = (rebuilt.added_mass[0], rebuilt.damping[0]);
    let (mut a0, mut b0) = (a, b);
    for j in 0..6 {
        for (r, s) in [(0, j), (j, 0)] {
            a0[(r, s)] = ship.mass_matrix.added[(r, s)];
            b0[(r, s)] = 0.0;
        }
    }
    let amplitude_m = 0.05;
    let fd = motion_rao(&rb, &a, &b, &c, &x, OMEGA_RAD_S)
        .unwrap()
        .map(|v| v * amplitude_m);
    let fd0 = motion_rao(&rb, &a0, &b0, &c, &x, OMEGA_RAD_S)
        .unwrap()
        .map(|v| v * amplitude_m);
    let [surge, pitch] = surge_and_pitch(&p);
    let [surge0, pitch0] = surge_and_pitch(&without_surge_radiation(&p, &ship));
    eprintln!(
        "surge: time domain {surge:.5e} (without surge radiation {surge0:.5e}), frequency domain {:.5e} ({:.5e})",
        fd[0], fd0[0]
    );
    eprintln!(
        "pitch: time domain {pitch:.5e} (without surge radiation {pitch0:.5e}), frequency domain {:.5e} ({:.5e})",
        fd[4], fd0[4]
    );
    assert!(
        (surge - fd[0]).norm() <= 0.03 * fd[0].norm(),
        "surge: time domain {surge} vs frequency domain {}",
        fd[0]
    );
    let (td_ratio, fd_ratio) = (pitch / pitch0, fd[4] / fd0[4]);
    assert!(
        (td_ratio - fd_ratio).norm() <= 0.03 * fd_ratio.norm(),
        "pitch with/without surge radiation: time domain {td_ratio}, frequency domain {fd_ratio}"
    );
}
