//! The roll of the RoPax in small irregular seas against the frequency-domain linear
//! estimate from the engine's own coefficients and excitation
//! ([`rollrisk::hydro::linear_response`], [`Simulation::linear_check`]; issue 21,
//! docs/linear-check.md).
//!
//! Long-crested JONSWAP (γ 3.3, 150 components) seas, the ship heading north; zero speed
//! a free ship, forward speed course keeping. Beam seas μ = 90° (waves travelling to
//! starboard) and stern-quartering seas μ = 45° (waves from the port quarter,
//! docs/CONVENTIONS.md §Frames). The time-domain roll std over a record after a 200 s
//! transient is compared, seed by seed, with the linear estimate for the same
//! realisation, Σ_j a_j²/2 |Ξ₄(ω_j, μ)|² (so the seed-to-seed scatter of the sea itself
//! drops out and what remains is the record's finite length and what the time domain
//! adds to the linear model), and the share of the roll variance within ±10 % of ω_φ
//! (periodogram of the record) with the linear model's share.
//!
//! The free ship at zero speed turns slowly out of the sea's direction with the linear
//! wave forces (no mean drift moment holds it beam on), so the linear estimate is taken
//! over the recorded headings ([`Simulation::linear_check`]).
//!
//! What is compared is the roll **in the wave-frequency band**, the encounter
//! frequencies of the realisation's components ([`LinearCheck::wave_band_rad_s`]; at zero
//! speed 0.58–5.64 rad/s): linear theory puts every bit of its response there and
//! nothing below it. The free, drifting and turning ship of the time domain also rolls
//! below the band: a slowly varying heel while it drifts and turns (< 0.05 rad/s) and
//! roll at ω_φ while it turns out of beam seas (a difference-frequency moment of its
//! second-order terms; which of them was not measured); in the
//! Hs 4.8 m beam case that is 0.08–0.11° of a 0.19–0.24° roll std (12–25 % of the
//! variance), which alone takes the total std 11–18 % above linear theory while the
//! wave-frequency band is within −4 … +5 % (docs/linear-check.md, "The Hs 4.8 m beam
//! case"). That part is not linear in the amplitude and not in the frequency-domain
//! model, so it is left out of the comparison with the linear model, not ignored: the
//! total std is still held to the same 15 % at Hs 1 m, where it is 4–6 % of the
//! variance, and the share of the roll variance near ω_φ to the linear share (below).
//!
//! How close a finite record can come: the record's variance of a sum of fixed-amplitude
//! components converges to Σ a_j²/2 |Ξ|² with cross terms of relative size
//! ~ 1/(Δω_jk T) between components closer than the response's bandwidth. For roll
//! resonant in a broad band the relative scatter of the variance estimate is
//! 1/√(B_e T) with the noise bandwidth B_e = π ζ ω_φ of the oscillator (Bendat & Piersol,
//! *Random Data*, 4th ed., Wiley 2010, §8.2): 17 % at 2000 s, 9 % on the std; in the
//! T1 5.9 s sea at zero speed the roll is at wave frequencies, where the record
//! converges much faster. The 15 % per seed is then a bound with room for the
//! record's scatter; the measured wave-band ratios are 0.92–1.06 over the grid, the
//! total at Hs 1 m 0.92–1.09 (docs/linear-check.md).

use crate::common::prepare_inline;
use rollrisk::simulation::{LinearCheck, Simulation};

/// Run time before the record, s: about three roll decay times 1/(ζ ω_φ) = 60 s
/// (ζ 0.05, ω_φ 0.33 rad/s), so the start leaves e^{-3} of its amplitude.
const TRANSIENT_S: f64 = 200.0;
/// Half-width of the band around ω_φ, as a fraction.
const BAND: f64 = 0.10;
/// The bound on |σ_TD/σ_linear − 1| per seed.
const TOLERANCE: f64 = 0.15;

/// One run: sea, heading, speed, model.
#[derive(Clone, Copy, Debug)]
struct Case {
    froude_krylov: &'static str,
    speed_kn: f64,
    mu_deg: f64,
    hs_m: f64,
    t1_s: f64,
    seed: u64,
    record_s: f64,
}

