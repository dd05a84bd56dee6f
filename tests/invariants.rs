//! Physics invariants of the calm-water simulator.

use rollrisk::config::simulation::Manoeuvre;
use rollrisk::control::manoeuvre::ManoeuvreController;
use rollrisk::control::steering::SteeringGear;
use rollrisk::dynamics::mass_matrix::{EquationsOfMotion, MassMatrix, seed_coriolis_power_w};
use rollrisk::dynamics::simulate::{RunEnd, Simulator};
use rollrisk::hull::equilibrium::equilibrium;
use rollrisk::state::State;

use crate::common::{prepare_inline, ropax};

fn idle_controller() -> ManoeuvreController {
    let gear = SteeringGear {
        angle_rad: 0.0,
        max_angle_rad: 0.6,
        max_rate_rad_s: 0.04,
    };
    ManoeuvreController::new(Manoeuvre::Free, gear, 0.0, 0.0)
}

/// A ship released at rest at its computed floating position feels no net force:
/// gravity balances buoyancy and the centre of buoyancy is on the vertical through G.
/// Any drift would come from an equilibrium that is not one of the simulated force
/// model (or from the integrator), so over 600 s the heave must stay within 1 cm and
/// roll and pitch within 0.01°.
#[test]
fn inv_equilibrium_at_rest_does_not_drift() {
    let dir = tempfile::tempdir().unwrap();
    let p = prepare_inline(
        dir.path(),
        "duration_s = 600.0\n[manoeuvre]\ntype = \"free\"\n",
    );
    let start = p.ship.initial_state(0.0, 0.0, 0.0);
    let (mut dz, mut droll, mut dpitch) = (0.0f64, 0.0f64, 0.0f64);
    let mut controller = idle_controller();
    let end = p
        .simulator
        .clone()
        .run(start, 600.0, &mut controller, |_, s, _| {
            dz = dz.max((s.eta[2] - start.eta[2]).abs());
            droll = droll.max(s.eta[3].abs());
            dpitch = dpitch.max((s.eta[4] - start.eta[4]).abs());
        });
    assert_eq!(end, RunEnd::Completed);
    assert!(dz < 0.01, "heave drift {dz} m");
    assert!(
        droll.to_degrees() < 0.01,
        "roll drift {}°",
        droll.to_degrees()
    );
    assert!(
        dpitch.to_degrees() < 0.01,
        "pitch drift {}°",
        dpitch.to_degrees()
    );
    eprintln!(
        "equilibrium drift over 600 s: heave {dz:.3e} m, roll {:.3e}°, pitch {:.3e}°",
        droll.to_degrees(),
        dpitch.to_degrees()
    );
}

/// The floating position that the time-domain force model finds (Newton on its own
/// forces) is the one the hydrostatics module finds by a different route (B on the
/// vertical through G, integrating buoyancy in hull axes): same draught and trim.
#[test]
fn inv_force_model_equilibrium_matches_hydrostatic_equilibrium() {
    let ship = ropax();
    let x_ref = 0.5 * ship.lpp_m;
    let pos = equilibrium(
        &ship.hull,
        ship.volume_m3,
        ship.lcg_m,
        0.0,
        ship.kg_m,
        x_ref,
    )
    .unwrap();
    let eq = ship.equilibrium;
    // Depth of the keel point at x_ref, measured along the hull's z axis.
    let (s, c) = eq.pitch_rad.sin_cos();
    let depth = eq.z_g_m - s * (x_ref - ship.lcg_m) + c * ship.kg_m;
    let draught = depth / c;
    assert!(
        (draught - pos.draught_m).abs() < 1e-6,
        "{draught} vs {}",
        pos.draught_m
    );
    assert!(
        (eq.pitch_rad - pos.trim_rad).abs() < 1e-8,
        "{} vs {}",
        eq.pitch_rad,
        pos.trim_rad
    );
}

