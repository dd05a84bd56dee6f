//! Excitation and response of the RoPax per sector of relative wave heading at a held
//! speed (docs/linear-check.md, "Per sector at 16.5 kn"): why the largest roll of the
//! seed turning circle falls in the sector it does.
//!
//! Per relative heading μ (0 following, 90 waves travelling to starboard, 180 head
//! seas: the convention of `stats::sectors` and summary.json `roll_by_heading`):
//! - frequency domain, from the run's own linear model
//!   (`Simulation::linear_seakeeping`, `hydro::linear_response`) and the sea's
//!   spectrum (the ensemble mean): the share of the wave variance met within ±10 % of
//!   ω_φ, the linear roll excitation σ_X₄ = (Σ S(ω)Δω |X₄(ω, μ)|²)^½ overall and of the
//!   components met within ±10 % of ω_φ, the linear roll std and its share near ω_φ;
//! - time domain, straight course (PD autopilot) at the speed held by the governor
//!   (`[propulsion] control = "speed"`), per wave-force model and seed, after a 200 s
//!   transient: roll std, max |φ|, mean φ, the share of the roll variance near ω_φ, the
//!   mean over non-overlapping windows of each of WINDOWS_S of the largest |φ| in the window (the
//!   largest roll to expect in a passage of that length), the mean speed and heading.
//!
//! Run: `cargo run --release --example sector_evidence -- FKS SPEED_KN HS_M T1_S SEEDS
//! RECORD_S MUS [WINDOWS_S]`, e.g. `… -- sectional,linear 16.5 4.8 5.9 1,2,3 1800
//! 0,30,45,60,90,120,150,180 20,40`. FKS are `froude_krylov` values, comma-separated.
//! The sea is JONSWAP γ 3.3 with 150 components, as the seed case.

use std::path::Path;

use rollrisk::hydro::linear_response::SeaComponents;
use rollrisk::simulation::Simulation;
use rollrisk::waves::spectrum::Spectrum;

/// Run time before the record, s (five roll decay times 1/(ζ ω_φ) ≈ 60 s of ζ 0.05).
const TRANSIENT_S: f64 = 200.0;
/// The band about ω_φ, as a fraction of ω_φ.
const BAND: f64 = 0.10;

/// Mean and range of `v`, formatted with `digits` decimals.
fn mean_range(v: &[f64], digits: usize) -> String {
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    format!("{mean:.digits$} [{lo:.digits$}, {hi:.digits$}]")
}

/// The mean over non-overlapping windows of `window` samples of the largest |x| in the
/// window (windows that do not fit at the end are left out); `None` if none fits.
fn mean_window_max(x: &[f64], window: usize) -> Option<f64> {
    if window == 0 || x.len() < window {
        return None;
    }
    let maxima: Vec<f64> = x
        .chunks_exact(window)
        .map(|w| w.iter().fold(0.0f64, |m, v| m.max(v.abs())))
        .collect();
    Some(maxima.iter().sum::<f64>() / maxima.len() as f64)
}

