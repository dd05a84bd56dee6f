//! The standard run in waves (`configs/bench_standard.toml`: RoPax, 1800 s at dt 0.05 s,
//! 150 wave components, 60 s memory, sectional Froude–Krylov, course keeping at 16.5 kn
//! in stern-quartering seas) through the `simulate` command's execution, one force
//! evaluation in waves, and the floor of a force evaluation: (stations) × (wave
//! components) phasor evaluations a_j cos(ω_j t − k_j ξ_s + ε_j), summed.
//!
//! Run: `RAYON_NUM_THREADS=1 cargo bench --bench seaway`. The standard run's throughput
//! in "elements/s", one element per simulated second, is the real-time factor on one
//! core. One RK4 step costs four force evaluations, so the floor of a run is
//! 4 × 36 000 × floor; the ratio of a force evaluation to the floor is printed.

use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rollrisk::forces::seaway::{FroudeKrylovModel, ShipForces};
use rollrisk::forces::{Actuators, ForceModel};
use rollrisk::simulation::Simulation;
use rollrisk::trig::{Arith, Plain, Simd};

fn repo(path: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// Σ_s Σ_j a_j cos(ω_j t − k_j ξ_s + ε_j): the phasor work of one force evaluation.
fn phasor_floor(omega: &[f64], k: &[f64], a: &[f64], eps: &[f64], xi: &[f64], t: f64) -> f64 {
    let mut sum = 0.0;
    for &x in xi {
        for j in 0..omega.len() {
            let (s, c) = (omega[j] * t - k[j] * x + eps[j]).sin_cos();
            sum += a[j] * c + 1e-3 * s;
        }
    }
    sum
}

/// The same sum with the engine's branch-free sin/cos ([`rollrisk::trig`]), as the
/// force model dispatches it: the vectorised floor.
fn phasor_floor_polynomial<A: Arith>(
    omega: &[f64],
    k: &[f64],
    a: &[f64],
    eps: &[f64],
    xi: &[f64],
    t: f64,
) -> f64 {
    // Lane blocks of 4 (the remainder, 2 of 150 components, dropped: a floor).
    let (omega, k, a, eps) = (
        omega.as_chunks::<4>().0,
        k.as_chunks::<4>().0,
        a.as_chunks::<4>().0,
        eps.as_chunks::<4>().0,
    );
    let mut sum = 0.0;
    for &x in xi {
        let mut lanes = [0.0; 4];
        for (((w, k), a), e) in omega.iter().zip(k).zip(a).zip(eps) {
            for l in 0..4 {
                let (s, c) = A::sin_cos(A::mul_add(w[l], t, A::mul_add(-k[l], x, e[l])));
                lanes[l] += a[l] * c + 1e-3 * s;
            }
        }
        sum += lanes.iter().sum::<f64>();
    }
    sum
}

/// The floor on AVX2 + FMA: four components per register, the engine's four-lane
/// sin/cos ([`rollrisk::trig::avx2::sin_cos4`]), the phase by two multiply-adds and the
/// sum by two, in two independent accumulators (the compiler does not vectorise the
/// scalar polynomial's quadrant selection, so [`phasor_floor_polynomial`] is not a
/// vector floor on this path).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn phasor_floor_avx2_fma(
    omega: &[f64],
    k: &[f64],
    a: &[f64],
    eps: &[f64],
    xi: &[f64],
    t: f64,
) -> f64 {
    use std::arch::x86_64::{
        _mm256_add_pd, _mm256_fmadd_pd, _mm256_loadu_pd, _mm256_set1_pd, _mm256_setzero_pd,
        _mm256_storeu_pd,
    };
    // Lane blocks of 4 (the remainder, 2 of 150 components, dropped: a floor).
    let blocks = omega.len() / 4;
    let time = _mm256_set1_pd(t);
    let small = _mm256_set1_pd(1e-3);
    let mut total = 0.0;
    for &x in xi {
        let minus_x = _mm256_set1_pd(-x);
        let mut acc = [_mm256_setzero_pd(); 2];
        for b in 0..blocks {
            let at = 4 * b;
            // SAFETY: at + 4 ≤ 4 · blocks ≤ len of each slice (equal lengths).
            let (w, kk, aa, e) = unsafe {
                (
                    _mm256_loadu_pd(omega.as_ptr().add(at)),
                    _mm256_loadu_pd(k.as_ptr().add(at)),
                    _mm256_loadu_pd(a.as_ptr().add(at)),
                    _mm256_loadu_pd(eps.as_ptr().add(at)),
                )
            };
            let theta = _mm256_fmadd_pd(w, time, _mm256_fmadd_pd(kk, minus_x, e));
            let (sin, cos) = rollrisk::trig::avx2::sin_cos4(theta);
            let lane = b % 2;
            acc[lane] = _mm256_fmadd_pd(aa, cos, _mm256_fmadd_pd(small, sin, acc[lane]));
        }
        let mut lanes = [0.0; 4];
        // SAFETY: `lanes` holds four f64.
        unsafe { _mm256_storeu_pd(lanes.as_mut_ptr(), _mm256_add_pd(acc[0], acc[1])) };
        total += lanes.iter().sum::<f64>();
    }
    total
}

