"""Every packaged FMU, checked by an independent tool (fmpy): the archive and
its model description validate, the binary exports exactly the 34 FMI 2.0 CS
functions, the default experiment runs as Co-Simulation, and the packaging is
reproducible, and a serialized FMU state replays the run bitwise."""

import hashlib
import os
import pathlib
import subprocess
import tempfile
import zipfile

import fmpy
import pytest
from fmpy.validation import validate_fmu
from fmpy.model_description import read_model_description

from conftest import ROOT, initialised_slave, source_root

# FMI 2.0 standard, section 2.1 and 4.2: the common and Co-Simulation functions.
FMI2_CS_FUNCTIONS = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
    "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal",
    "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger",
    "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
    "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate", "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus",
    "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus", "fmi2GetStringStatus",
}


def test_fmpy_validate_finds_no_problems(fmu):
    assert validate_fmu(str(fmu)) == []


def test_archive_layout(fmu):
    md = read_model_description(str(fmu))
    ident = md.coSimulation.modelIdentifier
    with zipfile.ZipFile(fmu) as z:
        names = z.namelist()
        assert "modelDescription.xml" in names
        assert f"binaries/linux64/{ident}.so" in names
        assert "documentation/index.html" in names
        assert not any("\\" in n for n in names)
        doc = z.read("documentation/index.html").decode()
    for v in md.modelVariables:
        assert f"<code>{v.name}</code>" in doc, f"{v.name} undocumented"


def test_exports_exactly_the_fmi2_cs_functions(fmu):
    md = read_model_description(str(fmu))
    with tempfile.TemporaryDirectory() as d:
        with zipfile.ZipFile(fmu) as z:
            so = z.extract(f"binaries/linux64/{md.coSimulation.modelIdentifier}.so", d)
        out = subprocess.run(["nm", "-D", "--defined-only", so], check=True, capture_output=True, text=True)
    symbols = {line.split()[2] for line in out.stdout.splitlines() if len(line.split()) == 3}
    assert symbols == FMI2_CS_FUNCTIONS


def test_default_experiment_runs_as_co_simulation(fmu):
    """The default experiment's step size, for at most 2 s (fmpy steps in
    Python; the full experiments run through armc), every output finite."""
    md = read_model_description(str(fmu))
    stop = min(float(md.defaultExperiment.stopTime), 2.0)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    result = fmpy.simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=stop, output=outputs)
    assert abs(result["time"][-1] - stop) < 1e-9
    for name in outputs:
        assert all(abs(x) < 1e300 for x in result[name]), name


def test_packaging_is_reproducible(fmu):
    import zipfile

    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    with zipfile.ZipFile(fmu) as z:
        win64 = any(n.startswith("binaries/win64/") for n in z.namelist())
    libs = ["--win64-lib-dir", str(target / "win64" / "x86_64-win7-windows-gnu" / "release")] if win64 else []
    with tempfile.TemporaryDirectory() as d:
        subprocess.run(
            [str(target / "release" / "fmu-package"), "--root", str(source_root(fmu)),
             "--lib-dir", str(target / "release"), *libs, "--licenses", str(target / "licenses"),
             "--out-dir", d, fmu.stem],
            check=True, capture_output=True,
        )
        again = pathlib.Path(d) / fmu.name
        assert hashlib.sha256(again.read_bytes()).hexdigest() == hashlib.sha256(fmu.read_bytes()).hexdigest()


def test_serialized_state_replays_the_run_bitwise(fmu):
    """fmi2GetFMUstate / Serialize / DeSerialize / SetFMUstate through fmpy:
    after restoring a state saved mid-run, the same inputs give bitwise the
    same outputs (FMI 2.0, 2.1.8), noise and every internal state included.
    Every continuous Real input is driven by a slow sine."""
    import math

    md = read_model_description(str(fmu))
    h = float(md.defaultExperiment.stepSize or 1e-3)
    inputs = [v.valueReference for v in md.modelVariables
              if v.causality == "input" and v.type == "Real" and v.variability == "continuous"]
    outputs = [v.valueReference for v in md.modelVariables
               if v.causality == "output" and v.type == "Real"]
    if not md.coSimulation.canGetAndSetFMUstate:
        # WallClock (a wall-clock instant cannot be restored) declares no
        # FMU state: the layer refuses the call with fmi2Error.
        from fmpy.fmi1 import FMICallException
        with initialised_slave(fmu, "state") as (slave, _, _):
            slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=h)
            with pytest.raises(FMICallException, match="fmi2GetFMUstate failed with status 3"):
                slave.getFMUstate()
        return
    with initialised_slave(fmu, "state") as (slave, _, _):

        def run(k0, n):
            got = []
            for k in range(k0, k0 + n):
                if inputs:
                    slave.setReal(inputs, [0.3 * math.sin(0.01 * k + i) for i in range(len(inputs))])
                slave.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
                got.append(tuple(slave.getReal(outputs)) if outputs else ())
            return got

        run(0, 50)
        state = slave.getFMUstate()
        blob = slave.serializeFMUstate(state)
        first = run(50, 50)
        slave.setFMUstate(slave.deSerializeFMUstate(blob))
        again = run(50, 50)
        assert [tuple(map(float.hex, o)) for o in again] == [tuple(map(float.hex, o)) for o in first]
        slave.freeFMUstate(state)
        slave.terminate()
