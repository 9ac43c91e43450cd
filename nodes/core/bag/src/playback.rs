//! Playback timing, pure: every call takes `now_ns` (a monotonic wall clock in ns, read by the
//! caller), so the node adapter owns sleeping and publishing and tests need no clock.

use serde::Deserialize;

use crate::BagError;

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlaybackSettings {
    /// Playback speed: 2.0 plays twice as fast as recorded.
    pub rate: f64,
    /// Start this far into the bag (from its first message).
    pub start_offset_ns: u64,
    /// Start over after the last message, with no gap.
    pub loop_playback: bool,
}

impl Default for PlaybackSettings {
    fn default() -> Self {
        PlaybackSettings {
            rate: 1.0,
            start_offset_ns: 0,
            loop_playback: false,
        }
    }
}

fn check_rate(rate: f64) -> Result<(), BagError> {
    if rate.is_finite() && rate > 0.0 && rate <= 1000.0 {
        Ok(())
    } else {
        Err(BagError::Playback(format!(
            "rate must be in (0, 1000], got {rate}"
        )))
    }
}

/// Maps bag time to wall time: at wall `anchor_wall_ns` the bag was at `anchor_bag_ns`.
#[derive(Debug, Clone, PartialEq)]
pub struct PlaybackClock {
    rate: f64,
    anchor_wall_ns: u64,
    anchor_bag_ns: u64,
    paused: bool,
}

impl PlaybackClock {
    /// Playback is at bag time `bag_ns` at wall time `now_ns`.
    pub fn new(bag_ns: u64, rate: f64, now_ns: u64) -> Result<Self, BagError> {
        check_rate(rate)?;
        Ok(PlaybackClock {
            rate,
            anchor_wall_ns: now_ns,
            anchor_bag_ns: bag_ns,
            paused: false,
        })
    }

    pub fn rate(&self) -> f64 {
        self.rate
    }
    pub fn is_paused(&self) -> bool {
        self.paused
    }

    /// The bag time being played at `now_ns` (what `/clock` publishes); frozen while paused.
    pub fn bag_time_ns(&self, now_ns: u64) -> u64 {
        if self.paused {
            return self.anchor_bag_ns;
        }
        let elapsed = now_ns.saturating_sub(self.anchor_wall_ns) as f64 * self.rate;
        self.anchor_bag_ns.saturating_add(elapsed as u64)
    }

    /// When a message logged at `bag_ns` is due; `None` while paused. Messages before the
    /// anchor are due at once.
    pub fn wall_time_ns(&self, bag_ns: u64) -> Option<u64> {
        if self.paused {
            return None;
        }
        let ahead = bag_ns.saturating_sub(self.anchor_bag_ns) as f64 / self.rate;
        Some(self.anchor_wall_ns.saturating_add(ahead.round() as u64))
    }

    pub fn pause(&mut self, now_ns: u64) {
        if !self.paused {
            self.anchor_bag_ns = self.bag_time_ns(now_ns);
            self.anchor_wall_ns = now_ns;
            self.paused = true;
        }
    }

    pub fn resume(&mut self, now_ns: u64) {
        if self.paused {
            self.anchor_wall_ns = now_ns;
            self.paused = false;
        }
    }

    /// Changes speed from `now_ns` on without a jump in bag time.
    pub fn set_rate(&mut self, rate: f64, now_ns: u64) -> Result<(), BagError> {
        check_rate(rate)?;
        self.anchor_bag_ns = self.bag_time_ns(now_ns);
        self.anchor_wall_ns = now_ns;
        self.rate = rate;
        Ok(())
    }

    /// Re-anchors so that bag time `bag_ns` plays at wall `wall_ns` (used to loop, or seek).
    pub fn jump(&mut self, bag_ns: u64, wall_ns: u64) {
        self.anchor_bag_ns = bag_ns;
        self.anchor_wall_ns = wall_ns;
    }
}

/// What to do next.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Step {
    /// Publish message `index` now; it was due at `due_wall_ns` (for lateness statistics).
    Publish {
        index: usize,
        due_wall_ns: u64,
    },
    /// Nothing is due for this long.
    Wait {
        ns: u64,
    },
    Paused,
    Finished,
}

