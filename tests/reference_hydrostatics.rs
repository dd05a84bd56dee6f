//! Hydrostatics and GZ curves against the RoPax reference tables and analytic results.
//!
//! The reference numbers are copied from `shared/hulls/ropax/README.md` (tables
//! "Hydrostatics at T = 6.1 m, even keel, computed by integrating the offsets" and
//! "GZ curve"); the offsets are the repository copy `configs/hulls/ropax_offsets.csv`,
//! identical to the shared one. The README integrated the offsets with the same
//! trapezoid scheme along x, so most quantities agree to the README's rounding; run with
//! `--nocapture` to see the errors. One difference of scheme shows: within a section the
//! README took the vertical moment ∫ z b(z) dz by the trapezoidal rule on the polyline,
//! which overestimates it by Δz² Δb/6 per segment, whereas `clip_integrals` integrates
//! the polygon exactly (Green's theorem). Recomputing the README's way gives its
//! KB = 3.5661 m; the exact polygon gives 3.5639 m, so KB, KM_T and GM_T here are
//! 0.0022 m lower (0.06 %, 0.02 %, 0.13 %).

use std::path::Path;

use approx::assert_relative_eq;
use rollrisk::hull::Hull;
use rollrisk::hull::equilibrium::{draught_for_volume_m, equilibrium, volume_at_draught_m3};
use rollrisk::hull::gz::{gz_curve, gz_curve_fixed_trim};
use rollrisk::hull::hydrostatics::{FloatingPosition, FormCoefficients, Hydrostatics, buoyancy};
use rollrisk::hull::offsets::{OffsetPoint, Offsets, StationOffsets, read_offsets};
use rollrisk::hull::report::HydrostaticsReport;

/// Lpp of the RoPax, m (README, main particulars).
const LPP_M: f64 = 158.0;
/// Draught reference station: midship of Lpp, m.
const X_MID_M: f64 = 0.5 * LPP_M;
/// Reference loading condition (README): ∇ 13766 m³, LCG 74.9 m from the AP, KG 10.9 m.
const VOLUME_M3: f64 = 13766.0;
const LCG_M: f64 = 74.9;
const KG_M: f64 = 10.9;

fn ropax(closed_at_m: f64) -> Hull {
    let path = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/configs/hulls/ropax_offsets.csv"
    ));
    let offsets = read_offsets(path).expect("RoPax offsets");
    Hull::from_offsets(&offsets, closed_at_m, path).expect("RoPax hull")
}

/// Relative error in per cent.
fn pct(value: f64, reference: f64) -> f64 {
    100.0 * (value - reference) / reference
}

/// README, "Hydrostatics at T = 6.1 m, even keel": every quantity of the table is
/// checked. The required ones (∇, LCB, KB, KM_T, and GM_T) to 0.5 %; the waterplane
/// and form coefficients to 0.05 % (they agree to the README's rounding); the hull
/// wetted surface, whose lofting the README does not fully specify, to 0.05 % (it is
/// 0.018 % high, see `rollrisk::hull::wetted`); the transom, given as 10.1 m², to 0.5 %.
#[test]
fn val_ropax_hydrostatics_at_design_draught() {
    let hull = ropax(15.0);
    let pos = FloatingPosition::upright(6.1, X_MID_M);
    let h = Hydrostatics::compute(&hull, &pos).unwrap();
    let f = FormCoefficients::upright(&hull, 6.1, LPP_M).unwrap();
    // (name, computed, README value, tolerance in per cent)
    let rows = [
        ("volume_m3", h.volume_m3, 13766.0, 0.5),
        ("lcb_m", h.lcb_m, 74.90, 0.5),
        ("kb_m", h.kb_m, 3.566, 0.5),
        ("km_t_m", h.km_t_m, 12.660, 0.5),
        ("bm_t_m", h.bm_t_m, 9.094, 0.05),
        ("i_t_m4", h.i_t_m4, 125187.0, 0.05),
        ("awp_m2", h.awp_m2, 3177.9, 0.05),
        ("lcf_m", h.lcf_m, 69.32, 0.05),
        ("bm_l_m", h.bm_l_m, 381.5, 0.05),
        ("i_l_m4", h.i_l_m4, 5.252e6, 0.05),
        ("km_l_m", h.km_l_m, 385.1, 0.05),
        ("gm_t_m (KG 10.9)", h.gm_t_m(KG_M), 1.760, 0.5),
        ("wetted_surface_m2", h.wetted_surface_m2, 4123.5, 0.05),
        ("wetted_transom_m2", h.wetted_transom_m2, 10.1, 0.5),
        ("cb", f.cb, 0.5713, 0.05),
        ("cp", f.cp, 0.5847, 0.05),
        ("cm", f.cm, 0.9771, 0.05),
        ("cwp", f.cwp, 0.8045, 0.05),
    ];
    println!(
        "{:<20}{:>14}{:>14}{:>10}",
        "quantity", "computed", "README", "err %"
    );
    for (name, value, reference, _) in rows {
        println!(
            "{name:<20}{value:>14.5}{reference:>14.5}{:>10.4}",
            pct(value, reference)
        );
    }
    for (name, value, reference, tol_pct) in rows {
        assert!(
            pct(value, reference).abs() <= tol_pct,
            "{name}: {value} vs README {reference} (tolerance {tol_pct} %)"
        );
    }
    // The centre of buoyancy upright is on the centreline and W is on the waterplane.
    assert!(h.tcb_m.abs() < 1e-12);
    assert_relative_eq!(h.b_earth_m[2], h.kb_m - 6.1, epsilon = 1e-12);
}

