#!/usr/bin/env bash
# The main job: builds and packs both FMUs into dist/, then co-simulates the paper's Fig. 3
# scenario (plant FMU + controller FMU, fmpy, 1 ms, 40 s), writing out/closed_loop.csv and
# out/closed_loop_fig3.png and printing the figures of merit. Options go to tools/closed_loop.py:
#   --atan-gain 1   the disturbance as printed (default: 0.01, the headline reading)
#   --parameters parameters/controller/paper-literal.ssv, --stop, --seed, --out
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-venv.sh
cargo run --release -q -p fmu-pack
.venv/bin/python tools/closed_loop.py "$@"
