#!/usr/bin/env bash
# The main job: builds and packs the FMUs into dist/, then simulates the plant FMU under an
# open-loop torque profile (Section IV scenario), writing out/plant_open_loop.csv and .png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-venv.sh
cargo run --release -q -p fmu-pack
.venv/bin/python tools/plant_open_loop.py "$@"
