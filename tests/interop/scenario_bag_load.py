"""Recording loss under the twin's camera load: `twinloop bag load-pub` (N cameras x 640x480
rgb8 + 16UC1 at 30 Hz, 1 kHz JointState) -> `twinloop bag record` -> published vs recorded per
topic, counted in the file with PyPI mcap.

usage: scenario_bag_load.py SECONDS CAMERAS COMPRESSION [OUT_DIR] [--kill] [--best-effort]
With --kill the recorder is SIGKILLed halfway and `bag recover` must give back a complete file."""
import atexit
import json
import os
import shutil
import subprocess
import signal
import sys
import tempfile
import time
from pathlib import Path

from peer import Proc, check, fail, run_cli

args = [a for a in sys.argv[1:] if not a.startswith("--")]
kill = "--kill" in sys.argv
seconds, cameras, compression = float(args[0]), int(args[1]), args[2]
if len(args) > 3:
    out_dir = Path(args[3])
else:  # a recording of ~1.3 GB per 10 s of 3 cameras: not left behind
    out_dir = Path(tempfile.mkdtemp(prefix="bag_load_"))
    atexit.register(shutil.rmtree, out_dir, ignore_errors=True)
out_dir.mkdir(parents=True, exist_ok=True)
out = out_dir / "load.mcap"
if out.exists():
    out.unlink()



def udp_rcvbuf_errors():
    """Datagrams this netns dropped because a socket's receive buffer was full."""
    lines = [l.split() for l in open("/proc/net/snmp") if l.startswith("Udp:")]
    return int(dict(zip(lines[0][1:], lines[1][1:]))["RcvbufErrors"])


def cpu_seconds():
    """(busy, steal) CPU seconds of the whole machine: steal is time the hypervisor took."""
    f = [int(x) for x in open("/proc/stat").readline().split()[1:]]
    hz = os.sysconf("SC_CLK_TCK")
    return (f[0] + f[1] + f[2] + f[5] + f[6]) / hz, f[7] / hz


drops_before = udp_rcvbuf_errors()
cpu_before = cpu_seconds()
topics = [f"/cam{i}/{k}/image_raw" for i in range(cameras) for k in ("color", "depth")] + ["/joint_states"]
rec = Proc("bag", "record", "-o", str(out), "--compression", compression, *topics)
# The twin's QoS (reliable keep-last-10) unless --best-effort (a sensor_data camera driver).
# --linger: the publisher stays for reliable repairs while the recorder catches up (on a loaded
# 2-core machine it lags by up to a few seconds; it is stopped only after the publisher).
load = Proc("bag", "load-pub", "--seconds", str(seconds), "--cameras", str(cameras), "--linger", "12",
            *(["--best-effort"] if "--best-effort" in sys.argv else []))
for t in topics:
    rec.wait_for(f"Subscribed to topic '{t}'", timeout=30)
if kill:
    time.sleep(seconds / 2 + 2)
    rec.p.send_signal(signal.SIGKILL)
    rec.p.wait()
    load.stop()
    fixed = out_dir / "recovered.mcap"
    r = run_cli("bag", "recover", str(out), str(fixed), timeout=120)
    print(r)
    from mcap.reader import make_reader
    with open(fixed, "rb") as f:
        reader = make_reader(f)
        check(reader.get_summary() is not None, "recovered file has no summary")
        n = sum(1 for _ in reader.iter_messages())
    check(n > 0 and f"recovered {n} messages" in r, f"recover output vs {n} messages in the file:\n{r}")
    print(f"OK SIGKILLed recorder: {n} messages recovered")
    sys.exit(0)

sent_line = load.wait_for("SENT ", timeout=seconds + 60)
# load-pub lingers a few seconds for reliable repairs, then exits by itself.
try:
    load.p.wait(timeout=30)
except subprocess.TimeoutExpired:
    pass
check(load.stop(timeout=10) == 0, f"load-pub failed:\n{load.output()}")
time.sleep(1.0)
# The recorder's peak resident memory, reported, not checked: it depends on how far a loaded
# machine lets the recorder fall behind (340 MB for 3 cameras on a quiet one, about 1 GB when
# the host starved it for seconds); with 2000-deep image readers it grew 130 MB/s regardless.
rec_peak_mb = next(int(l.split()[1]) for l in open(f"/proc/{rec.p.pid}/status") if l.startswith("VmHWM:")) / 1024
check(rec.stop(signal.SIGINT, timeout=60) == 0, f"recorder failed:\n{rec.output()}")
sent = json.loads(sent_line.split("SENT ", 1)[1])
load_line = load.wait_for("LOAD ", timeout=5)
print(load_line)
from mcap.reader import make_reader

recorded = {}
with open(out, "rb") as f:
    for _, ch, _ in make_reader(f).iter_messages():
        recorded[ch.topic] = recorded.get(ch.topic, 0) + 1
size = os.path.getsize(out)
udp_drops = udp_rcvbuf_errors() - drops_before
cpu_busy, cpu_steal = (a - b for a, b in zip(cpu_seconds(), cpu_before))
print(f"UDP datagrams dropped for a full receive buffer: {udp_drops}")
print("topic, published, recorded, lost")
lost_total = 0
for t in topics:
    lost = sent.get(t, 0) - recorded.get(t, 0)
    lost_total += lost
    print(f"{t}, {sent.get(t, 0)}, {recorded.get(t, 0)}, {lost}")
print("\n".join(l for l in rec.err if "recording:" in l)[-400:])
print("\n".join(rec.out[-3:]))
if recorded.get("/joint_states", 0) < sent.get("/joint_states", 0):
    # load-pub's joint state #i carries position[0] = i * 1e-3: which ones are missing says how
    # they were lost (a block at the start: the writer matched the recorder late; spread out:
    # the recorder fell behind).
    from mcap_ros2.reader import read_ros2_messages
    got = sorted({round(m.ros_msg.position[0] * 1e3) for m in read_ros2_messages(str(out), topics=["/joint_states"])})
    have, missing, i = set(got), [], 0
    n = sent["/joint_states"]
    while i < n:
        if i in have:
            i += 1
            continue
        j = i
        while j + 1 < n and j + 1 not in have:
            j += 1
        missing.append(f"{i}-{j}" if j > i else str(i))
        i = j + 1
    print(f"joint states missing (by index, of {n}): {', '.join(missing[:40])}{' ...' if len(missing) > 40 else ''}")
print(f"RESULT {json.dumps({'seconds': seconds, 'cameras': cameras, 'compression': compression, 'published': sum(sent.values()), 'recorded': sum(recorded.values()), 'lost': lost_total, 'udp_rcvbuf_drops': udp_drops, 'file_bytes': size, 'recorder_peak_rss_mb': round(rec_peak_mb), 'cpu_busy_s': round(cpu_busy, 1), 'cpu_steal_s': round(cpu_steal, 1)})}")
check(lost_total == 0, f"{lost_total} messages lost")
print(f"OK recorded all {sum(recorded.values())} messages")
