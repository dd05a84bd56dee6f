//! The anatomy of the difference-frequency roll moment of the non-linear Froude–Krylov +
//! hydrostatic force on the RoPax at zero speed in irregular beam seas
//! (docs/second-order-roll.md, issue 21).
//!
//! Run: `cargo run --release --example second_order_roll -- HS_M T1_S SEEDS RECORD_S
//! [panel] [free]`, e.g. `… -- 4.8 5.9 1,2,3 2000 panel free`. JONSWAP γ 3.3, 150
//! components, waves travelling to starboard (μ = 90°), the ship heading north at the
//! earth origin; the record runs from 200 s to 200 s + RECORD_S, sampled every 0.5 s.
//!
//! Per seed, body axes about the CG (sway Y, heave Z, roll K):
//! - **captive**: the ship held at its calm-water equilibrium; the sectional force minus
//!   the linear Froude–Krylov model's (`froude_krylov = "linear"`: the same calm-water
//!   value, the strip FK force of the excitation table) is the non-linear part; with
//!   `panel` also the panel path's;
//! - **strip estimates on the calm-water hull** (an independent computation from the wave
//!   components and the stations): the waterline term ½ρg ζ² of each side at the calm
//!   waterline half breadth b with the side's slope f' = db/dz there,
//!   K = Σ_s w_s ½ρg (ζ₋² − ζ₊²)(b f' − z_wl), Y = Σ_s w_s ½ρg (ζ₋² − ζ₊²) (z_wl the
//!   body z of the calm waterline, down from the CG; tests/second_order.rs for the wall
//!   side), and the quadratic velocity pressure −½ρ|∇φ|² of the incident wave on the
//!   calm wetted contour (3 Gauss points per segment of the stations' polylines), the
//!   term of a consistent second-order Froude–Krylov force the model does not have;
//! - **moving**: the ship given the linear wave-frequency motions of the frequency-domain
//!   model (`Simulation::linear_seakeeping`, RAOs at μ = 90°, the realisation's
//!   components): the sectional force less its first-order part (calm value, linear
//!   restoring −C(η − η₀), FK force at rest) — the waterline term on the relative
//!   elevation and the motion × pressure-gradient and rotation terms as the model has
//!   them; the waterline strip estimate on the relative elevation; and the diffraction
//!   force at the moved position and heading less at rest (its second-order part from
//!   the motion, which the free run has too);
//! - the roll each would cause: the Hann-windowed record's bins through the linear
//!   transfer functions of the run (6 DOF, `motion_rao` with A(ω), B(ω) + B_v, C: roll
//!   from sway, heave and roll forcing), and through the roll-only oscillator
//!   1/(C₄₄ − (I_x + a₄₄(ω))ω² + iω(b₄₄(ω) + b_v)), summed over 0.2–0.45 rad/s;
//! - with `free`: the free ship with the sectional force (the run of
//!   docs/linear-check.md), its roll variance in 0.2–0.45 rad/s (same periodogram).

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use rollrisk::forces::diffraction::DiffractionForce;
use rollrisk::forces::froude_krylov::WaveForce;
use rollrisk::forces::froude_krylov::linear::LinearFroudeKrylov;
use rollrisk::forces::froude_krylov::panel::{PanelFroudeKrylov, PanelOptions};
use rollrisk::forces::froude_krylov::sectional::SectionalFroudeKrylov;
use rollrisk::hydro::linear_response::LinearSeakeeping;
use rollrisk::hydro::rao::motion_rao;
use rollrisk::ship::Ship;
use rollrisk::simulation::Simulation;
use rollrisk::state::State;
use rollrisk::waves::realisation::WaveComponents;
use rustfft::FftPlanner;
use rustfft::num_complex::Complex64;

