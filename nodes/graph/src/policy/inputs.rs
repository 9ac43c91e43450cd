//! Messages -> the runner's inputs, and the step schedule. Pure code: no DDS, nothing here
//! panics on a bad message.

use std::collections::VecDeque;
use twinloop_msgs::{JointState, PointCloud2};
use twinloop_policy::obs::ARM_DOF;
use twinloop_policy::JointObs;

/// Joint states kept for picking the one at a step's stamp (200 Hz x 0.64 s).
const JOINT_HISTORY: usize = 128;

/// Franka joint names for a prefix (`panda_`): 7 arm joints and the 2 fingers.
pub struct JointNames {
    arm: [String; ARM_DOF],
    fingers: [String; 2],
}

impl JointNames {
    pub fn new(prefix: &str) -> JointNames {
        JointNames {
            arm: std::array::from_fn(|i| format!("{prefix}joint{}", i + 1)),
            fingers: [
                format!("{prefix}finger_joint1"),
                format!("{prefix}finger_joint2"),
            ],
        }
    }
}

fn fingers_width(f: &[f64]) -> Option<f64> {
    match f {
        [a, b] => Some(a + b),
        [a] => Some(2.0 * a),
        _ => None,
    }
}

/// The opening from a gripper's `~/joint_states` (its finger joints).
pub fn gripper_width(js: &JointState, names: &JointNames) -> Option<f64> {
    let f: Vec<f64> = names
        .fingers
        .iter()
        .filter_map(|n| js.name.iter().position(|h| h == n))
        .filter_map(|k| js.position.get(k).copied())
        .collect();
    fingers_width(&f).filter(|w| w.is_finite())
}

/// `/joint_states` -> arm positions/velocities (velocities zero when absent) and the gripper
/// opening (both fingers, or twice the one given; `gripper_m`, the gripper's own
/// `~/joint_states`, when the message has no finger joints).
pub fn joint_obs(
    js: &JointState,
    names: &JointNames,
    gripper_m: Option<f64>,
) -> Result<JointObs, String> {
    if js.position.len() != js.name.len() {
        return Err(format!(
            "{} names but {} positions",
            js.name.len(),
            js.position.len()
        ));
    }
    let has_vel = js.velocity.len() == js.name.len();
    let index = |n: &str| js.name.iter().position(|h| h == n);
    let mut q = [0.0; ARM_DOF];
    let mut qd = [0.0; ARM_DOF];
    for (i, n) in names.arm.iter().enumerate() {
        let k = index(n).ok_or_else(|| format!("joint {n} missing (have {:?})", js.name))?;
        q[i] = js.position[k];
        if has_vel {
            qd[i] = js.velocity[k];
        }
    }
    let fingers: Vec<f64> = names
        .fingers
        .iter()
        .filter_map(|n| index(n))
        .map(|k| js.position[k])
        .collect();
    let gripper_width_m = match (fingers_width(&fingers), gripper_m) {
        (Some(w), _) | (None, Some(w)) => w,
        (None, None) => {
            return Err(format!(
                "no finger joint {:?} (and nothing yet on the gripper's joint_states)",
                names.fingers
            ))
        }
    };
    let obs = JointObs {
        stamp_s: js.header.stamp.as_secs_f64(),
        q,
        qd,
        gripper_width_m,
    };
    let finite = q.iter().chain(&qd).all(|v| v.is_finite()) && gripper_width_m.is_finite();
    if !finite {
        return Err("NaN or infinite joint values".into());
    }
    Ok(obs)
}

/// Recent joint states by stamp.
pub struct JointHistory {
    keep: usize,
    items: VecDeque<(i64, JointObs)>,
}

impl Default for JointHistory {
    fn default() -> Self {
        JointHistory::keeping(JOINT_HISTORY)
    }
}

impl JointHistory {
    /// A history of the newest `keep` states.
    pub fn keeping(keep: usize) -> JointHistory {
        JointHistory {
            keep: keep.max(1),
            items: VecDeque::new(),
        }
    }

    pub fn push(&mut self, stamp_ns: i64, j: JointObs) {
        if self.items.back().is_some_and(|(s, _)| *s > stamp_ns) {
            self.items.clear(); // time went back: another run
        }
        self.items.push_back((stamp_ns, j));
        while self.items.len() > self.keep {
            self.items.pop_front();
        }
    }

