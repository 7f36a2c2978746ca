#!/usr/bin/env python3
"""Reference results of the FMUs, computed by running the built FMU itself through fmpy.

    reference.py stage FMU DIR        run FMU's reference experiment; write into DIR what the
                                      final FMU carries beside its binaries: the FMI-LS-REF files
                                      (extra/org.fmi-standard.fmi-ls-ref/), their documentation
                                      (documentation/fmi-ls-ref.html)
    reference.py cross-check DIR FMU..  write the FMI cross-check tree (rules v4.1) for the
                                      packaged FMUs under DIR/fmus/ from the files they carry

Each model has one short characteristic run (EXPERIMENTS): FlexPlate the paper's spin-up about
a2 to 10 rad/s in 5 s, FlexSpacecraft a smooth torque pulse about a2. The run is the one an
importer does with the files: every input set at each communication point t_k = k h from the
_in.csv row of t_k and held over the step, one doStep(t_k, h), the outputs read at t_k+1 (and
at 0 after initialization). So an output that feeds through from the inputs (FlexPlate's root
loads, FlexSpacecraft's domega and plate loads) at t_k+1 belongs to the inputs of t_k, as in
fmpy's simulate_fmu. Used by packaging/build_fmu.sh; tests/python/test_crosscheck.py replays
the files with fmpy.
"""

import math
import os
import shutil
import sys
import zipfile
from dataclasses import dataclass, field
from xml.sax.saxutils import quoteattr

LS_REF = "extra/org.fmi-standard.fmi-ls-ref"
TOOL = "FlexPlate"
# The tolerance the references are to be reproduced with: the largest difference of each output
# over the run, relative to its largest magnitude. The FMUs are fixed-step and deterministic;
# what is left between importers that follow the convention above is the round-off of their
# time grid and input interpolation (tests/python/test_crosscheck.py measures it).
REL_TOL = 1e-6


@dataclass
class Experiment:
    name: str
    description: str
    stop_time: float
    step_size: float
    inputs: object  # t -> {input name: value}; the others are 0
    outputs: list = field(default_factory=list)


def spin_up(t, omega=10.0, period=5.0):
    """The paper's spin-up about a2: omega_2 = (W/T)(t - (T/2 pi) sin(2 pi t/T)) up to T."""
    if t >= period:
        return {"omega_2": omega, "domega_2": 0.0}
    a = 2.0 * math.pi * t / period
    return {"omega_2": omega / period * (t - period / (2.0 * math.pi) * math.sin(a)),
            "domega_2": omega / period * (1.0 - math.cos(a))}


def torque_pulse(t, peak=2.0, width=0.5):
    """torque_2 = peak (1 - cos(2 pi t / width)) / 2 for t < width: a smooth 0.5 N m s pulse."""
    if t >= width:
        return {"torque_2": 0.0}
    return {"torque_2": peak * 0.5 * (1.0 - math.cos(2.0 * math.pi * t / width))}


EXPERIMENTS = {
    "FlexPlate": Experiment(
        name="spin-up",
        description="the paper's spin-up about a2 to 10 rad/s in 5 s, every parameter at its "
                    "default",
        stop_time=5.0, step_size=0.01, inputs=spin_up,
        outputs=["tip_u3", "tip_u3_corner_pos", "tip_u3_corner_neg", "tip_position_1",
                 "tip_position_3", "root_force_1", "root_force_3", "root_moment_2",
                 "root_moment_elastic_2", "strain_energy"]),
    "FlexSpacecraft": Experiment(
        name="torque-pulse",
        description="a smooth 2 N m, 0.5 s torque_2 pulse on the hub at rest, then 4.5 s free "
                    "(default parameters: two wings on a 50 kg, 5 kg m2 hub)",
        stop_time=5.0, step_size=0.01, inputs=torque_pulse,
        outputs=["omega_2", "domega_2", "attitude_q0", "attitude_q2", "tip_u3_1", "tip_u3_2",
                 "plates_moment_2", "angular_momentum_2", "strain_energy", "total_energy"]),
}


def number(x):
    """A C floating-point literal that reads back to the same double."""
    return format(x + 0.0, ".17g")  # + 0.0: no "-0"


def csv_text(names, rows):
    """CSV as the cross-check rules want it: quoted names, time first, no units row."""
    lines = [",".join(f'"{n}"' for n in names)]
    lines += [",".join(number(v) if i else format(v, ".12g") for i, v in enumerate(row))
              for row in rows]
    return "\n".join(lines) + "\n"


def model_of(fmu):
    from fmpy import read_model_description
    md = read_model_description(fmu)
    return md, md.coSimulation.modelIdentifier


