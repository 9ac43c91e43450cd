//! Approximate time synchronization of three cameras; time is an input.

use twinloop_fusion::{ApproxSync, SyncConfig, SyncEvent, SyncedSet};

const MS: i64 = 1_000_000;

fn sets<T>(events: &[SyncEvent<T>]) -> Vec<&SyncedSet<T>> {
    events
        .iter()
        .filter_map(|e| match e {
            SyncEvent::Set(s) => Some(s),
            _ => None,
        })
        .collect()
}

/// Stamp jitter of camera `c` at frame `i`: deterministic, within +-4 ms.
fn jitter(c: usize, i: i64) -> i64 {
    (((i * 7 + c as i64 * 13) % 9) - 4) * MS
}

#[test]
fn jittered_30hz_streams_pair_up_once_each() {
    let config = SyncConfig {
        slop_s: 0.01,
        ..SyncConfig::default()
    };
    let mut sync = ApproxSync::new(3, config, 0).unwrap();
    let mut got = Vec::new();
    for i in 0..90i64 {
        // Arrival order rotates between cameras; each frame arrives 5 ms after its stamp.
        for k in 0..3 {
            let c = ((i as usize) + k) % 3;
            let stamp = i * 33 * MS + jitter(c, i);
            let ev = sync
                .push(c, stamp, (i * 10 + c as i64) as u32, stamp + 5 * MS)
                .unwrap();
            got.extend(sets(&ev).into_iter().cloned());
        }
    }
    assert!(got.len() >= 88, "only {} sets", got.len());
    let mut used = std::collections::HashSet::new();
    for s in &got {
        assert_eq!(s.frames.len(), 3);
        assert!(!s.partial);
        let stamps: Vec<i64> = s.frames.iter().map(|f| f.1).collect();
        let spread = stamps.iter().max().unwrap() - stamps.iter().min().unwrap();
        assert!(spread <= 10 * MS, "spread {spread}");
        assert_eq!(s.stamp_ns, *stamps.iter().max().unwrap());
        for (cam, _, payload) in &s.frames {
            assert_eq!(*payload % 10, *cam as u32, "frame of the wrong camera");
            assert!(used.insert(*payload), "frame {payload} used twice");
        }
        // One frame index per set: the three cameras' frames of the same tick.
        let ticks: Vec<u32> = s.frames.iter().map(|f| f.2 / 10).collect();
        assert!(ticks.iter().all(|t| *t == ticks[0]), "{ticks:?}");
    }
}

#[test]
fn stamps_farther_apart_than_slop_never_pair() {
    let config = SyncConfig {
        slop_s: 0.01,
        ..SyncConfig::default()
    };
    let mut sync = ApproxSync::new(2, config, 0).unwrap();
    for i in 0..30i64 {
        let t = i * 33 * MS;
        assert!(sets(&sync.push(0, t, 0, t).unwrap()).is_empty());
        // Camera 1 runs 15 ms behind camera 0: more than the slop.
        assert!(sets(&sync.push(1, t + 15 * MS, 1, t + 16 * MS).unwrap()).is_empty());
    }
}

#[test]
fn silent_camera_is_reported_and_the_others_go_on() {
    let config = SyncConfig {
        camera_timeout_s: 0.2,
        ..SyncConfig::default()
    };
    let mut sync = ApproxSync::new(3, config, 0).unwrap();
    let mut events = Vec::new();
    let tick =
        |sync: &mut ApproxSync<u32>, i: i64, cams: &[usize], events: &mut Vec<SyncEvent<u32>>| {
            for &c in cams {
                events.extend(
                    sync.push(c, i * 33 * MS, c as u32, i * 33 * MS + MS)
                        .unwrap(),
                );
            }
        };
    for i in 0..10 {
        tick(&mut sync, i, &[0, 1, 2], &mut events);
    }
    assert_eq!(sets(&events).len(), 10);
    events.clear();
    // Camera 2 stops. Until the timeout nothing is fused; then it is reported once and the other
    // two are fused without it.
    for i in 10..30 {
        tick(&mut sync, i, &[0, 1], &mut events);
    }
    let silent: Vec<_> = events
        .iter()
        .filter(|e| matches!(e, SyncEvent::CameraSilent { camera: 2, .. }))
        .collect();
    assert_eq!(silent.len(), 1, "{events:?}");
    if let SyncEvent::CameraSilent { silent_for_s, .. } = silent[0] {
        assert!(*silent_for_s > 0.2 && *silent_for_s < 0.25);
    }
    let partial = sets(&events);
    assert!(partial.len() >= 12, "{} partial sets", partial.len());
    assert!(partial
        .iter()
        .all(|s| s.partial && s.frames.iter().map(|f| f.0).collect::<Vec<_>>() == [0, 1]));
    assert_eq!(sync.silent_cameras(), vec![2]);
    // It comes back: resumed, and full sets again.
    events.clear();
    for i in 30..35 {
        tick(&mut sync, i, &[0, 1, 2], &mut events);
    }
    let resumed = events
        .iter()
        .position(|e| *e == SyncEvent::CameraResumed { camera: 2 })
        .expect("camera 2 resumed");
    // Sets after the comeback include it again.
    let full = sets(&events[resumed..]);
    assert!(full.len() >= 4 && full.iter().all(|s| !s.partial && s.frames.len() == 3));
}