    /// The newest state stamped at or before `now_ns` (else the oldest one: the runner then
    /// judges its age).
    pub fn at(&self, now_ns: i64) -> Option<JointObs> {
        self.at_stamped(now_ns).map(|(_, j)| j)
    }

    /// [`JointHistory::at`] with the state's header stamp.
    pub fn at_stamped(&self, now_ns: i64) -> Option<(i64, JointObs)> {
        self.items
            .iter()
            .rev()
            .find(|(s, _)| *s <= now_ns)
            .or(self.items.front())
            .copied()
    }

    /// The state stamped exactly `stamp_ns`.
    pub fn exact(&self, stamp_ns: i64) -> Option<JointObs> {
        self.items
            .iter()
            .rev()
            .find(|(s, _)| *s == stamp_ns)
            .map(|(_, j)| *j)
    }

    pub fn clear(&mut self) {
        self.items.clear();
    }
}

/// The fused cloud, unpacked into buffers reused from step to step.
#[derive(Default, Clone)]
pub struct CloudBuf {
    pub stamp_s: f64,
    pub stamp_ns: i64,
    pub xyz_m: Vec<[f32; 3]>,
    pub rgb: Vec<[u8; 3]>,
}

impl CloudBuf {
    /// Unpacks a PointCloud2 in `base_frame` (fields x, y, z float32, optional PCL `rgb`).
    pub fn fill(&mut self, m: &PointCloud2, base_frame: &str) -> Result<(), String> {
        let frame = m.header.frame_id.trim_start_matches('/');
        if frame != base_frame {
            return Err(format!("cloud in frame `{frame}`, expected `{base_frame}`"));
        }
        let pts = m.to_xyzrgb().map_err(|e| e.to_string())?;
        self.xyz_m.clear();
        self.rgb.clear();
        self.xyz_m.extend(pts.iter().map(|p| p.xyz));
        self.rgb.extend(pts.iter().map(|p| p.rgb));
        self.stamp_ns = m.header.stamp.as_nanos();
        self.stamp_s = m.header.stamp.as_secs_f64();
        Ok(())
    }
}

/// When to step: on driving messages, by their stamps, once per control period. A message
/// is due when its stamp reaches the next slot (less a quarter period, so a stream at exactly
/// the control rate with some stamp jitter is never skipped); slots advance by one period, so
/// a faster stream (joint states at 200 Hz) gives exactly the control rate on average. The
/// schedule depends only on the stamps: the same messages give the same steps.
pub struct StepClock {
    period_ns: i64,
    next_ns: Option<i64>,
    last_ns: i64,
}

impl StepClock {
    pub fn new(rate_hz: f64) -> StepClock {
        StepClock {
            period_ns: ((1e9 / rate_hz).round() as i64).max(1),
            next_ns: None,
            last_ns: i64::MIN,
        }
    }

