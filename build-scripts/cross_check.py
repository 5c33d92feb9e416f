"""Publishes our FMUs as an FMI Cross-Check exporter publishes them (the
cross-check rules 4.1, sections 9.1.4-9.1.5):

    OUT/fmus/2.0/cs/linux64/armc-fmi/<version>/<Model>/
        <Model>.fmu          the FMU as built
        <Model>_in.csv       input signals, where the FMU has inputs
        <Model>_ref.opt      StartTime, StopTime, StepSize, RelTol, OutputIntervalLength
        <Model>_ref.csv      the reference, computed by our master (armc)
        <Model>_cc.sh        the independent check: fmpy simulates the FMU with the
        <Model>_cc.csv       same inputs and options (fmpy in place of the FMI
        <Model>_cc.log       Compliance Checker, which no registry here offers)
        ReadMe.md

Every CSV follows the rules' Appendix B (names quoted, numbers unquoted, at
most 1 MB; at most 10 variables in a reference). With --tests the test FMUs
(dist/test-fmus) go under armc-fmi-tests/<version> too.

    python build-scripts/cross_check.py [--out DIR] [--tests]
"""

import argparse
import math
import os
import pathlib
import shutil
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
ARMC = TARGET / "release" / "armc"
TOOL = "armc-fmi"


def version():
    for line in (ROOT / "Cargo.toml").read_text().splitlines():
        if line.startswith("version = "):
            return line.split('"')[1]
    raise RuntimeError("Cargo.toml names no workspace version")


def write_csv(path, names, rows):
    with open(path, "w") as f:
        f.write(",".join(f'"{n}"' for n in ["time", *names]) + "\n")
        for r in rows:
            f.write(",".join(repr(float(x)) for x in r) + "\n")
    if path.stat().st_size > 1_000_000:
        raise RuntimeError(f"{path} is larger than the rules' 1 MB")


def grid(stop, dt):
    n = int(round(stop / dt))
    return [k * dt for k in range(n + 1)]


def heart_ecg(stop, h):
    """The ECG that HeartMotion (synthetic, its defaults) makes, one sample a
    step, from our master: the EcgDetector's input."""
    out = TARGET / "cross-check-ecg"
    subprocess.run([str(ARMC), "run", str(ROOT / "dist" / "fmus" / "HeartMotion.fmu"),
                    "--step", repr(h), "--stop-time", repr(stop), "--record", "ecg", "--out", str(out)],
                   check=True, capture_output=True)
    lines = (out / "results.csv").read_text().splitlines()[1:]
    return [tuple(map(float, line.split(","))) for line in lines]


