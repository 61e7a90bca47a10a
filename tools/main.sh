#!/usr/bin/env bash
# The main job: builds and packs both FMUs into dist/ (a binary for every platform it can build
# here: Linux x86_64, Windows x86_64 and, in the FMI 3.0 FMUs, Linux aarch64; tools/toolchains.sh
# installs the cross toolchains, and one line says which platforms were left out and why), then
# co-simulates the paper's Fig. 3 scenario (plant FMU + controller FMU, fmpy, 1 ms, 40 s),
# writing out/closed_loop.csv and out/closed_loop_fig3.png and printing the figures of merit. Options go to tools/closed_loop.py:
#   --atan-gain 1   the disturbance as printed (default: 0.01, the headline reading)
#   --parameters parameters/controller/paper-literal.ssv, --stop, --seed, --out
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-venv.sh
# What the toolchains could not install goes into fmu-pack's one line on the platforms left out.
note=$(bash tools/toolchains.sh build 2>&1) || true
FMU_PACK_TOOLCHAINS_NOTE="$note" cargo run --release -q -p fmu-pack
.venv/bin/python tools/closed_loop.py "$@"
