"""The README's variable tables match the model descriptions."""

import re
import subprocess
import sys

import pytest
from fmpy import read_model_description

from fmusim import REPO, fmu_path


@pytest.mark.parametrize("model", ["FlexibleJointPlant", "FlexibleJointController"])
def test_readme_variable_table_matches_the_model_description(model):
    text = (REPO / "README.md").read_text()
    section = text.split(f"## {model} variables", 1)[1].split("\n## ", 1)[0]
    rows = {}
    for line in section.splitlines():
        m = re.match(r"\| `([^`]+)` \| (\w+) \| (\w+) \| ([^|]*) \| ([^|]*) \| (.*) \|$", line)
        if m:
            rows[m.group(1)] = [g.strip() for g in m.groups()[1:]]
    md = read_model_description(str(fmu_path(model)))
    # A "|" in a description would split its README table row.
    assert [v.name for v in md.modelVariables if "|" in v.description] == []
    assert set(rows) == {v.name for v in md.modelVariables}
    for v in md.modelVariables:
        causality, typ, unit, start, description = rows[v.name]
        assert (causality, typ, unit, description) == (v.causality, v.type, v.unit or "", v.description), v.name
        assert start == ("" if v.start is None else str(v.start)), v.name


def test_readme_fmpy_example_runs(monkeypatch, capsys):
    text = (REPO / "README.md").read_text()
    code = text.split("```python\n", 1)[1].split("```", 1)[0]
    assert len(code.strip().splitlines()) == 5
    monkeypatch.chdir(REPO)
    exec(compile(code, "README.md", "exec"), {})
    theta1, theta2 = (float(x) for x in capsys.readouterr().out.split())
    assert theta1 > 0.1 and theta2 < -0.1  # the torques turn the links their way


DOCS = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]


def test_the_documents_speak_to_users_and_name_no_machine_path():
    for path in DOCS:
        text = path.read_text()
        assert not re.findall(r"\b[Ii]ssues? \d+\b", text), path.name  # a reader has no issues
        assert not re.findall(r"/work/|/tmp/[A-Za-z]|/home/|/root/", text), path.name
        assert not re.findall(r"\]\(\.\./|`\.\./", text), path.name  # no file outside the repository


def test_where_the_deviations_are_counted_they_are_all_counted():
    notes = (REPO / "docs" / "paper-notes.md").read_text()
    last = max(int(n) for n in re.findall(r"^\| D(\d+) \| `", notes, re.M))
    for path in DOCS:
        for n in re.findall(r"D1[–-]D(\d+)\b", path.read_text()):
            assert int(n) == last, (path.name, f"D1–D{n}", f"the deviations go to D{last}")


def test_the_exponentials_table_is_what_its_generator_writes():
    # crates/common/src/exp_table.rs is generated (100-digit decimal arithmetic): a hand edit,
    # or a generator changed without regenerating, fails here.
    r = subprocess.run([sys.executable, str(REPO / "tools" / "exp_table.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
