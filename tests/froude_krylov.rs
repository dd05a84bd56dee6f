//! The non-linear hydrostatic + Froude–Krylov force: the sectional (default) path
//! against the panel (reference) path and against the calm-water hydrostatics.

use rollrisk::forces::Force6;
use rollrisk::forces::froude_krylov::panel::{PanelFroudeKrylov, PanelOptions, QuadratureRule};
use rollrisk::forces::froude_krylov::sectional::SectionalFroudeKrylov;
use rollrisk::forces::froude_krylov::{WaveForce, WettedHull};
use rollrisk::ship::Ship;
use rollrisk::state::State;
use rollrisk::units::KNOT_M_S;
use rollrisk::waves::realisation::{RealisationOptions, WaveComponents};
use rollrisk::waves::spectrum::Spectrum;

use crate::common::ropax;

/// The seed's sea state: JONSWAP Hs 4.8 m, T1 5.9 s, γ 3.3, 150 components over the
/// spectrum's energy band, travelling to `direction_rad`.
fn seed_sea(direction_rad: f64, seed: u64, g: f64) -> WaveComponents {
    let spectrum = Spectrum::jonswap(4.8, 5.9, 3.3).unwrap();
    WaveComponents::irregular(
        &spectrum,
        &RealisationOptions::default(),
        direction_rad,
        seed,
        g,
    )
    .unwrap()
}

/// The prescribed motion of the acceptance test: 16.5 kn on a straight course due north
/// (ψ = 0) with the waves travelling to β = μ, heave 0.5 m at 9 s, roll 10° at the
/// natural roll period 19 s, pitch 1° at 7.5 s, about the calm-water equilibrium.
fn prescribed(ship: &Ship, t_s: f64) -> State {
    let tau = std::f64::consts::TAU;
    let mut s = ship.initial_state(16.5 * KNOT_M_S, 0.0, 0.0);
    s.eta[0] = s.nu[0] * t_s;
    s.eta[2] += 0.5 * (tau * t_s / 9.0).sin();
    s.eta[3] = 10f64.to_radians() * (tau * t_s / 19.0 + 0.4).sin();
    s.eta[4] += 1f64.to_radians() * (tau * t_s / 7.5 + 1.1).sin();
    s
}

