"""`python -m armc_fmi`: run a closed-loop case or a system with the installed armc.

    python -m armc_fmi list                      # the cases and systems
    python -m armc_fmi run rhmpc-ecg-period-4-4  # a case: armc run systems/cases/<case>.ssd
    python -m armc_fmi run armc_loop --out out/loop --stop-time 10
    python -m armc_fmi paths                     # where the FMUs, systems and programs are

A case is one of `armc-experiments closed-loop`'s cases as an SSP system with
its parameters bound (Tables 5.2-5.4, A.1, A.2 of the dissertation); `run`
writes OUT/results.csv and OUT/summary.json and prints the summary's RMS
error and effort.
"""

import argparse
import json
import subprocess
import sys
from pathlib import Path

from . import DATA, PROGRAMS, __version__, cases, fmus, program, systems

DEFAULT_CASE = "rhmpc-ecg-period-4-4"


def _lookup(name: str) -> Path:
    everything = {**systems(), **cases()}
    if name in everything:
        return everything[name]
    near = [n for n in everything if name in n]
    hint = f"; did you mean {', '.join(near[:5])}?" if near else "; `python -m armc_fmi list` names them"
    sys.exit(f"armc_fmi: no case or system {name!r}{hint}")


def _run(a) -> int:
    system = _lookup(a.case)
    out = Path(a.out or f"out/{a.case}")
    cmd = [str(program("armc")), "run", str(system), "--out", str(out)]
    if a.stop_time is not None:
        cmd += ["--stop-time", repr(a.stop_time)]
    for s in a.set:
        cmd += ["--set", s]
    print("$", " ".join(cmd), flush=True)
    rc = subprocess.call(cmd)
    summary = out / "summary.json"
    if summary.is_file():
        s = json.loads(summary.read_text())
        print(f"{a.case}: {s.get('steps')} steps to t = {s.get('stop_time')} s, "
              f"results in {out}/ (armc {s.get('armc_version')}, source {s.get('source_revision')})")
    return rc


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m armc_fmi", description=__doc__.split("\n")[0])
    p.add_argument("--version", action="version", version=f"armc_fmi {__version__}")
    sub = p.add_subparsers(dest="command", required=True)
    sub.add_parser("list", help="the closed-loop cases and the systems")
    sub.add_parser("paths", help="where the FMUs, systems and programs are installed")
    r = sub.add_parser("run", help="run a case or system with the installed armc")
    r.add_argument("case", nargs="?", default=DEFAULT_CASE,
                   help=f"a case or system name (default {DEFAULT_CASE})")
    r.add_argument("--out", help="output directory (default out/<case>)")
    r.add_argument("--stop-time", type=float, help="stop time (s); default the system's")
    r.add_argument("--set", action="append", default=[], metavar="C.V=VALUE",
                   help="a parameter, as armc run --set")
    a = p.parse_args(argv)
    if a.command == "list":
        print("cases (python -m armc_fmi run <case>):")
        for n in cases():
            print(" ", n)
        print("systems:")
        for n in systems():
            print(" ", n)
        return 0
    if a.command == "paths":
        print("data", DATA)
        for m, f in fmus().items():
            print(m, f)
        for name in PROGRAMS:
            print(name, program(name))
        return 0
    return _run(a)


if __name__ == "__main__":
    sys.exit(main())
