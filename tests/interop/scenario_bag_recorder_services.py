"""rosbag2's recorder services from rclpy: `twinloop bag record -o DIR --start-paused` ->
`/rosbag2_recorder/is_paused` (true), `resume`, `split_bagfile` (a `WriteSplitEvent` on
`/events/write_split` names the closed and opened files), `pause`; the bag (read by rosbags
through its metadata.yaml) holds exactly the messages published between resume and pause, in
order, none lost, in two files split where asked. Then `--snapshot-mode --max-cache-size`: nothing
is written until `/rosbag2_recorder/snapshot`, which writes the newest messages that fit."""
import signal
import tempfile
import threading
import time
from pathlib import Path

import rclpy
import yaml
from rclpy.node import Node
from rclpy.qos import QoSProfile
from rosbag2_interfaces.msg import WriteSplitEvent
from rosbag2_interfaces.srv import IsPaused, Pause, Resume, Snapshot, SplitBagfile
from std_msgs.msg import String

from peer import Proc, check

tmp = Path(tempfile.mkdtemp(prefix="bag_recorder_services_"))
rclpy.init()
node = Node("py_recorder_services")
pub = node.create_publisher(String, "/chatter", QoSProfile(depth=1000))
splits = []
node.create_subscription(WriteSplitEvent, "/events/write_split", splits.append, QoSProfile(depth=10))
threading.Thread(target=lambda: rclpy.spin(node), daemon=True).start()
sent = [0]  # messages published so far: "m0", "m1", ...


def publish_forever():
    while True:
        pub.publish(String(data=f"m{sent[0]}"))
        sent[0] += 1
        time.sleep(0.01)


TYPES = {"pause": Pause, "resume": Resume, "is_paused": IsPaused, "split_bagfile": SplitBagfile,
         "snapshot": Snapshot}
clients = {}


def call(name):
    """One request (a split must not be sent twice), answered within 10 s."""
    if name not in clients:  # the snapshot recorder's
        clients[name] = node.create_client(TYPES[name], f"/rosbag2_recorder/{name}")
        check(clients[name].wait_for_service(timeout_sec=15), f"/rosbag2_recorder/{name} not found")
        time.sleep(1.0)  # the reply path matches after the request path
    fut = clients[name].call_async(TYPES[name].Request())
    t0 = time.time()
    while not fut.done():
        check(time.time() - t0 < 10, f"/rosbag2_recorder/{name}: no answer")
        time.sleep(0.01)
    return fut.result()


def recorded(bag):
    from rosbags.highlevel import AnyReader
    with AnyReader([bag]) as r:
        return [int(r.deserialize(raw, c.msgtype).data[1:]) for c, _, raw in r.messages()]


threading.Thread(target=publish_forever, daemon=True).start()
bag = tmp / "services"
rec = Proc("bag", "record", "-o", str(bag), "--start-paused", "/chatter")
rec.wait_for("Subscribed to topic '/chatter'", timeout=20)
for n in ("pause", "resume", "is_paused", "split_bagfile"):
    clients[n] = node.create_client(TYPES[n], f"/rosbag2_recorder/{n}")
    check(clients[n].wait_for_service(timeout_sec=15), f"/rosbag2_recorder/{n} not found")
time.sleep(1.0)  # the reply paths match after the request paths
check(call("is_paused").paused, "is_paused: not paused after --start-paused")
time.sleep(0.5)
before_resume = sent[0]
call("resume")
after_resume = sent[0]
check(not call("is_paused").paused, "is_paused after resume")
time.sleep(1.0)
call("split_bagfile")
at_split = sent[0]
time.sleep(1.0)
before_pause = sent[0]
call("pause")
after_pause = sent[0]
check(call("is_paused").paused, "is_paused after pause")
time.sleep(0.5)
t0 = time.time()
while not splits and time.time() - t0 < 5:
    time.sleep(0.05)
check(rec.stop(signal.SIGINT, timeout=15) == 0, f"recorder failed:\n{rec.output()}")

check(len(splits) == 1, f"{len(splits)} WriteSplitEvents")
e = splits[0]
check(e.closed_file == str(bag / "services_0.mcap") and e.opened_file == str(bag / "services_1.mcap")
      and e.node_name == "/rosbag2_recorder", f"WriteSplitEvent {e.closed_file} -> {e.opened_file} by {e.node_name}")
meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
check(meta["relative_file_paths"] == ["services_0.mcap", "services_1.mcap"], f"files {meta['relative_file_paths']}")
got = recorded(bag)
check(got == list(range(got[0], got[-1] + 1)), f"recorded messages are not contiguous: {len(got)} from m{got[0]}")
# A message published up to IN_FLIGHT before a request may reach the recorder after it.
IN_FLIGHT = 20  # 0.2 s
check(before_resume - IN_FLIGHT <= got[0] <= after_resume,
      f"first recorded m{got[0]}, resumed between m{before_resume} and m{after_resume}")
check(before_pause - IN_FLIGHT <= got[-1] <= after_pause,
      f"last recorded m{got[-1]}, paused between m{before_pause} and m{after_pause}")
first_file = recorded(bag / "services_0.mcap")
check(first_file and at_split - IN_FLIGHT <= first_file[-1] <= at_split, f"the first file ends at m{first_file[-1]}, split near m{at_split}")
print(f"recorded m{got[0]}..m{got[-1]} ({len(got)}), split after m{first_file[-1]}")

# Snapshot mode: a 2000-byte buffer; a String "mNNNN" is 16 bytes of CDR (4 + 4 + 6 padded).
snap = tmp / "snapshot"
rec = Proc("bag", "record", "-o", str(snap), "--snapshot-mode", "--max-cache-size", "2000", "/chatter")
rec.wait_for("Subscribed to topic '/chatter'", timeout=20)
time.sleep(2.0)
before = sent[0]
check(call("snapshot").success, "snapshot: not successful")
after = sent[0]
time.sleep(1.0)
check(rec.stop(signal.SIGINT, timeout=15) == 0, f"recorder failed:\n{rec.output()}")
got = recorded(snap)
check(got == list(range(got[0], got[-1] + 1)), f"snapshot not contiguous: {got[:5]}...")
check(before - IN_FLIGHT <= got[-1] <= after, f"snapshot ends at m{got[-1]}, taken between m{before} and m{after}")
check(100 <= len(got) <= 2000 // 12, f"snapshot holds {len(got)} messages for 2000 bytes")
print(f"snapshot: m{got[0]}..m{got[-1]} ({len(got)} messages)")
print("OK recorder services")
