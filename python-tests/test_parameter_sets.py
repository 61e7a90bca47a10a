"""Every parameter set names real FMU variables, of causality parameter, with legal values."""

import pytest
from fmpy import read_model_description

from closed_loop import load_parameter_sets, read_parameter_set
from fmusim import REPO, fmu_path

FILES = sorted((REPO / "parameters").glob("*/*.ssv"))
MODELS = {"plant": "FlexibleJointPlant", "controller": "FlexibleJointController"}


def test_the_sets_of_the_readme_are_there():
    assert {f"{f.parent.name}/{f.name}" for f in FILES} == {
        "plant/headline.ssv", "plant/printed-disturbance.ssv", "controller/paper-literal.ssv",
        "controller/g-identity.ssv", "controller/pd-baseline.ssv"}


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_parameter_set_matches_the_model_descriptions(path):
    component, values = read_parameter_set(path)
    assert values, path.name
    variables = {c: {v.name: v for v in read_model_description(str(fmu_path(m))).modelVariables}
                 for c, m in MODELS.items()}
    for name, value in values.items():
        assert name in variables[component], f"{path.name}: {MODELS[component]} has no variable {name}"
        v = variables[component][name]
        assert v.causality == "parameter", name
        assert {"Real": float, "Integer": int, "Boolean": bool}[v.type] is type(value), name
        if v.min is not None:
            assert value >= float(v.min), name
        if v.max is not None:
            assert value <= float(v.max), name


def write_set(path, *parameters):
    rows = "".join(f'<ssv:Parameter name="{n}"><ssv:{t} value="{v}"/></ssv:Parameter>' for n, t, v in parameters)
    path.write_text('<ssv:ParameterSet version="1.0" name="t" '
                    'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">'
                    f"<ssv:Parameters>{rows}</ssv:Parameters></ssv:ParameterSet>")
    return path


def test_sets_merge_in_order(tmp_path):
    for c in ("plant", "controller", "plnt"):
        (tmp_path / c).mkdir()
    a = write_set(tmp_path / "plant" / "a.ssv", ("noise.seed", "Integer", 1))
    b = write_set(tmp_path / "plant" / "b.ssv", ("noise.seed", "Integer", 2))
    c = write_set(tmp_path / "controller" / "c.ssv", ("u_max", "Real", 10),
                  ("backstepping.vsc_enabled", "Boolean", "false"))
    assert load_parameter_sets([a, c, b]) == ({"noise.seed": 2}, {"u_max": 10.0, "backstepping.vsc_enabled": False})
    with pytest.raises(ValueError):
        load_parameter_sets([write_set(tmp_path / "plnt" / "d.ssv", ("noise.seed", "Integer", 1))])
