//! Speed figures: physics real-time factor with arm + cabinet + grasp contacts, and the time
//! to render the three 640x480 RGB-D cameras: the whole image, and frame after frame at 30 Hz
//! through the scripted episode with the twin node's per-camera cache (only changed tiles cast).
//! `cargo run --release -p twinloop-twin --example bench_twin -- [THREADS] [RENDER_REPS]`
use std::time::Instant;
use twinloop_twin::camera::{default_rig, render_cached, Intrinsics, RenderCache};
use twinloop_twin::objects::Split;
use twinloop_twin::script::{plan_grasp_and_move, sample};
use twinloop_twin::world::{EpisodeSpec, Task, World, WorldConfig};

/// Process CPU time (user + system, all threads) in seconds, from /proc/self/stat: robust to
/// other load on a shared machine, unlike wall time.
fn cpu_s() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let after = stat.rsplit_once(')').map(|x| x.1).unwrap_or("");
    let f: Vec<f64> = after
        .split_whitespace()
        .filter_map(|x| x.parse().ok())
        .collect();
    // Fields 14 and 15 (utime, stime) are at 11 and 12 after the ')' (state is not numeric).
    (f.get(10).copied().unwrap_or(0.0) + f.get(11).copied().unwrap_or(0.0)) / 100.0
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let threads: usize = a.first().map(|s| s.parse()).transpose()?.unwrap_or(2);
    let reps: usize = a.get(1).map(|s| s.parse()).transpose()?.unwrap_or(30);
    let mut w = World::with_default_robot(WorldConfig::default())?;
    let info = w.reset(EpisodeSpec {
        split: Split::Train,
        object_index: 1,
        seed: 1,
        task: Task::OpenDrawer,
    })?;
    let plan = plan_grasp_and_move(&w, 0.23)?;
    let end = plan.last().map(|p| p.t_s).unwrap_or(0.0);
    // Physics: the scripted episode at 1 kHz, commands at 100 Hz; the contact phase is
    // timed separately (fingers on the handle, drawer moving).
    let (mut t, mut contact_wall, mut contact_sim) = (0.0, 0.0, 0.0);
    let t0 = Instant::now();
    let c0 = cpu_s();
    while t < end {
        if let Some((q, g)) = sample(&plan, t) {
            w.set_arm_command(&q, &[])?;
            w.set_gripper(g)?;
        }
        let s = Instant::now();
        w.step(0.01);
        if t >= 4.5 {
            contact_wall += s.elapsed().as_secs_f64();
            contact_sim += 0.01;
        }
        t += 0.01;
    }
    let wall = t0.elapsed().as_secs_f64();
    let physics_cpu = cpu_s() - c0;
    let steps = w.physics_steps() as f64;
    let success = w.task_status().map(|s| s.success).unwrap_or(false);

    let rig = default_rig(info.point_indicator_m, Intrinsics::realsense(640, 480));
    w.render_cameras(&rig, threads)?;
    // Minimum and median over repetitions: the minimum is robust to other load on the box.
    let mut times = vec![];
    let c1 = cpu_s();
    for _ in 0..reps.max(1) {
        let t1 = Instant::now();
        std::hint::black_box(w.render_cameras(&rig, threads)?);
        times.push(t1.elapsed().as_secs_f64() * 1000.0);
    }
    let render_cpu_ms = (cpu_s() - c1) * 1000.0 / reps.max(1) as f64;
    times.sort_by(f64::total_cmp);
    let render_ms = times[0];
    let render_median_ms = times[times.len() / 2];
    let prims = w.render_scene().len();

    // The same episode again, the cameras at 30 Hz of sim time through the cache.
    let info2 = w.reset(EpisodeSpec {
        split: Split::Train,
        object_index: 1,
        seed: 1,
        task: Task::OpenDrawer,
    })?;
    let rig = default_rig(info2.point_indicator_m, Intrinsics::realsense(640, 480));
    let mut caches = vec![RenderCache::default(); rig.len()];
    let (mut t, mut next_frame) = (0.0, 0.0);
    let (mut sets, mut cached_wall, mut cached_cpu, mut cast, mut all) = (0, 0.0, 0.0, 0, 0);
    while t < end {
        if let Some((q, g)) = sample(&plan, t) {
            w.set_arm_command(&q, &[])?;
            w.set_gripper(g)?;
        }
        w.step(0.01);
        t += 0.01;
        if t >= next_frame {
            next_frame += 1.0 / 30.0;
            let scene = w.render_scene();
            let (t1, c1) = (Instant::now(), cpu_s());
            for (cam, cache) in rig.iter().zip(&mut caches) {
                std::hint::black_box(render_cached(cam, &scene, threads, sets, cache)?);
                let (c, a) = cache.last_tiles_cast();
                cast += c;
                all += a;
            }
            cached_wall += t1.elapsed().as_secs_f64();
            cached_cpu += cpu_s() - c1;
            sets += 1;
        }
    }
    let per_set = |x: f64| x * 1000.0 / sets.max(1) as f64;
    println!(
        "{{\"physics_steps_per_s\": {:.0}, \"rtf_episode\": {:.2}, \"rtf_grasp_phase\": {:.2}, \"rtf_cpu_time\": {:.2}, \"episode_success\": {success}, \"render_three_640x480_ms\": {render_ms:.2}, \"render_three_640x480_median_ms\": {render_median_ms:.2}, \"render_three_640x480_cpu_ms\": {render_cpu_ms:.1}, \"cached_30hz_sets\": {sets}, \"cached_30hz_ms_per_set\": {:.2}, \"cached_30hz_cpu_ms_per_set\": {:.1}, \"cached_30hz_tiles_cast\": {:.3}, \"render_threads\": {threads}, \"primitives\": {prims}, \"point_indicator\": \"{:.4},{:.4},{:.4}\"}}",
        steps / wall,
        t / wall,
        contact_sim / contact_wall,
        t / physics_cpu.max(1e-9),
        per_set(cached_wall),
        per_set(cached_cpu),
        cast as f64 / all.max(1) as f64,
        info.point_indicator_m[0],
        info.point_indicator_m[1],
        info.point_indicator_m[2]
    );
    Ok(())
}
