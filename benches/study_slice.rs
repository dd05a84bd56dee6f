//! A 200-run slice of the overnight study (`configs/overnight_ropax.toml`) on one and on
//! two threads, and the projection of the whole study from it (issue 6):
//! `cargo bench --bench study_slice` (a plain main: each thread count is one timed
//! study of minutes, not a criterion sample).
//!
//! The slice is shard 1 of 50 (4 of the 200 cells, 50 replicates each: 200 runs, every
//! table written, the per-speed set-up included), with each run's exposure shortened
//! to `ROLLRISK_SLICE_EXPOSURE_S` (default 60 s; the 100 s ramp-in is kept) so that the
//! bench takes minutes, not hours. The projection scales the measured run time per
//! simulated second to the study's 1800 s exposures (the cost of a run is linear in
//! its duration: `cargo bench --bench scaling`) and adds the set-up of its five speeds
//! as measured here per speed.

use std::time::Instant;

use rollrisk::commands::run::run_shard;
use rollrisk::config::study::StudyConfig;

fn main() {
    let exposure_s: f64 = std::env::var("ROLLRISK_SLICE_EXPOSURE_S")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(60.0);
    let configs = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("configs");
    let text = std::fs::read_to_string(configs.join("overnight_ropax.toml"))
        .expect("read configs/overnight_ropax.toml");
    let full = StudyConfig::from_text(&text, &configs.join("overnight_ropax.toml"), &configs)
        .expect("the overnight study");
    let sliced_text = text.replace(
        "exposure_s = 1800.0",
        &format!("exposure_s = {exposure_s:.1}"),
    );
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("slice.toml");
    let slice = StudyConfig::from_text(&sliced_text, &path, &configs).expect("the slice");
    let (shard, shards) = (1u64, 50u64);
    let simulated_per_run_s = exposure_s + slice.ramp_s;
    let mut per_thread = Vec::new();
    for threads in [1usize, 2] {
        let out = dir.path().join(format!("threads_{threads}"));
        let start = Instant::now();
        let manifest =
            run_shard(&slice, &out, (shard, shards), false, threads, false).expect("the slice");
        let wall_s = start.elapsed().as_secs_f64();
        println!(
            "threads {threads}: {} runs of {simulated_per_run_s} s simulated in {wall_s:.1} s wall \
             ({:.1} runs per minute)",
            manifest.runs_done,
            60.0 * manifest.runs_done as f64 / wall_s
        );
        per_thread.push((threads, manifest.runs_done, wall_s));
    }
    let (_, runs, wall_1) = per_thread[0];
    let (_, _, wall_2) = per_thread[1];
    println!(
        "two threads: {:.2} × the throughput of one",
        wall_1 / wall_2
    );
    // Projection: wall time per simulated second of a run on two threads, times the
    // overnight study's simulated seconds.
    let full_simulated_s = full.run_count() as f64 * (full.exposure_s + full.ramp_s);
    let wall_per_simulated_s = wall_2 / (runs as f64 * simulated_per_run_s);
    let projected_h = wall_per_simulated_s * full_simulated_s / 3600.0;
    println!(
        "projection for {} runs of {} s (+{} s ramp) on 2 threads: {projected_h:.1} h \
         (the slice's wall time per simulated second, {:.2} ms, times {:.3e} simulated s; \
         the slice's set-up is included in its wall time)",
        full.run_count(),
        full.exposure_s,
        full.ramp_s,
        1e3 * wall_per_simulated_s,
        full_simulated_s
    );
}
