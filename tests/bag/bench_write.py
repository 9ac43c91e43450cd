"""The PyPI `mcap` writer on the same load as nodes/core/bag/examples/write_throughput.rs.
Usage: bench_write.py OUT.mcap SECONDS none|zstd|lz4   (prints one JSON line)"""

import json
import sys
import time

from mcap.writer import CompressionType, Writer

RGB, DEPTH, JOINT = 640 * 480 * 3 + 64, 640 * 480 * 2 + 64, 330
T0 = 1_700_000_000_000_000_000
TOPICS = [(f"/cam{c}/{k}/image_raw", "sensor_msgs/msg/Image") for c in range(3) for k in ("color", "depth")]
TOPICS.append(("/joint_states", "sensor_msgs/msg/JointState"))
QOS = ("- history: 1\n  depth: 5\n  reliability: 2\n  durability: 2\n  deadline:\n    sec: 9223372036\n    nsec: 854775807\n"
       "  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n  liveliness: 1\n  liveliness_lease_duration:\n"
       "    sec: 9223372036\n    nsec: 854775807\n  avoid_ros_namespace_conventions: false")


def base(n):
    return bytes(((((j * 31) ^ (j >> 9)) + (((j * 2_654_435_761) & 0xFFFFFFFFFFFFFFFF) >> 16 & 7)) & 0xFF) for j in range(n))


def size_of(t):
    return JOINT if t == 6 else (RGB if t % 2 == 0 else DEPTH)


def schedule(seconds):
    out = []
    for ms in range(seconds * 1000):
        t = T0 + ms * 1_000_000
        if (ms * 30) % 1000 < 30:
            out.extend((cam, t) for cam in range(6))
        out.append((6, t))
    return out


def main(out, seconds, compression):
    comp = {"none": CompressionType.NONE, "zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4}[compression]
    sched = schedule(int(seconds))
    payloads = [bytearray(base(size_of(t))) for t in range(7)]
    start = time.perf_counter()
    total = 0
    with open(out, "wb") as f:
        w = Writer(f, chunk_size=768 * 1024, compression=comp)
        w.start(profile="ros2", library="bench")
        ids = []
        for topic, ty in TOPICS:
            sid = w.register_schema(ty, "ros2msg", b"# schema text supplied by the recorder\n")
            ids.append(w.register_channel(topic, "cdr", sid, {"offered_qos_profiles": QOS}))
        for i, (t, ts) in enumerate(sched):
            data = payloads[t]
            data[:8] = i.to_bytes(8, "little")
            total += len(data)
            w.add_message(ids[t], log_time=ts, data=bytes(data), publish_time=ts, sequence=i)
        w.finish()
    secs = time.perf_counter() - start
    import os

    print(json.dumps({"writer": "pypi-mcap", "messages": len(sched), "payload_bytes": total,
                      "file_bytes": os.path.getsize(out), "seconds": round(secs, 4), "mb_s": round(total / 1e6 / secs, 1)}))


if __name__ == "__main__":
    main(*sys.argv[1:])