/// The vectorised floor on the best instruction set of this CPU.
fn vector_floor(omega: &[f64], k: &[f64], a: &[f64], eps: &[f64], xi: &[f64], t: f64) -> f64 {
    #[cfg(target_arch = "x86_64")]
    if Simd::detect() == Simd::Avx2Fma {
        // SAFETY: the CPU has AVX2 and FMA (Simd::detect).
        return unsafe { phasor_floor_avx2_fma(omega, k, a, eps, xi, t) };
    }
    phasor_floor_polynomial::<Plain>(omega, k, a, eps, xi, t)
}

fn seaway(c: &mut Criterion) {
    let prepared = match Simulation::from_file(&repo("configs/bench_standard.toml")) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("cannot prepare the standard run: {e}");
            return;
        }
    };
    let Some(setup) = prepared.seaway.as_ref() else {
        eprintln!("the standard run is not in waves");
        return;
    };
    let stations = match &setup.model.froude_krylov {
        FroudeKrylovModel::Sectional(m) => m.station_counts().0,
        FroudeKrylovModel::Panel(_) | FroudeKrylovModel::Linear(_) => 0,
    };
    let waves = &setup.waves;
    let n = waves.omega_rad_s.len();
    let xi: Vec<f64> = (0..stations)
        .map(|s| -75.0 + 150.0 * s as f64 / stations.max(1) as f64)
        .collect();
    let mut state = prepared.ship.initial_state(8.0, 0.0, 5f64.to_radians());
    state.nu[1] = -0.3;
    state.eta[2] += 0.2;
    let actuators = Actuators {
        rudder_rad: 0.05,
        propeller_rps: prepared.propeller_rps,
    };
    let forces = &prepared.simulator.forces;

    // The ratio, measured once here (criterion reports each figure as well): seconds
    // per call of `f` at 2000 times 0.05 s apart.
    let reps = 2000;
    let per_call = |f: &dyn Fn(f64) -> f64| {
        let t0 = Instant::now();
        for i in 0..reps {
            black_box(f(100.0 + f64::from(i) * 0.05));
        }
        t0.elapsed().as_secs_f64() / f64::from(reps)
    };
    let force_s = per_call(&|t| forces.evaluate(black_box(&state), &actuators, t).force_n.x);
    let floor_s = per_call(&|t| {
        phasor_floor(
            &waves.omega_rad_s,
            &waves.wavenumber_per_m,
            &waves.amplitude_m,
            &waves.phase_rad,
            black_box(&xi),
            t,
        )
    });
    let vector_floor_s = per_call(&|t| {
        vector_floor(
            &waves.omega_rad_s,
            &waves.wavenumber_per_m,
            &waves.amplitude_m,
            &waves.phase_rad,
            black_box(&xi),
            t,
        )
    });
    eprintln!(
        "force evaluation {:.1} µs; floor ({stations} stations × {n} components phasors) with std sin_cos {:.1} µs (ratio {:.2}), vectorised {:.1} µs (ratio {:.2})",
        1e6 * force_s,
        1e6 * floor_s,
        force_s / floor_s,
        1e6 * vector_floor_s,
        force_s / vector_floor_s
    );

    // The same forces with the diffraction table of the approach speed alone (before
    // the table by speed, issue 21): the cost of the interpolation in speed (the state's
    // u = 8 m/s lies between two tabulated speeds), measured in the same run.
    let frozen = {
        let mut model = setup.model.clone();
        model.excitation_by_speed = None;
        let mut sea = model
            .start_run(waves, prepared.config.dt_s)
            .expect("the standard run's waves");
        if let Some(d) = prepared
            .simulator
            .forces
            .sea
            .as_ref()
            .and_then(|s| s.roll_disturbance())
        {
            sea.set_roll_disturbance(Some(d.clone()));
        }
        ShipForces::in_waves(
            prepared.ship.forces.clone(),
            sea,
            &prepared.simulator.mass.added,
        )
    };
    if let Some(sea) = &forces.sea {
        sea.fill_tables();
    }
    if let Some(sea) = &frozen.sea {
        sea.fill_tables();
    }
    let by_speed_s = per_call(&|t| forces.evaluate(black_box(&state), &actuators, t).force_n.x);
    let frozen_s = per_call(&|t| frozen.evaluate(black_box(&state), &actuators, t).force_n.x);
    eprintln!(
        "force evaluation with the diffraction table by speed {:.1} µs, with the approach speed's alone {:.1} µs (ratio {:.3})",
        1e6 * by_speed_s,
        1e6 * frozen_s,
        by_speed_s / frozen_s
    );

    let mut group = c.benchmark_group("seaway");
    group.bench_function("force_evaluation_in_waves_approach_speed_table", |b| {
        b.iter(|| frozen.evaluate(black_box(&state), black_box(&actuators), 100.0))
    });
    group.bench_function("force_evaluation_in_waves", |b| {
        b.iter(|| forces.evaluate(black_box(&state), black_box(&actuators), 100.0))
    });
    // One RK4 step in waves: four force evaluations, the mass matrix solves and the
    // state updates (the memory history is pushed by the run loop, not here).
    group.bench_function("rk4_step_in_waves", |b| {
        b.iter(|| {
            prepared
                .simulator
                .step(black_box(&state), black_box(&actuators), 100.0)
        })
    });
    group.bench_function("phasor_floor", |b| {
        b.iter(|| {
            phasor_floor(
                &waves.omega_rad_s,
                &waves.wavenumber_per_m,
                &waves.amplitude_m,
                &waves.phase_rad,
                black_box(&xi),
                100.0,
            )
        })
    });
    group.bench_function("phasor_floor_vectorised", |b| {
        b.iter(|| {
            vector_floor(
                &waves.omega_rad_s,
                &waves.wavenumber_per_m,
                &waves.amplitude_m,
                &waves.phase_rad,
                black_box(&xi),
                100.0,
            )
        })
    });
    group.sample_size(10);
    group.throughput(Throughput::Elements(prepared.config.duration_s as u64));
    group.bench_function("standard_run_1800s", |b| {
        b.iter(|| black_box(&prepared).run_to_end())
    });
    // The whole of `rollrisk simulate` but the output files: the strip theory, the
    // kernels and the run's tables, then the run.
    group.bench_function("standard_run_1800s_with_setup", |b| {
        b.iter(
            || match Simulation::from_file(&repo("configs/bench_standard.toml")) {
                Ok(p) => Some(black_box(&p).run_to_end()),
                Err(_) => None,
            },
        )
    });
    group.finish();
}

criterion_group!(benches, seaway);
criterion_main!(benches);
