"""rosbag2 bag directories through the CLI as a ROS 2 user types it: rclpy publishers ->
`twinloop bag record -o DIR -s mcap --topics ... -b BYTES --storage-preset-profile zstd_fast`
-> a split bag directory that rosbags' rosbag2 reader opens through its metadata.yaml;
`bag info DIR` agrees; `bag play DIR` gives an rclpy subscriber every message in order across
the split files; rosbag2's player services (is_paused, play_next, burst, get/set_rate, seek,
resume) from rclpy; `bag recover DIR OUT` writes a bag directory again; `-s sqlite3` and an
existing directory are refused with the reason."""
import signal
import subprocess
import tempfile
import threading
import time
from pathlib import Path

import rclpy
import yaml
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile
from sensor_msgs.msg import JointState
from std_msgs.msg import String

from peer import BIN, Proc, check, fail, run_cli

tmp = Path(tempfile.mkdtemp(prefix="bag_directory_"))
bag = tmp / "run_bag"

rclpy.init()
node = Node("py_bag_directory")
latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
js_pub = node.create_publisher(JointState, "/joint_states", QoSProfile(depth=1000))
latched_pub = node.create_publisher(String, "/latched", latched)
latched_pub.publish(String(data="set before the recorder started"))
threading.Thread(target=lambda: rclpy.spin(node), daemon=True).start()

rec = Proc("bag", "record", "-o", str(bag), "-s", "mcap", "--topics", "/joint_states", "/latched",
           "-b", "8000", "--chunk-size", "2048", "--storage-preset-profile", "zstd_fast")
for t in ("/joint_states", "/latched"):
    rec.wait_for(f"Subscribed to topic '{t}'", timeout=20)
t0 = time.time()
while js_pub.get_subscription_count() == 0:
    check(time.time() - t0 < 15, "the recorder's subscription never matched")
    time.sleep(0.05)
time.sleep(1.0)
N = 300
for i in range(N):
    js_pub.publish(JointState(name=["panda_joint1"], position=[i * 1e-3]))
    time.sleep(0.003)
time.sleep(1.5)
check(rec.stop(signal.SIGINT, timeout=15) == 0, f"recorder failed:\n{rec.output()}")

meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
files = meta["relative_file_paths"]
check(len(files) >= 2 and files[0] == "run_bag_0.mcap" and all((bag / f).is_file() for f in files),
      f"metadata.yaml lists {files}; the directory has {sorted(p.name for p in bag.iterdir())}")
check(meta["storage_identifier"] == "mcap" and meta["message_count"] == N + 1, f"metadata.yaml: {meta}")

from rosbags.highlevel import AnyReader  # noqa: E402

with AnyReader([bag]) as r:
    rb = {c.topic: c.msgcount for c in r.connections}
    positions = [r.deserialize(raw, c.msgtype).position[0] for c, _, raw in r.messages() if c.topic == "/joint_states"]
check(rb == {"/joint_states": N, "/latched": 1}, f"rosbags counts {rb}")
check(positions == [i * 1e-3 for i in range(N)], "rosbags: joint states not all there in order")

info = run_cli("bag", "info", str(bag))
check(f"Messages:          {N + 1}" in info and "Compression:       zstd" in info, f"bag info DIR:\n{info}")
check(all(f in info for f in files), f"bag info lists the files:\n{info}")

# Play the directory into a fresh rclpy subscriber.
got = []
node.create_subscription(JointState, "/joint_states", lambda m: got.append(m.position[0]), QoSProfile(depth=1000))
late = []
node.create_subscription(String, "/latched", lambda m: late.append(m.data), latched)
time.sleep(0.5)
got.clear()
player = Proc("bag", "play", str(bag), "--wait-for-subscribers", "-r", "4", "-d", "0.2")
player.wait_for("Played ", timeout=30)
time.sleep(1.0)
check(player.stop() == 0, f"player failed:\n{player.output()}")
check(got == [i * 1e-3 for i in range(N)], f"bag play DIR: {len(got)} of {N} joint states, in order: "
      f"{got == sorted(got)}")