# Per model: the experiment, the inputs (name -> function of t, or rows) and
# the reference's variables. The inputs step once (a time given twice, as the
# rules' Appendix B example does) so that importers' handling of steps is
# exercised.
def cases():
    two_pi = 2 * math.pi

    def smooth(a, f, phase=0.0, offset=0.0):
        return lambda t: offset + a * math.sin(two_pi * f * t + phase)

    return {
        "HeartMotion": dict(stop=2.0, step=0.0005, interval=0.005, inputs={},
                            record=["positionX", "positionY", "positionZ", "breathingZ", "heartbeatZ", "ecg",
                                    "cardiacPhase"]),
        "EcgDetector": dict(stop=10.0, step=1 / 257, interval=None, inputs="ecg",
                            record=["rPeakTime", "rrPeriod", "heartPeriod", "confidence", "qrsCount"]),
        "PhantomPlant": dict(stop=1.0, step=0.0005, interval=0.005,
                             inputs={"torque1": smooth(20.0, 2.0), "torque2": smooth(10.0, 3.0, 1.0),
                                     "torque3": smooth(15.0, 1.5, 0.5)},
                             step_at=(0.5, "torque1", 30.0),
                             record=["position1", "position2", "position3", "velocity1", "jointAngle1"]),
        "WhiskerSensor": dict(stop=1.0, step=0.0005, interval=0.005,
                              inputs={"heartPositionX": smooth(2.0, 1.0), "heartPositionY": smooth(1.5, 1.3, 0.4),
                                      "heartPositionZ": smooth(3.0, 2.0, 0.0, 5.0), "toolPositionX": lambda t: 0.0,
                                      "toolPositionY": lambda t: 0.0, "toolPositionZ": lambda t: 0.0},
                              step_at=(0.5, "heartPositionX", 1.0),
                              record=["positionX", "positionY", "positionZ", "strainX", "bridgeVoltageX",
                                      "covarianceZZ"]),
        "ReferenceEstimator": dict(stop=2.0, step=0.0005, interval=0.005,
                                   inputs={"positionX": lambda t: 2 * math.sin(two_pi * 0.37 * t)
                                           + 3 * math.sin(two_pi * 2 * t),
                                           "positionY": smooth(1.0, 2.0, 0.3),
                                           "positionZ": smooth(4.0, 2.0, 1.0),
                                           "heartPeriod": lambda t: 0.5, "ecgConfidence": lambda t: 1.0,
                                           "rPeakTime": lambda t: 0.5 * math.floor(t / 0.5)},
                                   record=["estimateX0", "estimateX25", "estimateX50", "breathingX", "filteredX",
                                           "period"]),
        "RhmpcController": dict(stop=1.0, step=0.0005, interval=0.005,
                                inputs={"position1": smooth(0.5, 2.0), "position2": smooth(0.3, 2.0, 1.0),
                                        "position3": smooth(0.4, 2.0, 2.0)},
                                step_at=(0.5, "position1", 0.2),
                                record=["torque1", "torque2", "torque3", "torqueFeedback1", "torqueFeedforward1"]),
        # The master's test blocks.
        "TestGain": dict(stop=1.0, step=0.01, interval=None, inputs={"u": smooth(1.0, 1.0)},
                         step_at=(0.5, "u", 1.0), record=["y"], tests=True),
        "TestIntegrator": dict(stop=1.0, step=0.01, interval=None, inputs={"u": lambda t: 1.0},
                               step_at=(0.5, "u", -1.0), record=["x"], tests=True),
        "TestSine": dict(stop=1.0, step=0.01, interval=None, inputs={}, record=["y"], tests=True),
    }


def input_rows(case, names):
    """Rows of the input file on the output grid (or the step grid), the
    step at `step_at` as a repeated time: before it the signal, after it the
    signal plus the jump."""
    dt = case["interval"] or case["step"]
    at = case.get("step_at")
    rows = []
    for t in grid(case["stop"], dt):
        values = [case["inputs"][n](t) for n in names]
        if at and abs(t - at[0]) < 1e-12:
            rows.append([t, *values])
        if at and t >= at[0] - 1e-12:
            values[names.index(at[1])] += at[2]
        rows.append([t, *values])
    return rows


def export(model, case, fmu, out, ver):
    tool = TOOL + ("-tests" if case.get("tests") else "")
    d = out / "fmus" / "2.0" / "cs" / "linux64" / tool / ver / model
    shutil.rmtree(d, ignore_errors=True)
    d.mkdir(parents=True)
    shutil.copy(fmu, d / f"{model}.fmu")
    opt = [("StartTime", 0.0), ("StopTime", case["stop"]), ("StepSize", case["step"]), ("RelTol", 1e-4)]
    if case["interval"]:
        opt.append(("OutputIntervalLength", case["interval"]))
    (d / f"{model}_ref.opt").write_text("".join(f"{k}, {v!r}\n" for k, v in opt))
    armc = [str(ARMC), "run", f"{model}.fmu", "--options", f"{model}_ref.opt"]
    if case["inputs"] == "ecg":
        rows = heart_ecg(case["stop"], case["step"])
        write_csv(d / f"{model}_in.csv", ["ecg"], rows)
    elif case["inputs"]:
        names = list(case["inputs"])
        write_csv(d / f"{model}_in.csv", names, input_rows(case, names))
    has_input = (d / f"{model}_in.csv").is_file()
    if has_input:
        armc += ["--input", f"{model}_in.csv"]
    if case["interval"]:
        armc += ["--output-interval", repr(case["interval"])]
    for r in case["record"]:
        armc += ["--record", r]
    run_dir = TARGET / "cross-check-runs" / model
    res = subprocess.run(armc + ["--out", str(run_dir)], cwd=d, capture_output=True, text=True)
    if res.returncode:
        raise RuntimeError(f"{model}: {' '.join(armc)}: {res.stderr}")
    lines = (run_dir / "results.csv").read_text().splitlines()
    header = [h.split(".", 1)[1] if "." in h else h for h in lines[0].split(",")[1:]]
    write_csv(d / f"{model}_ref.csv", header, [tuple(map(float, l.split(","))) for l in lines[1:]])
    check(model, case, d, has_input)
    (d / "ReadMe.md").write_text(readme(model, case, armc, has_input, ver))
    return d


