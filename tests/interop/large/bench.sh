#!/usr/bin/env bash
# Large-message benchmark: 3 payloads x 2 directions x 2 QoS between `twinloop dds-bench`
# and the rclpy peer, SECONDS (default 30) each at RATE_HZ (default 30), every combination
# in its own loopback-only network namespace with its own ROS_DOMAIN_ID. Prints a table.
#   BIN=target/release/twinloop SECONDS_EACH=30 bash tests/interop/large/bench.sh
# PROFILE='' runs the rclpy side with Fast DDS defaults instead of tests/fastdds_profile.xml.
set -euo pipefail
root="$(cd "$(dirname "$0")/../../.." && pwd)"
bin="${BIN:-${TWINLOOP_BIN:-$root/target/release/twinloop}}"
py="${TWINLOOP_PYTHON:-$root/.venv/bin/python}"
secs="${SECONDS_EACH:-30}"
rate="${RATE_HZ:-30}"
profile="${PROFILE-$root/tests/fastdds_profile.xml}"
payloads="${PAYLOADS:-rgb8 mono16 cloud}"
directions="${DIRECTIONS:-rust2py py2rust}"
qoses="${QOSES:-reliable best-effort}"
[ -x "$bin" ] || { echo "no twinloop binary at $bin (set BIN)" >&2; exit 1; }
out="$(mktemp)"
domain="${DOMAIN_BASE:-40}"
for payload in $payloads; do
  for dir in $directions; do
    for qos in $qoses; do
      domain=$((domain + 1))
      echo "running $payload $dir $qos (domain $domain)..." >&2
      ROS_DOMAIN_ID=$domain bash "$root/tests/netns.sh" "$py" "$root/tests/interop/large/combo.py" \
        --bin "$bin" --payload "$payload" --direction "$dir" --qos "$qos" \
        --seconds "$secs" --rate-hz "$rate" --profile "$profile" | grep '^COMBO ' >>"$out" || true
    done
  done
done
"$py" - "$out" "$secs" "$rate" <<'PY'
import json, sys
rows = [json.loads(l[6:]) for l in open(sys.argv[1])]
print(f"# {sys.argv[2]} s per combination at {sys.argv[3]} Hz")
print(f"{'payload':8} {'direction':14} {'QoS':12} {'delivered/sent':>15} {'corrupt':>7} {'p50 ms':>8} {'p99 ms':>8}")
f = lambda v: "-" if v is None else f"{v:.1f}"
for r in rows:
    d = "rust -> rclpy" if r["direction"] == "rust2py" else "rclpy -> rust"
    print(f"{r['payload']:8} {d:14} {r['qos']:12} {str(r.get('received'))+'/'+str(r.get('sent')):>15} "
          f"{r.get('corrupt', '-'):>7} {f(r.get('p50_ms')):>8} {f(r.get('p99_ms')):>8}")
PY
rm -f "$out"
