//! The roll of the RoPax in long-crested irregular waves against the frequency-domain
//! linear estimate from the engine's own coefficients (docs/linear-check.md): one line
//! per seed and the mean and range over the seeds.
//!
//! Run: `cargo run --release --example linear_check -- FK SPEED_KN MU_DEG HS_M T1_S
//! SEEDS RECORD_S [EXTRA]`, e.g. `… -- linear 0 90 4.8 5.9 1,2,3 2000`. FK is the
//! `froude_krylov` key (`sectional`, `panel`, `linear`); MU_DEG the relative heading
//! (0 following, 90 waves travelling to starboard); EXTRA further top-level keys of the
//! simulation file, `;`-separated (e.g. `equations_of_motion = "seed"`). The ship heads
//! north; zero speed is a free ship, a forward speed course keeping (PD autopilot).
//! A transient of 200 s is run before the record. The environment variable
//! `LINEAR_CHECK_SHIP` names another ship file (a variant of the RoPax).

use std::path::Path;

use rollrisk::simulation::Simulation;

/// Run time before the record, s (five roll decay times 1/(ζ ω_φ) ≈ 60 s of ζ 0.05).
const TRANSIENT_S: f64 = 200.0;

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    anyhow::ensure!(
        args.len() >= 7,
        "usage: linear_check FK SPEED_KN MU_DEG HS_M T1_S SEEDS RECORD_S [EXTRA]"
    );
    let (fk, speed_kn, mu_deg, hs, t1) = (
        args[0].as_str(),
        args[1].parse::<f64>()?,
        args[2].parse::<f64>()?,
        args[3].parse::<f64>()?,
        args[4].parse::<f64>()?,
    );
    let seeds: Vec<u64> = args[5]
        .split(',')
        .map(str::parse)
        .collect::<Result<_, _>>()?;
    let record_s: f64 = args[6].parse()?;
    let extra = args.get(7).map_or(String::new(), |e| e.replace(';', "\n"));
    // The ship file: the RoPax, or the file named by LINEAR_CHECK_SHIP (a variant).
    let ship = std::env::var_os("LINEAR_CHECK_SHIP").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/ropax.toml"),
        std::path::PathBuf::from,
    );
    let manoeuvre = if speed_kn > 0.0 {
        format!("type = \"course_keeping\"\nspeed_kn = {speed_kn}\ncourse_deg = 0.0")
    } else {
        "type = \"free\"".to_string()
    };
    let dir = tempfile::tempdir()?;
    let mut rows = Vec::new();
    for seed in seeds {
        let text = format!(
            "ship = \"{}\"\nduration_s = {}\ndt_s = 0.05\noutput_interval_s = 0.5\n\
             froude_krylov = \"{fk}\"\n{extra}\n[manoeuvre]\n{manoeuvre}\n\
             [waves]\nspectrum = \"jonswap\"\nhs_m = {hs}\nt1_s = {t1}\ngamma = 3.3\n\
             direction_deg = {mu_deg}\ncomponents = 150\nseed = {seed}\n",
            ship.display(),
            TRANSIENT_S + record_s
        );
        let path = dir.path().join(format!("run{seed}.toml"));
        std::fs::write(&path, text)?;
        let sim = Simulation::from_file(&path)?;
        let outcome = sim.run_to_end();
        let c = sim.linear_check(&outcome, TRANSIENT_S, 0.10)?;
        println!(
            "seed {seed}: roll std {:.3}° vs linear {:.3}° (ratio {:.3}; spectrum mean {:.3}°), \
             near ω_φ {:.1} % vs {:.1} % (waves {:.2} %), v std {:.3} vs {:.3} m/s, \
             heave {:.3} vs {:.3} m, μ {:.1}° [{:.1}, {:.1}], U {:.2} m/s, end {:?}",
            c.roll_std_deg,
            c.linear_roll_std_deg,
            c.roll_std_deg / c.linear_roll_std_deg,
            c.linear_roll_std_mean_deg,
            100.0 * c.roll_share_near_resonance,
            100.0 * c.linear_roll_share_near_resonance,
            100.0 * c.wave_share_near_resonance,
            c.sway_velocity_std_m_s[0],
            c.sway_velocity_std_m_s[1],
            c.heave_std_m[0],
            c.heave_std_m[1],
            c.heading_deg[0],
            c.heading_deg[1],
            c.heading_deg[2],
            c.speed_m_s,
            outcome.end,
        );
        println!(
            "  wave band {:.3}–{:.3} rad/s: roll {:.4}° vs {:.4}° (ratio {:.3}), below it {:.4}°; \
             v {:.4} vs {:.4} m/s, below it {:.4} m/s; heave {:.4} vs {:.4} m; \
             near ω_φ untapered {:.1} %",
            c.wave_band_rad_s[0],
            c.wave_band_rad_s[1],
            c.roll_std_in_wave_band_deg[0],
            c.roll_std_in_wave_band_deg[1],
            c.roll_std_in_wave_band_deg[0] / c.roll_std_in_wave_band_deg[1],
            c.roll_std_below_wave_band_deg,
            c.sway_velocity_std_in_wave_band_m_s[0],
            c.sway_velocity_std_in_wave_band_m_s[1],
            c.sway_velocity_std_below_wave_band_m_s,
            c.heave_std_in_wave_band_m[0],
            c.heave_std_in_wave_band_m[1],
            100.0 * c.roll_share_near_resonance_untapered,
        );
        rows.push(c);
    }
    let stat = |f: &dyn Fn(&rollrisk::simulation::LinearCheck) -> f64| {
        let v: Vec<f64> = rows.iter().map(f).collect();
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let (lo, hi) = v
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        format!("{mean:.3} [{lo:.3}, {hi:.3}]")
    };
    println!(
        "mean [range] over {} seeds: roll std {}°, linear {}°, ratio {}, share near ω_φ {} vs linear {}; \
         wave band: roll ratio {}, below it {}°; v {} vs {} m/s, below it {} m/s, \
         share near ω_φ untapered {}",
        rows.len(),
        stat(&|c| c.roll_std_deg),
        stat(&|c| c.linear_roll_std_deg),
        stat(&|c| c.roll_std_deg / c.linear_roll_std_deg),
        stat(&|c| c.roll_share_near_resonance),
        stat(&|c| c.linear_roll_share_near_resonance),
        stat(&|c| c.roll_std_in_wave_band_deg[0] / c.roll_std_in_wave_band_deg[1]),
        stat(&|c| c.roll_std_below_wave_band_deg),
        stat(&|c| c.sway_velocity_std_in_wave_band_m_s[0]),
        stat(&|c| c.sway_velocity_std_in_wave_band_m_s[1]),
        stat(&|c| c.sway_velocity_std_below_wave_band_m_s),
        stat(&|c| c.roll_share_near_resonance_untapered),
    );
    Ok(())
}
