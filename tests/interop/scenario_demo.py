"""`twinloop demo --episodes 2 --policy expert`: the whole sim loop (twin, fusion, policy,
controller, recorder) finishes with a success summary, every node is gone afterwards, the
bag under --bag-dir opens with the mcap reader and holds the robot, the cameras, the fused
cloud and the GAPart boxes with their ROS 2 schemas, and `twinloop replay --expect-recorded`
reproduces every cloud, target and command of both episodes byte for byte (the twin starts
only once the recorder has subscribed, so the bag holds every input)."""
import glob
import os
import subprocess
import sys
import tempfile
import time

from mcap.reader import make_reader

from peer import BIN, check, fail

# Episodes the expert solves reliably (heldout_intra, seeds 0 and 1).
SEED = os.environ.get("DEMO_SEED", "0")
bags = tempfile.mkdtemp(prefix="demo_")
t0 = time.time()
r = subprocess.run([BIN, "demo", "--episodes", "2", "--policy", "expert", "--seed", SEED, "--bag-dir", bags,
                    "--camera-hz", "5", "--episode-timeout-s", "60"],
                   capture_output=True, text=True, timeout=220)
took = time.time() - t0
out = r.stdout + "\n" + r.stderr
print(out[-4000:])
logs = glob.glob(os.path.join(bags, "*.log"))
if r.returncode != 0:
    tail = open(logs[0]).read()[-4000:] if logs else "(no log)"
    fail(f"demo exited {r.returncode} after {took:.0f} s; node log tail:\n{tail}")
check("success 2/2" in r.stdout, "the summary reports both episodes solved")
check("loop latency" in r.stdout and "over" in r.stdout, "latency line with samples")

left = subprocess.run(["pgrep", "-f", BIN], capture_output=True, text=True).stdout.split()
check(not left, f"twinloop processes left after the demo: {left}")

files = glob.glob(os.path.join(bags, "demo_*.mcap"))
check(len(files) == 1, f"one bag, got {files}")
counts, schemas = {}, {}
with open(files[0], "rb") as f:
    reader = make_reader(f)
    summary = reader.get_summary()
    check(summary is not None, "the bag has a summary (finished cleanly)")
    for schema, channel, message in reader.iter_messages():
        counts[channel.topic] = counts.get(channel.topic, 0) + 1
        schemas[channel.topic] = schema.name
want = {
    "/tf": "tf2_msgs/msg/TFMessage",
    "/tf_static": "tf2_msgs/msg/TFMessage",
    "/robot_description": "std_msgs/msg/String",
    "/joint_states": "sensor_msgs/msg/JointState",
    "/camera_top/color/image_raw": "sensor_msgs/msg/Image",
    "/camera_left/color/image_raw": "sensor_msgs/msg/Image",
    "/camera_right/color/image_raw": "sensor_msgs/msg/Image",
    "/camera_top/aligned_depth_to_color/image_raw": "sensor_msgs/msg/Image",
    "/fusion/points": "sensor_msgs/msg/PointCloud2",
    "/twin/gaparts": "visualization_msgs/msg/MarkerArray",
    "/panda_arm_controller/joint_trajectory": "trajectory_msgs/msg/JointTrajectory",
}
for topic, ty in want.items():
    check(counts.get(topic, 0) > 0, f"{topic} recorded: counts {counts}")
    check(schemas.get(topic) == ty, f"{topic} schema {schemas.get(topic)}, want {ty}")
print(f"bag {os.path.basename(files[0])}: {os.path.getsize(files[0]) / 1e6:.1f} MB, "
      f"{sum(counts.values())} messages; demo took {took:.0f} s")
rp = subprocess.run([BIN, "replay", files[0], "--expect-recorded"], capture_output=True, text=True, timeout=120)
print(rp.stdout[-3000:])
check(rp.returncode == 0, f"the demo bag replays exactly (exit {rp.returncode}):\n{rp.stdout[-3000:]}\n{rp.stderr[-2000:]}")
print("OK demo")