/// GM_T = KM_T − KG = 1.76 m for KG = 10.9 m (README main particulars).
#[test]
fn val_ropax_gm_t() {
    let hull = ropax(15.0);
    let pos = equilibrium(&hull, VOLUME_M3, LCG_M, 0.0, KG_M, X_MID_M).unwrap();
    let h = Hydrostatics::compute(&hull, &pos).unwrap();
    println!("GM_T at the equilibrium: {:.5} m", h.gm_t_m(KG_M));
    assert!(
        (h.gm_t_m(KG_M) - 1.76).abs() < 0.005,
        "GM_T {}",
        h.gm_t_m(KG_M)
    );
}

/// README "GZ curve" table (KG 10.9 m, LCG 74.9 m, ∇ 13766 m³, free trim).
/// Columns: heel (deg), GZ closed at 9.5 m, GZ closed at 15 m (reference).
const README_GZ: [(f64, f64, f64); 13] = [
    (0.0, 0.000, 0.000),
    (5.0, 0.154, 0.154),
    (10.0, 0.310, 0.310),
    (15.0, 0.478, 0.478),
    (20.0, 0.582, 0.663),
    (25.0, 0.481, 0.855),
    (30.0, 0.215, 1.018),
    (35.0, -0.167, 1.136),
    (40.0, -0.622, 1.221),
    (45.0, -1.122, 1.189),
    (50.0, -1.645, 1.022),
    (55.0, -2.176, 0.758),
    (60.0, -2.707, 0.424),
];

/// Compute the GZ curve of the hull closed at `closed_at_m`, print it against the README
/// column and return the largest |error| over 0–40° and over 0–60°.
fn gz_errors(closed_at_m: f64, column: fn(&(f64, f64, f64)) -> f64) -> (f64, f64) {
    let hull = ropax(closed_at_m);
    let heels: Vec<f64> = README_GZ.iter().map(|r| r.0.to_radians()).collect();
    let curve = gz_curve(&hull, VOLUME_M3, LCG_M, KG_M, &heels, X_MID_M).unwrap();
    let fixed_trim = equilibrium(&hull, VOLUME_M3, LCG_M, 0.0, KG_M, X_MID_M)
        .unwrap()
        .trim_rad;
    let fixed = gz_curve_fixed_trim(&hull, VOLUME_M3, KG_M, fixed_trim, &heels, X_MID_M).unwrap();
    println!("closed at {closed_at_m} m");
    println!(
        "{:>6}{:>10}{:>10}{:>10}{:>11}{:>11}{:>12}",
        "heel", "GZ", "README", "error", "draught", "trim deg", "fixed trim"
    );
    let (mut max40, mut max60, mut max_trim, mut max_fixed) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for ((row, p), q) in README_GZ.iter().zip(&curve).zip(&fixed) {
        let reference = column(row);
        let err = p.gz_m - reference;
        println!(
            "{:>6.0}{:>10.4}{:>10.3}{:>10.4}{:>11.4}{:>11.4}{:>12.4}",
            row.0,
            p.gz_m,
            reference,
            err,
            p.draught_m,
            p.trim_rad.to_degrees(),
            q.gz_m
        );
        if row.0 <= 40.0 {
            max40 = max40.max(err.abs());
        }
        max60 = max60.max(err.abs());
        max_trim = max_trim.max(p.trim_rad.abs());
        max_fixed = max_fixed.max((p.gz_m - q.gz_m).abs());
    }
    println!(
        "max |error| 0–40°: {max40:.4} m, 0–60°: {max60:.4} m; max |trim| {:.3}°; max |free − fixed trim| {max_fixed:.4} m",
        max_trim.to_degrees()
    );
    (max40, max60)
}

/// The reference configuration, closed at 15 m: within 0.03 m from 0° to 60°.
#[test]
fn val_ropax_gz_closed_at_15m() {
    let (max40, max60) = gz_errors(15.0, |r| r.2);
    assert!(max40 <= 0.03, "max |GZ error| 0–40° = {max40} m");
    assert!(max60 <= 0.03, "max |GZ error| 0–60° = {max60} m");
}

