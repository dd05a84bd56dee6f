//! Ikeda's roll damping (src/hydro/ikeda.rs, src/forces/roll_damping.rs) against
//! published figures, its analytic limits, and a simulated roll decay (a second method).
//!
//! Published figures, read from the plots (pixel positions calibrated on the axis ticks):
//! - Kawahara, Maekawa & Ikeda (2011), the figure comparing the simple formula with
//!   Ikeda's method for L/B = 6, B/d = 4, C_B = 0.65, C_m = 0.98, φ_a = 10°,
//!   b_BK/B = 0.025, l_BK/L = 0.2, panel (a) OG/d = −0.2: the "Ikeda's Method. Bilge Keel
//!   Component" squares, B̂_BK against ω̂.
//! - Himeno (1981), Univ. of Michigan report 239, Figure 4.7 "Effect of advance speed on
//!   wave component": Series 60, C_B = 0.7 (B/d = 2.5), ω̂ = 0.719, the "estimated"
//!   B̂_W/B̂_W0 against τ = ωU/g.

use std::f64::consts::PI;

use rollrisk::config::ship::ShipConfig;
use rollrisk::hydro::ikeda::{
    LewisSection, bilge_keel_damping, eddy_speed_factor, nondimensional_factor, wave_speed_factor,
};
use rollrisk::ship::Ship;
use rollrisk::simulation::Simulation;
use rollrisk::units::knots_to_m_s;

use crate::common::repo;

/// The RoPax ship file with `damping.roll_model = "ikeda"` (and its linear `roll_zeta`
/// removed), written into `dir` with the offsets path made absolute; returns its path.
fn ropax_ikeda_file(dir: &std::path::Path) -> std::path::PathBuf {
    let text = std::fs::read_to_string(repo("configs/ropax.toml")).expect("ship file");
    assert!(text.contains("roll_zeta = 0.05\n") && text.contains("hulls/ropax_offsets.csv"));
    let offsets = repo("configs/hulls/ropax_offsets.csv");
    let text = text
        .replace("roll_zeta = 0.05\n", "roll_model = \"ikeda\"\n")
        .replace("hulls/ropax_offsets.csv", &offsets.display().to_string());
    let path = dir.join("ropax_ikeda.toml");
    std::fs::write(&path, text).expect("write ship file");
    path
}

/// Bilge-keel component (normal force + hull pressure) against Kawahara et al. (2011),
/// panel OG/d = −0.2. Eleven squares read at ω̂ = 0.26…0.97 (B̂_BK = 0.0025…0.0093);
/// they lie on B̂_BK = 0.0095 ω̂ within ±1.5 %, as the formula (∝ ω at fixed φ_a) says.
/// The section: the figure's midship (H₀ = 2, σ = C_m = 0.98) with the circular bilge of
/// that area coefficient (R = 0.108 B; the figure does not give R).
///
/// Tolerance 8 %: the reading (±1.5 px of 96 px per 0.005, ±2 % at B̂ = 0.004) plus the
/// bilge radius the figure leaves open (R ± 10 % moves B̂_BK by ∓3.5 %, mostly through
/// the hull-pressure part).
#[test]
fn val_bilge_keel_component_against_kawahara_et_al() {
    let read: [(f64, f64); 11] = [
        (0.257, 0.00249),
        (0.354, 0.00339),
        (0.409, 0.00386),
        (0.485, 0.00459),
        (0.555, 0.00525),
        (0.598, 0.00565),
        (0.648, 0.00615),
        (0.707, 0.00675),
        (0.778, 0.00738),
        (0.865, 0.00821),
        (0.972, 0.00925),
    ];
    let (rho, g) = (1000.0, 9.81);
    let l = 120.0;
    let b = l / 6.0;
    let d = b / 4.0;
    let volume = 0.65 * l * b * d;
    let og = -0.2 * d;
    let midship = LewisSection::new(b, d, 0.98).expect("Lewis form");
    let nd = nondimensional_factor(rho, volume, b, g);
    let scale = (b / (2.0 * g)).sqrt();
    let mut worst: f64 = 0.0;
    for (omega_hat, b_hat_read) in read {
        let omega = omega_hat / scale;
        let (normal, pressure) = bilge_keel_damping(
            &midship,
            og,
            0.2 * l,
            0.025 * b,
            omega,
            10f64.to_radians(),
            rho,
        );
        let b_hat = (normal + pressure) * nd;
        let err = b_hat / b_hat_read - 1.0;
        eprintln!(
            "ω̂ {omega_hat:.3}: B̂_BK {b_hat:.5} (normal {:.5}, hull pressure {:.5}), read {b_hat_read:.5}, {:+.1} %",
            normal * nd,
            pressure * nd,
            100.0 * err
        );
        worst = worst.max(err.abs());
    }
    assert!(worst < 0.08, "worst deviation {:.1} %", 100.0 * worst);
}

