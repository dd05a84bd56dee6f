//! Sine and cosine of a block of phases: `f64::sin_cos` against the branch-free
//! polynomial of [`rollrisk::trig`], in the portable build (plain arithmetic) and in the
//! AVX2 + FMA build (fused), as the force models dispatch them.
//!
//! Run: `cargo bench --bench trig`. Throughput is in phases per second.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rollrisk::trig::{Arith, BLOCK, Fused, Plain, Simd, sin_cos_slice};

fn blocks<A: Arith>(theta: &[f64], sin: &mut [f64], cos: &mut [f64]) {
    for ((t, s), c) in theta
        .chunks(BLOCK)
        .zip(sin.chunks_mut(BLOCK))
        .zip(cos.chunks_mut(BLOCK))
    {
        sin_cos_slice::<A>(black_box(t), s, c);
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn blocks_avx2_fma(theta: &[f64], sin: &mut [f64], cos: &mut [f64]) {
    blocks::<Fused>(theta, sin, cos);
}

fn trig(c: &mut Criterion) {
    let theta: Vec<f64> = (0..150 * BLOCK).map(|i| 0.731 * i as f64 - 900.0).collect();
    let mut sin = vec![0.0; theta.len()];
    let mut cos = vec![0.0; theta.len()];
    let mut group = c.benchmark_group("trig");
    group.throughput(Throughput::Elements(theta.len() as u64));
    group.bench_function("std_sin_cos", |b| {
        b.iter(|| {
            for ((t, s), c) in theta.iter().zip(&mut sin).zip(&mut cos) {
                (*s, *c) = black_box(*t).sin_cos();
            }
        })
    });
    group.bench_function("polynomial_portable", |b| {
        b.iter(|| blocks::<Plain>(&theta, &mut sin, &mut cos))
    });
    #[cfg(target_arch = "x86_64")]
    if Simd::detect() == Simd::Avx2Fma {
        group.bench_function("polynomial_avx2_fma", |b| {
            // SAFETY: the CPU has AVX2 and FMA (Simd::detect).
            b.iter(|| unsafe { blocks_avx2_fma(&theta, &mut sin, &mut cos) })
        });
    }
    group.finish();
}

criterion_group!(benches, trig);
criterion_main!(benches);
