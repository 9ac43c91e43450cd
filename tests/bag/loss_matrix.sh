#!/usr/bin/env bash
# Recording loss matrix for `twinloop bag record` under the twin's camera load (3 x 640x480 rgb8
# + 16UC1 at 30 Hz, 1 kHz JointState; tests/bag/record_loss.sh): reliable and best-effort
# publishers, the OS default socket buffers (TWINLOOP_DDS_OS_SOCKET_BUFFERS=1) and forced ones
# (SO_RCVBUFFORCE, as root), idle and beside BUSY busy loops. Prints one row per combination.
# usage: tests/bag/loss_matrix.sh [SECONDS=20] [BUSY=15] [COMPRESSION=none]
set -uo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
secs="${1:-20}" busy="${2:-15}" compression="${3:-none}"
printf '%-12s %-8s %-6s %11s %6s %7s %11s\n' QoS buffers load recorded lost rcvbuf "peak RSS MB"
for qos in reliable best-effort; do
  for buffers in os forced; do
    for load in 0 "$busy"; do
      pids=()
      for _ in $(seq "$load"); do (while :; do :; done) & pids+=($!); done
      [ "$load" = 0 ] || sleep 2
      line="$(TWINLOOP_DDS_OS_SOCKET_BUFFERS=$([ "$buffers" = os ] && echo 1 || echo 0) \
        bash "$root/tests/bag/record_loss.sh" "$secs" 3 "$compression" "/tmp/bag_matrix" \
        $([ "$qos" = best-effort ] && echo --best-effort) 2>&1 | grep '^RESULT ' || true)"
      [ ${#pids[@]} = 0 ] || { kill "${pids[@]}"; wait "${pids[@]}" 2>/dev/null; }
      "${TWINLOOP_PYTHON:-$root/.venv/bin/python}" - "$qos" "$buffers" "$load" "$line" <<'PY'
import json, sys
qos, buffers, load, line = sys.argv[1:]
if not line:
    print(f"{qos:12} {buffers:8} {load:6} {'failed':>11}"); sys.exit()
r = json.loads(line[7:])
print(f"{qos:12} {buffers:8} {load:6} {str(r['recorded'])+'/'+str(r['published']):>11} "
      f"{r['lost']:>6} {r['udp_rcvbuf_drops']:>7} {r['recorder_peak_rss_mb']:>11.0f}")
PY
    done
  done
done
rm -rf /tmp/bag_matrix