/// One time-domain record's figures.
struct Row {
    roll_std_deg: f64,
    max_roll_deg: f64,
    mean_roll_deg: f64,
    share_near: f64,
    window_max_deg: Vec<f64>,
    linear_roll_std_deg: f64,
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    anyhow::ensure!(
        args.len() >= 7,
        "usage: sector_evidence FKS SPEED_KN HS_M T1_S SEEDS RECORD_S MUS [WINDOWS_S]"
    );
    let fks: Vec<&str> = args[0].split(',').collect();
    let (speed_kn, hs, t1) = (
        args[1].parse::<f64>()?,
        args[2].parse::<f64>()?,
        args[3].parse::<f64>()?,
    );
    let seeds: Vec<u64> = args[4]
        .split(',')
        .map(str::parse)
        .collect::<Result<_, _>>()?;
    let record_s: f64 = args[5].parse()?;
    let mus: Vec<f64> = args[6]
        .split(',')
        .map(str::parse)
        .collect::<Result<_, _>>()?;
    let windows_s: Vec<f64> = args
        .get(7)
        .map_or("20,40", String::as_str)
        .split(',')
        .map(str::parse)
        .collect::<Result<_, _>>()?;
    let ship = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/ropax.toml");
    let spectrum = Spectrum::jonswap(hs, t1, 3.3)?;
    let (lo, hi) = spectrum.energy_band_rad_s();
    let sea = SeaComponents::from_spectrum(&spectrum, lo, hi, 4001)?;
    let dir = tempfile::tempdir()?;
    let mut fd_rows = Vec::new();
    let mut td_rows = Vec::new();
    for &mu_deg in &mus {
        let mut fd_done = false;
        for &fk in &fks {
            let mut rows = Vec::new();
            for &seed in &seeds {
                let text = format!(
                    "ship = \"{}\"\nduration_s = {}\ndt_s = 0.05\noutput_interval_s = 0.5\n\
                     froude_krylov = \"{fk}\"\n\
                     [manoeuvre]\ntype = \"course_keeping\"\nspeed_kn = {speed_kn}\n\
                     course_deg = 0.0\n[propulsion]\ncontrol = \"speed\"\n\
                     [waves]\nspectrum = \"jonswap\"\nhs_m = {hs}\nt1_s = {t1}\n\
                     gamma = 3.3\ndirection_deg = {mu_deg}\ncomponents = 150\nseed = {seed}\n",
                    ship.display(),
                    TRANSIENT_S + record_s
                );
                let path = dir.path().join(format!("run{seed}.toml"));
                std::fs::write(&path, text)?;
                let sim = Simulation::from_file(&path)?;
                let outcome = sim.run_to_end();
                let c = sim.linear_check(&outcome, TRANSIENT_S, BAND)?;
                let omega_roll = c.roll_frequency_rad_s;
                if !fd_done {
                    // The frequency domain at the approach speed and the fixed heading.
                    let linear = sim.linear_seakeeping()?;
                    let u = speed_kn * 0.514_444;
                    let mu = mu_deg.to_radians();
                    let r = linear.response(&sea, u, mu)?;
                    let (total, near) =
                        linear.excitation_variance(&sea, u, mu, omega_roll, BAND)?;
                    let line = format!(
                        "| {mu_deg:.0}° | {:.1} % | {:.2} | {:.3} ({:.1} %) | {:.2} | {:.0} % |",
                        100.0 * r.wave_share_near(omega_roll, BAND),
                        total[3].sqrt() * 1e-6,
                        near[3].sqrt() * 1e-6,
                        100.0 * near[3] / total[3],
                        r.std_of(3).to_degrees(),
                        100.0 * r.share_near(3, omega_roll, BAND),
                    );
                    println!("FD μ {mu_deg}: ω_φ {omega_roll:.4} rad/s {line}");
                    fd_rows.push(line);
                    fd_done = true;
                }
                let rec = &outcome.recording;
                let from = rec.t_s.partition_point(|&t| t < TRANSIENT_S);
                let roll: Vec<f64> = rec.eta[from..].iter().map(|e| e[3]).collect();
                let dt = rec.t_s[1] - rec.t_s[0];
                let row = Row {
                    roll_std_deg: c.roll_std_deg,
                    max_roll_deg: roll.iter().fold(0.0f64, |m, v| m.max(v.abs())).to_degrees(),
                    mean_roll_deg: (roll.iter().sum::<f64>() / roll.len() as f64).to_degrees(),
                    share_near: c.roll_share_near_resonance,
                    window_max_deg: windows_s
                        .iter()
                        .map(|w| {
                            mean_window_max(&roll, (w / dt).round() as usize)
                                .unwrap_or(f64::NAN)
                                .to_degrees()
                        })
                        .collect(),
                    linear_roll_std_deg: c.linear_roll_std_deg,
                };
                println!(
                    "TD μ {mu_deg} {fk} seed {seed}: roll std {:.3}° (linear {:.3}°), max |φ| \
                     {:.2}°, mean φ {:.2}°, near ω_φ {:.1} %, mean max in {windows_s:?} s {:.2?}°, \
                     U {:.2} m/s, μ {:.1}° [{:.1}, {:.1}], end {:?}",
                    row.roll_std_deg,
                    row.linear_roll_std_deg,
                    row.max_roll_deg,
                    row.mean_roll_deg,
                    100.0 * row.share_near,
                    row.window_max_deg,
                    c.speed_m_s,
                    c.heading_deg[0],
                    c.heading_deg[1],
                    c.heading_deg[2],
                    outcome.end,
                );
                rows.push(row);
            }
            let col = |f: &dyn Fn(&Row) -> f64, d: usize| {
                mean_range(&rows.iter().map(f).collect::<Vec<_>>(), d)
            };
            let line = format!(
                "| {mu_deg:.0}° | {fk} | {} | {} | {} | {} | {} | {} |",
                col(&|r| r.roll_std_deg, 2),
                col(&|r| r.roll_std_deg / r.linear_roll_std_deg, 2),
                col(&|r| r.max_roll_deg, 1),
                (0..windows_s.len())
                    .map(|k| col(&|r| r.window_max_deg[k], 1))
                    .collect::<Vec<_>>()
                    .join(" / "),
                col(&|r| 100.0 * r.share_near, 0),
                col(&|r| r.mean_roll_deg, 2),
            );
            println!("{line}");
            td_rows.push(line);
        }
    }
    println!(
        "\n| μ | wave share near ω_φ | σ_X₄ all, MN·m | σ_X₄ near ω_φ, MN·m (share of σ_X₄²) \
         | linear roll std, ° | linear share near ω_φ |\n|---|---|---|---|---|---|"
    );
    for l in &fd_rows {
        println!("{l}");
    }
    println!(
        "\n| μ | FK | roll std, ° | TD/linear | max |φ|, ° | mean max in {windows_s:?} s, ° \
         | share near ω_φ, % | mean φ, ° |\n|---|---|---|---|---|---|---|---|"
    );
    for l in &td_rows {
        println!("{l}");
    }
    Ok(())
}