fn prepare(case: &Case) -> Simulation {
    let dir = tempfile::tempdir().expect("temp dir");
    let manoeuvre = if case.speed_kn > 0.0 {
        format!(
            "type = \"course_keeping\"\nspeed_kn = {}\ncourse_deg = 0.0",
            case.speed_kn
        )
    } else {
        "type = \"free\"".to_string()
    };
    prepare_inline(
        dir.path(),
        &format!(
            "duration_s = {}\ndt_s = 0.05\noutput_interval_s = 0.5\nfroude_krylov = \"{}\"\n\
             [manoeuvre]\n{manoeuvre}\n[waves]\nspectrum = \"jonswap\"\nhs_m = {}\n\
             t1_s = {}\ngamma = 3.3\ndirection_deg = {}\ncomponents = 150\nseed = {}\n",
            TRANSIENT_S + case.record_s,
            case.froude_krylov,
            case.hs_m,
            case.t1_s,
            case.mu_deg,
            case.seed
        ),
    )
}

/// Run `case` and compare it with the linear estimate.
fn check(case: &Case) -> LinearCheck {
    let sim = prepare(case);
    let outcome = sim.run_to_end();
    assert_eq!(
        outcome.end,
        rollrisk::dynamics::simulate::RunEnd::Completed,
        "{case:?}"
    );
    let c = sim
        .linear_check(&outcome, TRANSIENT_S, BAND)
        .expect("linear check");
    eprintln!(
        "{} {:4.1} kn μ {:3.0}° Hs {:.1} T1 {:4.1} seed {}: roll std {:.3}° vs linear {:.3}° \
         (×{:.3}; spectrum {:.3}°), wave band {:.3}° vs {:.3}° (×{:.3}), below it {:.3}°, \
         near ω_φ {:.1} % (untapered {:.1} %) vs {:.1} % (waves {:.2} %), \
         μ {:.1}° [{:.1}, {:.1}]",
        case.froude_krylov,
        case.speed_kn,
        case.mu_deg,
        case.hs_m,
        case.t1_s,
        case.seed,
        c.roll_std_deg,
        c.linear_roll_std_deg,
        c.roll_std_deg / c.linear_roll_std_deg,
        c.linear_roll_std_mean_deg,
        c.roll_std_in_wave_band_deg[0],
        c.roll_std_in_wave_band_deg[1],
        c.roll_std_in_wave_band_deg[0] / c.roll_std_in_wave_band_deg[1],
        c.roll_std_below_wave_band_deg,
        100.0 * c.roll_share_near_resonance,
        100.0 * c.roll_share_near_resonance_untapered,
        100.0 * c.linear_roll_share_near_resonance,
        100.0 * c.wave_share_near_resonance,
        c.heading_deg[0],
        c.heading_deg[1],
        c.heading_deg[2],
    );
    c
}

/// Run the cases on two threads (each run is deterministic, so the order does not
/// matter).
fn check_all(cases: &[Case]) -> Vec<LinearCheck> {
    let mut out: Vec<Option<LinearCheck>> = vec![None; cases.len()];
    std::thread::scope(|s| {
        for (chunk_cases, chunk_out) in cases
            .chunks(cases.len().div_ceil(2))
            .zip(out.chunks_mut(cases.len().div_ceil(2)))
        {
            s.spawn(move || {
                for (c, o) in chunk_cases.iter().zip(chunk_out.iter_mut()) {
                    *o = Some(check(c));
                }
            });
        }
    });
    out.into_iter().map(|c| c.expect("run")).collect()
}

/// The share of the roll variance near ω_φ agrees with the linear model's within the
/// periodogram's resolution: the Hann main lobe ±2 bins (±4π/T = ±0.0063 rad/s at
/// 2000 s) against a band of ±0.033 rad/s leaks at most about a fifth of what lies
/// within 0.0063 rad/s of either edge, and the record's scatter adds its own; an
/// absolute 0.1 is the bound used. It holds for the Hann share and for the untapered
/// one ([`LinearCheck::roll_share_near_resonance_untapered`]; its side lobes fall as
/// 1/k², ≈ 10⁻³ of a line 10 bins outside the band): the taper weights the middle of
/// the record, and a free ship turning out of beam seas rolls at ω_φ at its start
/// (Hs 4.8 m beam: untapered 9.5, 2.9, 9.7 % against the Hann 0.6, 1.2, 0.8 %), so
/// only the untapered share sees all of it.
const SHARE_TOLERANCE: f64 = 0.10;

