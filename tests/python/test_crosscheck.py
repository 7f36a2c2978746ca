"""The reference results every FMU carries (FMI-LS-REF, extra/org.fmi-standard.fmi-ls-ref/) and
the FMI cross-check tree packaging/reference.py writes from them: each of the four FMUs simulated
by fmpy from its own _in.csv and _ref.opt reproduces its _ref.csv, by the cross-check's own
criterion (fmpy.util.validate_result: no sample outside the band) and within RelTol of each
output's largest magnitude."""

import os
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.cross_check.validate_vendor_repo import validate_test_fmu
from fmpy.util import read_csv, read_ref_opt_file, validate_result

from conftest import FMU, FMU3, ROOT, SPACECRAFT_FMU, SPACECRAFT_FMU3

LS_REF = "extra/org.fmi-standard.fmi-ls-ref"
FMUS = [FMU, FMU3, SPACECRAFT_FMU, SPACECRAFT_FMU3]
ID = ["FlexPlate-2", "FlexPlate-3", "FlexSpacecraft-2", "FlexSpacecraft-3"]
MANIFEST_NS = "{http://fmi-standard.org/fmi-ls-manifest}"
EXPERIMENTS_NS = "{http://modelica.org/HSExperiments1/HSExperiments}"


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    for fmu in FMUS:
        if not os.path.isfile(fmu):
            pytest.fail(f"{fmu} is missing: build it first with packaging/build_fmu.sh",
                        pytrace=False)
    out = tmp_path_factory.mktemp("cross-check")
    subprocess.run([sys.executable, os.path.join(ROOT, "packaging", "reference.py"),
                    "cross-check", str(out), *FMUS], check=True, capture_output=True)
    return out


def model_dir(tree, fmu):
    md = read_model_description(fmu)
    version = "3.0" if md.fmiVersion.startswith("3") else "2.0"
    name = md.coSimulation.modelIdentifier
    return os.path.join(tree, "fmus", version, "cs", "linux64", "FlexPlate", md.version, name), name


def replay(fmu, in_csv, opt, names):
    """What a cross-check importer does: fmpy with the input file and the options."""
    return simulate_fmu(fmu, start_time=opt["StartTime"], stop_time=opt["StopTime"],
                        output_interval=opt["StepSize"], input=read_csv(in_csv),
                        output=list(names))


def largest_error(result, reference):
    """{output: max |result - reference| / max |reference|} on the reference's time grid."""
    assert np.allclose(result["time"], reference["time"], rtol=0, atol=1e-9)
    errors = {}
    for name in reference.dtype.names[1:]:
        scale = np.max(np.abs(reference[name])) or 1.0
        errors[name] = float(np.max(np.abs(result[name] - reference[name])) / scale)
    return errors


@pytest.mark.parametrize("fmu", FMUS, ids=ID)
def test_cross_check_files_follow_the_rules(tree, fmu):
    d, name = model_dir(tree, fmu)
    assert sorted(os.listdir(d)) == sorted(
        [f"{name}.fmu", f"{name}_in.csv", f"{name}_ref.csv", f"{name}_ref.opt", "README.md"])
    # fmpy's checker of a vendor's submission: sizes, description, options, the CSVs' names.
    assert validate_test_fmu(d) == []
    reference = read_csv(os.path.join(d, f"{name}_ref.csv"))
    assert reference.dtype.names[0] == "time" and len(reference.dtype.names) - 1 <= 10
    md = read_model_description(fmu)
    inputs = sorted(v.name for v in md.modelVariables if v.causality == "input")
    assert sorted(read_csv(os.path.join(d, f"{name}_in.csv")).dtype.names[1:]) == inputs
    opt = read_ref_opt_file(os.path.join(d, f"{name}_ref.opt"))
    assert reference["time"][0] == opt["StartTime"] and reference["time"][-1] == opt["StopTime"]


@pytest.mark.parametrize("fmu", FMUS, ids=ID)
def test_fmpy_reproduces_the_cross_check_reference(tree, fmu):
    d, name = model_dir(tree, fmu)
    opt = read_ref_opt_file(os.path.join(d, f"{name}_ref.opt"))
    reference = read_csv(os.path.join(d, f"{name}_ref.csv"))
    result = replay(os.path.join(d, f"{name}.fmu"), os.path.join(d, f"{name}_in.csv"), opt,
                    reference.dtype.names[1:])
    # The cross-check's criterion: the share of samples outside the reference's band.
    assert validate_result(result, reference, stop_time=opt["StopTime"]) == 0
    errors = largest_error(result, reference)
    print(f"{name} FMI {read_model_description(fmu).fmiVersion}: largest error "
          f"{max(errors.values()):.2e} ({max(errors, key=errors.get)})")
    assert max(errors.values()) <= opt["RelTol"], errors
    # The run is not trivial: every output moves.
    assert all(np.ptp(reference[n]) > 0 for n in reference.dtype.names[1:])


@pytest.mark.parametrize("fmu", FMUS, ids=ID)
def test_the_fmu_carries_its_reference_in_the_fmi_ls_ref_layout(tree, fmu, tmp_path):
    d, name = model_dir(tree, fmu)
    with zipfile.ZipFile(fmu) as z:
        files = set(z.namelist())
        manifest = ET.fromstring(z.read(f"{LS_REF}/fmi-ls-manifest.xml"))
        assert manifest.tag == "fmiReferences"
        assert manifest.get(MANIFEST_NS + "fmi-ls-name") == "org.fmi-standard.fmi-ls-ref"
        assert manifest.get(MANIFEST_NS + "fmi-ls-version") == "1.0.0-alpha.1"
        assert manifest.get(MANIFEST_NS + "fmi-ls-description")
        related = {r.get("source"): r.get("role") for r in manifest.findall("Related")}
        for source in related:  # relative to the manifest's folder
            assert os.path.normpath(f"{LS_REF}/{source}") in files, source
        assert related["experiments.xml"] == "experiment/smoke-test"
        experiments = ET.fromstring(z.read(f"{LS_REF}/experiments.xml"))
        (experiment,) = experiments.findall(EXPERIMENTS_NS + "TransientExperiment")
        stimuli = experiment.find(EXPERIMENTS_NS + "Stimuli").get("source")
        references = experiment.find(EXPERIMENTS_NS + "References").get("source")
        for source, local in [(stimuli, "in.csv"), (references, "ref.csv")]:
            (tmp_path / local).write_bytes(z.read(f"{LS_REF}/{source}"))
    # The cross-check tree carries the same files.
    assert (tmp_path / "in.csv").read_text() == open(os.path.join(d, f"{name}_in.csv")).read()
    assert (tmp_path / "ref.csv").read_text() == open(os.path.join(d, f"{name}_ref.csv")).read()
    opt = {"StartTime": float(experiment.get("startTime")),
           "StopTime": float(experiment.get("stopTime")),
           "StepSize": float(experiment.get("stepSize"))}
    reference = read_csv(tmp_path / "ref.csv")
    result = replay(fmu, tmp_path / "in.csv", opt, reference.dtype.names[1:])
    rel_tol = read_ref_opt_file(os.path.join(d, f"{name}_ref.opt"))["RelTol"]
    assert max(largest_error(result, reference).values()) <= rel_tol
