"""Shared fixtures: the packaged FMUs in dist/fmus (or $ARMC_FMU_DIR)."""

import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = pathlib.Path(os.environ.get("ARMC_FMU_DIR", ROOT / "dist" / "fmus"))
# The master's test blocks, built on the same layer (tests/fmus).
TEST_FMU_DIR = ROOT / "dist" / "test-fmus"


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
