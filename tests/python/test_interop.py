"""Every system the project ships opens unchanged in other masters.

- OMSimulator reads only the first `ssc:Annotation` of a system and takes its
  step from `oms:FixedStepMaster`; libcosim takes its step from the
  DefaultExperiment's `com.opensimulationplatform` annotation, a component's
  rate from `osp:StepSizeHint`, and only the first ParameterSet of a
  component. Each shipped system is checked for the form both read, with
  FMU sources that are relative and resolve, and no parameter bound twice
  (SSP does not say which of two bindings wins).
- libcosim (libcosimpy, pinned) is a second, foreign master: each system runs
  1 s in libcosim and in `armc run --mode jacobi` (libcosim steps every
  component from the outputs of the step before: Jacobi), and every output
  agrees within 1e-9 of its range.

The two made to fail (tests/systems/failing.ssd, loop.ssd with its algebraic
loop) are left out of the runs."""

import subprocess
from fractions import Fraction
from xml.etree import ElementTree as ET

import numpy as np
import pytest

import libcosim_run
from conftest import ROOT, TARGET, SSP_NS as NS

MADE_TO_FAIL = {"failing.ssd", "loop.ssd"}
# A system with a device component (application/x-armc-device, the loop
# against phantom-device) runs in armc only: other masters have no devices
# (doc/src/devices.md says so); the test below checks that it is the only one.
ARMC_ONLY = {"armc_loop_device.ssd"}
ALL_SYSTEMS = sorted((ROOT / "systems").glob("*.ssd")) + sorted((ROOT / "experiments" / "systems").glob("*.ssd")) \
    + sorted((ROOT / "tests" / "systems").glob("*.ssd"))
SHIPPED = [p for p in ALL_SYSTEMS if p.name not in ARMC_ONLY]
RUNNABLE = [p for p in SHIPPED if p.name not in MADE_TO_FAIL]
ARMC = TARGET / "release" / "armc"


def ident(p):
    return f"{p.parent.name}/{p.name}"


def oms_step(root):
    """The step OMSimulator reads: the first annotation of the system must be
    its own, with a FixedStepMaster."""
    annotations = root.findall("ssd:System/ssd:Annotations/ssc:Annotation", NS)
    assert annotations, "the system has no annotation: OMSimulator has no step"
    first = annotations[0]
    assert first.get("type") == "org.openmodelica", \
        f"the system's first annotation is {first.get('type')!r}: OMSimulator reads only the first"
    m = first.find("oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster", NS)
    assert m is not None, "no oms:FixedStepMaster in the OMSimulator annotation"
    return float(m.get("stepSize"))


def test_the_systems_left_out_are_those_with_a_device():
    """Every shipped system but those holding a device is run in the other
    masters below; each left out holds one, and no other does."""
    with_device = {p.name for p in ALL_SYSTEMS if "application/x-armc-device" in p.read_text()}
    assert with_device == ARMC_ONLY


@pytest.mark.parametrize("path", SHIPPED, ids=ident)
def test_a_shipped_system_has_the_form_omsimulator_and_libcosim_read(path):
    root = ET.parse(str(path)).getroot()
    h = oms_step(root)
    assert libcosim_run.base_step(path) == h, "the OMSimulator and libcosim steps differ"
    for a in root.iter(f"{{{NS['ssc']}}}Annotation"):
        assert a.get("type"), "an annotation without a type (libcosim needs one on every annotation)"
    assert "org.armc-fmi" not in path.read_text(), "our own annotation: the others do not read it"
    for c in root.findall("ssd:System/ssd:Elements/ssd:Component", NS):
        name, source = c.get("name"), c.get("source")
        assert not source.startswith(("/", "file:")) and ":" not in source, \
            f"{name}: source {source} is not a relative path"
        assert (path.parent / source).is_file(), f"{name}: source {source} does not resolve"
        sets = c.findall("ssd:ParameterBindings/ssd:ParameterBinding", NS)
        assert len(sets) <= 1, f"{name}: {len(sets)} parameter bindings; libcosim applies only the first"
        names = [p.get("name") for p in c.findall(".//ssv:Parameter", NS)]
        twice = sorted({n for n in names if names.count(n) > 1})
        assert not twice, f"{name}: {twice} bound twice"
        for hint in c.findall("ssd:Annotations/ssc:Annotation/osp:StepSizeHint", NS):
            m = Fraction(hint.get("value")) / Fraction(str(h))
            assert m.denominator == 1 and m >= 1, f"{name}: StepSizeHint {hint.get('value')} is no multiple of {h}"
    assert not root.findall("ssd:System/ssd:ParameterBindings", NS), \
        "system-level parameter bindings: libcosim reads only the components'"