/// Largest significant wave height, m, at which the total roll std (all frequencies)
/// is held to linear theory too: at Hs 1 m the time domain's roll below the wave band
/// is 4–6 % of its variance, at Hs 4.8 m 12–25 % (module docs).
const TOTAL_STD_MAX_HS_M: f64 = 1.0;

/// Assert the per-seed ratios and shares of `results` for `cases`: the roll std in the
/// wave-frequency band within [`TOLERANCE`] of the linear estimate in every case, the
/// total roll std too up to [`TOTAL_STD_MAX_HS_M`], the share near ω_φ within
/// [`SHARE_TOLERANCE`].
fn assert_linear(cases: &[Case], results: &[LinearCheck]) {
    let mut failures = Vec::new();
    for (case, c) in cases.iter().zip(results) {
        let band_ratio = c.roll_std_in_wave_band_deg[0] / c.roll_std_in_wave_band_deg[1];
        if (band_ratio - 1.0).abs() > TOLERANCE {
            failures.push(format!(
                "{case:?}: roll std ratio in the wave band {band_ratio:.3}"
            ));
        }
        let ratio = c.roll_std_deg / c.linear_roll_std_deg;
        if case.hs_m <= TOTAL_STD_MAX_HS_M && (ratio - 1.0).abs() > TOLERANCE {
            failures.push(format!("{case:?}: roll std ratio {ratio:.3}"));
        }
        for (name, share) in [
            ("tapered", c.roll_share_near_resonance),
            ("untapered", c.roll_share_near_resonance_untapered),
        ] {
            let d = share - c.linear_roll_share_near_resonance;
            if d.abs() > SHARE_TOLERANCE {
                failures.push(format!(
                    "{case:?}: share near ω_φ ({name}) {share:.3} vs linear {:.3}",
                    c.linear_roll_share_near_resonance
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The seeds of the release runs.
const SEEDS: [u64; 3] = [1, 2, 3];

/// The grid: zero speed (a free ship), beam and stern-quartering seas, JONSWAP T1 5.9 s
/// at Hs 1 m and 4.8 m, three seeds of 2000 s (the measurement of issue 21).
fn grid(froude_krylov: &'static str) -> Vec<Case> {
    let mut cases = Vec::new();
    for mu_deg in [90.0, 45.0] {
        for hs_m in [1.0, 4.8] {
            for seed in SEEDS {
                cases.push(Case {
                    froude_krylov,
                    speed_kn: 0.0,
                    mu_deg,
                    hs_m,
                    t1_s: 5.9,
                    seed,
                    record_s: 2000.0,
                });
            }
        }
    }
    cases
}

/// With the linear wave-force model (`froude_krylov = "linear"`: the excitation table's
/// Froude–Krylov force and linear restoring) the time domain must reproduce the
/// frequency domain within 15 % seed by seed in the wave-frequency band in every case
/// of the grid, and in the total roll std at Hs 1 m (module docs).
#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "release: cargo test --release --test main linear_irregular"
)]
fn val_linear_irregular_roll_with_linear_wave_forces() {
    let cases = grid("linear");
    let results = check_all(&cases);
    assert_linear(&cases, &results);
}

/// The short version for the debug suite: Hs 1 m beam seas at zero speed, linear wave
/// forces, one seed, 1200 s. The bound: the record's scatter of the std is about
/// 1/(2√(πζω_φ T)) = 7 % at 1200 s for all-resonant roll (module docs); in this sea
/// the roll is at wave frequencies, where it converges faster, so the 15 % holds
/// here too.
#[test]
fn val_linear_irregular_roll_short_record() {
    let case = Case {
        froude_krylov: "linear",
        speed_kn: 0.0,
        mu_deg: 90.0,
        hs_m: 1.0,
        t1_s: 5.9,
        seed: 1,
        record_s: 1200.0,
    };
    let c = check(&case);
    assert_linear(&[case], &[c]);
}
