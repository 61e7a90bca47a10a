"""Draws docs/figures/architecture.png: the crates of the workspace and what each depends on
(normal dependencies as arrows, build dependencies dashed), read from `cargo metadata`.

    .venv/bin/python tools/architecture.py
"""

import json
import subprocess
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
# What each crate is, for the picture.
ROLE = {
    "flexible-joint-common": "codec, RK4, random generator",
    "fmu-declaration": "reads modelDescription/*.xml",
    "flexible-joint-plant": "plant model: eq. (1)-(3)",
    "flexible-joint-controller": "controller model: eq. (4)-(9)",
    "flexible-joint-fmu": "generic FMI layer + model descriptions",
    "flexible-joint-loop": "closed loop, offline fit",
    "flexible-joint-yardstick": "user's reference, figures, bars",
    "plant-fmu": "FlexibleJointPlant.so",
    "controller-fmu": "FlexibleJointController.so",
    "pass-through-fmu": "PassThrough.so (bench)",
    "fmu-pack": "packs .fmu, .ssp, docs",
    "fmu-cosim": "native master (dlopen)",
}


def graph():
    meta = json.loads(subprocess.run(["cargo", "metadata", "--format-version", "1", "--no-deps"], cwd=REPO,
                                     capture_output=True, text=True, check=True).stdout)
    names = {p["name"] for p in meta["packages"]}
    edges = []
    for p in meta["packages"]:
        for d in p["dependencies"]:
            if d["name"] in names and d["kind"] in (None, "build"):
                edges.append((p["name"], d["name"], d["kind"] or "normal"))
    return sorted(names), edges


def layers(names, edges):
    """Depth of each crate: 0 for a crate that depends on none of the others."""
    depth = {}

    def visit(n):
        if n not in depth:
            deps = [b for a, b, _ in edges if a == n]
            depth[n] = 1 + max((visit(d) for d in deps), default=-1)
        return depth[n]

    for n in names:
        visit(n)
    return depth


def main():
    names, edges = graph()
    depth = layers(names, edges)
    rows = {}
    for n in sorted(names, key=lambda n: (depth[n], n)):
        rows.setdefault(depth[n], []).append(n)
    pos = {}
    for d, row in rows.items():
        for i, n in enumerate(row):
            pos[n] = ((i + 0.5) / len(row), d)
    fig, ax = plt.subplots(figsize=(13, 7))
    for a, b, kind in edges:
        (x0, y0), (x1, y1) = pos[a], pos[b]
        ax.annotate("", xy=(x1, y1 + 0.18), xytext=(x0, y0 - 0.18),
                    arrowprops=dict(arrowstyle="->", color="#888", lw=1,
                                    linestyle="--" if kind == "build" else "-"))
    for n, (x, y) in pos.items():
        ax.text(x, y, f"{n}\n{ROLE.get(n, '')}", ha="center", va="center", fontsize=8.5,
                bbox=dict(boxstyle="round", fc="#eef4fb" if "fmu" in n else "#f7f7f7", ec="#446"))
    ax.set_xlim(-0.02, 1.02)
    ax.set_ylim(-0.6, max(rows) + 0.6)
    ax.axis("off")
    ax.set_title("The workspace: each crate and what it depends on (dashed: build dependency); "
                 "written by tools/architecture.py from cargo metadata", fontsize=10)
    out = REPO / "docs" / "figures" / "architecture.png"
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
