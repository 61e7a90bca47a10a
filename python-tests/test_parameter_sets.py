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


# Declared minima that a parameter cannot reach alone: the FMU refuses them at the exit of
# initialisation, naming the relation (a tool's range check cannot express it).
RELATIONAL = {
    ("FlexibleJointPlant", "M.m11_const"): "M(θ2) positive definite for every θ2, with m12 and m22",
    ("FlexibleJointPlant", "M.m22"): "M(θ2) positive definite for every θ2, with m11 and m12",
    ("FlexibleJointPlant", "payload.period"): "positive only when payload.count > 1",
}


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("model", MODELS.values())
def test_every_real_parameter_at_its_declared_minimum_initialises(model, version):
    """What the model description declares legal, the FMU accepts: each real parameter set alone
    to its declared min passes initialisation (a min of 0 on a parameter that must be positive
    let a tool offer a value the FMU then refused)."""
    from fmusim import slave

    refused = {}
    for v in read_model_description(str(fmu_path(model, version))).modelVariables:
        if v.causality != "parameter" or v.type not in ("Real", "Float64") or v.min is None:
            continue
        if (model, v.name) in RELATIONAL or v.dimensions:
            continue
        s = slave(model, version, instance_name="minimum")
        try:
            s.initialize(**{v.name: float(v.min)})
        except Exception:  # noqa: BLE001 - the FMU's refusal, reported below with its message
            refused[v.name] = [m[2] for m in s.messages][-1:]
        finally:
            s.free()
    assert not refused, refused