/// The open-vehicle-deck variant, closed at 9.5 m: same tolerance.
#[test]
fn val_ropax_gz_closed_at_9_5m() {
    let (max40, max60) = gz_errors(9.5, |r| r.1);
    assert!(max40 <= 0.03, "max |GZ error| 0–40° = {max40} m");
    assert!(max60 <= 0.03, "max |GZ error| 0–60° = {max60} m");
}

/// The angle of vanishing stability (used by the Circ.1627 failure definition of a
/// study) against the README's GZ table: closed at 9.5 m the tabulated GZ changes sign
/// between 30° (0.215 m) and 35° (−0.167 m), at 32.8° by linear interpolation; closed at
/// 15 m it is still 0.424 m at 60° and falling by about 0.33 m per 5°, so it vanishes
/// beyond 60°.
#[test]
fn val_ropax_angle_of_vanishing_stability_against_the_gz_table() {
    use rollrisk::hull::gz::angle_of_vanishing_stability_rad;
    let open_deck = angle_of_vanishing_stability_rad(&ropax(9.5), VOLUME_M3, LCG_M, KG_M, X_MID_M)
        .unwrap()
        .unwrap()
        .to_degrees();
    let table = 30.0 + 5.0 * 0.215 / (0.215 + 0.167);
    println!("closed at 9.5 m: vanishing at {open_deck:.2}° (table {table:.2}°)");
    assert!((open_deck - table).abs() < 0.5, "{open_deck} vs {table}");
    let closed = angle_of_vanishing_stability_rad(&ropax(15.0), VOLUME_M3, LCG_M, KG_M, X_MID_M)
        .unwrap()
        .map_or(90.0, f64::to_degrees);
    println!("closed at 15 m: vanishing at {closed:.2}°");
    assert!((60.0..75.0).contains(&closed), "{closed}");
}

/// A box barge L × B × D from offsets built here: upright ∇ = L B T, KB = T/2,
/// BM = B²/(12 T), A_wp = L B, and, heeled, the wall-sided formula
/// GZ = sin φ (GM + ½ BM tan² φ), exact for a box as long as the deck edge stays dry
/// and the bilge stays wet (tan φ < min(D − T, T)/(B/2)). The box has LCG at
/// mid-length, so free trim stays zero. The longitudinal second moment uses the
/// trapezoidal rule over the stations, exact for a box up to the rule's own error in
/// ∫x² dx: I_L = B (L³/12 + L h²/6) with station spacing h.
#[test]
fn val_box_barge_analytic() {
    let (l, b, d, t) = (120.0, 20.0, 12.0, 5.0);
    let n = 13;
    let half = 0.5 * b;
    let stations = (0..n)
        .map(|i| StationOffsets {
            x_ap_m: l * i as f64 / (n - 1) as f64,
            points: vec![
                OffsetPoint {
                    z_bl_m: 0.0,
                    half_breadth_m: 0.0,
                },
                OffsetPoint {
                    z_bl_m: 0.0,
                    half_breadth_m: half,
                },
                OffsetPoint {
                    z_bl_m: d,
                    half_breadth_m: half,
                },
            ],
        })
        .collect();
    let hull = Hull::from_offsets(&Offsets { stations }, d, Path::new("box")).unwrap();
    let x_mid = 0.5 * l;
    let h = Hydrostatics::compute(&hull, &FloatingPosition::upright(t, x_mid)).unwrap();
    let tol = 1e-9;
    assert_relative_eq!(h.volume_m3, l * b * t, max_relative = tol);
    assert_relative_eq!(h.kb_m, t / 2.0, max_relative = tol);
    assert_relative_eq!(h.lcb_m, x_mid, max_relative = tol);
    assert_relative_eq!(h.bm_t_m, b * b / (12.0 * t), max_relative = tol);
    assert_relative_eq!(h.awp_m2, l * b, max_relative = tol);
    assert_relative_eq!(h.lcf_m, x_mid, max_relative = tol);
    let spacing = l / (n - 1) as f64;
    let i_l = b * (l.powi(3) / 12.0 + l * spacing * spacing / 6.0);
    assert_relative_eq!(h.i_l_m4, i_l, max_relative = tol);
    // Bottom and sides L (B + 2T), plus the immersed bow end face B T (the wetted
    // surface counts the foremost section's face; the aft one is the transom).
    assert_relative_eq!(
        h.wetted_surface_m2,
        l * (b + 2.0 * t) + b * t,
        max_relative = tol
    );
    assert_relative_eq!(h.wetted_transom_m2, b * t, max_relative = tol);
    assert_relative_eq!(
        volume_at_draught_m3(&hull, t, 0.0, x_mid),
        l * b * t,
        max_relative = tol
    );

    let kg = 6.0;
    let bm = b * b / (12.0 * t);
    let gm = t / 2.0 + bm - kg;
    let limit = ((d - t).min(t) / half).atan();
    let heels: Vec<f64> = (0..=10).map(|k| k as f64 * 0.1 * limit).collect();
    let curve = gz_curve(&hull, l * b * t, x_mid, kg, &heels, x_mid).unwrap();
    let mut worst = 0.0f64;
    for p in &curve {
        let phi = p.heel_rad;
        let exact = phi.sin() * (gm + 0.5 * bm * phi.tan().powi(2));
        if phi > 0.0 {
            worst = worst.max(((p.gz_m - exact) / exact).abs());
            assert_relative_eq!(p.gz_m, exact, max_relative = tol);
        } else {
            assert!(p.gz_m.abs() < 1e-12);
        }
        assert!(
            p.trim_rad.abs() < 1e-10,
            "box trims at φ = {phi}: {}",
            p.trim_rad
        );
        // The waterline passes through the centreline point at the mid draught.
        assert_relative_eq!(p.draught_m, t, max_relative = tol);
    }
    println!(
        "box barge: largest relative GZ error up to {:.1}° = {worst:.2e}",
        limit.to_degrees()
    );
}

