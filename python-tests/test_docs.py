"""The README's variable table matches the model description."""

import re

from fmpy import read_model_description

from fmusim import REPO, fmu_path


def test_readme_variable_table_matches_the_model_description():
    text = (REPO / "README.md").read_text()
    rows = {}
    for line in text.splitlines():
        m = re.match(r"\| `(\w+)` \| (\w+) \| (\w+) \| ([^|]*) \| ([^|]*) \| (.*) \|$", line)
        if m:
            rows[m.group(1)] = [g.strip() for g in m.groups()[1:]]
    md = read_model_description(str(fmu_path("FlexibleJointPlant")))
    assert set(rows) == {v.name for v in md.modelVariables}
    for v in md.modelVariables:
        causality, typ, unit, start, description = rows[v.name]
        assert (causality, typ, unit, description) == (v.causality, v.type, v.unit or "", v.description), v.name
        assert start == ("" if v.start is None else str(v.start)), v.name