/// Ikeda's wave speed correction against Himeno (1981) Fig. 4.7 (Series 60 C_B 0.7,
/// ω̂ = 0.719, ξ_d = 2ω̂²d/B = 0.414). The curve read at τ = 0.05…0.45: 1.018, 1.074,
/// (0.25) 1.91, (0.27) 2.063, (0.30) 2.00, (0.35) 1.833, (0.40) 1.653, (0.45) 1.514
/// (reading ±0.02). Checked: 1 at rest; the peak, 2.06 at τ ≈ 0.27, within 3 % in value
/// and ±0.03 in τ; within 4 % below τ = 0.1 and within 8 % over τ = 0.25–0.45 (the
/// formula's tanh/exp shape against the smooth computed curve, worst 7 % at τ = 0.35).
/// Not checked: τ > 0.45, where the formula tends to A₂ = 1.56 while the figure's curve
/// falls to 0.82 at τ = 1 (docs/CONVENTIONS.md § Roll damping; the RoPax at 16.5 kn is at
/// τ = 0.29).
#[test]
fn val_wave_speed_correction_against_himeno_fig_4_7() {
    let g: f64 = 9.81;
    let b: f64 = 2.5;
    let d = 1.0;
    let omega = 0.719 / (b / (2.0 * g)).sqrt();
    let at_tau = |tau: f64| wave_speed_factor(omega, tau * g / omega, d, g);
    assert!((at_tau(0.0) - 1.0).abs() < 1e-3);
    for (tau, read) in [(0.05, 1.018), (0.1, 1.074)] {
        let f = at_tau(tau);
        eprintln!("τ {tau}: {f:.3} (read {read})");
        assert!(
            (f / read - 1.0).abs() < 0.04,
            "τ {tau}: {f:.3} against {read}"
        );
    }
    for (tau, read) in [
        (0.25, 1.91),
        (0.27, 2.063),
        (0.30, 2.00),
        (0.35, 1.833),
        (0.40, 1.653),
        (0.45, 1.514),
    ] {
        let f = at_tau(tau);
        eprintln!("τ {tau}: {f:.3} (read {read})");
        assert!(
            (f / read - 1.0).abs() < 0.08,
            "τ {tau}: {f:.3} against {read}"
        );
    }
    let (tau_peak, peak) = (0..=600)
        .map(|i| {
            let tau = 0.6 * f64::from(i) / 600.0;
            (tau, at_tau(tau))
        })
        .fold((0.0, 0.0), |best, c| if c.1 > best.1 { c } else { best });
    eprintln!("peak {peak:.3} at τ {tau_peak:.3} (read 2.063 at 0.27)");
    assert!((peak / 2.063 - 1.0).abs() < 0.03);
    assert!((tau_peak - 0.27).abs() < 0.03);
}

