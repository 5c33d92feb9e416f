"""The console scripts `armc`, `armc-experiments` and `phantom-device`: each replaces itself
with the installed program, so its exit status, signals and output are the
program's own."""

import os
import sys

from . import program


def _exec(name: str) -> None:
    path = str(program(name))
    try:
        os.execv(path, [path, *sys.argv[1:]])
    except OSError as e:  # not executable, or not a binary for this machine
        sys.exit(f"{name}: cannot run {path}: {e}")


def armc() -> None:
    """`armc`: the co-simulation master."""
    _exec("armc")


def armc_experiments() -> None:
    """`armc-experiments`: the closed-loop, prediction and ECG experiments."""
    _exec("armc-experiments")


def phantom_device() -> None:
    """`phantom-device`: PhantomPlant's model behind the armc device protocol."""
    _exec("phantom-device")
