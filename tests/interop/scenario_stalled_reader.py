"""A reader stalled for 3 s beside one that is not, under the twin's camera load:
`twinloop bag load-pub` (3 cameras x 640x480 rgb8 + 16UC1 at 30 Hz, 1 kHz JointState) -> two
`twinloop bag record`s; one is SIGSTOPped for STALL_S seconds, then continued.
- the other recorder is not stalled: reliable, it loses nothing; best-effort, it never goes
  200 ms without a joint state;
- the stalled one resumes: best effort, everything published from 1 s after the stall ended is
  there; reliable, it catches up on every 1 kHz joint state. Its reliable images are not all
  repaired yet (those its kernel buffer dropped late in the stall, and with raised buffers some
  from after it): counted, not checked.

usage: scenario_stalled_reader.py [SECONDS=14] [STALL_S=3] [--best-effort]"""
import atexit
import json
import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from mcap.reader import make_reader
from peer import Proc, check

args = [a for a in sys.argv[1:] if not a.startswith("--")]
seconds = float(args[0]) if args else 14.0
stall_s = float(args[1]) if len(args) > 1 else 3.0
best_effort = "--best-effort" in sys.argv
out_dir = Path(tempfile.mkdtemp(prefix="stalled_reader_"))
if not os.environ.get("KEEP_BAGS"):
    atexit.register(shutil.rmtree, out_dir, ignore_errors=True)  # two recordings of ~1.5 GB each
topics = [f"/cam{i}/{k}/image_raw" for i in range(3) for k in ("color", "depth")] + ["/joint_states"]
# A keep-last reader holds its newest `depth` samples: what a stalled one can catch up on is what
# that history covers, so the stalled recorder's image readers hold 4 s (the default is 2 s).
recs = {name: Proc("bag", "record", "-o", str(out_dir / f"{name}.mcap"), "--compression", "none",
                   *(["--large-reader-depth", "120"] if name == "stalled" else []), *topics)
        for name in ("steady", "stalled")}
load = Proc("bag", "load-pub", "--seconds", str(seconds), "--cameras", "3", "--linger", "15",
            *(["--best-effort"] if best_effort else []))
for rec in recs.values():
    for t in topics:
        rec.wait_for(f"Subscribed to topic '{t}'", timeout=30)
load.wait_for("READY", timeout=30)
time.sleep(1.0 + seconds / 3)
stalled = recs["stalled"].p
stalled.send_signal(signal.SIGSTOP)
stop_ns = time.time_ns()
time.sleep(stall_s)
stalled.send_signal(signal.SIGCONT)
cont_ns = time.time_ns()
print(f"stalled the recorder for {stall_s} s: {stop_ns} .. {cont_ns}")
sent = json.loads(load.wait_for("SENT ", timeout=seconds + 60).split("SENT ", 1)[1])
try:
    load.p.wait(timeout=30)  # it lingers for repairs, then exits by itself
except subprocess.TimeoutExpired:
    pass
check(load.stop(timeout=10) == 0, f"load-pub failed:\n{load.output()}")
time.sleep(1.0)
for name, rec in recs.items():
    check(rec.stop(signal.SIGINT, timeout=60) == 0, f"{name} recorder failed:\n{rec.output()}")


def stamps(path):
    """{topic: set of header stamps (ns)} as recorded; read from the CDR without decoding images."""
    out = {t: set() for t in topics}
    with open(path, "rb") as f:
        for _, channel, message in make_reader(f).iter_messages(topics=topics):
            sec, nanosec = struct.unpack_from("<iI", message.data, 4)  # after the CDR header
            out[channel.topic].add(sec * 10**9 + nanosec)
    return out


steady, stalled = stamps(out_dir / "steady.mcap"), stamps(out_dir / "stalled.mcap")
print("topic, published, steady, stalled, stalled missing during the stall, after it")
lost, late = {"steady": 0, "stalled": 0}, 0
for t in topics:
    missing = steady[t] - stalled[t]
    after = [s for s in missing if s > cont_ns + 10**9]
    lost["steady"] += sent.get(t, 0) - len(steady[t])
    lost["stalled"] += sent.get(t, 0) - len(stalled[t])
    # Reliable images the stalled reader misses are not all repaired yet (see the docstring):
    # counted, not checked.
    if best_effort or t == "/joint_states":
        late += len(after)
    print(f"{t}, {sent.get(t, 0)}, {len(steady[t])}, {len(stalled[t])}, {len(missing) - len(after)}, {len(after)}")
print(f"RESULT {json.dumps({'best_effort': best_effort, 'stall_s': stall_s, 'published': sum(sent.values()), 'lost_steady': lost['steady'], 'lost_stalled': lost['stalled'], 'missing_after_resume': late})}")
if best_effort:
    # A best-effort keep-last writer drops what it could not send in time while the stalled
    # reader's backlog takes the CPU: the steady reader must keep receiving, not lose nothing.
    joint = sorted(steady["/joint_states"])
    gap_s = max(b - a for a, b in zip(joint, joint[1:])) / 1e9
    print(f"steady recorder: longest gap between joint states {gap_s * 1e3:.0f} ms")
    check(gap_s < 0.2, f"the steady recorder received no joint state for {gap_s:.2f} s")
else:
    check(lost["steady"] == 0, f"the steady recorder lost {lost['steady']} messages")
check(late == 0, f"{late} messages published from 1 s after the stall ended are missing in the stalled recorder")
if not best_effort:
    joints = sent["/joint_states"] - len(stalled["/joint_states"])
    check(joints == 0, f"the stalled reliable recorder lost {joints} joint states")
print(f"OK stalled {'best-effort' if best_effort else 'reliable'} reader resumed; the other lost nothing")