/// The RoPax by Ikeda's method: lift vanishes at rest, the eddy part falls with speed
/// as (0.04K)²/(1 + (0.04K)²), the equivalent damping of the time-domain law is linear in
/// φ_a (its quadratic part B₂ enters as (8/3π) ω φ_a B₂), and the law reproduces the
/// components it was reduced from (exactly for eddy and lift, within 3 % of the total
/// for the fitted friction and bilge keels at 5°–20°). Prints ζ_eq at 0 and 16.5 kn.
#[test]
fn val_ropax_ikeda_limits_and_zeta_eq() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cfg = ShipConfig::from_file(&ropax_ikeda_file(dir.path())).expect("ship file");
    let ship = Ship::from_config(&cfg).expect("ship");
    let setup = ship
        .ikeda_roll_damping(&cfg)
        .expect("Ikeda set-up")
        .expect("a roll period");
    let law = ship
        .forces
        .damping
        .roll_ikeda
        .expect("the ikeda law is selected");
    assert_eq!(law, setup.law);
    let w = setup.roll_frequency_rad_s;
    let critical = 2.0 * w * ship.roll_inertia_total_kg_m2;
    let service = knots_to_m_s(16.5);

    let at_rest = setup.components(10f64.to_radians(), 0.0);
    assert_eq!(at_rest.lift, 0.0);
    assert_eq!(
        (at_rest.bilge_keel_normal, at_rest.bilge_keel_hull_pressure),
        (0.0, 0.0),
        "the RoPax has no bilge keels"
    );
    for u in [2.0, service, 12.0] {
        let c = setup.components(10f64.to_radians(), u);
        let k = w * ship.lpp_m / u;
        let expected = (0.04 * k).powi(2) / (1.0 + (0.04 * k).powi(2));
        assert!((c.eddy / at_rest.eddy - expected).abs() < 1e-12);
        assert!(c.lift > 0.0);
    }
    assert!(eddy_speed_factor(w, 40.0, ship.lpp_m) < 0.01);

    for u in [0.0, service] {
        let beq = |deg: f64| law.equivalent_linear(f64::to_radians(deg), u);
        let (b1, b2) = law.coefficients(u);
        assert!((beq(0.0) - b1).abs() <= 1e-9 * b1);
        for deg in [5.0, 10.0, 20.0] {
            let quadratic = 8.0 / (3.0 * PI) * w * f64::to_radians(deg) * b2;
            assert!((beq(deg) - b1 - quadratic).abs() <= 1e-9 * beq(deg));
            let c = setup.components(f64::to_radians(deg), u);
            assert!(
                (beq(deg) / c.total() - 1.0).abs() < 0.03,
                "{deg}° at {u} m/s"
            );
        }
    }

    for kn in [0.0, 16.5] {
        let u = knots_to_m_s(kn);
        for deg in [5.0, 10.0, 20.0] {
            let c = setup.components(f64::to_radians(deg), u);
            eprintln!(
                "RoPax {kn:4.1} kn, {deg:4.1}°: ζ_F {:.4} ζ_E {:.4} ζ_L {:.4} ζ_W {:.4} | ζ_eq {:.4} (law {:.4})",
                c.friction / critical,
                c.eddy / critical,
                c.lift / critical,
                c.wave / critical,
                c.total() / critical,
                law.equivalent_linear(f64::to_radians(deg), u) / critical
            );
        }
    }
    // Lift and the wave correction outweigh the eddy loss at speed.
    let z = |deg: f64, u: f64| law.equivalent_linear(f64::to_radians(deg), u) / critical;
    assert!(z(10.0, service) > z(10.0, 0.0));
    // At rest the damping grows with amplitude (eddy making is quadratic).
    assert!(z(20.0, 0.0) > z(5.0, 0.0));
}

