#!/usr/bin/env bash
# The whole test suite, as CI runs it: set-up, cargo tests, then the DDS interop suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tests/setup.sh
export TWINLOOP_PYTHON="$PWD/.venv/bin/python"
# rclpy peers read twinloop_msgs and the cell's interfaces through the generated typesupport.
export PYTHONPATH="$(cat .venv/typesupport/pythonpath)${PYTHONPATH:+:$PYTHONPATH}"
export LD_LIBRARY_PATH="$(cat .venv/typesupport/ldpath)${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
cargo build --release --workspace --bins
cargo clippy --release --workspace --all-targets -- -D warnings
cargo test --release --workspace
# Our fixes to RustDDS (nodes/vendor/rustdds/PATCHES.md), by their regression tests.
cargo test --release --manifest-path nodes/vendor/rustdds/Cargo.toml --lib -- \
  repaired_fragments_of_received_samples_do_not_stall_reassembly \
  new_reader_of_durable_writer_gets_history_before_new_samples \
  a_write_brings_the_periodic_heartbeat_within_the_fast_period \
  best_effort_reader_of_durable_writer_takes_pushes \
  receive_thread_keeps_a_burst_larger_than_the_socket_buffer \
  rate_limit_paces_each_destination \
  requested_fragments_come_out_as_runs
cargo test --release --manifest-path nodes/vendor/rustdds/Cargo.toml --test interrupted_poll_test
# Our fix to ros2-client (nodes/vendor/ros2-client/PATCHES.md) is tested in the workspace
# (nodes/runtime's raw::tests), so that crate is built once.
# The other distros' GUID layouts build (humble: ros2-client's 24-byte GIDs; jazzy = kilted's wire).
cargo check --release -p twinloop --no-default-features --features humble
export TWINLOOP_BIN="$PWD/target/release/twinloop"
.venv/bin/python -m pytest -q tests/ "$@"
# The same nodes against ROS 2 Jazzy's rclpy: the message, service, parameter and action
# scenarios, the controller, the twin and the Bullet cell (not its deployment episodes: over
# Jazzy's rclpy the expert's first episode halted, panda_joint5 0.302 rad behind its commands,
# the pacing problem of issue 23).
if [ $# -eq 0 ]; then
  PYTHONPATH="$(cat .venv-jazzy/typesupport/pythonpath)" LD_LIBRARY_PATH="$(cat .venv-jazzy/typesupport/ldpath)" \
    .venv-jazzy/bin/python -m pytest -q tests/test_interop.py tests/test_controller.py tests/test_twin.py tests/test_bullet_cell.py \
      -k "not twin_deployment"
fi