/// Mechanical energy E = ½ νᵀ M ν + U(η), with U the potential of gravity and of the
/// hydrostatic pressure field on the wetted hull. Without damping, propulsion or
/// manoeuvring forces and with the full added-mass Coriolis terms the system is
/// conservative: those terms do no work and the sectional buoyancy is the exact
/// gradient of U. So a free roll–heave–pitch motion must keep E constant to the
/// accuracy of RK4: within 0.1 % of the initial excursion energy over 100 roll periods.
/// With the seed's equations (the default) E changes by the work W of the seed's
/// added-mass centripetal terms, νᵀ F_C = (a₂₂ − a₁₁) u v r + w (a₁₁ p v − a₂₂ q u)
/// (docs/CONVENTIONS.md §Equations of motion): E − W must stay constant to the same
/// accuracy (W by the trapezoid rule over the accepted steps).
#[test]
fn inv_energy_conserved_without_damping() {
    let ship = ropax();
    for equations in [
        EquationsOfMotion::FullAddedMassCoriolis,
        EquationsOfMotion::Seed,
    ] {
        let mass = ship.mass_matrix.clone().with_equations(equations);
        let mut sim = Simulator {
            mass: mass.clone(),
            forces: ship.forces.hydrostatic_only(),
            rk4: rollrisk::dynamics::rk4::Rk4::new(0.05, std::path::Path::new("test")).unwrap(),
            capsize_roll_rad: 1.2,
        };
        let rest = ship.initial_state(0.0, 0.0, 0.0);
        let energy = |s: &State| {
            mass.kinetic_energy_j(&s.nu) + ship.forces.hydrostatic.potential_energy_j(s)
        };
        let seed_power = |s: &State| match equations {
            EquationsOfMotion::Seed => seed_coriolis_power_w(&mass.added, &s.nu),
            EquationsOfMotion::FullAddedMassCoriolis => 0.0,
        };
        let e_rest = energy(&rest);
        let mut start = ship.initial_state(0.0, 0.0, 12f64.to_radians());
        start.eta[2] += 0.3;
        start.eta[4] += 0.3f64.to_radians();
        let e0 = energy(&start) - e_rest;
        let (mut worst, mut work, mut work_max) = (0.0f64, 0.0f64, 0.0f64);
        let (mut t_prev, mut p_prev) = (0.0, seed_power(&start));
        let duration = 100.0 * 19.0;
        let mut controller = idle_controller();
        let end = sim.run(start, duration, &mut controller, |t, s, _| {
            let p = seed_power(s);
            work += 0.5 * (p + p_prev) * (t - t_prev);
            (t_prev, p_prev) = (t, p);
            work_max = work_max.max(work.abs() / e0);
            worst = worst.max(((energy(s) - e_rest - work) - e0).abs() / e0);
        });
        assert_eq!(end, RunEnd::Completed);
        eprintln!(
            "energy ({equations:?}): excursion {e0:.4e} J, worst relative change of E − W {worst:.3e}, \
             largest |W| {work_max:.3e} of it over {duration} s"
        );
        assert!(worst < 1e-3, "{equations:?}: E − W changed by {worst}");
    }
}

