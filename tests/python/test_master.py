"""The Rust master against a small Python master built on fmpy's FMU2Slave,
written here from the same description of the algorithm (master/src/plan.rs,
simulation.rs) but sharing no code with it: same SSP system, same
Gauss-Seidel order over the direct-feedthrough graph, same multi-rate hold.
The results must agree to 1e-12."""

import json
import os
import pathlib
import shutil
import subprocess
import tempfile

import numpy as np
import pytest
from lxml import etree
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import ROOT, SSP_NS as NS

TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))


def read_system(path):
    root = etree.parse(str(path)).getroot()
    step = float(root.find("ssd:System/ssd:Annotations/ssc:Annotation/oms:Annotations/oms:SimulationInformation/"
                           "oms:FixedStepMaster", NS).get("stepSize"))
    comps = []
    for c in root.findall("ssd:System/ssd:Elements/ssd:Component", NS):
        params = {p.get("name"): float(p.find("ssv:Real", NS).get("value")) for p in c.findall(".//ssv:Parameter", NS)}
        # A component's rate: libcosim's StepSizeHint, a whole multiple of the step.
        hint = c.find("ssd:Annotations/ssc:Annotation/osp:StepSizeHint", NS)
        comps.append(dict(name=c.get("name"), source=path.parent / c.get("source"), params=params,
                          factor=round(float(hint.get("value")) / step) if hint is not None else 1))
    conns = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
             for c in root.findall("ssd:System/ssd:Connections/ssd:Connection", NS)]
    stop = float(root.find("ssd:DefaultExperiment", NS).get("stopTime"))
    return comps, conns, step, stop


def python_master(path):
    comps, conns, h, stop = read_system(path)
    n_steps = round(stop / h)
    slaves, mds, dirs = {}, {}, []
    for c in comps:
        md = read_model_description(str(c["source"]))
        d = extract(str(c["source"]))
        dirs.append(d)
        s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="py-" + c["name"])
        s.instantiate()
        s.setupExperiment(startTime=0.0, stopTime=stop)
        for name, value in c["params"].items():
            s.setReal([vr_of(md, name)], [value])
        slaves[c["name"]], mds[c["name"]] = s, md
    order = [c["name"] for c in comps]
    factor = {c["name"]: c["factor"] for c in comps}
    source = {(b, v): (a, u) for a, u, b, v in conns}  # input -> output

    # Nodes: ("out", comp, var) and ("in", comp, var); edges: connections and
    # declared feedthrough from driven inputs.
    outputs = [(c, v.name) for c in order for v in mds[c].modelVariables if v.causality == "output"]
    driven = list(source)
    edges = {("out",) + o: [] for o in outputs}
    edges.update({("in",) + i: [] for i in driven})
    feedthrough = set()
    for c in order:
        for u in mds[c].outputs:
            for dep in u.dependencies:
                if (c, dep.name) in source:
                    edges[("in", c, dep.name)].append(("out", c, u.variable.name))
                    feedthrough.add((c, u.variable.name))
    for i, o in source.items():
        edges[("out",) + o].append(("in",) + i)
    indeg = {n: 0 for n in edges}
    for ts in edges.values():
        for t in ts:
            indeg[t] += 1
    ready = [n for n in edges if indeg[n] == 0]
    topo = []
    while ready:
        n = ready.pop(0)
        topo.append(n)
        for t in edges[n]:
            indeg[t] -= 1
            if indeg[t] == 0:
                ready.append(t)
    assert len(topo) == len(edges), "algebraic loop"

    value = {}

    def get(c, v):
        value[(c, v)] = slaves[c].getReal([vr_of(mds[c], v)])[0]

    def set_input(c, v):
        slaves[c].setReal([vr_of(mds[c], v)], [value[source[(c, v)]]])

    for s in slaves.values():
        s.enterInitializationMode()
    for kind, c, v in topo:
        set_input(c, v) if kind == "in" else get(c, v)
    for s in slaves.values():
        s.exitInitializationMode()
    for c, v in outputs:
        get(c, v)

    rows, pending = [], {}
    for n in range(n_steps + 1):
        t = n * h
        for c in list(pending):
            at, vals = pending[c]
            if at <= n:
                value.update(vals)
                del pending[c]
        for kind, c, v in topo:
            if n % factor[c] == 0:
                if kind == "in":
                    set_input(c, v)
                elif (c, v) in feedthrough:
                    get(c, v)
        rows.append([t] + [value[o] for o in outputs])
        if n == n_steps:
            break
        for c in order:
            m = factor[c]
            if n % m == 0 and n + m <= n_steps:
                slaves[c].doStep(currentCommunicationPoint=t, communicationStepSize=m * h)
                pending[c] = (n + m, {(c, v): slaves[c].getReal([vr_of(mds[c], v)])[0] for cc, v in outputs if cc == c})
    for s in slaves.values():
        s.terminate()
        s.freeInstance()
    for d in dirs:
        shutil.rmtree(d, ignore_errors=True)
    return ["time"] + [f"{c}.{v}" for c, v in outputs], np.array(rows)


def vr_of(md, name):
    return next(v.valueReference for v in md.modelVariables if v.name == name)


def armc_run(path):
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([str(TARGET / "release" / "armc"), "run", str(path), "--out", d], check=True, capture_output=True)
        with open(os.path.join(d, "results.csv")) as f:
            header = f.readline().strip().split(",")
        return header, np.loadtxt(os.path.join(d, "results.csv"), delimiter=",", skiprows=1)


@pytest.mark.parametrize("system", ["feedback.ssd", "chain.ssd", "multirate.ssd"])
def test_rust_master_equals_the_fmpy_master(system):
    path = ROOT / "tests" / "systems" / system
    py_header, py = python_master(path)
    rs_header, rs = armc_run(path)
    assert sorted(py_header) == sorted(rs_header)
    for name in py_header:
        a, b = py[:, py_header.index(name)], rs[:, rs_header.index(name)]
        assert np.max(np.abs(a - b)) <= 1e-12 * max(1.0, np.max(np.abs(a))), name


@pytest.mark.parametrize("mode", ["gauss-seidel", "jacobi"])
def test_a_feedthrough_output_is_read_once_per_point(mode):
    """Gauss-Seidel refreshes a feedthrough output (a gain's y) at every
    communication point before anything reads or records it, so the master
    does not also read it after the step; Jacobi has no refresh and reads it
    after the step. Counted by --profile on chain.ssd (100 steps of 0.01 s):
    gain1's calls are fmi2SetupExperiment, fmi2SetReal k, Enter-, the
    initialization set u and get y, Exit-, the get y after it (7), then
    Gauss-Seidel: a set u and a get y at each of the 101 points and 100
    doSteps; Jacobi: 101 sets, 100 doSteps, 100 gets after them; and
    fmi2Terminate. (That the values are the same as reading after every step
    is what test_rust_master_equals_the_fmpy_master checks: its fmpy master
    reads every output after every step.)"""
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([str(TARGET / "release" / "armc"), "run", str(ROOT / "tests" / "systems" / "chain.ssd"),
                        "--out", d, "--profile", "--mode", mode], check=True, capture_output=True)
        with open(os.path.join(d, "summary.json")) as f:
            calls = {c["name"]: c["fmi_calls"] for c in json.load(f)["components"]}
    expected = 7 + (101 * 2 + 100 if mode == "gauss-seidel" else 101 + 100 + 100) + 1
    assert calls["gain1"] == expected == calls["gain2"], calls
