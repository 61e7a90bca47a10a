"""Every unit of the packed model descriptions, read independently of the generator: each
Real variable has a unit, declared in <UnitDefinitions>, whose name, read as a product of SI
symbols, gives exactly the exponents of its <BaseUnit>; and docs/units.md names real
variables with their units."""

import re
import xml.etree.ElementTree as ET
import zipfile

import pytest

from fmusim import REPO, fmu_path

BASE = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"]
DERIVED = {"N": {"kg": 1, "m": 1, "s": -2}, "1": {}}
MODELS = ["FlexibleJointPlant", "FlexibleJointController"]


def exponents(name):
    """kg.m2/s2 → {kg: 1, m: 2, s: -2}; '/' divides the factor after it, '(…)' groups."""
    tokens = re.findall(r"\(|\)|[./]|[A-Za-z]+-?\d*|1", name)
    assert "".join(tokens) == name, f"unit '{name}' has characters outside the grammar"
    pos = 0

    def factor():
        nonlocal pos
        if tokens[pos] == "(":
            pos += 1
            e = product()
            assert pos < len(tokens) and tokens[pos] == ")", name
            pos += 1
            return e
        symbol, power = re.fullmatch(r"([A-Za-z]+|1)(-?\d*)", tokens[pos]).groups()
        pos += 1
        base = DERIVED[symbol] if symbol in DERIVED else ({symbol: 1} if symbol in BASE else None)
        assert base is not None, f"unit '{name}': unknown symbol '{symbol}'"
        p = int(power) if power else 1
        return {k: v * p for k, v in base.items()}

    def product():
        nonlocal pos
        e = factor()
        while pos < len(tokens) and tokens[pos] in "./":
            sign = 1 if tokens[pos] == "." else -1
            pos += 1
            for k, v in factor().items():
                e[k] = e.get(k, 0) + sign * v
        return e

    e = product()
    assert pos == len(tokens), name
    return {k: v for k, v in e.items() if v}


def model_description(model):
    with zipfile.ZipFile(fmu_path(model)) as z:
        return ET.fromstring(z.read("modelDescription.xml"))


@pytest.mark.parametrize("model", MODELS)
def test_every_unit_is_a_declared_fmi_unit_whose_base_units_match_its_name(model):
    root = model_description(model)
    declared = {}
    for unit in root.find("UnitDefinitions"):
        base = unit.find("BaseUnit")
        declared[unit.get("name")] = {k: int(v) for k, v in (base.attrib if base is not None else {}).items()}
    for name, base in declared.items():
        assert exponents(name) == base, name
    used = set()
    for sv in root.find("ModelVariables"):
        typed = sv[0]
        if typed.tag == "Real":
            assert typed.get("unit") in declared, sv.get("name")
            used.add(typed.get("unit"))
        else:
            assert typed.get("unit") is None, sv.get("name")
    assert used == set(declared), "every declared unit is used"


def test_the_parser_refuses_what_is_not_a_unit():
    for bad in ["Nm", "m^2", "furlong", "rad/(s"]:
        with pytest.raises(AssertionError):
            exponents(bad)
    assert exponents("rad/(kg.m2)") == {"rad": 1, "kg": -1, "m": -2}
    assert exponents("N.m.s/rad") == {"kg": 1, "m": 2, "s": -1, "rad": -1}


def test_docs_units_table_names_variables_with_their_units():
    units = {}
    for model in MODELS:
        for sv in model_description(model).find("ModelVariables"):
            units[(model, sv.get("name"))] = sv[0].get("unit")
    rows = [line.split("|")[1:-1] for line in (REPO / "docs" / "units.md").read_text().splitlines()
            if line.startswith("| Flexible")]
    assert len(rows) > 10
    for model, names, unit_list, _ in rows:
        for name in re.findall(r"`([^`]+)`", names):
            assert units[(model.strip(), name)] in [u.strip() for u in unit_list.split(",")], name
