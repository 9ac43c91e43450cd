"""rosbag2's own zstd compression, both ways: `twinloop bag record --compression-mode file|message
--compression-format zstd` -> a bag directory whose metadata.yaml rosbags reads (NAME_0.mcap.zstd
for file mode, compressed payloads for message mode), every message back in order; bags that
rosbags writes with either mode -> `twinloop bag info` counts them and `bag play` gives an rclpy
subscriber every message in order; a mode without a format is refused."""
import signal
import subprocess
import tempfile
import threading
import time
from pathlib import Path

import rclpy
import yaml
from rclpy.node import Node
from rclpy.qos import QoSProfile
from rclpy.serialization import serialize_message
from std_msgs.msg import String

from peer import BIN, Proc, check, run_cli

N = 50
tmp = Path(tempfile.mkdtemp(prefix="bag_compression_"))
rclpy.init()
node = Node("py_bag_compression")
pub = node.create_publisher(String, "/chatter", QoSProfile(depth=1000))
got = []
node.create_subscription(String, "/played", lambda m: got.append(m.data), QoSProfile(depth=1000))
threading.Thread(target=lambda: rclpy.spin(node), daemon=True).start()


def read_rosbags(bag):
    from rosbags.highlevel import AnyReader
    with AnyReader([bag]) as r:
        return [r.deserialize(raw, c.msgtype).data for c, _, raw in r.messages()]


for mode in ("file", "message"):
    bag = tmp / f"rec_{mode}"
    rec = Proc("bag", "record", "-o", str(bag), "--compression-mode", mode, "--compression-format", "zstd",
               "/chatter")
    rec.wait_for("Subscribed to topic '/chatter'", timeout=20)
    t0 = time.time()
    while pub.get_subscription_count() == 0:
        check(time.time() - t0 < 15, "the recorder's subscription never matched")
        time.sleep(0.05)
    time.sleep(0.5)
    for i in range(N):
        pub.publish(String(data=f"{mode} {i} " + "x" * 200))
        time.sleep(0.005)
    time.sleep(1.0)
    check(rec.stop(signal.SIGINT, timeout=15) == 0, f"recorder failed:\n{rec.output()}")
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    want_files = [f"rec_{mode}_0.mcap" + (".zstd" if mode == "file" else "")]
    check(meta["compression_mode"] == mode.upper() and meta["compression_format"] == "zstd"
          and meta["relative_file_paths"] == want_files, f"{mode}: metadata.yaml {meta}")
    check(sorted(p.name for p in bag.iterdir()) == sorted(want_files + ["metadata.yaml"]),
          f"{mode}: the directory has {sorted(p.name for p in bag.iterdir())}")
    data = read_rosbags(bag)
    check(data == [f"{mode} {i} " + "x" * 200 for i in range(N)], f"{mode}: rosbags read {len(data)} of {N}")
    print(f"recorded with --compression-mode {mode}: rosbags reads all {N}")


def write_rosbags(outdir, mode):
    from rosbags.rosbag2 import CompressionFormat, CompressionMode, StoragePlugin, Writer
    from rosbags.typesys import Stores, get_typestore
    w = Writer(outdir, version=9, storage_plugin=StoragePlugin.MCAP)
    w.set_compression(getattr(CompressionMode, mode.upper()), CompressionFormat.ZSTD)
    w.open()
    c = w.add_connection("/played", "std_msgs/msg/String", typestore=get_typestore(Stores.ROS2_KILTED))
    for i in range(N):
        w.write(c, 1_700_000_000_000_000_000 + i * 10_000_000, serialize_message(String(data=f"{mode} {i}")))
    w.close()
    return outdir


for mode in ("file", "message"):
    bag = write_rosbags(tmp / f"rosbags_{mode}", mode)
    info = run_cli("bag", "info", str(bag))
    check(f"Messages:          {N}" in info, f"bag info of a rosbags {mode}-compressed bag:\n{info}")
    got.clear()
    player = Proc("bag", "play", str(bag), "--wait-for-subscribers", "-r", "5")
    player.wait_for("Played ", timeout=30)
    time.sleep(1.0)
    check(player.stop() == 0, f"player failed:\n{player.output()}")
    check(got == [f"{mode} {i}" for i in range(N)], f"bag play of a rosbags {mode}-compressed bag: {got[:3]}... {len(got)}")
    print(f"rosbags --compression-mode {mode}: info and play agree")

r = subprocess.run([BIN, "bag", "record", "-o", str(tmp / "x"), "--compression-mode", "file", "/chatter"],
                   capture_output=True, text=True, timeout=30)
check(r.returncode != 0 and "--compression-format zstd" in r.stderr, f"mode without format: {r.returncode} {r.stderr[-300:]}")
print("OK bag compression")
