//! Frequency-domain hydrodynamics benchmarks: Frank sections and strip theory for the
//! RoPax (≈ 56 immersed stations × 100 frequencies) and the 6×6 retardation kernels.
//!
//! Run: `cargo bench --bench hydro`.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Matrix6;
use rollrisk::commands::kernels::default_strip_frequencies;
use rollrisk::config::ship::ShipConfig;
use rollrisk::hydro::frank::FrankOptions;
use rollrisk::hydro::retardation::{KernelOptions, RetardationKernels};
use rollrisk::hydro::strip::StripModel;
use rollrisk::ship::Ship;

fn hydro(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/ropax.toml");
    let Ok(ship) = ShipConfig::from_file(&path).and_then(|cfg| Ship::from_config(&cfg)) else {
        eprintln!("cannot build the RoPax");
        return;
    };
    let Ok(model) = StripModel::new(
        &ship.hull,
        ship.draught_m,
        ship.lcg_m,
        ship.kg_m,
        FrankOptions::default(),
    ) else {
        eprintln!("cannot build the strip model");
        return;
    };
    let omega = default_strip_frequencies();
    let mut group = c.benchmark_group("hydro");
    group.sample_size(10);
    group.bench_function("strip_ropax_100_frequencies", |b| {
        b.iter(|| model.radiation(black_box(&omega), 0.0, 8.0e5))
    });
    let Ok(coeffs) = model.radiation(&omega, 0.0, 8.0e5) else {
        return;
    };
    group.bench_function("kernels_6x6", |b| {
        b.iter(|| {
            RetardationKernels::compute(
                black_box(&coeffs),
                Matrix6::zeros(),
                KernelOptions::default(),
            )
        })
    });
    group.finish();
}

criterion_group!(benches, hydro);
criterion_main!(benches);
