"""The FMI 3.0 model description through fmpy's reader and validator: the array output
deflection_u3 and the structural parameters n_elements_length/width that size it. Checked on
the packaged FMU (target/fmu/FlexPlate-fmi3.fmu) and on the committed
modelDescription/flexplate/fmi3/modelDescription.xml, which the FMU must carry unchanged."""

import os
import zipfile
from xml.etree import ElementTree

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import FMU3, ROOT

XML_DIR = os.path.join(ROOT, "modelDescription", "flexplate", "fmi3")
XML = os.path.join(XML_DIR, "modelDescription.xml")


# Both sources: the committed XML (no build needed) and the packaged FMU.
@pytest.fixture(scope="module", params=["xml", "fmu"])
def source(request):
    return XML if request.param == "xml" else request.getfixturevalue("fmu3_path")


@pytest.fixture(scope="module")
def md3(source):
    return read_model_description(source, validate=True, validate_variable_names=True,
                                  validate_model_structure=True)


def by_name(md):
    return {v.name: v for v in md.modelVariables}


def raw_variables(source):
    """The <ModelVariables> elements of the XML of `source` (an .xml or an .fmu), by name."""
    if source.endswith(".fmu"):
        with zipfile.ZipFile(source) as z:
            root = ElementTree.fromstring(z.read("modelDescription.xml"))
    else:
        root = ElementTree.parse(source).getroot()
    return {e.get("name"): e for e in root.find("ModelVariables")}


def test_the_fmu_carries_the_committed_description(fmu3_path):
    with zipfile.ZipFile(fmu3_path) as z, open(XML, "rb") as f:
        assert z.read("modelDescription.xml") == f.read()


def test_validate_fmu_reports_no_problems(fmu3_path):
    assert validate_fmu(fmu3_path) == []


def test_validate_reports_no_problems_in_the_committed_xml():
    # validate_fmu also takes a directory holding an extracted FMU's modelDescription.xml.
    assert validate_fmu(XML_DIR) == []


def test_structural_parameters_are_uint64(md3, source):
    v = by_name(md3)
    raw = raw_variables(source)
    for name, start, lo, hi in [("n_elements_length", 8, 1, 200),
                                ("n_elements_width", 4, 2, 100)]:
        p = v[name]
        assert p.type == "UInt64", name
        assert p.causality == "structuralParameter", name
        assert p.variability == "fixed", name
        assert p.initial == "exact", name
        assert int(p.start) == start, name
        assert p.dimensions == [], name
        # fmpy 0.3.32 reads min/max of Float*, Int* and Enumeration only (not UInt*): from
        # the XML itself.
        element = raw[name]
        assert element.tag == "UInt64"
        assert (element.get("min"), element.get("max")) == (str(lo), str(hi)), name


def test_deflection_u3_is_an_array_sized_by_the_structural_parameters(md3):
    v = by_name(md3)
    u3 = v["deflection_u3"]
    assert u3.type == "Float64"
    assert (u3.causality, u3.variability, u3.initial) == ("output", "continuous", "calculated")
    assert u3.unit == "m"
    assert u3.start is None
    # [n_elements_length][n_elements_width][4 corners] at the start values.
    assert u3.shape == (8, 4, 4)
    dims = [(d.valueReference, d.start) for d in u3.dimensions]
    assert dims == [(v["n_elements_length"].valueReference, None),
                    (v["n_elements_width"].valueReference, None),
                    (None, 4)]
    assert dims[0][0] is not None and dims[1][0] is not None
    assert [d.variable.name for d in u3.dimensions[:2]] == ["n_elements_length",
                                                           "n_elements_width"]
    # After the table's rows (0..55), before time (1000000).
    assert u3.valueReference == 56
    assert v["time"].valueReference == 1_000_000


def test_value_references_are_unique(md3):
    vrs = [v.valueReference for v in md3.modelVariables]
    assert len(vrs) == len(set(vrs))


def test_deflection_u3_in_the_model_structure(md3):
    u3 = by_name(md3)["deflection_u3"]
    outputs = [u for u in md3.outputs if u.variable is u3]
    initial = [u for u in md3.initialUnknowns if u.variable is u3]
    assert len(outputs) == 1 and len(initial) == 1
    # A function of the state alone, and the plate starts at rest.
    assert outputs[0].dependencies == [] and initial[0].dependencies == []
    # Listed in value-reference order with the other outputs.
    for unknowns in (md3.outputs, md3.initialUnknowns):
        vrs = [u.variable.valueReference for u in unknowns]
        assert vrs == sorted(vrs)


def test_fmi2_description_has_no_array():
    md2 = read_model_description(os.path.join(ROOT, "modelDescription", "flexplate", "fmi2", "modelDescription.xml"))
    v = by_name(md2)
    assert "deflection_u3" not in v
    assert v["n_elements_length"].type == "Integer"
    assert v["n_elements_length"].causality == "parameter"