def test_the_form_check_can_fail(tmp_path):
    """The armc annotation first, as the systems had it, is refused."""
    text = (ROOT / "tests" / "systems" / "feedback.ssd").read_text()
    bad = tmp_path / "bad.ssd"
    bad.write_text(text.replace(
        '    <ssd:Annotations>\n      <ssc:Annotation type="org.openmodelica">',
        '    <ssd:Annotations>\n      <ssc:Annotation type="org.armc-fmi"/>\n      <ssc:Annotation type="org.openmodelica">', 1))
    with pytest.raises(AssertionError, match="reads only the first"):
        oms_step(ET.parse(str(bad)).getroot())


def armc_results(path, out, step, stop):
    import pandas as pd

    res = subprocess.run([str(ARMC), "run", str(path), "--mode", "jacobi", "--step", repr(float(step)),
                          "--stop-time", repr(float(stop)), "--out", str(out)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    return pd.read_csv(out / "results.csv")


def compare(path, tmp_path):
    """Largest difference of each output between libcosim and armc over 1 s
    (the whole base steps in it), relative to the output's range, and
    libcosim's wall time."""
    # libcosim counts time in whole nanoseconds and truncates a step that is
    # none (1/257 s, 1/360 s): its communication points are n times that
    # step, so armc is given the same step, and both step at the same points.
    t, lc, wall = libcosim_run.run(path, 1.0)
    h = t[0]
    ours = armc_results(path, tmp_path, h, t[-1])
    at = ours["time"].to_numpy()
    rows = np.searchsorted(at, t - 1e-9 * h)
    assert np.allclose(at[rows], t, rtol=0, atol=1e-9 * h), "the masters' communication points differ"
    worst = {}
    for name, theirs in lc.items():
        assert name in ours, f"{name}: an output libcosim records and armc does not"
        mine = ours[name].to_numpy()[rows]
        both = np.concatenate([mine, theirs])
        scale = np.ptp(both) or max(1.0, np.max(np.abs(both)))
        worst[name] = np.max(np.abs(mine - theirs)) / scale
    return worst, wall


@pytest.mark.parametrize("path", RUNNABLE, ids=ident)
def test_libcosim_and_armc_agree_within_1e_9_of_each_range(path, tmp_path):
    worst, _ = compare(path, tmp_path)
    bad = {k: v for k, v in worst.items() if not v <= 1e-9}
    assert not bad, f"outputs differing by more than 1e-9 of their range: {sorted(bad.items())[:5]}"


def test_libcosim_runs_a_packed_ssp_unchanged(tmp_path):
    """`armc pack` writes one .ssp holding the system and its FMUs; libcosim
    opens it as it is and gives the same final values as the .ssd it came
    from."""
    src = ROOT / "tests" / "systems" / "multirate.ssd"
    ssp = tmp_path / "multirate.ssp"
    res = subprocess.run([str(ARMC), "pack", str(src), "--out", str(ssp)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    _, a, _ = libcosim_run.run(src, 1.0)
    _, b, _ = libcosim_run.run(ssp, 1.0)
    assert a.keys() == b.keys()
    for k in a:
        assert np.array_equal(a[k], b[k]), k