/// Roll decays of the RoPax with `roll_model = "ikeda"` at 0 and 16.5 kn, from 10°,
/// against the law's ζ_eq (a second method): each decay cycle's damping ratio from the
/// logarithmic decrement (src/stats/manoeuvre/roll_decay.rs), less the damping the
/// calm-water model has without any roll damping term (the same decay with the linear
/// model at ζ = 0: the sway–roll coupling of the manoeuvring hull, the rudders and
/// propellers, the heave and pitch damping; its ζ(A) line fitted over its cycles),
/// against ζ_eq at that cycle's mean amplitude, within 10 % (the existing linear decay
/// test's tolerance for the same analysis), from the second half-cycle on (the first
/// holds the release transient of heave and sway, in the bare decay as much as in this
/// one).
#[test]
fn val_ikeda_roll_decay_matches_zeta_eq() {
    let dir = tempfile::tempdir().expect("temp dir");
    let ikeda_ship = ropax_ikeda_file(dir.path());
    let bare_text = std::fs::read_to_string(&ikeda_ship)
        .expect("ship file")
        .replace("roll_model = \"ikeda\"\n", "roll_zeta = 0.0\n");
    let bare_ship = dir.path().join("ropax_bare.toml");
    std::fs::write(&bare_ship, bare_text).expect("write ship file");
    let decay = |ship: &std::path::Path, kn: f64| {
        let run = format!(
            "ship = \"{}\"\nduration_s = 500.0\ndt_s = 0.05\noutput_interval_s = 0.1\n\n[manoeuvre]\ntype = \"roll_decay\"\ninitial_roll_deg = 10.0\nspeed_kn = {kn}\n",
            ship.display()
        );
        let run_path = dir.path().join("decay.toml");
        std::fs::write(&run_path, run).expect("write run file");
        let p = Simulation::from_file(&run_path).expect("run file");
        let o = p.run_to_end();
        (p, o.summary)
    };
    for kn in [0.0, 16.5] {
        let (_, bare) = decay(&bare_ship, kn);
        let bare = bare.decay.expect("decay metrics");
        let (p, summary) = decay(&ikeda_ship, kn);
        let metrics = summary.decay.clone().expect("decay metrics");
        let law = p.ship.forces.damping.roll_ikeda.expect("ikeda law");
        let w = law.roll_frequency_rad_s;
        let critical = 2.0 * w * p.ship.roll_inertia_total_kg_m2;
        let u = knots_to_m_s(kn);
        assert!(
            metrics.cycles.len() >= 10,
            "{} cycles",
            metrics.cycles.len()
        );
        let mut worst: f64 = 0.0;
        // The first half-cycle holds the release transient (heave and sway start from the
        // upright equilibrium): the bare decay's first ζ is 0.0029 against 0.0026 on its own
        // fit line (+11 %), its next ones within 3 % of it, so the comparison starts at the second.
        for (i, c) in metrics.cycles.iter().enumerate().skip(1) {
            let background =
                bare.zeta_fit_intercept + bare.zeta_fit_slope_per_rad * c.amplitude_rad;
            let expected = law.equivalent_linear(c.amplitude_rad, u) / critical;
            let err = (c.zeta - background) / expected - 1.0;
            if i % 8 == 1 {
                eprintln!(
                    "{kn} kn: cycle at {:.0} s, amplitude {:.2}°: ζ {:.4} − background {:.4} = {:.4}; ζ_eq {:.4} ({:+.1} %)",
                    c.t_start_s,
                    c.amplitude_rad.to_degrees(),
                    c.zeta,
                    background,
                    c.zeta - background,
                    expected,
                    100.0 * err
                );
            }
            worst = worst.max(err.abs());
        }
        eprintln!(
            "{kn} kn: {} cycles, worst {:+.1} %",
            metrics.cycles.len(),
            100.0 * worst
        );
        assert!(worst < 0.10, "{kn} kn: worst {:.1} %", 100.0 * worst);
        let reported = &summary.roll_damping;
        assert_eq!(reported.model, "ikeda");
        let at_10 = law.equivalent_linear(10f64.to_radians(), u) / critical;
        assert!((reported.zeta_eq[1].zeta - at_10).abs() < 1e-9);
    }
}
