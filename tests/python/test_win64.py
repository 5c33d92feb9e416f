"""Every FMU's win64 binary, built here from the same sources
(build-scripts/build-win64: x86_64-win7-windows-gnu, so it loads on Windows 7
and later and under Wine 8.0), run through the pinned fmpy's remoting under
Wine, against the same FMU's linux64 binary run natively by fmpy; the
layer's abuse cases and panic containment compiled for Windows and run under
Wine; and armc.exe running the default loop under Wine.

Maths: the two platforms' libms (glibc's and msvcrt's) round some
transcendental functions differently in the last bit. Where an FMU's
results go through such a function they may differ by that much:
HeartMotion (ECGSYN's exp, sin and cos: measured 1.6e-16 of a signal's
range) and TestSine (sin: 4e-21 near sin(pi)) are held to 1e-12 of each
signal's range; every other FMU, on its cross-check inputs, gives the same
bits on both platforms, and is held to that."""

import os
import re
import shutil
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from conftest import ROOT, TARGET, all_fmus, cross_check_model

WIN = TARGET / "win64" / "x86_64-win7-windows-gnu" / "release"
WINE = "/usr/lib/wine/wine64"
LIBM = {"HeartMotion", "TestSine"}  # results through exp/sin/cos: last-bit differences
FUNCTIONS = 34
SYSTEM_DLLS = {"ADVAPI32.dll", "KERNEL32.dll", "msvcrt.dll", "ntdll.dll", "USERENV.dll", "WS2_32.dll"}


def win64_missing():
    if not os.access(WINE, os.X_OK):
        return f"no Wine ({WINE}): build-scripts/setup installs wine64"
    if not shutil.which("x86_64-w64-mingw32-objdump"):
        return "no MinGW-w64 binutils: build-scripts/setup installs gcc-mingw-w64-x86-64"
    for f in all_fmus():
        with zipfile.ZipFile(f) as z:
            if not any(n.startswith("binaries/win64/") for n in z.namelist()):
                return f"{f.name} carries no binaries/win64 (build-fmus said why it skipped win64)"
    return None


pytestmark = pytest.mark.skipif(win64_missing() is not None, reason=str(win64_missing()))


@pytest.fixture(scope="module")
def wine_env(tmp_path_factory):
    """PATH with `wine64` first, as fmpy's remoting client starts its server:
    `wine64 server_tcp.exe LIBRARY LOCKFILE`. The server exits as soon as it
    can open LOCKFILE, taking that for a client that died; under Wine it can
    while the client holds its (native, fcntl) lock, which Wine's share
    modes do not see, so any run longer than the server's first check was cut
    off and hung. This stand-in starts the server without the lock file; the
    client still terminates it at the end. Test harness only."""
    d = tmp_path_factory.mktemp("wine")
    w = d / "wine64"
    w.write_text('#!/bin/sh\ncase "$1" in *server_tcp.exe) exec %s "$1" "$2" ;; esac\nexec %s "$@"\n'
                 % (WINE, WINE))
    w.chmod(0o755)
    env = dict(os.environ, PATH=f"{d}{os.pathsep}{os.path.dirname(WINE)}{os.pathsep}{os.environ['PATH']}")
    env.pop("WINEDEBUG", None)
    # A new machine's Wine prefix is made on first use, which can outlast the
    # remoting client's wait for its server: made here first.
    subprocess.run([WINE, "wineboot", "--init"], env=env, capture_output=True, timeout=600)
    subprocess.run([os.path.join(os.path.dirname(WINE), "wineserver"), "-w"], env=env, capture_output=True,
                   timeout=600)
    old = os.environ.copy()
    os.environ.update(env)
    yield env
    os.environ.clear()
    os.environ.update(old)


def objdump(path):
    res = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", str(path)], capture_output=True, text=True,
                         check=True)
    return res.stdout


@pytest.mark.parametrize("fmu", all_fmus(), ids=lambda p: p.stem)
def test_every_fmu_carries_linux64_and_a_win64_dll_with_the_34_exports(fmu, tmp_path):
    with zipfile.ZipFile(fmu) as z:
        names = z.namelist()
        ident = next(n for n in names if n.startswith("binaries/linux64/")).split("/")[-1][:-3]
        assert f"binaries/win64/{ident}.dll" in names, names
        dll = tmp_path / f"{ident}.dll"
        dll.write_bytes(z.read(f"binaries/win64/{ident}.dll"))
    text = objdump(dll)
    imports = set(re.findall(r"DLL Name: (\S+)", text))
    assert imports <= SYSTEM_DLLS, f"imports beyond Windows' own DLLs: {imports - SYSTEM_DLLS}"
    exports = sorted(set(re.findall(r"\]\s+(fmi2\w+)", text)))
    assert len(exports) == FUNCTIONS, exports


def win64_only(fmu, d):
    """A copy of `fmu` with binaries/win64 alone (fmpy remotes only an FMU
    that lacks the host's platform)."""
    out = d / fmu.name
    with zipfile.ZipFile(fmu) as zi, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as zo:
        for n in zi.namelist():
            if not n.startswith("binaries/linux64/"):
                zo.writestr(n, zi.read(n))
    return out