def input_table(md, experiment):
    """(names, rows): every input of the FMU at every communication point."""
    names = [v.name for v in md.modelVariables if v.causality == "input"]
    n = int(round(experiment.stop_time / experiment.step_size))
    rows = []
    for k in range(n + 1):
        t = k * experiment.step_size
        given = experiment.inputs(t)
        rows.append([t] + [float(given.get(name, 0.0)) for name in names])
    return ["time"] + names, rows


def run(fmu, md, experiment, in_names, in_rows):
    """The reference run through fmpy's FMU2Slave / FMU3Slave: (names, rows) of the outputs."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave
    from fmpy.fmi3 import FMU3Slave
    by_name = {v.name: v for v in md.modelVariables}
    vin = [by_name[n].valueReference for n in in_names[1:]]
    vout = [by_name[n].valueReference for n in experiment.outputs]
    unzipped = extract(fmu)
    fmi3 = md.fmiVersion.startswith("3")
    cls = FMU3Slave if fmi3 else FMU2Slave
    token = md.instantiationToken if fmi3 else md.guid
    slave = cls(guid=token, unzipDirectory=unzipped,
                modelIdentifier=md.coSimulation.modelIdentifier, instanceName="reference")
    h = experiment.step_size
    try:
        slave.instantiate()
        if fmi3:
            set_values, get_values = slave.setFloat64, slave.getFloat64
            slave.enterInitializationMode(startTime=0.0, stopTime=experiment.stop_time)
        else:
            set_values, get_values = slave.setReal, slave.getReal
            slave.setupExperiment(startTime=0.0, stopTime=experiment.stop_time)
            slave.enterInitializationMode()
        set_values(vin, in_rows[0][1:])
        slave.exitInitializationMode()
        rows = [[0.0] + list(get_values(vout))]
        for k in range(len(in_rows) - 1):
            t = k * h
            set_values(vin, in_rows[k][1:])
            # The step ends on the grid point (k + 1) h, not on an accumulated sum.
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=(k + 1) * h - t)
            rows.append([(k + 1) * h] + list(get_values(vout)))
        slave.terminate()
    finally:
        slave.freeInstance()
        shutil.rmtree(unzipped, ignore_errors=True)
    return ["time"] + experiment.outputs, rows


def manifest(model):
    ns = "http://fmi-standard.org/fmi-ls-manifest"
    related = [
        ("application/x-ma-hs-experiments", "experiments.xml", "experiment/smoke-test",
         "The reference run: its stimuli and reference outputs"),
        ("text/csv", f"{model}_in.csv", "testcase", "Stimuli of the reference run"),
        ("text/csv", f"{model}_ref.csv", "testcase",
         "Outputs of the reference run (not of the default experiment)"),
        ("text/html", "../../documentation/fmi-ls-ref.html", "document",
         "How the reference run was made and how to compare with it"),
    ]
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<fmiReferences xmlns:fmi-ls="{ns}"',
             '    fmi-ls:fmi-ls-name="org.fmi-standard.fmi-ls-ref"',
             '    fmi-ls:fmi-ls-version="1.0.0-alpha.1"',
             '    fmi-ls:fmi-ls-description="Layered Standard providing information on related '
             'files included in an FMU.">']
    for mime, source, role, description in related:
        lines.append(f'  <Related type="{mime}" source="{source}" role="{role}" '
                     f'description={quoteattr(description)}/>')
    lines.append("</fmiReferences>")
    return "\n".join(lines) + "\n"


def experiments_xml(model, e):
    return f'''<?xml version="1.0" encoding="UTF-8"?>
<Experiments xmlns="http://modelica.org/HSExperiments1/HSExperiments" name="{model} reference"
    description={quoteattr(f"{model}: {e.description}")}>
  <TransientExperiment name="{e.name}" startTime="0" stopTime="{e.stop_time:g}"
      stepSize="{e.step_size:g}">
    <Stimuli source="{model}_in.csv" type="text/csv"/>
    <References source="{model}_ref.csv" type="text/csv"/>
  </TransientExperiment>
</Experiments>
'''


def convention(model, e):
    """The paragraphs both the FMU's fmi-ls-ref.html and the cross-check README carry."""
    return [
        f"{model}: {e.description}, {e.stop_time:g} s in communication steps of "
        f"{e.step_size * 1000:g} ms.",
        f"{model}_in.csv holds every input of the FMU at every communication point (linear "
        "interpolation between its rows gives the same values on that grid). The reference run "
        "set the inputs at each communication point t from the row of t, held them over the step "
        "(no input derivatives), called doStep(t, h) and read the outputs at t + h, and at 0 "
        "after initialization. An output that feeds through from the inputs therefore belongs at "
        "t + h to the inputs of t, as with fmpy's simulate_fmu.",
        f"{model}_ref.csv holds {len(e.outputs)} outputs: {', '.join(e.outputs)}. They are "
        "produced by the packaging (packaging/reference.py) from this FMU, through fmpy.",
        f"An importer that does the same should reproduce every output within {REL_TOL:g} of "
        "its largest magnitude over the run (RelTol in the cross-check's _ref.opt); the FMU is "
        "fixed-step and deterministic, so what is left is round-off.",
    ]


