"""Rewrites the variable tables of README.md from the packed FMUs' model descriptions (the
test python-tests/test_docs.py checks that they match).

    .venv/bin/python tools/readme_tables.py
"""

import sys
from pathlib import Path

from fmpy import read_model_description

REPO = Path(__file__).resolve().parent.parent


def table(model):
    md = read_model_description(str(REPO / "dist" / f"{model}.fmu"))
    lines = ["| name | causality | type | unit | start | description |", "|---|---|---|---|---|---|"]
    for v in md.modelVariables:
        start = v.start if v.start is not None else ""
        lines.append(f"| `{v.name}` | {v.causality} | {v.type} | {v.unit or ''} | {start} | {v.description} |")
    return "\n".join(lines) + "\n"


def main():
    path = REPO / "README.md"
    text = path.read_text()
    for model in ("FlexibleJointPlant", "FlexibleJointController"):
        head, rest = text.split(f"## {model} variables", 1)
        body, sep, tail = rest.partition("\n## ")
        intro = body.split("| name |", 1)[0]
        text = head + f"## {model} variables" + intro + table(model) + (sep + tail if sep else "")
    path.write_text(text)
    print(f"rewrote the variable tables of {path}")


if __name__ == "__main__":
    sys.exit(main())