/// Start of the record, s (the free run's transient).
const TRANSIENT_S: f64 = 200.0;
/// Sampling interval of the records, s.
const DT_S: f64 = 0.5;
/// The resonant band, rad/s.
const BAND_RAD_S: (f64, f64) = (0.2, 0.45);
/// Gauss–Legendre nodes and weights on [0, 1], three points.
const GAUSS: [(f64, f64); 3] = [
    (0.112_701_665_379_258_3, 5.0 / 18.0),
    (0.5, 8.0 / 18.0),
    (0.887_298_334_620_741_7, 5.0 / 18.0),
];

/// A point of a station's calm wetted contour: body (y, z) about the CG (m, z down),
/// outward normal (n_y, n_z), the length it stands for times the station's weight (m²),
/// its phase factors e^{−i k_j y} and decays e^{−k_j Z} per wave component.
struct ContourPoint {
    y_m: f64,
    z_m: f64,
    normal: [f64; 2],
    area_m2: f64,
    phase: Vec<Complex64>,
    decay: Vec<f64>,
}

/// A station of the strip estimates.
struct StripStation {
    /// Body x about the CG, m.
    x_m: f64,
    /// Trapezoidal weight, m.
    weight_m: f64,
    /// Calm waterline half breadth, m.
    b_m: f64,
    /// db/dz_bl of the side at the calm waterline (flare positive).
    slope: f64,
    /// Body z of the calm waterline at the centreline, m (down from the CG).
    z_wl_m: f64,
    /// Contour points of both sides.
    points: Vec<ContourPoint>,
}

/// The stations of `ship` at its calm-water equilibrium, for the waves `w`.
fn strip_stations(ship: &Ship, w: &WaveComponents) -> Vec<StripStation> {
    let (z_g, pitch) = (ship.equilibrium.z_g_m, ship.equilibrium.pitch_rad);
    let mut out = Vec::new();
    for s in &ship.hull.sections {
        let x = s.x_ap_m - ship.lcg_m;
        // Earth depth of a body point: Z = Z_G − sin θ x + cos θ z.
        let z_wl = (pitch.sin() * x - z_g) / pitch.cos();
        let zbl_wl = ship.kg_m - z_wl;
        let hb = &s.half_breadths;
        if hb.is_empty() || zbl_wl <= hb[0][0] {
            continue;
        }
        // The starboard contour from the centreline keel up to the calm waterline, in
        // (y, z_bl).
        let mut poly: Vec<[f64; 2]> = Vec::new();
        if hb[0][1] > 0.0 {
            poly.push([0.0, hb[0][0]]);
        }
        let (mut b, mut slope) = (hb[hb.len() - 1][1], 0.0);
        for (i, p) in hb.iter().enumerate() {
            if p[0] < zbl_wl {
                poly.push([p[1], p[0]]);
                continue;
            }
            let q = hb[i - 1];
            let f = (zbl_wl - q[0]) / (p[0] - q[0]);
            b = q[1] + f * (p[1] - q[1]);
            slope = (p[1] - q[1]) / (p[0] - q[0]);
            poly.push([b, zbl_wl]);
            break;
        }
        let mut points = Vec::new();
        for seg in poly.windows(2) {
            // Body (y, z): z = KG − z_bl.
            let (p, q) = (
                [seg[0][0], ship.kg_m - seg[0][1]],
                [seg[1][0], ship.kg_m - seg[1][1]],
            );
            let t = [q[0] - p[0], q[1] - p[1]];
            let len = t[0].hypot(t[1]);
            if len == 0.0 {
                continue;
            }
            let n = [-t[1] / len, t[0] / len];
            for side in [1.0, -1.0] {
                for &(u, gw) in &GAUSS {
                    let y = side * (p[0] + u * t[0]);
                    let z = p[1] + u * t[1];
                    let depth = (z_g - pitch.sin() * x + pitch.cos() * z).max(0.0);
                    points.push(ContourPoint {
                        y_m: y,
                        z_m: z,
                        normal: [side * n[0], n[1]],
                        area_m2: gw * len * s.weight_m,
                        phase: w
                            .wavenumber_per_m
                            .iter()
                            .map(|&k| Complex64::from_polar(1.0, -k * y))
                            .collect(),
                        decay: w
                            .wavenumber_per_m
                            .iter()
                            .map(|&k| (-k * depth).exp())
                            .collect(),
                    });
                }
            }
        }
        out.push(StripStation {
            x_m: x,
            weight_m: s.weight_m,
            b_m: b,
            slope,
            z_wl_m: z_wl,
            points,
        });
    }
    out
}