#[test]
fn strict_mode_waits_for_all_cameras_and_poll_reports_silence() {
    let config = SyncConfig {
        camera_timeout_s: 0.1,
        continue_without_silent: false,
        ..SyncConfig::default()
    };
    let mut sync: ApproxSync<u32> = ApproxSync::new(2, config, 0).unwrap();
    // Nobody publishes at all: poll with the clock reports both once.
    assert!(sync.poll(50 * MS).is_empty());
    let ev = sync.poll(150 * MS);
    assert_eq!(ev.len(), 2);
    assert!(sync.poll(300 * MS).is_empty());
    let mut n = 0;
    for i in 10..20i64 {
        n += sets(&sync.push(0, i * 33 * MS, 0, i * 33 * MS).unwrap()).len();
    }
    assert_eq!(n, 0, "strict mode must not fuse a partial set");
    let ev = sync.push(1, 19 * 33 * MS, 1, 19 * 33 * MS).unwrap();
    assert!(ev.contains(&SyncEvent::CameraResumed { camera: 1 }));
    assert_eq!(sets(&ev).len(), 1);
}

#[test]
fn bad_config_and_camera_index_are_errors() {
    for c in [
        SyncConfig {
            slop_s: -1.0,
            ..SyncConfig::default()
        },
        SyncConfig {
            camera_timeout_s: 0.0,
            ..SyncConfig::default()
        },
        SyncConfig {
            queue_len: 0,
            ..SyncConfig::default()
        },
    ] {
        assert!(ApproxSync::<u8>::new(3, c, 0)
            .unwrap_err()
            .to_string()
            .starts_with("sync config: "));
    }
    assert!(ApproxSync::<u8>::new(0, SyncConfig::default(), 0).is_err());
    let mut s = ApproxSync::new(2, SyncConfig::default(), 0).unwrap();
    assert_eq!(
        s.push(5, 0, 0u8, 0).unwrap_err().to_string(),
        "camera index 5 out of range (have 2)"
    );
    // Stamps going backwards (a restarted driver) do not wedge the queue.
    s.push(0, 100 * MS, 1, 0).unwrap();
    s.push(0, 50 * MS, 2, 0).unwrap();
    let ev = s.push(1, 50 * MS, 3, 0).unwrap();
    assert_eq!(sets(&ev).len(), 1);
    assert_eq!(sets(&ev)[0].frames[0].2, 2);
}

proptest::proptest! {
    /// Arbitrary arrival sequences (any stamps, any receive times) never panic, never reuse a
    /// frame and never emit a set wider than the slop.
    #[test]
    fn arbitrary_streams_keep_the_invariants(
        pushes in proptest::collection::vec((0usize..3, -5i64..200, 0i64..300), 0..200),
        extreme in proptest::bool::ANY,
    ) {
        let config = SyncConfig { slop_s: 0.01, camera_timeout_s: 0.05, ..SyncConfig::default() };
        let mut sync = ApproxSync::new(3, config, 0).unwrap();
        let mut used = std::collections::HashSet::new();
        for (n, (cam, stamp_ms, now_ms)) in pushes.into_iter().enumerate() {
            let stamp = if extreme && n % 7 == 0 { [i64::MIN, i64::MAX][n % 2] } else { stamp_ms * MS };
            for e in sync.push(cam, stamp, n, now_ms * MS).unwrap() {
                if let SyncEvent::Set(s) = e {
                    let lo = s.frames.iter().map(|f| f.1).min().unwrap();
                    let hi = s.frames.iter().map(|f| f.1).max().unwrap();
                    proptest::prop_assert!(hi.abs_diff(lo) <= 10 * MS as u64);
                    for f in &s.frames {
                        proptest::prop_assert!(used.insert(f.2), "frame {} reused", f.2);
                    }
                }
            }
        }
    }
}
