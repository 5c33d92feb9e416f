"""The release (issue 34): build-scripts/release's bundle and wheel, used as a
user would, away from the repository and from Rust.

The expected numbers come from the repository's own run: the bundle's and
the wheel's `armc` running their own copies of systems/armc_loop.ssd must
give, bit for bit, the results.csv that target/release/armc gives on the
repository's system (the same FMU bytes, the same master). fmpy
(independent of our Rust) simulates each installed FMU.
"""

import csv
import hashlib
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tarfile
import tomllib
import zipfile

import pytest

from conftest import ROOT, TARGET

MODELS = ("HeartMotion", "EcgDetector", "ReferenceEstimator", "RhmpcController",
          "PhantomPlant", "WhiskerSensor")
VERSION = tomllib.loads((ROOT / "Cargo.toml").read_text())["workspace"]["package"]["version"]
BUNDLE = f"armc-fmi-{VERSION}-linux-x86_64"
# The default loop, 1 s: long enough that every component has run its
# cycle (2000 steps of 0.5 ms; the ECG detector's first decisions).
STOP = "1"


def sha256(path):
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()


def release_into(out):
    env = {**os.environ, "ARMC_RELEASE_SKIP_BUILD": "1", "ARMC_RELEASE_OUT": str(out)}
    subprocess.run(["bash", str(ROOT / "build-scripts" / "release")], cwd=ROOT, env=env,
                   check=True, capture_output=True, text=True)
    return out