/// Equilibrium round trip. The physics: a floating position is an equilibrium for the
/// mass it displaces, with G anywhere on the vertical through its B; given that volume
/// and such a G, the solver must return the position (the equilibrium is unique for a
/// stable ship). Checked for a trimmed-and-heeled condition (heel free, TCG ≠ 0) and a
/// trimmed upright one.
#[test]
fn inv_equilibrium_round_trip() {
    let hull = ropax(15.0);
    for given in [
        FloatingPosition::new(5.8, 0.004, 0.06, X_MID_M),
        FloatingPosition::new(6.4, -0.003, 0.0, X_MID_M),
    ] {
        let b = buoyancy(&hull, &given);
        let c = b.centre_hull_m().unwrap();
        let up = given.earth_axes().up;
        let lambda = (KG_M - c[2]) / up[2];
        let g = [c[0] + lambda * up[0], c[1] + lambda * up[1], KG_M];
        let found = equilibrium(&hull, b.volume_m3, g[0], g[1], g[2], X_MID_M).unwrap();
        println!("round trip: given {given:?}\n            found {found:?}");
        assert_relative_eq!(found.draught_m, given.draught_m, epsilon = 1e-8);
        assert_relative_eq!(found.trim_rad, given.trim_rad, epsilon = 1e-10);
        assert_relative_eq!(found.heel_rad, given.heel_rad, epsilon = 1e-8);
        let v = buoyancy(&hull, &found).volume_m3;
        assert_relative_eq!(v, b.volume_m3, max_relative = 1e-9);
    }
}

/// The RoPax reference condition (∇ 13766 m³, LCG 74.9 m) floats at T ≈ 6.1 m, even
/// keel: the README's LCB at 6.1 m even keel is 74.90 m and its volume 13766.0 m³.
#[test]
fn inv_ropax_equilibrium_is_design_draught() {
    let hull = ropax(15.0);
    let pos = equilibrium(&hull, VOLUME_M3, LCG_M, 0.0, KG_M, X_MID_M).unwrap();
    println!(
        "equilibrium: draught {:.6} m at x = {X_MID_M} m, trim {:.3e} rad = {:.4} m over Lpp, heel {}",
        pos.draught_m,
        pos.trim_rad,
        pos.trim_m(LPP_M),
        pos.heel_rad
    );
    assert!((pos.draught_m - 6.1).abs() < 0.005, "{pos:?}");
    assert!(pos.trim_m(LPP_M).abs() < 0.05, "{pos:?}");
    assert!(pos.heel_rad.abs() < 1e-15);
    let upright_t = draught_for_volume_m(&hull, VOLUME_M3, 0.0, 0.0, X_MID_M).unwrap();
    println!("even-keel draught for 13766 m³: {upright_t:.6} m");
    assert!((upright_t - 6.1).abs() < 0.005);
}

/// The report of the reference condition: its numbers agree with the direct
/// computations, and it prints.
#[test]
fn val_ropax_report() {
    let hull = ropax(15.0);
    let r = HydrostaticsReport::compute(&hull, VOLUME_M3, LCG_M, KG_M, X_MID_M).unwrap();
    println!("{}", r.to_table());
    assert_relative_eq!(r.volume_m3, VOLUME_M3, max_relative = 1e-9);
    assert!((r.gm_t_m - 1.76).abs() < 0.005);
    assert_eq!(r.gz.len(), 13);
    for (p, row) in r.gz.iter().zip(&README_GZ) {
        assert!((p.gz_m - row.2).abs() <= 0.03, "{p:?} vs {row:?}");
    }
}
