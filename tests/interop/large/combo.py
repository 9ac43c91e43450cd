"""Runs one large-message combination (payload, direction, QoS) between `twinloop dds-bench`
and the rclpy peer, and prints one `COMBO {json}` line. Run it inside tests/netns.sh so no
packet leaves loopback; ROS_DOMAIN_ID comes from the environment.

Usage: combo.py --bin BIN --payload rgb8|mono16|cloud --direction rust2py|py2rust
                --qos reliable|best-effort [--seconds 30] [--rate-hz 30] [--depth N]
                [--profile FILE|'']
"""

import argparse
import json
import os
import subprocess
import sys
import signal
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_PROFILE = os.path.join(HERE, "..", "..", "fastdds_profile.xml")


def spawn(cmd, env):
    err = tempfile.TemporaryFile(mode="w+")
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=err, text=True, env=env)
    p.errfile = err
    return p


def stderr_of(p):
    p.errfile.seek(0)
    return p.errfile.read()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--payload", required=True, choices=["rgb8", "mono16", "cloud"])
    ap.add_argument("--direction", required=True, choices=["rust2py", "py2rust"])
    ap.add_argument("--qos", required=True, choices=["reliable", "best-effort"])
    ap.add_argument("--seconds", type=float, default=30.0)
    ap.add_argument("--rate-hz", type=float, default=30.0)
    ap.add_argument("--depth", type=int, default=None,
                    help="keep-last depth on both sides (default: each profile's)")
    ap.add_argument("--profile", default=DEFAULT_PROFILE,
                    help="Fast DDS XML profile for the rclpy side; '' for Fast DDS defaults")
    a = ap.parse_args()

    count = int(round(a.seconds * a.rate_hz))
    common = ["--payload", a.payload, "--qos", a.qos, "--rate-hz", str(a.rate_hz),
              "--count", str(count)] + (["--depth", str(a.depth)] if a.depth else [])
    env = dict(os.environ)
    env.setdefault("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
    if a.profile:
        env["FASTDDS_DEFAULT_PROFILES_FILE"] = os.path.abspath(a.profile)
    else:
        env.pop("FASTDDS_DEFAULT_PROFILES_FILE", None)
    py = [sys.executable, os.path.join(HERE, "peer.py")]
    rust = [a.bin, "dds-bench"]
    if a.direction == "rust2py":
        recv_cmd, send_cmd = py + ["--role", "sub"] + common, rust + ["--role", "pub"] + common
    else:
        recv_cmd, send_cmd = rust + ["--role", "sub"] + common, py + ["--role", "pub"] + common

    recv = spawn(recv_cmd, env)
    line = recv.stdout.readline()
    if not line.startswith("READY"):
        recv.kill()
        recv.wait()
        print("receiver did not start: " + line + stderr_of(recv), file=sys.stderr)
        sys.exit(2)
    send = spawn(send_cmd, env)
    timeout = a.seconds + 60
    try:
        recv_out, _ = recv.communicate(timeout=timeout)
        try:
            # The sender lingers to answer late NACKs; once the receiver is done it may go.
            send_out, _ = send.communicate(timeout=1.0)
        except subprocess.TimeoutExpired:
            send.send_signal(signal.SIGINT)
            send_out, _ = send.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        send.kill()
        recv.kill()
        print("timed out", file=sys.stderr)
        sys.exit(3)

    def tagged(out, tag):
        for l in out.splitlines():
            if l.startswith(tag + " "):
                return json.loads(l[len(tag) + 1:])
        return None

    sent, result = tagged(send_out, "SENT"), tagged(recv_out, "RESULT")
    if sent is None or result is None:
        print("sender rc=%s stderr:\n%s\nreceiver rc=%s stderr:\n%s" % (
            send.returncode, stderr_of(send)[-3000:], recv.returncode,
            stderr_of(recv)[-3000:]), file=sys.stderr)
    if os.environ.get("TWINLOOP_BENCH_STDERR"):
        sys.stderr.write(stderr_of(send)[-4000:] + stderr_of(recv)[-4000:])
    out = {"payload": a.payload, "direction": a.direction, "qos": a.qos, "count": count,
           "sent": sent and sent["sent"], "publish_failed": sent and sent["failed"],
           **{k: v for k, v in (result or {}).items() if k != "expected"}}
    print("COMBO " + json.dumps(out), flush=True)


if __name__ == "__main__":
    main()