/// The seed's equations conserve the kinetic energy exactly when a₁₁ = a₂₂ and the
/// motion stays in the horizontal plane: the RoPax's added masses with a₁₁ set to a₂₂
/// and only a₂₆ off the diagonal (so sway and yaw do not drive roll), hydrostatics only, released at
/// u = 6 m/s, v = 1 m/s, r = 0.02 rad/s. The velocity turns at the rate r without
/// changing ½ νᵀ M ν (to 1e-9 over 600 s), and the motion stays plane (to the drift of the equilibrium itself). With the RoPax's
/// own a₁₁ ≠ a₂₂ the kinetic energy changes, by the work of (a₂₂ − a₁₁) u v r.
#[test]
fn inv_seed_equations_conserve_plane_kinetic_energy_for_equal_added_masses() {
    let ship = ropax();
    let base = &ship.mass_matrix;
    // Only the diagonal and the sway–yaw coupling a₂₆ (no a₂₄, a₄₆, a₃₅), so that sway
    // and yaw do not drive roll, heave or pitch.
    let mut plane = nalgebra::Matrix6::from_diagonal(&base.added.diagonal());
    plane[(1, 5)] = base.added[(1, 5)];
    plane[(5, 1)] = base.added[(5, 1)];
    let mut equal = plane;
    equal[(0, 0)] = equal[(1, 1)];
    for (added, conserved) in [(equal, true), (plane, false)] {
        let mass = MassMatrix::new(base.mass_kg, base.inertia_kg_m2, added).unwrap();
        assert_eq!(mass.equations, EquationsOfMotion::Seed);
        let mut sim = Simulator {
            mass: mass.clone(),
            forces: ship.forces.hydrostatic_only(),
            rk4: rollrisk::dynamics::rk4::Rk4::new(0.05, std::path::Path::new("test")).unwrap(),
            capsize_roll_rad: 1.2,
        };
        let mut start = ship.initial_state(6.0, 0.0, 0.0);
        start.nu[1] = 1.0;
        start.nu[5] = 0.02;
        let t0 = mass.kinetic_energy_j(&start.nu);
        let (mut worst, mut off_plane, mut work) = (0.0f64, 0.0f64, 0.0f64);
        let (mut t_prev, mut p_prev) = (0.0, seed_coriolis_power_w(&added, &start.nu));
        let mut controller = idle_controller();
        let end = sim.run(start, 600.0, &mut controller, |t, s, _| {
            let p = seed_coriolis_power_w(&added, &s.nu);
            work += 0.5 * (p + p_prev) * (t - t_prev);
            (t_prev, p_prev) = (t, p);
            let change = mass.kinetic_energy_j(&s.nu) - t0;
            worst = worst.max(if conserved { change } else { change - work }.abs() / t0);
            off_plane = off_plane.max(s.nu[2].abs() + s.nu[3].abs() + s.nu[4].abs());
        });
        assert_eq!(end, RunEnd::Completed);
        eprintln!(
            "plane motion, a11 = a22: {conserved}: worst relative change {worst:.3e}, \
             |W|/T0 at the end {:.3e}, off-plane |w| + |p| + |q| {off_plane:.3e}",
            work.abs() / t0
        );
        assert!(off_plane < 1e-4, "the motion left the plane: {off_plane}");
        if conserved {
            assert!(worst < 1e-9, "kinetic energy changed by {worst}");
            assert!(
                work.abs() < 1e-12 * t0,
                "the seed's power is not zero: {work}"
            );
        } else {
            assert!(worst < 1e-6, "T − W changed by {worst}");
            assert!(work.abs() > 1e-3 * t0, "a11 ≠ a22 must do work: {work}");
        }
    }
}

/// With the configured damping (roll, heave, pitch) and no propulsion, rudder or
/// forward speed, the only non-conservative forces are dissipative: the mechanical
/// energy must never increase (beyond the integrator's round-off-level error).
#[test]
fn inv_energy_never_increases_with_damping_only() {
    let ship = ropax();
    let mut forces = ship.forces.hydrostatic_only();
    forces.damping = ship.forces.damping;
    let mut sim = Simulator {
        mass: ship.mass_matrix.clone(),
        forces,
        rk4: rollrisk::dynamics::rk4::Rk4::new(0.05, std::path::Path::new("test")).unwrap(),
        capsize_roll_rad: 1.2,
    };
    let energy = |s: &State| {
        ship.mass_matrix.kinetic_energy_j(&s.nu) + ship.forces.hydrostatic.potential_energy_j(s)
    };
    let mut start = ship.initial_state(0.0, 0.0, 15f64.to_radians());
    start.eta[2] += 0.5;
    let e0 = energy(&start);
    let e_rest = energy(&ship.initial_state(0.0, 0.0, 0.0));
    let mut previous = e0;
    let mut rises = 0.0f64;
    let mut controller = idle_controller();
    sim.run(start, 600.0, &mut controller, |_, s, _| {
        let e = energy(s);
        rises = rises.max((e - previous) / (e0 - e_rest));
        previous = e;
    });
    assert!(
        rises < 1e-9,
        "energy rose by {rises} of the excursion in one step"
    );
    assert!(
        previous - e_rest < 0.01 * (e0 - e_rest),
        "damping removed too little energy"
    );
}
