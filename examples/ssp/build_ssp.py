#!/usr/bin/env python3
"""Builds the spacecraft SSP packages: the FMUs written in Python (pythonfmu) and the SSP 1.0
archives that put them together with FlexPlate.fmu or FlexSpacecraft.fmu.

Systems (one SystemStructure.ssd each, committed under examples/ssp/<system>/ for the default
scenario, and packed with the FMUs it names into target/ssp/<system>[-<scenario>].ssp):

- spacecraft: FlexSpacecraft.fmu (hub with two wings inside, docs/SPACECRAFT.md) and the attitude
  controller; attitude and rates to the controller, torques to the spacecraft.
- wings: the same spacecraft closed the way a user without FlexSpacecraft would: RigidHub.fmu
  (pythonfmu) and two FlexPlate.fmu instances ("wing_pos" at +a1, "wing_neg" at −a1, yaw π),
  hub rates to the plates, the plates' root moments to the hub, plus the same controller.

Scenarios: slew (default; examples/spacecraft.py's 20° slew about a2 in 1.5 s, PD at 8 rad/s,
ζ = 0.7, rigid-body feedforward, wheel torque limit) and pulse (no feedback: 10 N·m about a2
for 2 s, the coupling study's). Parameters are SSP parameter values (ssv inside the .ssd).

Usage: build_ssp.py [--system spacecraft wings] [--scenario slew] [--out target/ssp]
       build_ssp.py --update    (rewrites the committed examples/ssp/*/SystemStructure.ssd)
Needs target/fmu/FlexPlate.fmu (packaging/build_fmu.sh); the spacecraft system needs
target/fmu/FlexSpacecraft.fmu and stops with a message naming it when it is missing.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import zipfile
from xml.sax.saxutils import quoteattr

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TARGET = os.environ.get("CARGO_TARGET_DIR") or os.path.join(ROOT, "target")
FMU_DIR = os.path.join(TARGET, "fmu")
OUT = os.path.join(TARGET, "ssp")
PYTHON_FMUS = ("AttitudeController", "RigidHub")
SYSTEMS = ("spacecraft", "wings")
SCENARIOS = ("slew", "pulse")

# The spacecraft of examples/spacecraft.py: the paper plate as two wings clamped at ±R_MOUNT
# along a1, a hub of 3 times the wings' inertia about a2.
PLATE = dict(length=1.0, width=0.5, areal_density=7.5)
R_MOUNT = 0.5
HUB_TO_WINGS = 3.0
SLEW = dict(angle_deg=20.0, time=1.5, bandwidth=8.0, zeta=0.7, wheel_limit=25.0)
PULSE = dict(torque=10.0, duration=2.0)
STEP, STOP = 0.01, 4.0


def wings_inertia(r=R_MOUNT, p=PLATE):
    """Inertia (J11, J22, J33) about O of the two rigid wings clamped at ±r along a1."""
    rho, big_l, w = p["areal_density"], p["length"], p["width"]
    j_x2 = 2.0 * rho * w * ((r + big_l) ** 3 - r ** 3) / 3.0   # ∫ x² dm
    j_y2 = 2.0 * rho * big_l * w ** 3 / 12.0                  # ∫ y² dm
    return j_y2, j_x2, j_x2 + j_y2


def hub_inertia(ratio=HUB_TO_WINGS):
    """The hub's inertia (J11, J22, J33): ratio times the wings' about a2, about every axis."""
    return (ratio * wings_inertia()[1],) * 3


def controller_parameters(scenario, j_hub=None):
    """The AttitudeController's parameter values for a scenario (SSP parameter values)."""
    if scenario == "pulse":
        return {"pulse_torque_2": PULSE["torque"], "pulse_duration": PULSE["duration"]}
    j_hub = hub_inertia() if j_hub is None else j_hub
    wc, zeta = SLEW["bandwidth"], SLEW["zeta"]
    p = {"slew_angle": math.radians(SLEW["angle_deg"]), "slew_time": SLEW["time"],
         "slew_axis_1": 0.0, "slew_axis_2": 1.0, "slew_axis_3": 0.0,
         "wheel_torque_max": SLEW["wheel_limit"]}
    for i, (jh, jw) in enumerate(zip(j_hub, wings_inertia()), start=1):
        j_tot = jh + jw
        p[f"inertia_{i}"] = j_tot
        p[f"kp_{i}"] = j_tot * wc * wc
        p[f"kd_{i}"] = 2.0 * zeta * wc * j_tot
    return p


