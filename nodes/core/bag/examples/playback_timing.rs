//! Playback timing error of the Scheduler driving a real sleep loop on the twin's recording
//! schedule (1 kHz joint states + 6 camera streams at 30 Hz).
//! Usage: playback_timing SECONDS RATE   (prints one JSON line per wait strategy)
#[path = "../benches/workload.rs"]
mod workload;

use std::time::{Duration, Instant};
use twinloop_bag::{PlaybackSettings, Scheduler, Step};
use twinloop_common::stats::percentile_sorted;

/// Sleeps until `wait_ns` from now; `spin_ns` > 0 sleeps short and spins the rest.
fn wait(clock: &Instant, wait_ns: u64, spin_ns: u64) {
    let target = clock.elapsed().as_nanos() as u64 + wait_ns;
    if wait_ns > spin_ns {
        std::thread::sleep(Duration::from_nanos(wait_ns - spin_ns));
    }
    while (clock.elapsed().as_nanos() as u64) < target {
        std::hint::spin_loop();
    }
}

/// Linux wakes a sleeping thread up to its timer slack (50 us by default) late, to batch
/// wake-ups; 1 ns asks for the exact time. Returns whether it took.
fn set_timer_slack_ns(ns: u64) -> bool {
    #[cfg(target_os = "linux")]
    {
        const PR_SET_TIMERSLACK: std::ffi::c_int = 29;
        extern "C" {
            fn prctl(option: std::ffi::c_int, ...) -> std::ffi::c_int;
        }
        // SAFETY: PR_SET_TIMERSLACK takes one unsigned long and only affects this thread.
        unsafe { prctl(PR_SET_TIMERSLACK, ns as std::ffi::c_ulong) == 0 }
    }
    #[cfg(not(target_os = "linux"))]
    {
        let _ = ns;
        false
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let seconds: u64 = args.get(1).map(|s| s.parse()).transpose()?.unwrap_or(3);
    let rate: f64 = args.get(2).map(|s| s.parse()).transpose()?.unwrap_or(1.0);
    let log_times: Vec<u64> = workload::schedule(seconds)
        .into_iter()
        .map(|(_, t)| t)
        .collect();
    for (name, spin_ns, slack_ns) in [
        ("sleep", 0u64, 50_000u64),
        ("sleep, timer slack 1 ns", 0, 1),
        ("sleep+spin 200us", 200_000, 50_000),
    ] {
        set_timer_slack_ns(slack_ns);
        let clock = Instant::now();
        let now = || clock.elapsed().as_nanos() as u64;
        let settings = PlaybackSettings {
            rate,
            ..Default::default()
        };
        let mut s = Scheduler::new(log_times.clone(), &settings, now())?;
        let mut late_ns = Vec::with_capacity(log_times.len());
        loop {
            match s.next(now()) {
                Step::Publish { due_wall_ns, .. } => {
                    late_ns.push(now().saturating_sub(due_wall_ns))
                }
                Step::Wait { ns } => wait(&clock, ns, spin_ns),
                Step::Paused | Step::Finished => break,
            }
        }
        late_ns.sort_unstable();
        // Nearest-rank, in us (0 when nothing was published).
        let us = |q| percentile_sorted(&late_ns, q).map_or(0.0, |ns| ns as f64 / 1000.0);
        println!(
            "{{\"strategy\": \"{name}\", \"rate\": {rate}, \"messages\": {}, \"p50_us\": {:.1}, \"p99_us\": {:.1}, \"max_us\": {:.1}}}",
            late_ns.len(),
            us(50.0),
            us(99.0),
            us(100.0)
        );
    }
    Ok(())
}
