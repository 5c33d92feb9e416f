"""armc_fmi: the FMUs, systems and programs of armc-fmi, installed.

The active-relative-motion-canceling (ARMC) loop of robotic beating-heart
surgery (Bebek 2008) as six FMI 2.0 Co-Simulation FMUs, the SSP systems that
connect them and the `armc` master that runs them::

    import armc_fmi, fmpy
    fmpy.simulate_fmu(armc_fmi.fmu_path("HeartMotion"), stop_time=2.0)
    armc_fmi.systems()["armc_loop"]      # the closed loop, for `armc run`

`python -m armc_fmi run <case>` runs a closed-loop case (`list` names them).
The package data lives under `armc_fmi/data/` in the layout of the release
bundle: `fmus/`, `systems/`, `systems/cases/`, `bin/`.
"""

from pathlib import Path

from ._version import __version__

#: The installed data: fmus/, systems/, systems/cases/, bin/, the licences.
DATA = Path(__file__).resolve().parent / "data"

#: The six FMUs of the loop.
MODELS = ("HeartMotion", "EcgDetector", "ReferenceEstimator", "RhmpcController",
          "PhantomPlant", "WhiskerSensor")

__all__ = ["DATA", "MODELS", "__version__", "fmu_path", "fmus", "systems", "cases",
           "program"]


def _present(path: Path, what: str) -> Path:
    if not path.exists():
        raise FileNotFoundError(
            f"armc_fmi {__version__}: {what} is not installed at {path} "
            "(a wheel built by build-scripts/release carries it; reinstall the wheel)")
    return path


def fmu_path(model: str) -> Path:
    """The installed FMU of `model` (one of MODELS, e.g. "HeartMotion")."""
    if model not in MODELS:
        raise KeyError(f"no FMU {model!r}: the FMUs are {', '.join(MODELS)}")
    return _present(DATA / "fmus" / f"{model}.fmu", f"the FMU {model}")


def fmus() -> dict:
    """Every installed FMU: {model name: path}."""
    return {m: fmu_path(m) for m in MODELS}


def systems() -> dict:
    """The SSP systems (systems/*.ssd), by name: "armc_loop" (the closed
    loop at 2 kHz), "armc_loop_whisker", "heart_motion", ... Their FMU
    sources resolve inside the installed package."""
    d = _present(DATA / "systems", "the systems directory")
    return {p.stem: p for p in sorted(d.glob("*.ssd"))}


def cases() -> dict:
    """The closed-loop cases (systems/cases/*.ssd, one system per case of
    `armc-experiments closed-loop` with its parameters bound), by name."""
    d = _present(DATA / "systems" / "cases", "the cases directory")
    return {p.stem: p for p in sorted(d.glob("*.ssd"))}


#: The installed programs.
PROGRAMS = ("armc", "armc-experiments", "phantom-device")

def program(name: str = "armc") -> Path:
    """The installed program `armc`, `armc-experiments` or `phantom-device`."""
    if name not in PROGRAMS:
        raise KeyError(f"no program {name!r}: the programs are {', '.join(PROGRAMS)}")
    return _present(DATA / "bin" / name, f"the program {name}")