def components(system, scenario, j_hub=None):
    """[(name, fmu file name, {parameter: value}, [(connector, kind)])] of a system;
    j_hub: the hub's (J11, J22, J33), default hub_inertia()."""
    j_hub = hub_inertia() if j_hub is None else j_hub
    ctrl_conn = ([(f"attitude_q{i}", "input") for i in range(4)]
                 + [(f"omega_{i}", "input") for i in (1, 2, 3)]
                 + [(f"torque_{i}", "output") for i in (1, 2, 3)]
                 + [(f"wheel_torque_{i}", "output") for i in (1, 2, 3)]
                 + [(f"attitude_error_{i}", "output") for i in (1, 2, 3)])
    controller = ("controller", "AttitudeController.fmu", controller_parameters(scenario, j_hub),
                  ctrl_conn)
    motion = [(f"{q}_{i}", "output") for q in ("omega", "domega") for i in (1, 2, 3)]
    attitude = [(f"attitude_q{i}", "output") for i in range(4)]
    torque = [(f"torque_{i}", "input") for i in (1, 2, 3)]
    if system == "spacecraft":
        params = {"n_plates": 2, "mount_position_1": R_MOUNT, "hub_mass": 50.0,
                  "hub_inertia_11": j_hub[0], "hub_inertia_22": j_hub[1], "hub_inertia_33": j_hub[2]}
        conn = (torque + motion + attitude + [(f"tip_u3_{k}", "output") for k in (1, 2)]
                + [(f"plates_moment_{i}", "output") for i in (1, 2, 3)]
                + [(f"angular_momentum_{i}", "output") for i in (1, 2, 3)])
        return [("spacecraft", "FlexSpacecraft.fmu", params, conn), controller]
    hub_conn = (torque + [(f"plate{k}_moment_{i}", "input") for k in (1, 2) for i in (1, 2, 3)]
                + motion + attitude)
    hub = ("hub", "RigidHub.fmu", {f"hub_inertia_{i}{i}": j_hub[i - 1] for i in (1, 2, 3)}, hub_conn)
    wing_conn = ([(f"{q}_{i}", "input") for q in ("omega", "domega") for i in (1, 2, 3)]
                 + [(f"root_moment_{i}", "output") for i in (1, 2, 3)] + [("tip_u3", "output")])
    wings = [("wing_pos", "FlexPlate.fmu", {"mount_position_1": R_MOUNT}, wing_conn),
             ("wing_neg", "FlexPlate.fmu", {"mount_position_1": -R_MOUNT, "mount_yaw": math.pi},
              wing_conn)]
    return [hub, *wings, controller]


def connections(system):
    """[(start element, start connector, end element, end connector)]."""
    plant = "spacecraft" if system == "spacecraft" else "hub"
    c = [(plant, f"attitude_q{i}", "controller", f"attitude_q{i}") for i in range(4)]
    c += [(plant, f"omega_{i}", "controller", f"omega_{i}") for i in (1, 2, 3)]
    c += [("controller", f"torque_{i}", plant, f"torque_{i}") for i in (1, 2, 3)]
    if system == "wings":
        for k, w in ((1, "wing_pos"), (2, "wing_neg")):
            c += [("hub", f"{q}_{i}", w, f"{q}_{i}") for q in ("omega", "domega") for i in (1, 2, 3)]
            c += [(w, f"root_moment_{i}", "hub", f"plate{k}_moment_{i}") for i in (1, 2, 3)]
    return c


