#!/usr/bin/env bash
# Two "hosts" (network namespaces joined by a veth pair, nothing else): Rust in A, rclpy in B.
set -u
# Manual check (needs root): discovery and large messages across two "hosts", two network
# namespaces joined by a veth pair (1500-byte MTU, multicast discovery, no loopback path).
# Nothing leaves the machine. BIN=target/release/twinloop bash tests/interop/large/two_hosts.sh
tmp="$(mktemp -d)"
A=tlA$$; Bn=tlB$$
trap 'ip netns del $A 2>/dev/null; ip netns del $Bn 2>/dev/null; rm -rf "$tmp"' EXIT
ip netns add $A; ip netns add $Bn
ip link add va$$ type veth peer name vb$$
ip link set va$$ netns $A; ip link set vb$$ netns $Bn
ip -n $A addr add 10.199.0.1/24 dev va$$; ip -n $Bn addr add 10.199.0.2/24 dev vb$$
for n in $A $Bn; do ip -n $n link set lo up; done
ip -n $A link set va$$ up; ip -n $Bn link set vb$$ up
ip -n $A route add 224.0.0.0/4 dev va$$; ip -n $Bn route add 224.0.0.0/4 dev vb$$
export ROS_DOMAIN_ID=91 FASTDDS_DEFAULT_PROFILES_FILE="$(cd "$(dirname "$0")/../.." && pwd)/fastdds_profile.xml"
root="$(cd "$(dirname "$0")/../../.." && pwd)"
BIN="${BIN:-$root/target/release/twinloop}"; PY="${TWINLOOP_PYTHON:-$root/.venv/bin/python}"; PEER="$root/tests/interop/large/peer.py"
for payload in ${PAYLOADS:-cloud rgb8}; do for qos in reliable best-effort; do
  # rclpy -> Rust
  ip netns exec $A $BIN dds-bench --role sub --payload $payload --qos $qos --count 150 > $tmp/sub.out 2>$tmp/sub.err &
  s=$!; sleep 0.5
  ip netns exec $Bn $PY $PEER --role pub --payload $payload --qos $qos --count 150 > $tmp/pub.out 2>&1
  wait $s; echo "py2rust $payload $qos $(grep RESULT $tmp/sub.out)"
  # Rust -> rclpy
  ip netns exec $Bn $PY $PEER --role sub --payload $payload --qos $qos --count 150 > $tmp/sub.out 2>$tmp/sub.err &
  s=$!; sleep 1.5
  ip netns exec $A $BIN dds-bench --role pub --payload $payload --qos $qos --count 150 > $tmp/pub.out 2>&1
  wait $s; echo "rust2py $payload $qos $(grep RESULT $tmp/sub.out)"
done; done