    pub fn due(&mut self, stamp_ns: i64) -> bool {
        // A stamp far behind the last one: time was reset (sim restart, bag loop).
        if stamp_ns < self.last_ns.saturating_sub(self.period_ns) {
            self.next_ns = None;
        }
        let due = match self.next_ns {
            None => true,
            Some(next) => stamp_ns.saturating_add(self.period_ns / 4) >= next,
        };
        if due {
            let mut next = self
                .next_ns
                .unwrap_or(stamp_ns)
                .saturating_add(self.period_ns);
            if next <= stamp_ns {
                next = stamp_ns.saturating_add(self.period_ns); // missed slots: skip them
            }
            self.next_ns = Some(next);
        }
        self.last_ns = stamp_ns;
        due
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use twinloop_msgs::{Header, PointField};

    fn js(names: &[&str], pos: &[f64]) -> JointState {
        JointState {
            header: Header::new(1_500_000_000, ""),
            name: names.iter().map(|s| s.to_string()).collect(),
            position: pos.to_vec(),
            ..Default::default()
        }
    }

    #[test]
    fn joint_history_by_stamp() {
        let names = JointNames::new("panda_");
        let mut n: Vec<String> = (1..=7).map(|i| format!("panda_joint{i}")).collect();
        n.push("panda_finger_joint1".into());
        let refs: Vec<&str> = n.iter().map(|s| s.as_str()).collect();
        let j = joint_obs(&js(&refs, &[0.0; 8]), &names, None).unwrap();
        let mut h = JointHistory::keeping(3);
        for s in [10, 20, 30, 40] {
            h.push(s, j);
        }
        assert_eq!(h.at_stamped(35).map(|(s, _)| s), Some(30));
        assert_eq!(h.at_stamped(5).map(|(s, _)| s), Some(20)); // oldest kept
        assert!(h.exact(30).is_some());
        assert!(h.exact(10).is_none() && h.exact(35).is_none());
    }

    #[test]
    fn joint_states_reorder_and_reject() {
        let names = JointNames::new("panda_");
        let mut n: Vec<String> = (1..=7).rev().map(|i| format!("panda_joint{i}")).collect();
        n.push("panda_finger_joint1".into());
        n.push("panda_finger_joint2".into());
        let refs: Vec<&str> = n.iter().map(|s| s.as_str()).collect();
        let pos = [7.0, 6.0, 5.0, 4.0, 3.0, 2.0, 1.0, 0.01, 0.02];
        let j = joint_obs(&js(&refs, &pos), &names, None).unwrap();
        assert_eq!(j.q, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]);
        assert_eq!(j.qd, [0.0; 7]);
        assert!((j.gripper_width_m - 0.03).abs() < 1e-12);
        assert!((j.stamp_s - 1.5).abs() < 1e-12);
        assert!(joint_obs(&js(&refs[..8], &pos[..8]), &names, None).is_ok()); // one finger
        assert!(joint_obs(&js(&refs[..7], &pos[..7]), &names, None).is_err()); // none
        let from_gripper = joint_obs(&js(&refs[..7], &pos[..7]), &names, Some(0.03)).unwrap();
        assert_eq!(from_gripper.gripper_width_m, 0.03);
        assert!(joint_obs(&js(&refs, &pos[..4]), &names, None).is_err());
        let mut nan = pos;
        nan[2] = f64::NAN;
        assert!(joint_obs(&js(&refs, &nan), &names, None).is_err());
        assert!(joint_obs(&js(&refs[1..], &pos[1..]), &names, None).is_err());
    }

    #[test]
    fn history_picks_by_stamp() {
        let mut h = JointHistory::default();
        let j = |s: f64| JointObs {
            stamp_s: s,
            q: [0.0; 7],
            qd: [0.0; 7],
            gripper_width_m: 0.0,
        };
        assert!(h.at(0).is_none());
        for k in 1..=3 {
            h.push(k * 10, j(k as f64));
        }
        assert_eq!(h.at(25).unwrap().stamp_s, 2.0);
        assert_eq!(h.at(5).unwrap().stamp_s, 1.0);
        assert_eq!(h.at(99).unwrap().stamp_s, 3.0);
    }

    #[test]
    fn step_clock_gives_the_control_rate() {
        // 200 Hz joint states -> 30 Hz steps.
        let mut c = StepClock::new(30.0);
        let steps = (0..2000).filter(|k| c.due(k * 5_000_000)).count();
        assert!((299..=301).contains(&steps), "{steps} steps in 10 s");
        // A 30 Hz stream with +-3 ms jitter: every message steps.
        let mut c = StepClock::new(30.0);
        let jitter = [0i64, 3, -3, 2, -2, 1];
        let steps = (0..300)
            .filter(|k| c.due(k * 33_333_333 + jitter[*k as usize % 6] * 1_000_000))
            .count();
        assert_eq!(steps, 300);
        // Repeated stamps never step twice; time going back restarts the schedule.
        let mut c = StepClock::new(30.0);
        assert!(c.due(1_000_000_000));
        assert!(!c.due(1_000_000_000));
        assert!(c.due(0));
    }

    #[test]
    fn cloud_unpacks_and_rejects() {
        let pts = [twinloop_msgs::convert::XyzRgb {
            xyz: [1.0, 2.0, 3.0],
            rgb: [10, 20, 30],
        }];
        let mut m = PointCloud2::from_xyzrgb(Header::new(7, "panda_link0"), &pts);
        let mut buf = CloudBuf::default();
        buf.fill(&m, "panda_link0").unwrap();
        assert_eq!(buf.xyz_m, vec![[1.0, 2.0, 3.0]]);
        assert_eq!(buf.rgb, vec![[10, 20, 30]]);
        assert_eq!(buf.stamp_ns, 7);
        m.data.truncate(5);
        assert!(buf.fill(&m, "panda_link0").is_err());
        m.header.frame_id = "camera".into();
        assert!(buf.fill(&m, "panda_link0").is_err());
        m.header.frame_id = "panda_link0".into();
        m.fields = vec![PointField::default()];
        assert!(buf.fill(&m, "panda_link0").is_err());
    }
}
