"""Shared fixtures: the packaged FMUs in dist/fmus (or $ARMC_FMU_DIR)."""

import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = pathlib.Path(os.environ.get("ARMC_FMU_DIR", ROOT / "dist" / "fmus"))


def all_fmus():
    fmus = sorted(FMU_DIR.glob("*.fmu"))
    if not fmus:
        raise RuntimeError(f"no FMUs in {FMU_DIR}: run build-scripts/build-fmus first")
    return fmus


def fmu_path(model):
    path = FMU_DIR / f"{model}.fmu"
    if not path.is_file():
        raise RuntimeError(f"{path} is missing: run build-scripts/build-fmus first")
    return path


@pytest.fixture(params=all_fmus(), ids=lambda p: p.stem)
def fmu(request):
    """Each packaged FMU in turn."""
    return request.param