/// The incident elevation at earth Y = `y_m` (beam sea, waves travelling to +Y), m,
/// from the phasors c_j = a_j e^{i(ω_j t + ε_j)}.
fn elevation(w: &WaveComponents, c: &[Complex64], y_m: f64) -> f64 {
    c.iter()
        .zip(&w.wavenumber_per_m)
        .map(|(c, &k)| (c * Complex64::from_polar(1.0, -k * y_m)).re)
        .sum()
}

/// Waterline term (sway, roll) of the strip stations for the relative elevations
/// `zeta(station, side)` (side +1 starboard, −1 port), N and N·m.
fn waterline_term(
    stations: &[StripStation],
    rho_g: f64,
    zeta: &dyn Fn(&StripStation, f64) -> f64,
) -> [f64; 3] {
    let (mut y, mut k) = (0.0, 0.0);
    for s in stations {
        let d = 0.5 * rho_g * (zeta(s, -1.0).powi(2) - zeta(s, 1.0).powi(2)) * s.weight_m;
        y += d;
        k += d * (s.b_m * s.slope - s.z_wl_m);
    }
    [y, 0.0, k]
}

/// The quadratic velocity pressure −½ρ|∇φ|² of the incident wave on the calm wetted
/// contour: (sway, heave, roll), N and N·m; `c` the phasors a_j e^{i(ω_j t + ε_j)}.
fn velocity_term(
    stations: &[StripStation],
    w: &WaveComponents,
    c: &[Complex64],
    rho: f64,
) -> [f64; 3] {
    let oc: Vec<Complex64> = c.iter().zip(&w.omega_rad_s).map(|(c, &o)| c * o).collect();
    let mut f = [0.0; 3];
    for s in stations {
        for p in &s.points {
            // u + i w = Σ ω a e^{−kZ} e^{iθ}: |∇φ|² = |Σ …|² (deep water, one direction).
            let mut v = Complex64::new(0.0, 0.0);
            for ((o, phase), decay) in oc.iter().zip(&p.phase).zip(&p.decay) {
                v += o * phase * decay;
            }
            let pressure = -0.5 * rho * v.norm_sqr();
            let (ny, nz) = (p.normal[0], p.normal[1]);
            f[0] -= pressure * ny * p.area_m2;
            f[1] -= pressure * nz * p.area_m2;
            f[2] -= pressure * (p.y_m * nz - p.z_m * ny) * p.area_m2;
        }
    }
    f
}

/// The Hann-windowed spectrum of the records (one per DOF): the bins k = 0 … N/2 and the
/// factor that turns |X_k|² into the variance in bin k (one-sided).
fn spectrum(records: &[Vec<f64>]) -> (Vec<Vec<Complex64>>, f64) {
    let n = records[0].len();
    let window: Vec<f64> = (0..n)
        .map(|i| (PI * i as f64 / n as f64).sin().powi(2))
        .collect();
    let power: f64 = window.iter().map(|w| w * w).sum();
    let fft = FftPlanner::new().plan_fft_forward(n);
    let bins = records
        .iter()
        .map(|r| {
            let mean = r.iter().sum::<f64>() / n as f64;
            let mut b: Vec<Complex64> = r
                .iter()
                .zip(&window)
                .map(|(x, w)| Complex64::new(w * (x - mean), 0.0))
                .collect();
            fft.process(&mut b);
            b.truncate(n / 2 + 1);
            b
        })
        .collect();
    (bins, 2.0 / (n as f64 * power))
}