def check(model, case, d, has_input):
    """The independent check: fmpy validates the FMU and simulates it with the
    same inputs and options; its result goes to _cc.csv, what it said to
    _cc.log, the command to _cc.sh."""
    import fmpy
    from fmpy.util import read_csv

    cmd = (f"python -c \"import fmpy; from fmpy.util import read_csv, write_csv; "
           f"write_csv('{model}_cc.csv', fmpy.simulate_fmu('{model}.fmu', start_time=0.0, "
           f"stop_time={case['stop']!r}, step_size={case['step']!r}, "
           f"output_interval={(case['interval'] or case['step'])!r}, "
           f"input={'read_csv(' + repr(model + '_in.csv') + ')' if has_input else 'None'}, "
           f"output={case['record']!r}))\"")
    (d / f"{model}_cc.sh").write_text(f"#!/bin/sh\n# fmpy {fmpy.__version__}\ncd \"$(dirname \"$0\")\"\n{cmd}\n")
    (d / f"{model}_cc.sh").chmod(0o755)
    log = []
    from fmpy.validation import validate_fmu

    problems = validate_fmu(str(d / f"{model}.fmu"))
    log.append(f"fmpy {fmpy.__version__} validate: " + ("no problems" if not problems else "; ".join(problems)))
    import contextlib
    import io

    said = io.StringIO()
    with contextlib.redirect_stdout(said):  # fmpy prints its warnings (inputs left at their start values)
        result = fmpy.simulate_fmu(str(d / f"{model}.fmu"), start_time=0.0, stop_time=case["stop"],
                                   step_size=case["step"], output_interval=case["interval"] or case["step"],
                                   input=read_csv(str(d / f"{model}_in.csv")) if has_input else None,
                                   output=case["record"])
    log += said.getvalue().splitlines()
    write_csv(d / f"{model}_cc.csv", case["record"], [tuple(r) for r in result])
    (d / f"{model}_cc.log").write_text("\n".join(log) + "\n")


def readme(model, case, armc, has_input, ver):
    return f"""# {model} (armc-fmi {ver})

FMI 2.0 Co-Simulation FMU of the armc-fmi project (the ARMC loop of robotic
beating-heart surgery, Bebek 2008), built from Rust; linux64 binary.

- `{model}_ref.csv`: computed by the project's own master, in this directory:
  `{' '.join(['armc', *armc[1:]])}`
  (fixed step {case['step']!r} s, every {case['interval'] or case['step']!r} s recorded).
- `{model}_in.csv`: {'the input signals (one step, as a time given twice)' if has_input else 'none: the FMU has no inputs it needs driven'}.
- `{model}_cc.*`: the independent check. No registry this project can reach
  offers the FMI Compliance Checker; fmpy (an independent importer) validated
  the model description and simulated the FMU with the same inputs and
  options (`{model}_cc.sh`, its result `{model}_cc.csv`, what it said
  `{model}_cc.log`).

Written by `build-scripts/cross-check`.
"""


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", default=str(ROOT / "dist" / "cross-check"))
    p.add_argument("--tests", action="store_true", help="also the test FMUs, under armc-fmi-tests")
    a = p.parse_args()
    out = pathlib.Path(a.out)
    ver = version()
    for model, case in cases().items():
        if case.get("tests") and not a.tests:
            continue
        fmu = ROOT / "dist" / ("test-fmus" if case.get("tests") else "fmus") / f"{model}.fmu"
        if not fmu.is_file():
            sys.exit(f"cross-check: {fmu} is missing: run build-scripts/build-fmus")
        print(export(model, case, fmu, out, ver))


if __name__ == "__main__":
    main()