/// Schedules a bag's messages (their log times, in log-time order as the reader yields them).
#[derive(Debug, Clone)]
pub struct Scheduler {
    log_times_ns: Vec<u64>,
    first: usize,
    cursor: usize,
    looping: bool,
    loops: u64,
    clock: PlaybackClock,
}

impl Scheduler {
    /// Starts playback at `now_ns`: the first message at or after the start offset is due at once.
    pub fn new(
        log_times_ns: Vec<u64>,
        settings: &PlaybackSettings,
        now_ns: u64,
    ) -> Result<Self, BagError> {
        let bag_start = log_times_ns.iter().copied().min().unwrap_or(0);
        let start = bag_start.saturating_add(settings.start_offset_ns);
        let first = log_times_ns
            .iter()
            .position(|&t| t >= start)
            .unwrap_or(log_times_ns.len());
        let clock = PlaybackClock::new(start, settings.rate, now_ns)?;
        Ok(Scheduler {
            log_times_ns,
            first,
            cursor: first,
            looping: settings.loop_playback,
            loops: 0,
            clock,
        })
    }

    pub fn clock(&self) -> &PlaybackClock {
        &self.clock
    }
    pub fn clock_mut(&mut self) -> &mut PlaybackClock {
        &mut self.clock
    }
    /// How many times playback has wrapped around.
    pub fn loops(&self) -> u64 {
        self.loops
    }

    pub fn next(&mut self, now_ns: u64) -> Step {
        if self.clock.is_paused() {
            return Step::Paused;
        }
        if self.cursor >= self.log_times_ns.len() {
            if !self.looping || self.first >= self.log_times_ns.len() {
                return Step::Finished;
            }
            // The loop's first message is due when the last one was: no gap, no catch-up burst.
            let last_due = self
                .log_times_ns
                .last()
                .and_then(|&t| self.clock.wall_time_ns(t))
                .unwrap_or(now_ns);
            let restart = self.log_times_ns.get(self.first).copied().unwrap_or(0);
            self.clock.jump(restart, last_due);
            self.cursor = self.first;
            self.loops += 1;
        }
        let Some(&t) = self.log_times_ns.get(self.cursor) else {
            return Step::Finished;
        };
        let Some(due) = self.clock.wall_time_ns(t) else {
            return Step::Paused;
        };
        if due <= now_ns {
            let index = self.cursor;
            self.cursor += 1;
            Step::Publish {
                index,
                due_wall_ns: due,
            }
        } else {
            Step::Wait { ns: due - now_ns }
        }
    }
}

impl Scheduler {
    /// rosbag2's play_next: while paused, the next message now (and bag time moves to it);
    /// `None` when not paused or at the end.
    pub fn play_next(&mut self, now_ns: u64) -> Option<usize> {
        if !self.clock.is_paused() {
            return None;
        }
        let &t = self.log_times_ns.get(self.cursor)?;
        self.clock.jump(t, now_ns);
        self.cursor += 1;
        Some(self.cursor - 1)
    }

    /// rosbag2's burst: while paused, up to `n` next messages now (0: the rest of the bag).
    pub fn burst(&mut self, n: u64, now_ns: u64) -> std::ops::Range<usize> {
        let start = self.cursor;
        while n == 0 || ((self.cursor - start) as u64) < n {
            if self.play_next(now_ns).is_none() {
                break;
            }
        }
        start..self.cursor
    }

    /// rosbag2's seek: playback goes on from bag time `bag_ns` (the first message at or after
    /// it is next), paused or not; false, and nothing changes, outside the bag's time range.
    pub fn seek(&mut self, bag_ns: u64, now_ns: u64) -> bool {
        let (Some(&first), Some(&last)) = (self.log_times_ns.first(), self.log_times_ns.last())
        else {
            return false;
        };
        if bag_ns < first || bag_ns > last {
            return false;
        }
        self.cursor = self.log_times_ns.partition_point(|&t| t < bag_ns);
        self.clock.jump(bag_ns, now_ns);
        true
    }
}

/// `/clock` ticks at a fixed wall-clock rate.
#[derive(Debug, Clone, PartialEq)]
pub struct ClockTicker {
    period_ns: u64,
    next_tick_ns: u64,
}