/// Bin frequency, rad/s.
fn bin_omega(k: usize, n: usize) -> f64 {
    TAU * k as f64 / (n as f64 * DT_S)
}

/// Variance of record `dof` of `spec` in the resonant band.
fn band_variance(spec: &(Vec<Vec<Complex64>>, f64), dof: usize, n: usize) -> f64 {
    spec.0[dof]
        .iter()
        .enumerate()
        .filter(|(k, _)| (BAND_RAD_S.0..=BAND_RAD_S.1).contains(&bin_omega(*k, n)))
        .map(|(_, x)| spec.1 * x.norm_sqr())
        .sum()
}

/// The roll transfer functions of the band's bins: (6-DOF roll per unit sway force,
/// heave force, roll moment; roll-only oscillator per unit roll moment), rad/N, rad/(N·m).
fn roll_transfer(
    linear: &LinearSeakeeping,
    n: usize,
) -> anyhow::Result<Vec<([Complex64; 3], Complex64)>> {
    let mut out = Vec::new();
    for k in 0..=n / 2 {
        let w = bin_omega(k, n);
        if !(BAND_RAD_S.0..=BAND_RAD_S.1).contains(&w) {
            out.push(([Complex64::new(0.0, 0.0); 3], Complex64::new(0.0, 0.0)));
            continue;
        }
        let (added, damping) = linear.radiation_matrices(w)?;
        let column = |d: usize| -> anyhow::Result<Complex64> {
            let mut f = [Complex64::new(0.0, 0.0); 6];
            f[d] = Complex64::new(1.0, 0.0);
            Ok(motion_rao(&linear.mass_rb, &added, &damping, &linear.stiffness, &f, w)?[3])
        };
        let six = [column(1)?, column(2)?, column(3)?];
        let inertia = linear.mass_rb[(3, 3)] + added[(3, 3)];
        let one = 1.0
            / Complex64::new(
                linear.stiffness[(3, 3)] - inertia * w * w,
                w * damping[(3, 3)],
            );
        out.push((six, one));
    }
    Ok(out)
}

/// Roll variance in the band caused by the force records of `spec` (sway, heave, roll):
/// (6 DOF, roll only), rad².
fn roll_caused(spec: &(Vec<Vec<Complex64>>, f64), h: &[([Complex64; 3], Complex64)]) -> (f64, f64) {
    let (mut six, mut one) = (0.0, 0.0);
    for (k, (hs, h1)) in h.iter().enumerate() {
        let phi = hs[0] * spec.0[0][k] + hs[1] * spec.0[1][k] + hs[2] * spec.0[2][k];
        six += spec.1 * phi.norm_sqr();
        one += spec.1 * (h1 * spec.0[2][k]).norm_sqr();
    }
    (six, one)
}

/// Number of records per seed (see `main`).
const RECORDS: usize = 10;

