"""Shared fixtures: the packaged FMUs in dist/fmus (or $ARMC_FMU_DIR)."""

import os
import pathlib

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = pathlib.Path(os.environ.get("ARMC_FMU_DIR", ROOT / "dist" / "fmus"))
# The master's test blocks, built on the same layer (tests/fmus).
TEST_FMU_DIR = ROOT / "dist" / "test-fmus"
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
# The SSP namespaces, with OMSimulator's and libcosim's annotation ones.
SSP_NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
# The shared recordings (never copied into the repository).
DATA = pathlib.Path(os.environ.get("ARMC_DATA_DIR", ROOT.parent / "shared" / "data"))


def all_fmus():
    fmus = sorted(FMU_DIR.glob("*.fmu")) + sorted(TEST_FMU_DIR.glob("*.fmu"))
    if not fmus:
        raise RuntimeError(f"no FMUs in {FMU_DIR}: run build-scripts/build-fmus first")
    return fmus


def source_root(fmu):
    """The directory holding the FMU's modeldescriptions/ and fmus/."""
    return ROOT / "tests" if fmu.parent == TEST_FMU_DIR else ROOT


def fmu_path(model):
    path = FMU_DIR / f"{model}.fmu"
    if not path.is_file():
        raise RuntimeError(f"{path} is missing: run build-scripts/build-fmus first")
    return path


@pytest.fixture(params=all_fmus(), ids=lambda p: p.stem)
def fmu(request):
    """Each packaged FMU in turn."""
    return request.param


def read_212(path, n, channels=2):
    """The first n frames of a format-212 file: two 12-bit samples in 3 bytes."""
    b = np.fromfile(path, dtype=np.uint8, count=3 * n * channels // 2).astype(np.int32)
    s0 = b[0::3] | ((b[1::3] & 0x0F) << 8)
    s1 = b[2::3] | ((b[1::3] & 0xF0) << 4)
    s = np.empty(2 * len(s0), dtype=np.int32)
    s[0::2], s[1::2] = s0, s1
    s[s >= 2048] -= 4096
    return s.reshape(-1, channels)


class initialised_slave:
    """fmpy's FMU2Slave of `path`, instantiated, set up at t = 0, with the
    `start` values set in Initialization mode (str -> String, bool ->
    Boolean, else Real) and initialised; freed and its extraction removed on
    exit. Yields (slave, model description, value references by name)."""

    def __init__(self, path, name, start=None):
        self.path, self.name, self.start = str(path), name, start or {}

    def __enter__(self):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        md = read_model_description(self.path)
        vr = {v.name: v.valueReference for v in md.modelVariables}
        self.unzipped = extract(self.path)
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=self.unzipped,
                               modelIdentifier=md.coSimulation.modelIdentifier,
                               instanceName=self.name)
        self.slave.instantiate()
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        for name, value in self.start.items():
            if isinstance(value, str):
                self.slave.setString([vr[name]], [value])
            elif isinstance(value, bool):
                self.slave.setBoolean([vr[name]], [value])
            else:
                self.slave.setReal([vr[name]], [value])
        self.slave.exitInitializationMode()
        return self.slave, md, vr

    def __exit__(self, *exc):
        import shutil

        try:
            self.slave.freeInstance()
        finally:
            shutil.rmtree(self.unzipped, ignore_errors=True)
        return False


@pytest.fixture(scope="session")
def cross_check_tree(tmp_path_factory):
    """Our FMUs and the test FMUs published as a cross-check exporter does
    (build-scripts/cross_check.py): per model its inputs, options and
    reference."""
    import subprocess
    import sys

    out = tmp_path_factory.mktemp("xc")
    res = subprocess.run([sys.executable, str(ROOT / "build-scripts" / "cross_check.py"), "--out", str(out),
                          "--tests"], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    return out


def cross_check_model(tree, model):
    """The directory of `model` in a tree made by build-scripts/cross_check.py."""
    tool = "armc-fmi-tests" if model.startswith("Test") else "armc-fmi"
    (version,) = (tree / "fmus" / "2.0" / "cs" / "linux64" / tool).iterdir()
    return version / model
