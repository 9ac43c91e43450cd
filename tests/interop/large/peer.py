"""rclpy side of the large-message benchmark: the same roles, payloads and tags as
`twinloop dds-bench` (frame_id = "bench <seq> <crc32 hex>", header.stamp = send time)."""

import argparse
import json
import os
import sys
import time
import zlib

import rclpy
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import Image, PointCloud2, PointField


def qos_of(name, depth=None):
    if name == "reliable":
        return QoSProfile(depth=depth or 10, reliability=ReliabilityPolicy.RELIABLE,
                          history=HistoryPolicy.KEEP_LAST)
    return QoSProfile(depth=depth or 5, reliability=ReliabilityPolicy.BEST_EFFORT,
                      history=HistoryPolicy.KEEP_LAST)


def make(payload, seq):
    if payload == "cloud":
        data = os.urandom(4096 * 16)
        m = PointCloud2()
        m.height, m.width = 1, 4096
        m.fields = [PointField(name=n, offset=4 * i, datatype=PointField.FLOAT32, count=1)
                    for i, n in enumerate(["x", "y", "z", "rgb"])]
        m.is_bigendian, m.point_step, m.row_step, m.is_dense = False, 16, 4096 * 16, True
    else:
        bpp, enc = (3, "rgb8") if payload == "rgb8" else (2, "16UC1")
        data = os.urandom(640 * 480 * bpp)
        m = Image()
        m.height, m.width, m.encoding, m.is_bigendian, m.step = 480, 640, enc, 0, 640 * bpp
    m.data = data
    m.header.frame_id = "bench %d %08x" % (seq, zlib.crc32(data))
    now = time.time_ns()
    m.header.stamp.sec, m.header.stamp.nanosec = now // 10**9, now % 10**9
    return m


def check(frame_id, data):
    parts = frame_id.split(" ")
    if len(parts) != 3 or parts[0] != "bench":
        return None
    try:
        return int(parts[1]), int(parts[2], 16) == zlib.crc32(data)
    except ValueError:
        return None


def percentile(v, q):
    if not v:
        return None
    v = sorted(v)
    import math
    return v[min(len(v), max(1, math.ceil(q * len(v)))) - 1]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--role", choices=["pub", "sub"], required=True)
    ap.add_argument("--payload", choices=["rgb8", "mono16", "cloud"], required=True)
    ap.add_argument("--qos", choices=["reliable", "best-effort"], default="reliable")
    ap.add_argument("--topic", default="bench")
    ap.add_argument("--rate-hz", type=float, default=30.0)
    ap.add_argument("--count", type=int, default=900)
    ap.add_argument("--settle-s", type=float, default=1.0)
    ap.add_argument("--idle-timeout-s", type=float, default=4.0)
    ap.add_argument("--discovery-timeout-s", type=float, default=30.0)
    ap.add_argument("--depth", type=int, default=None, help="keep-last depth (default 10 reliable, 5 best-effort)")
    a = ap.parse_args()

    rclpy.init()
    node = rclpy.create_node("dds_bench_py_" + a.role)
    mtype = PointCloud2 if a.payload == "cloud" else Image
    qos = qos_of(a.qos, a.depth)

    if a.role == "pub":
        pub = node.create_publisher(mtype, a.topic, qos)
        print("READY", flush=True)
        deadline = time.monotonic() + a.discovery_timeout_s
        while pub.get_subscription_count() == 0:
            if time.monotonic() > deadline:
                print("no subscriber matched", file=sys.stderr)
                sys.exit(1)
            rclpy.spin_once(node, timeout_sec=0.02)
        end = time.monotonic() + a.settle_s
        while time.monotonic() < end:
            rclpy.spin_once(node, timeout_sec=0.05)
        period, nxt, sent = 1.0 / a.rate_hz, time.monotonic(), 0
        for seq in range(a.count):
            msg = make(a.payload, seq)
            while True:
                d = nxt - time.monotonic()
                if d <= 0:
                    break
                time.sleep(min(d, 0.005))
            nxt += period
            now = time.time_ns()  # stamp at the moment of sending, not of building
            msg.header.stamp.sec, msg.header.stamp.nanosec = now // 10**9, now % 10**9
            pub.publish(msg)
            sent += 1
        print("SENT " + json.dumps({"sent": sent, "failed": 0}), flush=True)
        end = time.monotonic() + 3.0  # let the reliable writer answer the last NACKs
        try:
            while time.monotonic() < end:
                rclpy.spin_once(node, timeout_sec=0.05)
        except BaseException:  # SIGINT from the driver once the receiver is done
            pass
    else:
        st = {"seen": set(), "corrupt": 0, "dup": 0, "lat": [], "last": None}

        def on_msg(m):
            now = time.time_ns()
            c = check(m.header.frame_id, m.data)
            st["last"] = time.monotonic()
            if c is None or not c[1]:
                st["corrupt"] += 1
                return
            if c[0] in st["seen"]:
                st["dup"] += 1
                return
            st["seen"].add(c[0])
            sent = m.header.stamp.sec * 10**9 + m.header.stamp.nanosec
            st["lat"].append((now - sent) / 1e6)

        node.create_subscription(mtype, a.topic, on_msg, qos)
        print("READY", flush=True)
        start = time.monotonic()
        while len(st["seen"]) < a.count:
            rclpy.spin_once(node, timeout_sec=0.05)
            now = time.monotonic()
            if st["last"] is None and now - start > a.discovery_timeout_s:
                break
            if st["last"] is not None and now - st["last"] > a.idle_timeout_s:
                break
        seen = st["seen"]
        r = {"side": "python", "expected": a.count, "received": len(seen),
             "corrupt": st["corrupt"], "duplicates": st["dup"],
             "first_seq": min(seen) if seen else None, "last_seq": max(seen) if seen else None,
             "p50_ms": percentile(st["lat"], 0.5), "p99_ms": percentile(st["lat"], 0.99)}
        print("RESULT " + json.dumps(r), flush=True)
    try:
        node.destroy_node()
        rclpy.try_shutdown()
    except Exception:
        pass


if __name__ == "__main__":
    main()
