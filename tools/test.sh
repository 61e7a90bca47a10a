#!/usr/bin/env bash
# Every test: formatting, clippy, the Rust tests, packing, and the Python tests against the
# packed FMUs through fmpy, fmu-manipulation-toolbox and libcosimpy.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-venv.sh
echo "== cargo fmt --check"
cargo fmt --all --check
echo "== cargo clippy --all-targets -- -D warnings"
cargo clippy --all-targets -- -D warnings
echo "== cargo doc (warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc -q --no-deps --workspace
echo "== cargo test --release"
cargo test --release --workspace
echo "== fmu-pack, fmu-cosim"
cargo run --release -q -p fmu-pack
cargo build --release -q -p fmu-cosim
echo "== pytest python-tests"
.venv/bin/python -m pytest python-tests -q -p no:cacheprovider
echo "== cost figures (printed for the log, not asserted: docs/performance.md)"
cargo bench -q --bench step_cost
cargo bench -q --bench plant_step_cost
cargo bench -q --bench model_exchange_cost
target/release/fmu-cosim --repeat 3 --set plant.disturbance.atan_gain=0.01 | tail -1
