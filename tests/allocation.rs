//! No allocation inside the time step (issue 6): a counting global allocator wraps the
//! system one for this test binary alone, and a seed-case run in waves (turning circle,
//! 150 components, sectional Froude–Krylov, radiation memory, rudder, propeller) is
//! stepped after a warm-up while the count is watched.
//!
//! Its own test binary, because a global allocator is one per binary and the counter
//! must not see other tests' threads.

use std::alloc::{GlobalAlloc, Layout, System};
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

use rollrisk::control::manoeuvre::ManoeuvreController;
use rollrisk::control::steering::SteeringGear;
use rollrisk::simulation::Simulation;

/// The system allocator, counting every allocation and reallocation.
struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

// SAFETY: every call is forwarded to `System` unchanged; the counter is an atomic.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: the caller's contract is `System`'s.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: as above.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: as above.
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// The memory paths of the radiation force: the convolution and the state-space
/// approximation.
fn simulation_file(dir: &Path, memory_model: Option<&str>) -> std::path::PathBuf {
    let ship = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/ropax.toml");
    let memory_line = memory_model.map_or(String::new(), |m| format!("memory_model = \"{m}\"\n"));
    let text = format!(
        "ship = {ship:?}\nduration_s = 160.0\ndt_s = 0.05\noutput_interval_s = 0.5\n\
         memory_s = 60.0\n{memory_line}\n\
         [manoeuvre]\ntype = \"turning_circle\"\nspeed_kn = 16.5\ncourse_deg = 0.0\n\
         rudder_deg = 35.0\nside = \"starboard\"\nexecute_s = 40.0\n\n\
         [propulsion]\ncontrol = \"speed\"\n\n\
         [waves]\nspectrum = \"jonswap\"\nhs_m = 4.8\nt1_s = 5.9\ndirection_deg = 180.0\n\
         components = 150\nseed = 1\n"
    );
    let path = dir.join("alloc_run.toml");
    std::fs::write(&path, text).expect("write the simulation file");
    path
}

/// Steps 401 … 3200 (the rudder is put over at step 800, the speed governor with its
/// feed-forward stepped every step) allocate nothing: the
/// counter is read in the observer after the warm-up and at the end of the run.
#[test]
fn inv_the_time_step_allocates_nothing_after_warm_up() {
    let dir = tempfile::tempdir().expect("temp dir");
    for memory_model in [None, Some("state_space")] {
        let prepared =
            Simulation::from_file(&simulation_file(dir.path(), memory_model)).expect("prepare");
        let cfg = &prepared.config;
        let gear = SteeringGear {
            angle_rad: 0.0,
            max_angle_rad: prepared.ship.rudder_max_rad,
            max_rate_rad_s: prepared.ship.rudder_rate_rad_s,
        };
        assert!(prepared.governor.is_some(), "the run holds its speed");
        let mut controller =
            ManoeuvreController::new(cfg.manoeuvre, gear, prepared.propeller_rps, cfg.course_rad)
                .with_governor(prepared.governor.clone());
        let initial = prepared
            .ship
            .initial_state(cfg.speed_m_s, cfg.course_rad, 0.0);
        let mut simulator = prepared.simulator.clone();
        let warm_up_steps = 400u64;
        let mut step = 0u64;
        let mut at_warm_up = 0u64;
        let mut last_roll = 0.0f64;
        let end = simulator.run(initial, cfg.duration_s, &mut controller, |_, state, _| {
            if step == warm_up_steps {
                at_warm_up = ALLOCATIONS.load(Ordering::Relaxed);
            }
            last_roll = state.roll_rad();
            step += 1;
        });
        let at_end = ALLOCATIONS.load(Ordering::Relaxed);
        assert!(
            at_warm_up > 1000,
            "the counter counts (the set-up allocates)"
        );
        assert_eq!(end, rollrisk::dynamics::simulate::RunEnd::Completed);
        assert_eq!(step, 3201, "the observer sees t = 0 and every step");
        assert!(last_roll.abs() > 1e-3, "the ship moves in the waves");
        assert_eq!(
            at_end - at_warm_up,
            0,
            "{:?}: {} allocations in {} steps after the warm-up",
            memory_model,
            at_end - at_warm_up,
            step - 1 - warm_up_steps
        );
    }
}
