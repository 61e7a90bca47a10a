"""Every parameter file names real FMU variables, of causality parameter, with legal values."""

import json
from pathlib import Path

import pytest
from fmpy import read_model_description

from closed_loop import load_parameter_sets
from fmusim import REPO, fmu_path

FILES = sorted((REPO / "parameters").glob("*.json"))


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_parameter_file_matches_the_model_descriptions(path):
    data = json.loads(path.read_text())
    assert data.get("description")
    for section, model in (("plant", "FlexibleJointPlant"), ("controller", "FlexibleJointController")):
        variables = {v.name: v for v in read_model_description(str(fmu_path(model))).modelVariables}
        for name, value in data.get(section, {}).items():
            assert name in variables, f"{path.name}: {model} has no variable {name}"
            v = variables[name]
            assert v.causality == "parameter", name
            if v.min is not None:
                assert value >= float(v.min), name
            if v.max is not None:
                assert value <= float(v.max), name


def test_files_merge_in_order(tmp_path):
    a = tmp_path / "a.json"
    b = tmp_path / "b.json"
    a.write_text('{"description": "a", "plant": {"noise_seed": 1}, "controller": {"u_max": 10}}')
    b.write_text('{"description": "b", "plant": {"noise_seed": 2}}')
    assert load_parameter_sets([a, b]) == ({"noise_seed": 2}, {"u_max": 10})
    (tmp_path / "c.json").write_text('{"description": "c", "plnt": {}}')
    with pytest.raises(ValueError):
        load_parameter_sets([tmp_path / "c.json"])