def documentation_html(model, e):
    paragraphs = "\n".join(f"<p>{p}</p>" for p in convention(model, e))
    return f'''<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{model}: reference results</title></head>
<body>
<h1>{model}: reference results (FMI-LS-REF)</h1>
<p>The files under <code>{LS_REF}/</code>: <code>fmi-ls-manifest.xml</code>,
<code>experiments.xml</code> (MA-HS-Experiments), <code>{model}_in.csv</code> and
<code>{model}_ref.csv</code> (CSV as the FMI cross-check rules write it).</p>
{paragraphs}
</body></html>
'''


def stage(fmu, out):
    md, model = model_of(fmu)
    e = EXPERIMENTS[model]
    in_names, in_rows = input_table(md, e)
    ref_names, ref_rows = run(fmu, md, e, in_names, in_rows)
    ref = os.path.join(out, LS_REF)
    os.makedirs(ref, exist_ok=True)
    os.makedirs(os.path.join(out, "documentation"), exist_ok=True)
    files = {
        os.path.join(ref, "fmi-ls-manifest.xml"): manifest(model),
        os.path.join(ref, "experiments.xml"): experiments_xml(model, e),
        os.path.join(ref, f"{model}_in.csv"): csv_text(in_names, in_rows),
        os.path.join(ref, f"{model}_ref.csv"): csv_text(ref_names, ref_rows),
        os.path.join(out, "documentation", "fmi-ls-ref.html"): documentation_html(model, e),
    }
    for path, text in files.items():
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
    print(f"reference.py: {model} (FMI {md.fmiVersion}) reference run -> {ref}")


def cross_check(out, fmus):
    """fmus/{2.0,3.0}/cs/{platform}/FlexPlate/{version}/{Model}/ for each FMU and each platform
    it carries a binary for (linux64, win64)."""
    from fmpy import supported_platforms
    for fmu in fmus:
        md, model = model_of(fmu)
        e = EXPERIMENTS[model]
        version = "3.0" if md.fmiVersion.startswith("3") else "2.0"
        platforms = [p for p in ("linux64", "win64")
                     if p in supported_platforms(fmu)
                     or {"linux64": "x86_64-linux", "win64": "x86_64-windows"}[p]
                     in supported_platforms(fmu)]
        with zipfile.ZipFile(fmu) as z:
            carried = {n: z.read(f"{LS_REF}/{model}{n}").decode() for n in ("_in.csv", "_ref.csv")}
        opt = (f"StartTime, 0.0\nStopTime, {e.stop_time:.1f}\nStepSize, {e.step_size:g}\n"
               f"RelTol, {REL_TOL:g}\n")
        readme = (f"# {model} (FMI {version} Co-Simulation)\n\n"
                  + "\n\n".join(convention(model, e))
                  + f"\n\nExported by {TOOL} {md.version} (packaging/build_fmu.sh), "
                  "a Rust crate that builds these FMUs; MIT OR Apache-2.0.\n")
        for platform in platforms:
            d = os.path.join(out, "fmus", version, "cs", platform, TOOL, md.version, model)
            os.makedirs(d, exist_ok=True)
            shutil.copyfile(fmu, os.path.join(d, f"{model}.fmu"))
            for suffix, text in [("_in.csv", carried["_in.csv"]), ("_ref.csv", carried["_ref.csv"]),
                                 ("_ref.opt", opt)]:
                with open(os.path.join(d, model + suffix), "w", encoding="utf-8") as f:
                    f.write(text)
            with open(os.path.join(d, "README.md"), "w", encoding="utf-8") as f:
                f.write(readme)
            print(f"reference.py: {d}")


def main(argv):
    if len(argv) == 3 and argv[0] == "stage":
        stage(argv[1], argv[2])
    elif len(argv) >= 3 and argv[0] == "cross-check":
        cross_check(argv[1], argv[2:])
    else:
        print("usage: reference.py stage FMU DIR | reference.py cross-check DIR FMU..",
              file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
