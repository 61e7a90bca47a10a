"""Each .fmu carries documentation/index.html: the model's equations, the deviations from the
paper, the variable table with units and start values, the citation, and the Fig. 3 plot."""

import re
import zipfile
from html.parser import HTMLParser

import pytest
from fmpy import read_model_description

from fmusim import fmu_path


class Cells(HTMLParser):
    """The text of every table row, and whether the tags nest properly."""

    def __init__(self):
        super().__init__()
        self.rows, self.row, self.cell, self.stack, self.images = [], None, None, [], []

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            self.images.append(dict(attrs)["src"])
            return
        if tag == "meta":
            return
        self.stack.append(tag)
        if tag == "tr":
            self.row = []
        if tag in ("td", "th"):
            self.cell = ""

    def handle_endtag(self, tag):
        assert self.stack and self.stack[-1] == tag, (tag, self.stack[-3:])
        self.stack.pop()
        if tag in ("td", "th"):
            self.row.append(self.cell)
            self.cell = None
        if tag == "tr":
            self.rows.append(self.row)

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("model", ["FlexibleJointPlant", "FlexibleJointController"])
def test_the_fmu_documents_itself(model, version):
    with zipfile.ZipFile(fmu_path(model, version)) as z:
        html = z.read("documentation/index.html").decode()
        names = z.namelist()
    parser = Cells()
    parser.feed(html)
    assert parser.stack == []
    assert "Chatlatanagulchai" in html and "Meckl" in html
    assert "<h2>The model</h2>" in html and ("eq. (1)" in html or "(4)–(5)" in html)
    for image in parser.images:
        assert f"documentation/{image}" in names
    assert parser.images
    md = read_model_description(str(fmu_path(model, version)))
    assert md.guid in html  # the GUID, or the FMI 3.0 instantiation token
    interfaces = "Model Exchange and Co-Simulation" if md.modelExchange else "Co-Simulation"
    assert f"FMI {version}.0 {interfaces} FMU" in html
    variables = [v for v in md.modelVariables if v.causality != "independent"]
    rows = {r[0]: r for r in parser.rows if r and r[0] in {v.name for v in variables}}
    for v in variables:
        assert v.name in rows, v.name
        name, causality, typ, unit, start, description = rows[v.name]
        assert unit == (v.unit or "") and description == v.description and typ == v.type, v.name
        if v.start is None:
            assert start == "", v.name
        elif v.type == "Boolean":
            assert start == str(v.start).lower(), v.name
        elif v.start is not None:
            assert float(start) == pytest.approx(float(v.start)), v.name
    if model == "FlexibleJointController":
        for d in range(1, 19):
            assert any(r and r[0] == f"D{d}" for r in parser.rows), f"deviation D{d}"
        assert re.search(r"diverges", html)