MODELS = ["EcgDetector", "HeartMotion", "PhantomPlant", "ReferenceEstimator", "RhmpcController",
          "WhiskerSensor", "TestGain", "TestIntegrator", "TestSine"]


@pytest.mark.parametrize("model", MODELS)
def test_the_win64_binary_under_wine_gives_the_linux64_results(model, cross_check_tree, wine_env, tmp_path):
    """fmpy simulates the model on its cross-check inputs and options twice:
    natively (linux64) and through its remoting under Wine (win64)."""
    import fmpy
    from fmpy.util import read_csv, read_ref_opt_file

    d = cross_check_model(cross_check_tree, model)
    opt = read_ref_opt_file(str(d / f"{model}_ref.opt"))
    names = list(read_csv(str(d / f"{model}_ref.csv")).dtype.names[1:])
    inp = d / f"{model}_in.csv"
    kw = dict(start_time=opt["StartTime"], stop_time=opt["StopTime"], step_size=opt["StepSize"],
              output_interval=opt.get("OutputIntervalLength", opt["StepSize"]),
              input=read_csv(str(inp)) if inp.is_file() else None, output=names)
    linux = fmpy.simulate_fmu(str(d / f"{model}.fmu"), **kw)
    # The remote run in a process of its own: fmpy's remoting client, loaded
    # a second time into one process for another FMU, crashes it.
    out = tmp_path / "win64.npy"
    script = (
        "import sys, numpy as np, fmpy\n"
        "from fmpy.util import read_csv, read_ref_opt_file\n"
        f"kw = dict(start_time={kw['start_time']!r}, stop_time={kw['stop_time']!r}, step_size={kw['step_size']!r},"
        f" output_interval={kw['output_interval']!r}, output={names!r},"
        f" input=read_csv({str(inp)!r}) if {inp.is_file()!r} else None)\n"
        f"r = fmpy.simulate_fmu({str(win64_only(d / f'{model}.fmu', tmp_path))!r}, remote_platform='win64', **kw)\n"
        f"np.save({str(out)!r}, r)\n"
    )
    res = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=wine_env, timeout=300)
    assert res.returncode == 0, res.stdout[-2000:] + res.stderr[-2000:]
    windows = np.load(out)
    assert np.array_equal(linux["time"], windows["time"])
    for n in names:
        if model in LIBM:
            scale = np.ptp(linux[n]) or 1.0
            assert np.max(np.abs(linux[n] - windows[n])) <= 1e-12 * scale, n
        else:
            assert np.array_equal(linux[n], windows[n]), f"{n}: the platforms' bits differ"


def newest(pattern):
    found = sorted(WIN.glob(pattern), key=lambda p: p.stat().st_mtime)
    if not found:
        pytest.fail(f"no {WIN / pattern}: build-scripts/test builds it (build-scripts/build-win64 -p armc-tests)")
    return found[-1]


@pytest.mark.parametrize("suite", ["raw_abi", "layer_exports"])
def test_the_abuse_cases_and_panic_containment_hold_under_wine(suite, wine_env):
    """tests/rust/raw_abi.rs (NULL, freed and foreign pointers, foreign
    states, short buffers, every resource-URI form: against PhantomPlant's
    win64 DLL) and tests/rust/layer_exports.rs (the layer's state machine,
    FMU states in every state, a panic in a step contained), compiled for
    Windows and run under Wine."""
    exe = newest(f"deps/{suite}-*.exe")
    res = subprocess.run([WINE, str(exe)], capture_output=True, text=True, env=wine_env, cwd=ROOT, timeout=300)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-2000:]
    summary = re.search(r"test result: ok\. (\d+) passed; 0 failed; (\d+) ignored", res.stdout)
    assert summary and int(summary.group(1)) >= 7, res.stdout[-2000:]


def test_armc_exe_runs_the_default_loop_under_wine(wine_env, tmp_path):
    """armc.exe (the master built for Windows) runs systems/armc_loop.ssd with
    the win64 FMUs under Wine; every output agrees with the linux64 run
    within 1e-9 of its range (libm's last bits; measured 2e-13)."""
    import pandas as pd

    exe = WIN / "armc.exe"
    assert exe.is_file(), f"{exe}: build-fmus builds it"
    system = ROOT / "systems" / "armc_loop.ssd"
    res = subprocess.run([WINE, str(exe), "run", str(system), "--stop-time", "0.5", "--out", str(tmp_path / "win")],
                         capture_output=True, text=True, env=wine_env, timeout=300)
    assert res.returncode == 0, res.stderr[-2000:]
    subprocess.run([str(TARGET / "release" / "armc"), "run", str(system), "--stop-time", "0.5", "--out",
                    str(tmp_path / "linux")], check=True, capture_output=True)
    a = pd.read_csv(tmp_path / "win" / "results.csv")
    b = pd.read_csv(tmp_path / "linux" / "results.csv")
    assert list(a.columns) == list(b.columns) and len(a) == len(b) == 1001
    for c in a.columns:
        scale = np.ptp(b[c].to_numpy()) or 1.0
        assert np.max(np.abs(a[c].to_numpy() - b[c].to_numpy())) <= 1e-9 * scale, c