def ssd_text(system, scenario, step=STEP, stop=STOP, j_hub=None):
    """The SystemStructure.ssd of a system (SSP 1.0)."""
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<!-- Generated by examples/ssp/build_ssp.py; edit that script, then run it with the update option. -->',
           '<ssd:SystemStructureDescription version="1.0" name=%s' % quoteattr(f"{system}-{scenario}"),
           '    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"',
           '    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"',
           '    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"',
           '    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations">',
           '  <ssd:System name="spacecraft">',
           '    <ssd:Elements>']
    for name, fmu, params, conn in components(system, scenario, j_hub):
        out.append(f'      <ssd:Component name="{name}" source="resources/{fmu}"'
                   ' type="application/x-fmu-sharedlibrary">')
        out.append('        <ssd:Connectors>')
        for cname, kind in conn:
            out.append(f'          <ssd:Connector name="{cname}" kind="{kind}"><ssc:Real/></ssd:Connector>')
        out.append('        </ssd:Connectors>')
        if params:
            out += ['        <ssd:ParameterBindings>',
                    '          <ssd:ParameterBinding>',
                    '            <ssd:ParameterValues>',
                    f'              <ssv:ParameterSet version="1.0" name="{name}">',
                    '                <ssv:Parameters>']
            for pname, value in params.items():
                if isinstance(value, int):
                    v = f'<ssv:Integer value="{value}"/>'
                else:
                    v = f'<ssv:Real value="{value!r}"/>'
                out.append(f'                  <ssv:Parameter name="{pname}">{v}</ssv:Parameter>')
            out += ['                </ssv:Parameters>',
                    '              </ssv:ParameterSet>',
                    '            </ssd:ParameterValues>',
                    '          </ssd:ParameterBinding>',
                    '        </ssd:ParameterBindings>']
        out.append('      </ssd:Component>')
    out += ['    </ssd:Elements>', '    <ssd:Connections>']
    for a, ac, b, bc in connections(system):
        out.append(f'      <ssd:Connection startElement="{a}" startConnector="{ac}" '
                   f'endElement="{b}" endConnector="{bc}"/>')
    out += ['    </ssd:Connections>',
            '  </ssd:System>',
            f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{stop!r}">',
            '    <ssd:Annotations>',
            '      <ssc:Annotation type="com.opensimulationplatform">',
            f'        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{step!r}"/></osp:Algorithm>',
            '      </ssc:Annotation>',
            '    </ssd:Annotations>',
            '  </ssd:DefaultExperiment>',
            '</ssd:SystemStructureDescription>', '']
    return "\n".join(out)


def committed_ssd(system):
    return os.path.join(HERE, system, "SystemStructure.ssd")


def build_python_fmus(out=OUT):
    """Builds AttitudeController.fmu and RigidHub.fmu with pythonfmu into out/fmus (again only
    when the script is newer than the FMU). Returns {name: path}."""
    from pythonfmu.builder import FmuBuilder
    dest = os.path.join(out, "fmus")
    os.makedirs(dest, exist_ok=True)
    paths = {}
    for name in PYTHON_FMUS:
        src = os.path.join(HERE, "fmus", f"{name}.py")
        fmu = os.path.join(dest, f"{name}.fmu")
        if not os.path.isfile(fmu) or os.path.getmtime(fmu) < os.path.getmtime(src):
            FmuBuilder.build_FMU(src, dest=dest, needsExecutionTool="false")
        paths[name] = fmu
    return paths


def fmu_sources(system, out=OUT):
    """{file name in the package: path} of the FMUs a system needs; exits naming the first
    one that is missing."""
    py = build_python_fmus(out)
    need = {"AttitudeController.fmu": py["AttitudeController"]}
    if system == "spacecraft":
        need["FlexSpacecraft.fmu"] = os.path.join(FMU_DIR, "FlexSpacecraft.fmu")
    else:
        need["RigidHub.fmu"] = py["RigidHub"]
        need["FlexPlate.fmu"] = os.path.join(FMU_DIR, "FlexPlate.fmu")
    for name, path in need.items():
        if not os.path.isfile(path):
            raise SystemExit(f"build_ssp: {path} is missing ({system} system needs {name}); "
                             "build it with packaging/build_fmu.sh")
    return need


def pack(system, scenario="slew", out=OUT, step=STEP, stop=STOP, j_hub=None, name=None):
    """Writes out/<name>.ssp (default name: system, or system-scenario) and returns its path."""
    fmus = fmu_sources(system, out)
    name = name or (system if scenario == "slew" else f"{system}-{scenario}")
    path = os.path.join(out, f"{name}.ssp")
    os.makedirs(out, exist_ok=True)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd_text(system, scenario, step, stop, j_hub))
        for fname, src in fmus.items():
            z.write(src, f"resources/{fname}")
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--system", nargs="+", choices=SYSTEMS, default=list(SYSTEMS))
    ap.add_argument("--scenario", choices=SCENARIOS, default="slew")
    ap.add_argument("--out", default=OUT)
    ap.add_argument("--update", action="store_true",
                    help="rewrite the committed examples/ssp/*/SystemStructure.ssd and exit")
    args = ap.parse_args(argv)
    if args.update:
        for system in SYSTEMS:
            os.makedirs(os.path.dirname(committed_ssd(system)), exist_ok=True)
            with open(committed_ssd(system), "w") as f:
                f.write(ssd_text(system, "slew"))
            print(f"wrote {committed_ssd(system)}")
        return 0
    for system in SYSTEMS:
        with open(committed_ssd(system)) as f:
            if f.read() != ssd_text(system, "slew"):
                raise SystemExit(f"build_ssp: {committed_ssd(system)} is stale: "
                                 "run examples/ssp/build_ssp.py --update")
    for system in args.system:
        print(f"wrote {pack(system, args.scenario, args.out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