/// One seed's figures.
#[derive(Default, Clone)]
struct Row {
    /// Band std of the roll moment, MN·m: linear FK, captive non-linear (sectional),
    /// captive non-linear (panel), waterline strip, velocity strip, waterline + velocity,
    /// moving non-linear (sectional), moving waterline strip on the relative elevation,
    /// moving diffraction (second-order part), moving sectional + diffraction.
    moment: [f64; RECORDS],
    /// Band std of the sway force, kN, for the same records.
    sway: [f64; RECORDS],
    /// Band roll std caused, deg, 6 DOF then roll-only, for the same records.
    roll6: [f64; RECORDS],
    roll1: [f64; RECORDS],
    /// Mean sway force, kN: captive non-linear sectional, moving non-linear sectional.
    mean_sway_kn: [f64; 2],
    /// Free run: band roll std and total roll std, deg; the relative heading μ over the
    /// record, mean, minimum and maximum, deg.
    free: [f64; 5],
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    anyhow::ensure!(
        args.len() >= 4,
        "usage: second_order_roll HS_M T1_S SEEDS RECORD_S [panel] [free]"
    );
    let (hs, t1) = (args[0].parse::<f64>()?, args[1].parse::<f64>()?);
    let seeds: Vec<u64> = args[2]
        .split(',')
        .map(str::parse)
        .collect::<Result<_, _>>()?;
    let record_s: f64 = args[3].parse()?;
    let with_panel = args[4..].iter().any(|a| a == "panel");
    let with_free = args[4..].iter().any(|a| a == "free");
    let ship_path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/ropax.toml");
    let dir = tempfile::tempdir()?;
    let n = (record_s / DT_S).round() as usize;
    let mut rows = Vec::new();
    for seed in seeds {
        let text = format!(
            "ship = \"{}\"\nduration_s = {}\ndt_s = 0.05\noutput_interval_s = {DT_S}\n\
             froude_krylov = \"sectional\"\n[manoeuvre]\ntype = \"free\"\n\
             [waves]\nspectrum = \"jonswap\"\nhs_m = {hs}\nt1_s = {t1}\ngamma = 3.3\n\
             direction_deg = 90\ncomponents = 150\nseed = {seed}\n",
            ship_path.display(),
            TRANSIENT_S + record_s
        );
        let path = dir.path().join(format!("run{seed}.toml"));
        std::fs::write(&path, text)?;
        let sim = Simulation::from_file(&path)?;
        let sw = sim
            .seaway
            .as_ref()
            .ok_or_else(|| anyhow::anyhow!("no waves"))?;
        let waves = &sw.waves;
        anyhow::ensure!((waves.direction_rad - FRAC_PI_2).abs() < 1e-12);
        let ship = &sim.ship;
        let hull = ship.wetted_hull()?;
        let (rho, rho_g) = (hull.rho_kg_m3(), hull.rho_g_n_m3());
        let sectional = SectionalFroudeKrylov::new(&hull);
        let sect_run = sectional.prepare_waves(waves)?;
        let linear_fk = LinearFroudeKrylov::new(&hull, &sw.model.excitation)?;
        let lin_run = linear_fk.prepare(waves)?;
        // The diffraction force of the run (the excitation table's diffraction part, at
        // zero speed), applied at the instantaneous position and heading.
        let diffraction = DiffractionForce::new(&sw.model.excitation, waves)?;
        let panel = if with_panel {
            let p = PanelFroudeKrylov::new(&hull, PanelOptions::default())?;
            let r = p.prepare_waves(waves)?;
            Some((p, r))
        } else {
            None
        };
        let linear = sim.linear_seakeeping()?;
        let stations = strip_stations(ship, waves);
        if std::env::var_os("SECOND_ORDER_STATIONS").is_some() {
            for st in &stations {
                eprintln!(
                    "x {:7.2} w {:5.2} b {:6.2} f' {:7.3} z_wl {:6.2} points {}",
                    st.x_m,
                    st.weight_m,
                    st.b_m,
                    st.slope,
                    st.z_wl_m,
                    st.points.len()
                );
            }
        }
        // The linear motions: Ξ_d(ω_j) at μ = 90°, zero speed.
        let raos: Vec<[Complex64; 6]> = waves
            .omega_rad_s
            .iter()
            .map(|&o| linear.rao(o, 0.0, FRAC_PI_2).map(|r| r.0))
            .collect::<Result<_, _>>()?;
        let rest = ship.initial_state(0.0, 0.0, 0.0);
        let dofs = |f: rollrisk::forces::Force6| -> [f64; 3] {
            [f.force_n.y, f.force_n.z, f.moment_n_m.x]
        };
        // Records: 0 linear FK, 1 captive NL sectional, 2 captive NL panel, 3 waterline
        // strip, 4 velocity strip, 5 waterline + velocity, 6 moving NL sectional,
        // 7 moving waterline strip, 8 moving diffraction (second-order part), 9 moving
        // sectional + diffraction; each (Y, Z, K).
        let mut rec: Vec<Vec<Vec<f64>>> = vec![vec![Vec::new(); 3]; RECORDS];
        for i in 0..n {
            let t = TRANSIENT_S + DT_S * i as f64;
            let c: Vec<Complex64> = (0..waves.len())
                .map(|j| {
                    Complex64::from_polar(
                        waves.amplitude_m[j],
                        waves.omega_rad_s[j] * t + waves.phase_rad[j],
                    )
                })
                .collect();
            let lin = dofs(linear_fk.force_in_scaled(&rest, &lin_run, t, 1.0));
            let sect = dofs(sectional.force(&rest, &sect_run, t));
            let pan = panel
                .as_ref()
                .map_or([0.0; 3], |(p, r)| dofs(p.force(&rest, r, t)));
            let wl = waterline_term(&stations, rho_g, &|s, side| {
                elevation(waves, &c, side * s.b_m)
            });
            let vel = velocity_term(&stations, waves, &c, rho);
            // The linear motion at t and the state it gives.
            let eta: [f64; 6] =
                std::array::from_fn(|d| raos.iter().zip(&c).map(|(x, c)| (x[d] * c).re).sum());
            let mut moving: State = rest;
            for (m, e) in moving.eta.iter_mut().zip(eta) {
                *m += e;
            }
            // The first-order part at the moving state: the calm-water value, the linear
            // restoring −C(η − η₀) and the FK force at rest (the linear model's FK at the
            // moved position differs from it at second order, which belongs to the
            // model's second-order part).
            let restoring_m = dofs(linear_fk.force_in_scaled(&moving, &lin_run, t, 0.0));
            let restoring_0 = dofs(linear_fk.force_in_scaled(&rest, &lin_run, t, 0.0));
            let first_m: [f64; 3] =
                std::array::from_fn(|d| restoring_m[d] + lin[d] - restoring_0[d]);
            let sect_m = dofs(sectional.force(&moving, &sect_run, t));
            // The diffraction force's second-order part from the motion: at the moved
            // position and heading less at rest.
            let d_m = diffraction.force(moving.eta[0], moving.eta[1], moving.eta[5], t);
            let d_0 = diffraction.force(rest.eta[0], rest.eta[1], rest.eta[5], t);
            let diff2 = [d_m[1] - d_0[1], d_m[2] - d_0[2], d_m[3] - d_0[3]];
            // Relative elevation at the side: ζ(Y + η₂) + η₃ ± b φ − x θ (down positive
            // heave and roll starboard down raise the water on the hull).
            let wl_m = waterline_term(&stations, rho_g, &|s, side| {
                elevation(waves, &c, eta[1] + side * s.b_m) + eta[2] + side * s.b_m * eta[3]
                    - s.x_m * eta[4]
            });
            for d in 0..3 {
                let panel_d = if panel.is_some() {
                    pan[d] - lin[d]
                } else {
                    0.0
                };
                let values = [
                    lin[d],
                    sect[d] - lin[d],
                    panel_d,
                    wl[d],
                    vel[d],
                    wl[d] + vel[d],
                    sect_m[d] - first_m[d],
                    wl_m[d],
                    diff2[d],
                    sect_m[d] - first_m[d] + diff2[d],
                ];
                for (r, v) in rec.iter_mut().zip(values) {
                    r[d].push(v);
                }
            }
        }
        let h = roll_transfer(&linear, n)?;
        let mut row = Row::default();
        for (r, records) in rec.iter().enumerate() {
            let spec = spectrum(records);
            row.moment[r] = band_variance(&spec, 2, n).sqrt() / 1e6;
            row.sway[r] = band_variance(&spec, 0, n).sqrt() / 1e3;
            let (six, one) = roll_caused(&spec, &h);
            row.roll6[r] = six.sqrt().to_degrees();
            row.roll1[r] = one.sqrt().to_degrees();
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        row.mean_sway_kn = [mean(&rec[1][0]) / 1e3, mean(&rec[6][0]) / 1e3];
        if with_free {
            let outcome = sim.run_to_end();
            let from = outcome.recording.t_s.partition_point(|&t| t < TRANSIENT_S);
            let roll: Vec<f64> = outcome.recording.eta[from..].iter().map(|e| e[3]).collect();
            let m = roll.len();
            let rm = mean(&roll);
            let total = (roll.iter().map(|r| (r - rm).powi(2)).sum::<f64>() / m as f64).sqrt();
            let spec = spectrum(&[roll]);
            let band: f64 = spec.0[0]
                .iter()
                .enumerate()
                .filter(|(k, _)| (BAND_RAD_S.0..=BAND_RAD_S.1).contains(&bin_omega(*k, m)))
                .map(|(_, x)| spec.1 * x.norm_sqr())
                .sum();
            let mu: Vec<f64> = outcome.recording.heading_rad[from..]
                .iter()
                .map(|h| h.unwrap_or(f64::NAN).to_degrees())
                .collect();
            let (lo, hi) = mu
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                    (a.min(x), b.max(x))
                });
            row.free = [
                band.sqrt().to_degrees(),
                total.to_degrees(),
                mean(&mu),
                lo,
                hi,
            ];
        }
        println!(
            "seed {seed}: band K std MN·m [lin, NL sect, NL panel, wl strip, vel strip, wl+vel, \
             moving NL sect, moving wl strip, moving diffraction, moving sect + diffraction] = {:.3?}; band Y std kN {:.1?}; roll caused 6-DOF ° {:.3?}; roll-only ° \
             {:.3?}; mean sway kN (captive, moving) {:.1?}; free band/total roll std °, μ mean/min/max ° {:.3?}; \
             ω_φ {:.3} rad/s",
            row.moment,
            row.sway,
            row.roll6,
            row.roll1,
            row.mean_sway_kn,
            row.free,
            sw.seaway_roll_period_s.map_or(f64::NAN, |t| TAU / t)
        );
        rows.push(row);
    }
    let stat = |f: &dyn Fn(&Row) -> f64| {
        let v: Vec<f64> = rows.iter().map(f).collect();
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let (lo, hi) = v
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        format!("{mean:.3} [{lo:.3}, {hi:.3}]")
    };
    let names = [
        "linear FK (first order)",
        "captive, sectional − linear",
        "captive, panel − linear",
        "waterline term ½ρgζ² (strip)",
        "velocity term −½ρ|∇φ|² (strip)",
        "waterline + velocity (consistent incident FK)",
        "moving, sectional − linear",
        "moving, waterline term on ζ_r (strip)",
        "moving, diffraction force at the moved position − at rest",
        "moving, sectional + diffraction second-order parts",
    ];
    println!(
        "\n| record | band K std, MN·m | band Y std, kN | roll caused, 6 DOF, ° | roll caused, roll only, ° |\n|---|---|---|---|---|"
    );
    for (r, name) in names.iter().enumerate() {
        if r == 2 && !with_panel {
            continue;
        }
        println!(
            "| {name} | {} | {} | {} | {} |",
            stat(&|x| x.moment[r]),
            stat(&|x| x.sway[r]),
            stat(&|x| x.roll6[r]),
            stat(&|x| x.roll1[r])
        );
    }
    println!(
        "mean sway force, kN: captive {}, moving {}",
        stat(&|x| x.mean_sway_kn[0]),
        stat(&|x| x.mean_sway_kn[1])
    );
    if with_free {
        println!(
            "free run (sectional): band roll std {}°, total {}°, μ mean {}°, min {}°, max {}°",
            stat(&|x| x.free[0]),
            stat(&|x| x.free[1]),
            stat(&|x| x.free[2]),
            stat(&|x| x.free[3]),
            stat(&|x| x.free[4])
        );
    }
    Ok(())
}