fn dofs(f: &Force6) -> [f64; 6] {
    f.to_vector().into()
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

fn models(ship: &Ship) -> (WettedHull, SectionalFroudeKrylov) {
    let hull = ship.wetted_hull().unwrap();
    let sectional = SectionalFroudeKrylov::new(&hull);
    (hull, sectional)
}

/// The builds of the sectional path's hot loop (`rollrisk::trig`): the reference (the
/// platform's `sin_cos` of every station's phases), the portable one (polynomial
/// sin/cos, plain multiply-adds, phasors walked along the stations) and, where the CPU
/// has them, AVX2 + FMA (fused) give the same force within 1e-12 of its scale, in the
/// seed's sea with the ship moving and turned, over 1000 s; each is reproducible bit
/// for bit.
#[test]
fn inv_sectional_phase_walk_matches_direct_phases() {
    use rollrisk::trig::Simd;
    let ship = ropax();
    let (_, sectional) = models(&ship);
    let reference = sectional.clone().with_simd(Simd::Reference);
    let portable = sectional.clone().with_simd(Simd::Portable);
    let best = sectional.with_simd(Simd::detect());
    let sea = seed_sea(35f64.to_radians(), 3, ship.forces.hydrostatic.g_m_s2());
    let run = best.prepare_waves(&sea).unwrap();
    let weight = ship.forces.hydrostatic.weight_n();
    let mut worst = 0.0f64;
    for i in 0..40 {
        let t = 25.3 * f64::from(i);
        let mut s = prescribed(&ship, t);
        s.eta[5] = 0.02 * f64::from(i);
        let r = dofs(&reference.force(&s, &run, t));
        for model in [&portable, &best] {
            let f = dofs(&model.force(&s, &run, t));
            for m in 0..6 {
                let scale = if m < 3 { weight } else { weight * ship.lpp_m };
                let d = (f[m] - r[m]).abs() / scale;
                worst = worst.max(d);
                assert!(
                    d <= 1e-12,
                    "t {t} DOF {m}: {} vs {} (reference)",
                    f[m],
                    r[m]
                );
            }
            assert_eq!(dofs(&model.force(&s, &run, t)), f);
        }
    }
    eprintln!("worst difference from the reference path: {worst:.2e} of the scale");
}

/// The heading nodes of a run's tables are filled when a force evaluation first needs
/// them: the force at a state must not depend on which nodes earlier evaluations
/// filled, nor in what order. One run's tables are filled sweeping the heading up,
/// another's sweeping it down, a third's only at the state asked: the forces are equal
/// bit for bit.
#[test]
fn inv_sectional_forces_do_not_depend_on_the_order_tables_fill() {
    let ship = ropax();
    let (_, sectional) = models(&ship);
    let sea = seed_sea(35f64.to_radians(), 5, ship.forces.hydrostatic.g_m_s2());
    let headings: Vec<f64> = (0..48).map(|i| -3.0 + 0.13 * f64::from(i)).collect();
    let state_at = |yaw: f64| {
        let mut s = prescribed(&ship, 40.0);
        s.eta[5] = yaw;
        s
    };
    let (up, down) = (
        sectional.prepare_waves(&sea).unwrap(),
        sectional.prepare_waves(&sea).unwrap(),
    );
    let forces_up: Vec<[f64; 6]> = headings
        .iter()
        .map(|&y| dofs(&sectional.force(&state_at(y), &up, 40.0)))
        .collect();
    let mut forces_down: Vec<[f64; 6]> = headings
        .iter()
        .rev()
        .map(|&y| dofs(&sectional.force(&state_at(y), &down, 40.0)))
        .collect();
    forces_down.reverse();
    assert_eq!(forces_up, forces_down);
    for (i, &y) in headings.iter().enumerate().step_by(7) {
        let fresh = sectional.prepare_waves(&sea).unwrap();
        assert_eq!(
            dofs(&sectional.force(&state_at(y), &fresh, 40.0)),
            forces_up[i]
        );
    }
    // The sweep crosses the nodes: the forces change with the heading.
    assert!(forces_up.windows(2).all(|w| w[0] != w[1]));
}

/// In calm water the sectional path is the calm-water hydrostatics: the same sections,
/// the same trapezoidal rule, the same clipped polygons (a different clipping routine),
/// so they agree to round-off, here in six states from upright to 40° heel with trim
/// and deck immersion.
#[test]
fn inv_sectional_calm_water_is_the_hydrostatic_force() {
    let ship = ropax();
    let (_, sectional) = models(&ship);
    let calm = WaveComponents::calm();
    let run = sectional.prepare_waves(&calm).unwrap();
    let weight = ship.forces.hydrostatic.weight_n();
    for (dz, roll_deg, dpitch_deg) in [
        (0.0, 0.0, 0.0),
        (0.4, 5.0, 0.5),
        (-0.6, -12.0, -1.0),
        (1.0, 25.0, 0.3),
        (0.0, 40.0, 0.0),
        (2.0, -35.0, 2.0),
    ] {
        let mut s = ship.initial_state(0.0, 0.7, f64::to_radians(roll_deg));
        s.eta[2] += dz;
        s.eta[4] += f64::to_radians(dpitch_deg);
        let a = sectional.force(&s, &run, 12.0);
        let b = ship.forces.hydrostatic.force(s.eta[2], s.eta[3], s.eta[4]);
        let df = (a.force_n - b.force_n).norm();
        let dm = (a.moment_n_m - b.moment_n_m).norm();
        assert!(df < 1e-11 * weight, "{dz} {roll_deg}: ΔF {df} N");
        assert!(
            dm < 1e-11 * weight * ship.lpp_m,
            "{dz} {roll_deg}: ΔM {dm} N·m"
        );
    }
}

/// Linear consistency: in a regular wave of 0.1 m height, the RoPax fixed at its
/// calm-water position at zero speed, the dynamic part of each path's force (the force
/// minus the calm-water one), as a phasor relative to the elevation at the CG, against
/// the strip-theory Froude–Krylov force of `StripModel::hydrodynamics` (Salvesen, Tuck
/// & Faltinsen) at four frequencies and three headings. The phasor comes from the force
/// at four instants a quarter period apart, X = [F(0) − F(T/2) − i (F(T/4) − F(3T/4))]/2a,
/// which cancels the mean and every even harmonic of the second-order part.
///
/// The moments of the surge force about the CG (−∫ z ∂p/∂x dV and ∫ y ∂p/∂x dV), which
/// STF leave out, are part of the strip excitation
/// (`strip_excitation::surge_force_moments`) as of both paths here.
/// Sway, heave, roll, pitch and yaw must agree within 2 % for the sectional path and
/// 4 % for the panel path (its surface is the ruled loft, not the trapezoidal
/// stations, and it integrates along x exactly), each relative to the largest value of
/// that component over the three headings. What else differs by construction: the
/// sectional path averages each wave over its station's strip (sinc(k_x w/2), below
/// 1 % here) where strip theory samples it; the surge force, a small difference of the
/// end pressures, is reported only.
#[test]
fn val_small_regular_waves_give_the_strip_theory_froude_krylov() {
    use rustfft::num_complex::Complex64;
    let ship = ropax();
    let (hull, sectional) = models(&ship);
    let panel = PanelFroudeKrylov::new(&hull, PanelOptions::default()).unwrap();
    let strip = crate::common::strip_model(&ship);
    let omegas = [0.4, 0.6, 0.8, 1.0];
    let headings: Vec<f64> = [30.0f64, 90.0, 150.0]
        .iter()
        .map(|d| d.to_radians())
        .collect();
    let (_, excitation) = strip
        .hydrodynamics(&omegas, &headings, 0.0, ship.mass_matrix.added[(0, 0)])
        .unwrap();
    let fk = excitation.froude_krylov.unwrap();
    let g = hull.g_m_s2();
    let rest = ship.initial_state(0.0, 0.0, 0.0);
    let amplitude = 0.05;
    let names = ["X", "Y", "Z", "K", "M", "N"];
    let mut worst = [[0.0f64; 6]; 2];
    for (i, &omega) in omegas.iter().enumerate() {
        let references: Vec<[Complex64; 6]> = fk[i].clone();
        for (h, &mu) in headings.iter().enumerate() {
            let period = std::f64::consts::TAU / omega;
            let wave = WaveComponents::regular(2.0 * amplitude, period, mu, 0.0, g).unwrap();
            let sect_run = sectional.prepare_waves(&wave).unwrap();
            let panel_run = panel.prepare_waves(&wave).unwrap();
            let phasor = |f: &dyn Fn(f64) -> [f64; 6]| -> [Complex64; 6] {
                let at = [0.0, 0.25, 0.5, 0.75].map(|q| f(q * period));
                std::array::from_fn(|m| {
                    Complex64::new(at[0][m] - at[2][m], -(at[1][m] - at[3][m])) / (2.0 * amplitude)
                })
            };
            let sect = phasor(&|t| dofs(&sectional.force(&rest, &sect_run, t)));
            let pan = phasor(&|t| dofs(&panel.force(&rest, &panel_run, t)));
            for m in 0..6 {
                let scale = references.iter().map(|r| r[m].norm()).fold(0.0, f64::max);
                let es = (sect[m] - references[h][m]).norm() / scale;
                let ep = (pan[m] - references[h][m]).norm() / scale;
                worst[0][m] = worst[0][m].max(es);
                worst[1][m] = worst[1][m].max(ep);
                eprintln!(
                    "ω {omega} μ {:.0}° {}: strip {:.4e}∠{:+.3} sectional {:.2} % panel {:.2} %",
                    mu.to_degrees(),
                    names[m],
                    references[h][m].norm(),
                    references[h][m].arg(),
                    100.0 * es,
                    100.0 * ep
                );
            }
        }
    }
    for m in 0..6 {
        eprintln!(
            "{}: worst sectional {:.2} %, panel {:.2} %",
            names[m],
            100.0 * worst[0][m],
            100.0 * worst[1][m]
        );
    }
    for m in 1..6 {
        assert!(
            worst[0][m] < 0.02,
            "sectional {}: {:.2} %",
            names[m],
            100.0 * worst[0][m]
        );
        assert!(
            worst[1][m] < 0.04,
            "panel {}: {:.2} %",
            names[m],
            100.0 * worst[1][m]
        );
    }
}

/// Refinement study of the panel path at six instants of the acceptance run: the
/// forces with 2, 1 (default), 0.5 and 0.25 m panels and the vertex rule, and with
/// 0.5 m panels and the three- and seven-point Gauss rules, against 0.25 m panels with
/// three Gauss points. The differences are measured against the spread of the
/// reference over the six instants; the default must be within 0.3 % of it in heave,
/// roll and pitch, and the vertex-rule differences must shrink as the panels do.
#[test]
fn val_panel_refinement_converges() {
    let ship = ropax();
    let (hull, _) = models(&ship);
    let g = hull.g_m_s2();
    let sea = seed_sea(35f64.to_radians(), 7, g);
    let times = [10.0, 60.0, 110.0, 160.0, 210.0, 260.0];
    let evaluate = |h: f64, rule: QuadratureRule| -> (Vec<[f64; 6]>, usize) {
        let panel = PanelFroudeKrylov::new(
            &hull,
            PanelOptions {
                max_panel_size_m: h,
                rule,
            },
        )
        .unwrap();
        let run = panel.prepare_waves(&sea).unwrap();
        let forces = times
            .iter()
            .map(|&t| dofs(&panel.force(&prescribed(&ship, t), &run, t)))
            .collect();
        (forces, panel.triangle_count())
    };
    let (reference, ref_count) = evaluate(0.25, QuadratureRule::ThreePoint);
    let spread: [f64; 6] = std::array::from_fn(|m| {
        let v: Vec<f64> = reference.iter().map(|f| f[m]).collect();
        let mv = mean(&v);
        rms(&v.iter().map(|x| x - mv).collect::<Vec<_>>())
    });
    eprintln!("reference 0.25 m, 3 Gauss points: {ref_count} triangles");
    let mut vertex_errors = Vec::new();
    for (h, rule) in [
        (2.0, QuadratureRule::Vertex),
        (1.0, QuadratureRule::Vertex),
        (0.5, QuadratureRule::Vertex),
        (0.25, QuadratureRule::Vertex),
        (0.5, QuadratureRule::ThreePoint),
        (0.5, QuadratureRule::SevenPoint),
    ] {
        let (forces, count) = evaluate(h, rule);
        let errors: [f64; 6] = std::array::from_fn(|m| {
            let d: Vec<f64> = forces
                .iter()
                .zip(&reference)
                .map(|(f, r)| f[m] - r[m])
                .collect();
            rms(&d) / spread[m]
        });
        eprintln!(
            "{h} m {rule:?} ({count} triangles): X {:.3} % Y {:.3} % Z {:.3} % K {:.3} % M {:.3} % N {:.3} %",
            100.0 * errors[0],
            100.0 * errors[1],
            100.0 * errors[2],
            100.0 * errors[3],
            100.0 * errors[4],
            100.0 * errors[5]
        );
        if rule == QuadratureRule::Vertex {
            vertex_errors.push(errors);
        }
        if h == PanelOptions::default().max_panel_size_m && rule == PanelOptions::default().rule {
            for m in [2, 3, 4] {
                assert!(
                    errors[m] < 3e-3,
                    "default panels, DOF {m}: {:.3} %",
                    100.0 * errors[m]
                );
            }
        }
    }
    for w in vertex_errors.windows(2) {
        for m in [2, 3, 4] {
            assert!(w[1][m] < w[0][m], "no convergence in DOF {m}: {w:?}");
        }
    }
}

/// THE ACCEPTANCE TEST of the sectional path. The RoPax at 16.5 kn in the seed's sea
/// (JONSWAP Hs 4.8 m, T1 5.9 s, 150 components) stern-quartering at μ = 35°, with a
/// prescribed motion of realistic size (heave 0.5 m, roll 10° at 19 s, pitch 1°),
/// sampled every 0.5 s over 300 s: the RMS of the difference between the sectional and
/// the panel forces must stay under 3 % of the RMS of the panel force about its mean,
/// for the heave force, the roll moment and the pitch moment.
#[test]
fn val_sectional_matches_panel_in_irregular_waves() {
    let ship = ropax();
    let (hull, sectional) = models(&ship);
    let panel = PanelFroudeKrylov::new(&hull, PanelOptions::default()).unwrap();
    let g = hull.g_m_s2();
    let mu = 35f64.to_radians();
    let sea = seed_sea(mu, 7, g);
    let prepared = panel.prepare_waves(&sea).unwrap();
    let run = sectional.prepare_waves(&sea).unwrap();
    let samples: Vec<(f64, [f64; 6], [f64; 6])> = (0..=600)
        .map(|i| {
            let t = 0.5 * f64::from(i);
            let s = prescribed(&ship, t);
            (
                t,
                dofs(&panel.force(&s, &prepared, t)),
                dofs(&sectional.force(&s, &run, t)),
            )
        })
        .collect();
    let names = ["X", "Y", "Z", "K", "M", "N"];
    let mut worst = 0.0f64;
    for (m, name) in names.iter().enumerate() {
        let p: Vec<f64> = samples.iter().map(|s| s.1[m]).collect();
        let d: Vec<f64> = samples.iter().map(|s| s.2[m] - s.1[m]).collect();
        let pm = mean(&p);
        let spread = rms(&p.iter().map(|v| v - pm).collect::<Vec<_>>());
        let ratio = rms(&d) / spread;
        eprintln!(
            "{name}: panel RMS about mean {spread:.4e}, RMS difference {:.4e} ({:.2} %), mean difference {:.3e}",
            rms(&d),
            100.0 * ratio,
            mean(&d)
        );
        if [2, 3, 4].contains(&m) {
            worst = worst.max(ratio);
        }
    }
    assert!(worst < 0.03, "worst RMS difference {:.2} %", 100.0 * worst);
}
