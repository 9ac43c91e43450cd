"""Helpers for rclpy peer scenarios: start twinloop processes, spin until a condition holds,
fail with a clear message."""
import atexit
import os
import signal
import subprocess
import sys
import threading
import time

BIN = os.environ.get("TWINLOOP_BIN", "twinloop")
_procs = []


@atexit.register
def _stop_all():
    """A failed check exits at once: stop the processes it started, so none outlives its test
    (a later test counts twinloop processes)."""
    for p in _procs:
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
    for p in _procs:
        try:
            p.wait(3)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()


def fail(msg):
    print(f"FAIL: {msg}", flush=True)
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)


def collect_lines(p):
    """Two lists that fill with `p`'s stdout and stderr lines as they come."""
    out, err = [], []

    def pump(stream, sink):
        for line in stream:
            sink.append(line.rstrip("\n"))
    for stream, sink in ((p.stdout, out), (p.stderr, err)):
        threading.Thread(target=pump, args=(stream, sink), daemon=True).start()
    return out, err


def keep_recent(node, msgs, topic, typ, qos, n):
    """Subscribes `node` to `topic`, keeping its last `n` messages in msgs[topic] as
    (monotonic arrival time, message)."""
    msgs[topic] = []

    def cb(m):
        lst = msgs[topic]
        lst.append((time.monotonic(), m))
        del lst[:-n]
    node.create_subscription(typ, topic, cb, qos)


class Proc:
    """A twinloop subprocess whose stdout and stderr lines are collected as they come."""

    def __init__(self, *args):
        self.args = [BIN, *args]
        self.p = subprocess.Popen(self.args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        _procs.append(self.p)
        self.out, self.err = collect_lines(self.p)

    def wait_for(self, text, timeout=10.0, stream="out"):
        lines = self.out if stream == "out" else self.err
        t0 = time.time()
        while time.time() - t0 < timeout:
            for line in list(lines):
                if text in line:
                    return line
            if self.p.poll() is not None and not any(text in l for l in lines):
                time.sleep(0.2)
                break
            time.sleep(0.05)
        fail(f"`{text}` not seen from {' '.join(self.args)} in {timeout}s\nstdout: {self.out[-20:]}\nstderr: {self.err[-20:]}")

    def stop(self, sig=signal.SIGINT, timeout=5.0):
        if self.p.poll() is None:
            self.p.send_signal(sig)
            try:
                self.p.wait(timeout)
            except subprocess.TimeoutExpired:
                self.p.kill()
                self.p.wait()
                fail(f"{' '.join(self.args)} did not stop within {timeout}s of {sig!r}")
        return self.p.returncode

    def output(self):
        return "\n".join(self.out) + "\n" + "\n".join(self.err)


def spin_until(node, cond, timeout=10.0, what="condition"):
    import rclpy
    t0 = time.time()
    while time.time() - t0 < timeout:
        if cond():
            return time.time() - t0
        rclpy.spin_once(node, timeout_sec=0.05)
    fail(f"timed out after {timeout}s waiting for {what() if callable(what) else what}")


def call_service(node, srv_type, name, req, timeout=10):
    """Calls a service and returns its response. wait_for_service sees only the request path; a
    reply sent before the reply path has matched is lost (the usual DDS service race), so the
    request is resent as robust clients do."""
    import rclpy
    cli = node.create_client(srv_type, name)
    check(cli.wait_for_service(timeout_sec=timeout), f"service {name} not available")
    for _ in range(4):
        fut = cli.call_async(req)
        t0 = time.time()
        while not fut.done() and time.time() - t0 < 2.5:
            rclpy.spin_once(node, timeout_sec=0.05)
        if fut.done():
            return fut.result()
    fail(f"no reply from {name} after 4 requests")


def run_cli(*args, timeout=30):
    r = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        fail(f"twinloop {' '.join(args)} exited {r.returncode}: {r.stderr[-2000:]}")
    return r.stdout


def fields(msg):
    """A message's fields as a dict (twinloop_msgs reports read like the JSON they once were)."""
    return {k: getattr(msg, k) for k in msg.get_fields_and_field_types()}


def stamp_ns(t):
    """builtin_interfaces/Time -> ns."""
    return t.sec * 1_000_000_000 + t.nanosec