check("set before the recorder started" in late, f"/latched not played: {late}")

# rosbag2's player services (rosbag2_interfaces, /rosbag2_player/...), from rclpy: started
# paused, play_next plays message 0, burst 9 messages 1-9, a rate of 0 is refused, seek jumps
# to message 200's log time, resume plays from there to the end.
from rosbag2_interfaces.srv import Burst, GetRate, IsPaused, PlayNext, Resume, Seek, SetRate  # noqa: E402
from builtin_interfaces.msg import Time  # noqa: E402

with AnyReader([bag]) as r:
    stamps = [t for c, t, _ in r.messages() if c.topic == "/joint_states"]
clients = {n: node.create_client(t, f"/rosbag2_player/{n}") for n, t in
           (("is_paused", IsPaused), ("play_next", PlayNext), ("burst", Burst), ("get_rate", GetRate),
            ("set_rate", SetRate), ("seek", Seek), ("resume", Resume))}
types = {"is_paused": IsPaused, "play_next": PlayNext, "burst": Burst, "get_rate": GetRate,
         "set_rate": SetRate, "seek": Seek, "resume": Resume}


def call(name, **fields):
    """One request (play_next and burst must not be sent twice), answered within 10 s."""
    fut = clients[name].call_async(types[name].Request(**fields))
    t0 = time.time()
    while not fut.done():
        check(time.time() - t0 < 10, f"/rosbag2_player/{name}: no answer")
        time.sleep(0.02)
    return fut.result()


got.clear()
player = Proc("bag", "play", str(bag), "-p", "-x", "^/latched$", "-s", "mcap")  # rosbag2's short flags
player.wait_for("PLAYING", timeout=30)
for n, c in clients.items():
    check(c.wait_for_service(timeout_sec=10), f"/rosbag2_player/{n} not found")
time.sleep(1.5)  # the reply paths match after the request paths
check(call("is_paused").paused, "is_paused: not paused after --start-paused")
check(call("play_next").success, "play_next refused while paused")
check(call("burst", num_messages=9).actually_burst == 9, "burst 9")
check(call("get_rate").rate == 1.0, "get_rate")
check(not call("set_rate", rate=0.0).success and call("set_rate", rate=8.0).success, "set_rate 0 / 8")
t = stamps[200]
check(call("seek", time=Time(sec=t // 10**9, nanosec=t % 10**9)).success, "seek to message 200")
check(not call("seek", time=Time(sec=1)).success, "seek before the bag accepted")
call("resume")
player.wait_for("Played ", timeout=30)
time.sleep(1.0)
check(player.stop() == 0, f"player failed:\n{player.output()}")
want = [i * 1e-3 for i in list(range(10)) + list(range(200, N))]
check(got == want, f"player services: got {len(got)} joint states, want {len(want)}: first {got[:12]}, "
      f"at 10: {got[10:12]}")

# Recover the directory into a new one; rosbags reads it.
fixed = tmp / "fixed"
out = run_cli("bag", "recover", str(bag), str(fixed))
check(f"recovered {N + 1} messages" in out and (fixed / "metadata.yaml").is_file(), out)
with AnyReader([fixed]) as r:
    check(sum(c.msgcount for c in r.connections) == N + 1, "rosbags on the recovered directory")

# What rosbag2 refuses, refused with the reason.
for args, want in ((["-o", str(bag)], "already exists"), (["-o", str(tmp / "x"), "-s", "sqlite3"], "MCAP only")):
    r = subprocess.run([BIN, "bag", "record", *args, "/joint_states"], capture_output=True, text=True, timeout=30)
    check(r.returncode != 0 and want in r.stderr, f"bag record {args}: exit {r.returncode}, stderr {r.stderr[-500:]}")
print(f"OK bag directory: {len(files)} split files in metadata.yaml; rosbags, bag info, bag play ({N} in order) and "
      f"bag recover agree; player services; existing directory and sqlite3 refused")
