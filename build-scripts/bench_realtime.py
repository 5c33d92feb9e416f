"""build-scripts/bench-realtime: the default loop plus the WallClock test FMU,
paced at real time by armc (FMU loop, and the loop against phantom-device) and
by libcosim's real-time mode; each step's lateness as WallClock measured it
(wall-clock time since the first step minus simulated time since it, at each
fmi2DoStep's call), and armc's own report (each step's finish against its
deadline)."""

import json
import os
import pathlib
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests" / "python"))

root = pathlib.Path(sys.argv[1])
seconds = float(sys.argv[2])
out = (root / sys.argv[3]).resolve()
target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", root / "target"))
armc = target / "release" / "armc"
device_bin = target / "release" / "phantom-device"
H = 0.0005  # the loop's base step (s)


def with_wall_clock(system, name):
    """`system` (systems/*.ssd) with a WallClock component, written as
    out/<name>/SystemStructure.ssd with its FMU sources relative to it."""
    d = out / name
    d.mkdir(parents=True, exist_ok=True)
    text = (root / "systems" / system).read_text()
    rel = os.path.relpath(root / "dist", d)
    text = text.replace('source="../dist/', f'source="{rel}/')
    wall = (f'      <ssd:Component name="wall" type="application/x-fmu-sharedlibrary" '
            f'source="{rel}/test-fmus/WallClock.fmu">\n'
            '        <ssd:Connectors>\n'
            '          <ssd:Connector name="lateness" kind="output"><ssc:Real/></ssd:Connector>\n'
            '          <ssd:Connector name="wallTime" kind="output"><ssc:Real/></ssd:Connector>\n'
            '        </ssd:Connectors>\n'
            '      </ssd:Component>\n')
    text = text.replace("    </ssd:Elements>", wall + "    </ssd:Elements>", 1)
    (d / "SystemStructure.ssd").write_text(text)
    return d


def distribution(lateness):
    """WallClock's lateness samples (s), the first step's (0 by definition)
    left out: their median (µs: where the typical step is called against the
    first, whose own delay it carries) and, above the median, the 99th and
    99.9th percentiles and the largest (µs: the jitter), and the misses
    (steps called more than one period after the median)."""
    x = np.asarray(lateness[1:]) * 1e6
    if len(x) == 0:
        raise SystemExit("bench-realtime: no lateness samples")
    p50 = float(np.percentile(x, 50))
    return {
        "steps": len(x),
        "p50": p50,
        "p99": float(np.percentile(x, 99)) - p50,
        "p99.9": float(np.percentile(x, 99.9)) - p50,
        "max": float(x.max()) - p50,
        "misses": int((x - p50 > H * 1e6).sum()),
    }


def armc_run(system_dir, name, extra=()):
    run_dir = out / name / "run"
    cmd = [str(armc), "run", str(system_dir), "--real-time", "1", "--stop-time", str(seconds),
           "--record", "wall.lateness", "--out", str(run_dir), *extra]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"bench-realtime: {' '.join(cmd)} failed:\n{r.stdout}{r.stderr}")
    text = (run_dir / "results.csv").read_text().splitlines()
    i = text[0].split(",").index("wall.lateness")
    lateness = [float(l.split(",")[i]) for l in text[1:]]
    summary = json.loads((run_dir / "summary.json").read_text())
    return distribution(lateness[1:]), summary, r.stdout.strip()


def libcosim_run(system_dir):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(str(system_dir))
    n = int(round(seconds / H))
    obs = CosimObserver.create_time_series(buffer_size=n + 16)
    ex.add_observer(obs)
    wall = next(i for i in ex.slave_infos() if i.name.decode() == "wall")
    vr = next(v.reference for v in ex.slave_variables(wall.index) if v.name.decode() == "lateness")
    obs.start_time_series(wall.index, vr, CosimVariableType.REAL)
    assert ex.real_time_simulation_enabled(True) and ex.real_time_factor_target(1.0)
    start = time.perf_counter()
    if not ex.simulate_until(int(round(seconds * 1e9))):
        raise SystemExit("bench-realtime: libcosim failed")
    elapsed = time.perf_counter() - start
    samples = []
    step = 1
    while len(samples) < n:
        _, steps, values = obs.time_series_real_samples(wall.index, vr, from_step=step,
                                                          sample_count=min(10000, n - len(samples)))
        if not values:
            break
        samples.extend(values)
        step = steps[-1] + 1
    # The sample after step k holds the lateness at step k's call.
    return distribution(samples), elapsed


def row(name, d):
    return (f"| {name} | {d['steps']} | {d['p50']:.1f} | {d['p99']:.1f} | {d['p99.9']:.1f} | "
            f"{d['max']:.1f} | {d['misses']} |")


out.mkdir(parents=True, exist_ok=True)
load = pathlib.Path("/proc/loadavg").read_text().split()[:3]
fmu_dir = with_wall_clock("armc_loop.ssd", "fmu-loop")
dev_dir = with_wall_clock("armc_loop_device.ssd", "device-loop")

fmu_d, fmu_s, fmu_said = armc_run(fmu_dir, "fmu-loop")

device = subprocess.Popen([str(device_bin), "--bind", "127.0.0.1:0", "--runs", "1", "--real-time"],
                          stdout=subprocess.PIPE, text=True)
ready = device.stdout.readline()
address = ready.split("udp://", 1)[1].split(";", 1)[0]
device_said = ready.strip()
try:
    dev_d, dev_s, dev_said = armc_run(dev_dir, "device-loop", ["--device", f"plant={address}"])
finally:
    device.wait(timeout=10)
cosim_d, cosim_elapsed = libcosim_run(fmu_dir)

lines = [
    f"# Real time: the default loop plus WallClock at 2 kHz, {seconds:g} s each",
    "",
    f"Machine: {os.cpu_count()} cores, load average {' '.join(load)} at the start. "
    "Lateness as WallClock measured it at each fmi2DoStep's call (µs): the median against "
    "the first step, then the 99th and 99.9th percentiles and the largest above the median; "
    "a miss is a step called more than one 500 µs period after the median.",
    "",
    "| master | steps | median | p99 − median | p99.9 − median | max − median | misses |",
    "|---|---|---|---|---|---|---|",
    row("armc --real-time, FMU loop", fmu_d),
    row("armc --real-time, PhantomPlant as phantom-device (UDP)", dev_d),
    row("libcosim real-time mode (libcosimpy), FMU loop", cosim_d),
    "",
    "armc's own report (each step's finish against its deadline):",
    "",
    f"- FMU loop: {fmu_said.splitlines()[0]}",
    f"- device loop: {' / '.join(dev_said.splitlines()[:2])}",
    f"- {device_said}",
    "",
    f"libcosim took {cosim_elapsed:.2f} s for {seconds:g} s simulated.",
]
text = "\n".join(lines) + "\n"
(out / "bench-realtime.md").write_text(text)
print(text, end="")