@pytest.fixture(scope="module")
def release(tmp_path_factory):
    """build-scripts/release (packaging what build-fmus built) into a
    temporary directory."""
    return release_into(tmp_path_factory.mktemp("release"))


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The repository's armc on the repository's default loop: results.csv."""
    out = tmp_path_factory.mktemp("reference")
    subprocess.run([str(TARGET / "release" / "armc"), "run", str(ROOT / "systems" / "armc_loop.ssd"),
                    "--stop-time", STOP, "--out", str(out)], check=True, capture_output=True)
    return out / "results.csv"


def bare_env(tmp):
    """An environment with nothing of Rust's: PATH holds one empty directory
    (no cargo, no rustc), HOME is empty, no CARGO_* or RUSTUP_* variables."""
    empty = tmp / "empty-bin"
    empty.mkdir(exist_ok=True)
    home = tmp / "home"
    home.mkdir(exist_ok=True)
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("CARGO", "RUSTUP", "RUST", "ARMC_", "VIRTUAL_ENV", "PYTHON"))}
    env.update(PATH=str(empty), HOME=str(home))
    assert shutil.which("cargo", path=env["PATH"]) is None
    return env


def test_release_is_reproducible(release, tmp_path):
    """Two releases of the same commit are byte-identical (bundle and wheel)."""
    again = release_into(tmp_path / "again")
    names = sorted(p.name for p in release.iterdir() if p.is_file())
    assert names == sorted(p.name for p in again.iterdir() if p.is_file())
    assert f"{BUNDLE}.tar.gz" in names and "SHA256SUMS" in names
    assert any(n.endswith(".whl") for n in names)
    for n in names:
        assert sha256(release / n) == sha256(again / n), n
    for line in (release / "SHA256SUMS").read_text().splitlines():
        digest, name = line.split("  ")
        assert sha256(release / name) == digest, name


def unpack(release, into):
    with tarfile.open(release / f"{BUNDLE}.tar.gz") as t:
        t.extractall(into, filter="data")
    return into / BUNDLE


def test_bundle_holds_what_a_user_needs(release, tmp_path):
    b = unpack(release, tmp_path)
    for f in ("README.md", "CHANGELOG.md", "LICENSE-MIT", "LICENSE-APACHE",
              "THIRD-PARTY-NOTICES.md", "SHA256SUMS", "bin/armc", "bin/armc-experiments", "bin/phantom-device",
              "systems/armc_loop.ssd", "systems/cases/rhmpc-ecg-period-4-4.ssd"):
        assert (b / f).is_file(), f
    assert os.access(b / "bin" / "armc", os.X_OK)
    # SHA256SUMS covers every other file, and each digest holds.
    listed = {}
    for line in (b / "SHA256SUMS").read_text().splitlines():
        digest, name = line.split("  ")
        listed[name] = digest
    files = {p.relative_to(b).as_posix() for p in b.rglob("*") if p.is_file()} - {"SHA256SUMS"}
    assert set(listed) == files
    for name, digest in listed.items():
        assert sha256(b / name) == digest, name
    # Every FMU: both binary platforms the build made, and its licences.
    for m in MODELS:
        with zipfile.ZipFile(b / "fmus" / f"{m}.fmu") as z:
            names = set(z.namelist())
            assert f"binaries/linux64/{m}.so" in names
            repo = zipfile.ZipFile(ROOT / "dist" / "fmus" / f"{m}.fmu")
            for platform in ("linux64", "win64"):
                assert any(n.startswith(f"binaries/{platform}/") for n in repo.namelist()) == \
                    any(n.startswith(f"binaries/{platform}/") for n in names)
            for lic in ("LICENSE-MIT", "LICENSE-APACHE", "THIRD-PARTY-NOTICES.md",
                        "RUST-STANDARD-LIBRARY.html"):
                assert f"documentation/licenses/{lic}" in names, (m, lic)
            assert f'version="{VERSION}"' in z.read("modelDescription.xml").decode()
    # Every system's FMU sources resolve inside the bundle (a device's is its
    # address: the loop against bin/phantom-device).
    for ssd in [*(b / "systems").glob("*.ssd"), *(b / "systems" / "cases").glob("*.ssd")]:
        for src in re.findall(r'source="([^"]*)"', ssd.read_text()):
            if src.startswith("udp://"):
                assert ssd.name == "armc_loop_device.ssd" and os.access(b / "bin" / "phantom-device", os.X_OK)
                continue
            target = (ssd.parent / src).resolve()
            assert target.is_file() and b.resolve() in target.parents, (ssd.name, src)


def test_third_party_notices_name_what_each_fmu_links(release, tmp_path):
    """The notice lists the crates.io packages Cargo.lock links into the FMU,
    with their licence texts: nalgebra (Apache-2.0) in RhmpcController, and
    the Rust standard library in every one."""
    b = unpack(release, tmp_path)
    with zipfile.ZipFile(b / "fmus" / "RhmpcController.fmu") as z:
        notice = z.read("documentation/licenses/THIRD-PARTY-NOTICES.md").decode()
    lock = (ROOT / "Cargo.lock").read_text()
    nalgebra = re.search(r'name = "nalgebra"\nversion = "([^"]+)"', lock).group(1)
    assert f"| nalgebra | {nalgebra} | Apache-2.0 |" in notice
    assert "Apache License" in notice and "Rust standard library" in notice
    # Procedural macros run in the compiler and are not linked in.
    assert "| syn |" not in notice and "| nalgebra-macros |" not in notice


def run_loop(armc, system, out, env, cwd):
    r = subprocess.run([str(armc), "run", str(system), "--stop-time", STOP, "--out", str(out)],
                       env=env, cwd=cwd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out


def test_bundle_runs_the_default_loop_without_rust(release, reference, tmp_path):
    """Unpacked in an empty directory, with no cargo on the PATH, the bundle's
    armc runs its own systems/armc_loop.ssd: the repository's results, bit for
    bit. armc-experiments finds the bundle's systems by itself."""
    work = tmp_path / "user"
    work.mkdir()
    b = unpack(release, work)
    env = bare_env(tmp_path)
    out = run_loop(b / "bin" / "armc", "systems/armc_loop.ssd", work / "loop", env, b)
    assert (out / "results.csv").read_bytes() == reference.read_bytes()
    summary = json.loads((out / "summary.json").read_text())
    for c in summary["components"]:
        # Relative to the working directory, the bundle.
        assert (b / c["fmu"]).resolve().parent == (b / "fmus").resolve(), c
    # The default experiment's case, 1 s after a 0.5 s warm-up, from the
    # bundle's systems (not the repository's: the bundle is all it has).
    r = subprocess.run([str(b / "bin" / "armc-experiments"), "closed-loop", "--quick",
                        "--warmup", "0.5", "--only", "RHMPC, ECG period (4.4)",
                        "--out", str(work / "exp")],
                       env=env, cwd=work, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "RHMPC, ECG period (4.4)" in (work / "exp" / "tables.md").read_text()
    case = json.loads((work / "exp" / "case-00" / "summary.json").read_text())
    for c in case["components"]:
        assert pathlib.Path(c["fmu"]).resolve().parent == (b / "fmus").resolve(), c


def test_versions_and_revision(release, reference):
    """One version everywhere; armc --version names the source revision;
    summary.json records both and each FMU's GUID and version."""
    rev = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout.strip()
    v = subprocess.run([str(TARGET / "release" / "armc"), "--version"], check=True,
                       capture_output=True, text=True).stdout.strip()
    m = re.fullmatch(r"armc (\S+) \(source (\S+)\)", v)
    assert m, v
    assert m.group(1) == VERSION
    assert m.group(2) in (rev, f"{rev}-modified")
    summary = json.loads((reference.parent / "summary.json").read_text())
    assert summary["armc_version"] == VERSION and summary["source_revision"] == m.group(2)
    for c in summary["components"]:
        md = zipfile.ZipFile(c["fmu"]).read("modelDescription.xml").decode()
        guid = re.search(r'guid="([^"]+)"', md).group(1)
        assert c["guid"] == guid and c["version"] == VERSION, c
    wheel = next(release.glob("*.whl"))
    assert wheel.name.startswith(f"armc_fmi-{VERSION}-py3-none-manylinux_2_")


@pytest.fixture(scope="module")
def venv(release, tmp_path_factory):
    """A fresh venv outside the repository with the wheel and fmpy (pinned as
    in tests/python/requirements.txt) installed."""
    d = tmp_path_factory.mktemp("venv")
    subprocess.run([sys.executable, "-m", "venv", str(d / "venv")], check=True)
    py = d / "venv" / "bin" / "python"
    wheel = next(release.glob("*.whl"))
    subprocess.run([str(py), "-m", "pip", "install", "-q", "--disable-pip-version-check",
                    "-c", str(ROOT / "tests" / "python" / "requirements.txt"),
                    str(wheel), "FMPy"], check=True, cwd=d)
    return py


def test_wheel_installs_fmus_systems_and_armc(venv, reference, tmp_path):
    """From the fresh venv, in a directory away from the repository: fmpy
    simulates each installed FMU; the installed armc runs the default loop
    (the repository's results, bit for bit); python -m armc_fmi runs a
    closed-loop case."""
    env = bare_env(tmp_path)
    env["PATH"] = f"{venv.parent}:{env['PATH']}"
    script = f"""
import armc_fmi, fmpy, json, pathlib
assert pathlib.Path(armc_fmi.__file__).is_relative_to({str(venv.parent.parent)!r}), armc_fmi.__file__
assert armc_fmi.__version__ == {VERSION!r}
out = {{}}
for m in armc_fmi.MODELS:
    md = fmpy.read_model_description(str(armc_fmi.fmu_path(m)))
    stop = min(float(md.defaultExperiment.stopTime), 0.5)
    r = fmpy.simulate_fmu(str(armc_fmi.fmu_path(m)), fmi_type="CoSimulation", stop_time=stop)
    out[m] = [float(r["time"][-1]), stop, len(r.dtype.names)]
print(json.dumps({{"fmus": out, "systems": sorted(armc_fmi.systems()),
                  "loop": str(armc_fmi.systems()["armc_loop"])}}))
import armc_dask.sweep
"""
    r = subprocess.run([str(venv), "-c", script], env=env, cwd=tmp_path, capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout.strip().splitlines()[-1])
    for m in MODELS:
        t_end, stop, columns = got["fmus"][m]
        assert abs(t_end - stop) < 1e-9 and columns > 1, (m, got["fmus"][m])
    assert "armc_loop" in got["systems"]
    armc = shutil.which("armc", path=env["PATH"])
    assert armc and pathlib.Path(armc).parent == venv.parent
    out = run_loop(armc, got["loop"], tmp_path / "loop", env, tmp_path)
    assert (out / "results.csv").read_bytes() == reference.read_bytes()
    r = subprocess.run([str(venv), "-m", "armc_fmi", "run", "rhmpc-ecg-period-4-4",
                        "--stop-time", STOP, "--out", str(tmp_path / "case")],
                       env=env, cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "case" / "results.csv") as f:
        rows = list(csv.reader(f))
    assert float(rows[-1][0]) == pytest.approx(float(STOP))
    r = subprocess.run([str(venv), "-m", "armc_fmi", "run", "no-such-case"], env=env,
                       cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode != 0 and "no case or system 'no-such-case'" in r.stderr


def test_set_version_sets_the_one_version(tmp_path):
    """build-scripts/set-version on a copy: the workspace version, each model
    description's fmiModelDescription version (not the XML declaration's nor
    fmiVersion) and Cargo.lock; a non-semantic version is refused and
    changes nothing."""
    (tmp_path / "build-scripts").mkdir()
    shutil.copy(ROOT / "build-scripts" / "set-version", tmp_path / "build-scripts")
    for d in ("modeldescriptions", "tests/modeldescriptions"):
        shutil.copytree(ROOT / d, tmp_path / d)
    (tmp_path / "Cargo.toml").write_text(
        '[workspace]\nresolver = "3"\nmembers = ["a"]\n\n[workspace.package]\n'
        f'version = "{VERSION}"\nedition = "2024"\n')
    (tmp_path / "a" / "src").mkdir(parents=True)
    (tmp_path / "a" / "Cargo.toml").write_text(
        '[package]\nname = "a"\nversion.workspace = true\nedition.workspace = true\n')
    (tmp_path / "a" / "src" / "lib.rs").write_text("")
    run = lambda v: subprocess.run(["bash", "build-scripts/set-version", v], cwd=tmp_path,
                                   capture_output=True, text=True)
    r = run("9.8.7-rc.1")
    assert r.returncode == 0, r.stderr
    assert 'version = "9.8.7-rc.1"' in (tmp_path / "Cargo.toml").read_text()
    assert 'name = "a"\nversion = "9.8.7-rc.1"' in (tmp_path / "Cargo.lock").read_text()
    xmls = [*(tmp_path / "modeldescriptions").glob("*.xml"),
            *(tmp_path / "tests" / "modeldescriptions").glob("*.xml")]
    # The six FMUs' and the test FMUs' (TestGain, TestIntegrator, TestSine, WallClock).
    assert len(xmls) == 10
    for xml in xmls:
        text = xml.read_text()
        assert text.startswith('<?xml version="1.0"') and 'fmiVersion="2.0"' in text
        tag = re.search(r"<fmiModelDescription\b[^>]*>", text).group(0)
        assert ' version="9.8.7-rc.1"' in tag, xml.name
        original = (ROOT / xml.relative_to(tmp_path)).read_text()
        assert text == original.replace(f' version="{VERSION}"', ' version="9.8.7-rc.1"', 1)
    r = run("1.x")
    assert r.returncode != 0 and "not a semantic version" in r.stderr
    assert 'version = "9.8.7-rc.1"' in (tmp_path / "Cargo.toml").read_text()
