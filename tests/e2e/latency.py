"""End-to-end latency of the sim loop over DDS, multi-process (issue 7 item 6): camera frame
stamp -> JointTrajectory published, p50/p99, missed control periods, CPU per node.

Run in a private netns from the repository root (tests/e2e/bench.sh does this):
    bash tests/netns.sh .venv/bin/python tests/e2e/latency.py [SECONDS] [POLICY] [CAMERA_HZ]

It subscribes with rclpy first, then launches assets/launch/sim.yaml (twin with three 640x480
RGB-D cameras, fusion, policy, controller; no recorder), so the nodes' writers start with the
reader already there:
- /policy/target_pose: its stamp is the stamp of the data the policy stepped on (the fused
  cloud's = the camera frames', for a policy that reads points);
- /controller/timing (the controller's own report, `publish_timing`): for each command that
  carries a new target, camera stamp -> command published on the controller's clock, the
  target's wait for the tick (an early tick on its arrival, the default, or the next regular
  one) and the tick's work: the headline figure;
- /panda_arm_controller/joint_trajectory: the first command that arrives after target k is
  taken as the one carrying it; latency = its arrival - target k's stamp (so it includes one
  DDS hop to rclpy; it reads low when this peer gets target k before the controller does);
- missed control periods: gaps between commands longer than 1.5 controller periods, as they
  arrived here and as the controller stamped them (its tick times);
- /fusion/points: arrival - stamp (camera set stamp -> fused cloud received), and the policy's
  own step time from /policy/latency, to show where the time goes.
The default policy is the trained student when policies/student/policy.toml exists, else the
random-weight PointNet fixture (tests/policy/fixtures/pointnet: the student's shapes, 4096 x 6
points + state), so the measured path runs through the cameras and fusion; the scripted expert
steps on /joint_states and would bypass them.
CPU per node: utime + stime from /proc over the window, as % of one core. Per minute: the
headline figure, the late periods by stamp, the host's steal (/proc/stat) and the time of a fixed
computation (`core_speed_ms`), so a minute where the hypervisor took the CPU, or ran this VM's
cores slower, shows as such.
"""
import json
import os
import struct
import subprocess
import sys
import threading
import time

import rclpy
import rclpy.executors
from rclpy.node import Node
from geometry_msgs.msg import PoseStamped
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import PointCloud2
from twinloop_msgs.msg import ControllerTiming, FusionTiming, PolicyStepTiming
from trajectory_msgs.msg import JointTrajectory

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.environ.get("TWINLOOP_BIN", os.path.join(ROOT, "target/release/twinloop"))
seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 60.0
policy = sys.argv[2] if len(sys.argv) > 2 else (
    "policies/student" if os.path.exists(os.path.join(ROOT, "policies/student/policy.toml"))
    else "tests/policy/fixtures/pointnet")
camera_hz = sys.argv[3] if len(sys.argv) > 3 else "30"
# Fusion projects each camera as it arrives (the default); E2E_FUSION_STREAM=false for comparison.
fusion_stream = os.environ.get("E2E_FUSION_STREAM", "true")
# The controller's tick rate (sim.yaml's default 100 Hz); E2E_CONTROL_HZ=200 halves the wait.
CONTROL_HZ = float(os.environ.get("E2E_CONTROL_HZ", "100"))
# The controller commands each target on arrival (the default); E2E_TICK_ON_TARGET=false waits
# for its next tick, for comparison.
TICK_ON_TARGET = os.environ.get("E2E_TICK_ON_TARGET", "true")
TICK = os.sysconf("SC_CLK_TCK")

def node_pids():
    """node name -> pid of the launch's children (from their `__node:=` argument)."""
    out = {}
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            if ppid != launch.pid:
                continue
            with open(f"/proc/{d}/cmdline", "rb") as f:
                argv = [a.decode() for a in f.read().split(b"\0")]
            name = next((a.split(":=", 1)[1] for a in argv if a.startswith("__node:=")), argv[0])
            out[name] = int(d)
        except (OSError, ValueError, IndexError):
            pass
    return out


