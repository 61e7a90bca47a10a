#!/usr/bin/env bash
# Every test: formatting, clippy, the Rust tests, packing, the C-ABI tests built for Windows
# and Linux aarch64 and run under wine and qemu-user, and the Python tests against the packed FMUs
# through fmpy, fmu-manipulation-toolbox and libcosimpy. What the other platforms need is
# installed by tools/toolchains.sh (as root); where it cannot be, the tests that need it say so
# in one line, and fail under CI=true.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-venv.sh
echo "== toolchains of the other platforms (tools/toolchains.sh test)"
if ! note=$(bash tools/toolchains.sh test 2>&1); then
    echo "$note"
    [ "${CI:-}" != true ] || exit 1
fi
echo "== cargo fmt --check"
cargo fmt --all --check
echo "== cargo clippy --workspace --all-targets -- -D warnings"
cargo clippy --workspace --all-targets -- -D warnings
echo "== cargo doc (warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc -q --no-deps --workspace
echo "== cargo test --release"
cargo test --release --workspace
echo "== fmu-pack (every platform), fmu-cosim"
FMU_PACK_TOOLCHAINS_NOTE="${note:-}" cargo run --release -q -p fmu-pack
cargo build --release -q -p fmu-cosim
echo "== the C-ABI tests for Windows (under wine) and Linux aarch64 (under qemu-user); fmu-cosim for both"
bash tools/cross.sh test
echo "== pytest python-tests"
.venv/bin/python -m pytest python-tests -q -rs -p no:cacheprovider -n 2 --dist loadfile
echo "== cost figures (printed for the log, not asserted: docs/performance.md)"
cargo bench -q --bench step_cost
cargo bench -q --bench plant_step_cost
cargo bench -q --bench model_exchange_cost
target/release/fmu-cosim --repeat 3 --set plant.disturbance.atan_gain=0.01 | tail -1