impl ClockTicker {
    /// First tick due at `now_ns`.
    pub fn new(hz: f64, now_ns: u64) -> Result<Self, BagError> {
        if !(hz.is_finite() && hz > 0.0 && hz <= 10_000.0) {
            return Err(BagError::Playback(format!(
                "clock rate must be in (0, 10000] Hz, got {hz}"
            )));
        }
        Ok(ClockTicker {
            period_ns: (1e9 / hz).round() as u64,
            next_tick_ns: now_ns,
        })
    }

    /// `Ok(bag_time)` to publish on `/clock` now, or `Err(wait_ns)` until the next tick. Ticks
    /// missed by more than a period are skipped rather than burst.
    pub fn poll(&mut self, clock: &PlaybackClock, now_ns: u64) -> Result<u64, u64> {
        if now_ns < self.next_tick_ns {
            return Err(self.next_tick_ns - now_ns);
        }
        self.next_tick_ns += self.period_ns;
        if self.next_tick_ns <= now_ns {
            let behind = (now_ns - self.next_tick_ns) / self.period_ns + 1;
            self.next_tick_ns += behind * self.period_ns;
        }
        Ok(clock.bag_time_ns(now_ns))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MS: u64 = 1_000_000;

    fn publish(index: usize, due_wall_ns: u64) -> Step {
        Step::Publish { index, due_wall_ns }
    }

    fn run_all(s: &mut Scheduler, mut now: u64, limit: usize) -> Vec<(usize, u64)> {
        let mut out = Vec::new();
        while out.len() < limit {
            match s.next(now) {
                Step::Publish { index, due_wall_ns } => out.push((index, due_wall_ns)),
                Step::Wait { ns } => now += ns,
                Step::Paused | Step::Finished => break,
            }
        }
        out
    }

    #[test]
    fn plays_with_recorded_spacing_scaled_by_rate() {
        let times = vec![1000 * MS, 1010 * MS, 1030 * MS];
        let settings = PlaybackSettings {
            rate: 2.0,
            ..Default::default()
        };
        let mut s = Scheduler::new(times, &settings, 5_000 * MS).unwrap();
        assert_eq!(s.next(5_000 * MS), publish(0, 5_000 * MS));
        assert_eq!(s.next(5_000 * MS), Step::Wait { ns: 5 * MS });
        assert_eq!(s.next(5_005 * MS), publish(1, 5_005 * MS));
        assert_eq!(s.next(5_020 * MS), publish(2, 5_015 * MS));
        assert_eq!(s.next(5_020 * MS), Step::Finished);
    }

    #[test]
    fn start_offset_skips_and_starts_immediately() {
        let times = vec![0, 100 * MS, 200 * MS, 300 * MS];
        let settings = PlaybackSettings {
            start_offset_ns: 150 * MS,
            ..Default::default()
        };
        let mut s = Scheduler::new(times, &settings, 0).unwrap();
        // Bag time 150 ms plays at wall 0, so the 200 ms message is due at 50 ms.
        assert_eq!(run_all(&mut s, 0, 10), vec![(2, 50 * MS), (3, 150 * MS)]);
    }

    #[test]
    fn pause_freezes_time_and_resume_shifts_schedule() {
        let mut s = Scheduler::new(vec![0, 100 * MS], &PlaybackSettings::default(), 0).unwrap();
        assert!(matches!(s.next(0), Step::Publish { index: 0, .. }));
        s.clock_mut().pause(40 * MS);
        assert_eq!(s.next(500 * MS), Step::Paused);
        assert_eq!(s.clock().bag_time_ns(900 * MS), 40 * MS);
        s.clock_mut().resume(1_000 * MS);
        assert_eq!(s.next(1_000 * MS), Step::Wait { ns: 60 * MS });
        assert_eq!(s.next(1_060 * MS), publish(1, 1_060 * MS));
    }

    #[test]
    fn play_next_burst_and_seek_as_rosbag2s_player() {
        let times: Vec<u64> = (0..10).map(|i| 1_000 * MS + i * 100 * MS).collect();
        let settings = PlaybackSettings {
            rate: 1.0,
            start_offset_ns: 0,
            loop_playback: false,
        };
        let mut s = Scheduler::new(times.clone(), &settings, 0).unwrap();
        assert_eq!(s.play_next(0), None, "only while paused");
        assert_eq!(s.next(0), publish(0, 0));
        s.clock_mut().pause(10 * MS);
        assert_eq!(s.play_next(10 * MS), Some(1));
        assert_eq!(
            s.clock().bag_time_ns(50 * MS),
            times[1],
            "bag time at the played message"
        );
        assert_eq!(s.next(20 * MS), Step::Paused);
        assert_eq!(s.burst(3, 30 * MS), 2..5);
        assert!(!s.seek(0, 40 * MS), "before the bag");
        assert!(!s.seek(times[9] + 1, 40 * MS), "after the bag");
        assert!(s.seek(times[7] - 50 * MS, 40 * MS));
        s.clock_mut().resume(100 * MS);
        // Message 7 is 50 ms of bag time after the seek point.
        assert_eq!(s.next(100 * MS), Step::Wait { ns: 50 * MS });
        assert_eq!(s.next(150 * MS), publish(7, 150 * MS));
        assert!(s.seek(times[2], 160 * MS), "back, while playing");
        assert_eq!(s.next(160 * MS), publish(2, 160 * MS));
        s.clock_mut().pause(170 * MS);
        assert_eq!(s.burst(0, 170 * MS), 3..10, "0: the rest");
        assert_eq!(s.play_next(180 * MS), None, "at the end");
    }

    #[test]
    fn loops_without_gap() {
        let settings = PlaybackSettings {
            loop_playback: true,
            ..Default::default()
        };
        let mut s = Scheduler::new(vec![10 * MS, 20 * MS, 30 * MS], &settings, 0).unwrap();
        let got = run_all(&mut s, 0, 7);
        let idx: Vec<usize> = got.iter().map(|g| g.0).collect();
        assert_eq!(idx, vec![0, 1, 2, 0, 1, 2, 0]);
        let due: Vec<u64> = got.iter().map(|g| g.1 / MS).collect();
        assert_eq!(due, vec![0, 10, 20, 20, 30, 40, 40]);
        assert_eq!(s.loops(), 2);
    }

    #[test]
    fn rate_change_keeps_bag_time_continuous() {
        let mut c = PlaybackClock::new(0, 1.0, 0).unwrap();
        c.set_rate(4.0, 100 * MS).unwrap();
        assert_eq!(c.bag_time_ns(100 * MS), 100 * MS);
        assert_eq!(c.bag_time_ns(200 * MS), 500 * MS);
        assert!(c.set_rate(f64::NAN, 0).is_err());
        assert!(PlaybackClock::new(0, 0.0, 0).is_err());
        assert!(PlaybackClock::new(0, -1.0, 0).is_err());
    }

    #[test]
    fn empty_and_offset_past_end() {
        assert_eq!(
            Scheduler::new(vec![], &PlaybackSettings::default(), 0)
                .unwrap()
                .next(0),
            Step::Finished
        );
        let s = PlaybackSettings {
            start_offset_ns: 10 * MS,
            loop_playback: true,
            ..Default::default()
        };
        assert_eq!(
            Scheduler::new(vec![0, 1], &s, 0).unwrap().next(0),
            Step::Finished
        );
    }

    #[test]
    fn clock_ticks_at_rate_and_skips_missed() {
        let c = PlaybackClock::new(1_000 * MS, 0.5, 0).unwrap();
        let mut t = ClockTicker::new(100.0, 0).unwrap();
        assert_eq!(t.poll(&c, 0), Ok(1_000 * MS));
        assert_eq!(t.poll(&c, 4 * MS), Err(6 * MS));
        assert_eq!(t.poll(&c, 10 * MS), Ok(1_005 * MS));
        // 35 ms late: one tick, then the next is back on the 10 ms grid.
        assert_eq!(t.poll(&c, 55 * MS), Ok(1_000 * MS + 27_500_000));
        assert_eq!(t.poll(&c, 56 * MS), Err(4 * MS));
        assert!(ClockTicker::new(0.0, 0).is_err());
    }
}