def cpu_ticks(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return int(fields[11]) + int(fields[12])


def host_ticks():
    """(all, steal) ticks of the whole machine from /proc/stat: steal is time the hypervisor
    ran something else while this VM had work."""
    with open("/proc/stat") as f:
        v = [int(x) for x in f.readline().split()[1:9]]
    return sum(v), v[7]


def core_speed_ms():
    """A fixed pure-Python computation, timed: how fast the host runs this VM's cores, which
    varied up to 2.4x between stretches of one day with no steal to show for it. The minimum
    over a minute's samples leaves out this probe's own preemption."""
    t = time.perf_counter()
    x = 0
    for i in range(30000):
        x += i * i
    return (time.perf_counter() - t) * 1e3


def host_sample():
    """(time, all ticks, steal ticks, core speed ms): taken every 5 s through the window."""
    return (time.time(), *host_ticks(), core_speed_ms())


rclpy.init()
node = Node("e2e_latency")
# One executor that keeps the node: rclpy.spin_once(node) adds and removes the node on every
# call, rebuilding its wait set each time.
executor = rclpy.executors.SingleThreadedExecutor()
executor.add_node(node)
targets = []   # (arrival s, stamp s)
commands = []  # arrival s
clouds = []    # (arrival s, stamp s)
steps_ms = []  # the policy's own step time


# Raw (CDR) subscriptions for the loop's messages: the probe reads only their header stamps, so it
# skips rclpy's Python deserialization. With both, this probe takes about 17 % of a core of the
# 2-core machine the loop fills, against 22 % with rclpy.spin_once and typed messages.
def stamp_of(raw):
    """header.stamp (s) of a CDR message that starts with std_msgs/Header."""
    sec, nsec = struct.unpack_from("<iI" if raw[1] == 1 else ">iI", raw, 4)
    return sec + nsec * 1e-9


def raw_sub(msg_type, topic, on_raw, qos=100):
    node.create_subscription(msg_type, topic, on_raw, qos, raw=True)


raw_sub(PoseStamped, "/policy/target_pose", lambda r: targets.append((time.time(), stamp_of(r))))
command_stamps = []  # the controller's tick times (header stamps)
raw_sub(JointTrajectory, "/panda_arm_controller/joint_trajectory",
        lambda r: (commands.append(time.time()), command_stamps.append(stamp_of(r))))
raw_sub(PointCloud2, "/fusion/points", lambda r: clouds.append((time.time(), stamp_of(r))),
        QoSProfile(depth=5, reliability=ReliabilityPolicy.BEST_EFFORT))
# The nodes' own reports (twinloop_msgs), a few tens a second: typed.
node.create_subscription(PolicyStepTiming, "/policy/latency", lambda m: steps_ms.append(m.step_ms), 100)
fusion = []  # (camera stamp -> cloud published ms, pipeline ms) from the fusion's own report
node.create_subscription(FusionTiming, "/fusion/timing",
                         lambda m: fusion.append((m.latency_ms, m.total_ms, m.set_to_publish_ms,
                                                  m.streamed_frames, list(m.received_ms))), 100)
controller = []  # the controller's own report per command with a new target (/controller/timing)
ns = lambda t: t.sec * 1_000_000_000 + t.nanosec  # noqa: E731
node.create_subscription(ControllerTiming, "/controller/timing", lambda m: controller.append({
    "target_stamp_ns": ns(m.target_stamp), "target_received_ns": ns(m.target_received), "tick_ns": ns(m.tick),
    "published_ns": ns(m.published), "early": m.early}), 100)


def trained_without_self_filter(policy_dir):
    """True when the policy's points input keeps the robot (`robot = "kept"`), as `twinloop demo`
    reads it: the fusion then runs without its self-filter, as the policy was trained."""
    import tomllib
    try:
        with open(os.path.join(ROOT, policy_dir, "policy.toml"), "rb") as f:
            inputs = tomllib.load(f).get("policy", {}).get("inputs", [])
    except (OSError, ValueError):
        return False
    return any(i.get("source", {}).get("robot") == "kept" for i in inputs)


# The cameras stay at 640x480 whatever resolution the policy was trained at (the benchmark's
# load); only the self-filter follows the policy.
self_filter = "false" if trained_without_self_filter(policy) else "true"
launch = subprocess.Popen([BIN, "launch", os.path.join(ROOT, "assets/launch/sim.yaml"), f"policy:={policy}",
                           f"camera_hz:={camera_hz}", "record:=false", f"self_filter:={self_filter}",
                           "fusion_timing:=true", f"fusion_stream:={fusion_stream}",
                           "controller_timing:=true", f"controller_rate_hz:={CONTROL_HZ:g}",
                           f"controller_tick_on_target:={TICK_ON_TARGET}"],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=ROOT)
log = []
threading.Thread(target=lambda: [log.append(l) for l in launch.stdout], daemon=True).start()


t0 = time.time()
while time.time() - t0 < 90 and not (targets and commands):
    executor.spin_once(timeout_sec=0.05)
if not (targets and commands):
    launch.terminate()
    print("".join(log[-60:]))
    # Which side failed: discovery (no writer seen on the topic) or delivery (matched, no data).
    seen = {t: len(node.get_publishers_info_by_topic(t))
            for t in ("/policy/target_pose", "/panda_arm_controller/joint_trajectory", "/fusion/points")}
    sys.exit(f"the loop did not start (targets {len(targets)}, commands {len(commands)}, clouds {len(clouds)}, "
             f"policy latency reports {len(steps_ms)}; publishers discovered per topic: {seen})")
# Warm-up, then the measured window.
t_warm = time.time()
while time.time() - t_warm < 5:
    executor.spin_once(timeout_sec=0.01)
targets.clear()
commands.clear()
command_stamps.clear()
clouds.clear()
steps_ms.clear()
fusion.clear()
controller.clear()
pids = {**node_pids(), "probe": os.getpid()}  # the probe's own share, to see what it takes
cpu0 = {n: cpu_ticks(p) for n, p in pids.items()}
w0 = time.time()
host = [host_sample()]
while time.time() - w0 < seconds:
    executor.spin_once(timeout_sec=0.005)
    if time.time() - host[-1][0] >= 5:
        host.append(host_sample())
wall = time.time() - w0
host.append(host_sample())
cpu = {}
for n, p in pids.items():
    try:
        cpu[n] = 100.0 * (cpu_ticks(p) - cpu0[n]) / TICK / wall
    except OSError:
        cpu[n] = None
launch.send_signal(2)
launch.wait(30)


def pct(v, q):
    if not v:
        return None
    v = sorted(v)
    return v[min(len(v) - 1, max(0, int(round(q / 100 * len(v) + 0.5)) - 1))]


lat, ci = [], 0
for arrival, stamp in targets:
    while ci < len(commands) and commands[ci] < arrival:
        ci += 1
    if ci < len(commands):
        lat.append((commands[ci] - stamp) * 1e3)
gaps = [b - a for a, b in zip(commands, commands[1:])]
missed = sum(1 for g in gaps if g > 1.5 / CONTROL_HZ)
stamps = sorted(command_stamps)
stamp_gaps = [b - a for a, b in zip(stamps, stamps[1:])]
missed_by_stamp = sum(1 for g in stamp_gaps if g > 1.5 / CONTROL_HZ)
target_gaps = [b[0] - a[0] for a, b in zip(targets, targets[1:])]
cloud_ms = [(a - st) * 1e3 for a, st in clouds]
steps_ms = [x for x in steps_ms if isinstance(x, (int, float))]
target_ms = [(a - st) * 1e3 for a, st in targets]
# On the controller's clock: camera stamp -> command published (the figure the issue names,
# without the hop to this probe), the target's wait for a tick, and the tick's own work.
published_ms = [(c["published_ns"] - c["target_stamp_ns"]) * 1e-6 for c in controller]
wait_ms = [(c["tick_ns"] - c["target_received_ns"]) * 1e-6 for c in controller if c["target_received_ns"]]
tick_work_ms = [(c["published_ns"] - c["tick_ns"]) * 1e-6 for c in controller]
on_arrival = sum(1 for c in controller if c.get("early"))


def per_minute():
    """Per minute of the window: camera stamp -> command published (controller's clock, by the
    camera stamp), periods late by the command stamps, and the host's steal, to tell the
    minutes the host took the CPU from the others."""
    out = []
    for m in range(max(1, round(wall / 60))):
        a, b = w0 + 60 * m, w0 + 60 * (m + 1) if m + 1 < round(wall / 60) else w0 + wall
        pub = [(c["published_ns"] - c["target_stamp_ns"]) * 1e-6 for c in controller
               if a <= c["target_stamp_ns"] * 1e-9 < b]
        late = sum(1 for x, y in zip(stamps, stamps[1:]) if a <= y < b and y - x > 1.5 / CONTROL_HZ)
        h = [x for x in host if a - 2.5 <= x[0] <= b + 2.5]
        steal = 100.0 * (h[-1][2] - h[0][2]) / max(1, h[-1][1] - h[0][1]) if len(h) > 1 else None
        out.append({"minute": m, "published_p50_ms": pct(pub, 50), "published_p99_ms": pct(pub, 99),
                    "published_max_ms": max(pub) if pub else None, "late_periods_by_stamp": late,
                    "host_steal_percent": round(steal, 1) if steal is not None else None,
                    "core_speed_ms": round(min(x[3] for x in h), 2) if h else None})
    return out


result = {
    "policy": policy,
    "self_filter": self_filter == "true",
    "camera_hz": float(camera_hz),
    "seconds": round(wall, 1),
    "policy_steps": len(targets),
    "policy_rate_hz": round(len(targets) / wall, 2),
    "camera_stamp_to_command_ms": {"p50": pct(lat, 50), "p99": pct(lat, 99), "max": max(lat) if lat else None,
                                   "samples": len(lat)},
    "camera_stamp_to_command_published_ms": {"p50": pct(published_ms, 50), "p99": pct(published_ms, 99),
                                             "max": max(published_ms) if published_ms else None,
                                             "samples": len(published_ms)},
    "controller_target_wait_ms": {"p50": pct(wait_ms, 50), "p99": pct(wait_ms, 99)},
    "controller_tick_to_publish_ms": {"p50": pct(tick_work_ms, 50), "p99": pct(tick_work_ms, 99)},
    "camera_stamp_to_cloud_received_ms": {"p50": pct(cloud_ms, 50), "p99": pct(cloud_ms, 99),
                                          "samples": len(cloud_ms), "rate_hz": round(len(cloud_ms) / wall, 2)},
    "stamp_to_policy_target_received_ms": {"p50": pct(target_ms, 50), "p99": pct(target_ms, 99)},
    "policy_step_ms": {"p50": pct(steps_ms, 50), "p99": pct(steps_ms, 99), "samples": len(steps_ms)},
    # The fusion's report: camera stamp -> cloud published (the render, the image transfer and
    # the wait for the set before the pipeline), and the pipeline alone.
    "fusion_stamp_to_publish_ms": {"p50": pct([f[0] for f in fusion], 50), "p99": pct([f[0] for f in fusion], 99)},
    "fusion_pipeline_ms": {"p50": pct([f[1] for f in fusion], 50), "p99": pct([f[1] for f in fusion], 99),
                           "samples": len(fusion)},
    # From the set's completion to the cloud's publication: with streaming, only the frames not
    # yet projected (normally the last camera), the voxel centroids and FPS.
    "fusion_set_to_publish_ms": {"p50": pct([f[2] for f in fusion], 50), "p99": pct([f[2] for f in fusion], 99)},
    "fusion_stream": fusion_stream == "true",
    "controller_rate_hz": CONTROL_HZ,
    "controller_tick_on_target": TICK_ON_TARGET == "true",
    # Targets commanded by an early tick, on their arrival (the rest waited for a tick).
    "controller_targets_on_arrival": on_arrival,
    "fusion_clouds_published_hz": round(len(fusion) / wall, 2),
    # Camera stamp -> each camera's pair complete in fusion, by position in the set.
    "fusion_received_ms": [{"p50": pct(r, 50), "p99": pct(r, 99)} for r in
                           ([f[4][i] for f in fusion if len(f[4]) > i] for i in range(3))],
    "fusion_sets_streamed": sum(1 for f in fusion if f[3] > 0),
    "commands": len(commands),
    "command_rate_hz": round(len(commands) / wall, 1),
    # As this probe received the commands (its own lateness included) ...
    "missed_control_periods": missed,
    "longest_command_gap_ms": round(max(gaps) * 1e3, 1) if gaps else None,
    # ... and as the controller ticked (its header stamps).
    "missed_control_periods_by_stamp": missed_by_stamp,
    "longest_tick_gap_ms": round(max(stamp_gaps) * 1e3, 1) if stamp_gaps else None,
    "longest_policy_gap_ms": round(max(target_gaps) * 1e3, 1) if target_gaps else None,
    "cpu_percent_of_one_core": {n: (round(c, 1) if c is not None else None) for n, c in sorted(cpu.items())},
    "host_steal_percent": round(100.0 * (host[-1][2] - host[0][2]) / max(1, host[-1][1] - host[0][1]), 1),
    # The fixed computation's time (`core_speed_ms`), lowest and highest of the samples: how
    # fast the host ran this VM's cores through the run.
    "core_speed_ms": {"min": round(min(x[3] for x in host), 2), "max": round(max(x[3] for x in host), 2)},
    "per_minute": per_minute(),
    "load_average": os.getloadavg(),
}
if os.environ.get("E2E_CONTROLLER_TIMING"):  # the controller's reports, one JSON per line
    with open(os.environ["E2E_CONTROLLER_TIMING"], "w") as f:
        f.writelines(json.dumps(c) + "\n" for c in controller)
if os.environ.get("E2E_LOG"):  # the launched nodes' log, for reading what they said
    with open(os.environ["E2E_LOG"], "w") as f:
        f.write("".join(log))
print(json.dumps(result, indent=1))
