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
export TWINLOOP_BIN="$PWD/target/release/twinloop"
.venv/bin/python -m pytest -q tests/ "$@"
