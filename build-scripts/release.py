#!/usr/bin/env python3
"""Stages, archives and wheels a release (build-scripts/release runs it).

    release.py --target-dir DIR --out DIR --epoch SECONDS --python PYTHON

Stages OUT/stage/armc-fmi-<version>-linux-x86_64/ from the built programs
(TARGET/release/armc, armc-experiments), the packaged FMUs (dist/fmus), the
systems (systems/*.ssd -> systems/, experiments/systems/*.ssd ->
systems/cases/, their FMU sources rewritten to the bundle's fmus/), the
README, CHANGELOG and licences (TARGET/licenses, from
build-scripts/third_party_notices.py); writes the stage's SHA256SUMS, the
reproducible tar.gz of it, the wheel (pip wheel of python/ with the stage),
and OUT/SHA256SUMS of the two.
"""

import argparse
import gzip
import hashlib
import io
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tempfile
import tomllib
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PLATFORM = "linux-x86_64"
MODELS = ("HeartMotion", "EcgDetector", "ReferenceEstimator", "RhmpcController",
          "PhantomPlant", "WhiskerSensor")


def die(msg):
    sys.exit(f"release: {msg}")


# The programs of the bundle and the wheel: the master, the experiments and
# PhantomPlant behind the device protocol (systems/armc_loop_device.ssd).
PROGRAMS = ("armc", "armc-experiments", "phantom-device")

def version():
    cargo = tomllib.loads((ROOT / "Cargo.toml").read_text())
    return cargo["workspace"]["package"]["version"]


def copy(src: Path, dst: Path, mode=0o644):
    if not src.is_file():
        die(f"{src} is missing (build-scripts/build-fmus builds it)")
    dst.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(src, dst)
    os.chmod(dst, mode)


def rewrite_sources(text: str, old: str, new: str, name: str) -> str:
    """FMU sources `old<Model>.fmu` -> `new<Model>.fmu`; every source must be
    one of the bundle's FMUs."""
    sources = re.findall(r'source="([^"]*)"', text)
    for s in sources:
        if s.startswith("udp://"):  # a device's address (doc/src/devices.md)
            continue
        if not s.startswith(old) or Path(s).name[:-4] not in MODELS:
            die(f"{name}: FMU source {s!r} is not one of {old}<Model>.fmu")
    return text.replace(f'source="{old}', f'source="{new}')


def glibc_floor(files):
    """The newest GLIBC_2.N symbol version the ELF files import: the wheel's
    manylinux_2_N tag."""
    newest = (2, 17)
    for f in files:
        out = subprocess.run(["objdump", "-T", str(f)], check=True, capture_output=True,
                             text=True).stdout
        for m in re.finditer(r"GLIBC_2\.(\d+)", out):
            newest = max(newest, (2, int(m.group(1))))
    return f"{newest[0]}.{newest[1]}"


def stage(target: Path, out: Path, ver: str) -> Path:
    name = f"armc-fmi-{ver}-{PLATFORM}"
    st = out / "stage" / name
    if st.exists():
        shutil.rmtree(st)
    st.mkdir(parents=True)
    for prog in PROGRAMS:
        copy(target / "release" / prog, st / "bin" / prog, 0o755)
    for m in MODELS:
        fmu = ROOT / "dist" / "fmus" / f"{m}.fmu"
        copy(fmu, st / "fmus" / f"{m}.fmu")
        with zipfile.ZipFile(fmu) as z:
            names = z.namelist()
        lic = [n for n in names if n.startswith("documentation/licenses/")]
        if "documentation/licenses/THIRD-PARTY-NOTICES.md" not in lic:
            die(f"{fmu} carries no documentation/licenses/THIRD-PARTY-NOTICES.md: rebuild it")
    (st / "systems").mkdir()
    for ssd in sorted((ROOT / "systems").glob("*.ssd")):
        text = rewrite_sources(ssd.read_text(), "../dist/fmus/", "../fmus/", ssd.name)
        (st / "systems" / ssd.name).write_text(text)
    cases = st / "systems" / "cases"
    cases.mkdir()
    for ssd in sorted((ROOT / "experiments" / "systems").glob("*.ssd")):
        text = rewrite_sources(ssd.read_text(), "../../dist/fmus/", "../../fmus/", ssd.name)
        (cases / ssd.name).write_text(text)
    for f in ("README.md", "CHANGELOG.md", "LICENSE-MIT", "LICENSE-APACHE"):
        copy(ROOT / f, st / f)
    copy(target / "licenses" / "armc.md", st / "THIRD-PARTY-NOTICES.md")
    copy(target / "licenses" / "RUST-STANDARD-LIBRARY.html", st / "RUST-STANDARD-LIBRARY.html")
    (st / "VERSION").write_text(ver + "\n")
    with tempfile.TemporaryDirectory() as d:
        elves = [st / "bin" / p for p in PROGRAMS]
        for m in MODELS:
            with zipfile.ZipFile(st / "fmus" / f"{m}.fmu") as z:
                so = f"binaries/linux64/{m}.so"
                (Path(d) / f"{m}.so").write_bytes(z.read(so))
                elves.append(Path(d) / f"{m}.so")
        glibc = glibc_floor(elves)
    files = sorted(p.relative_to(st).as_posix() for p in st.rglob("*") if p.is_file())
    sums = "".join(f"{hashlib.sha256((st / f).read_bytes()).hexdigest()}  {f}\n" for f in files)
    (st / "SHA256SUMS").write_text(sums)
    return st, glibc


def tar_gz(st: Path, dest: Path, epoch: int):
    """A tar.gz that depends only on the files' bytes and modes: sorted
    entries, every mtime the commit's, owner root, gzip without name or time."""
    raw = io.BytesIO()
    with tarfile.open(fileobj=raw, mode="w", format=tarfile.PAX_FORMAT) as tar:
        paths = [st] + sorted(st.rglob("*"), key=lambda p: p.relative_to(st).as_posix())
        for p in paths:
            info = tar.gettarinfo(str(p), arcname=(Path(st.name) / p.relative_to(st)).as_posix())
            info.mtime = epoch
            info.uid = info.gid = 0
            info.uname = info.gname = ""
            if p.is_dir():
                info.mode = 0o755
                tar.addfile(info)
            else:
                info.mode = 0o755 if os.access(p, os.X_OK) else 0o644
                with open(p, "rb") as f:
                    tar.addfile(info, f)
    with open(dest, "wb") as f, gzip.GzipFile(filename="", mode="wb", fileobj=f, mtime=0,
                                              compresslevel=9) as gz:
        gz.write(raw.getvalue())


def wheel(st: Path, glibc: str, out: Path, epoch: int, python: str) -> Path:
    with tempfile.TemporaryDirectory() as d:
        env = {**os.environ, "ARMC_RELEASE_STAGE": str(st), "SOURCE_DATE_EPOCH": str(epoch),
               "ARMC_MANYLINUX_GLIBC": glibc,
               "PIP_NO_INDEX": "1", "PIP_DISABLE_PIP_VERSION_CHECK": "1"}
        subprocess.run([python, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                        "--no-index", "-q", "-w", d, str(ROOT / "python")], check=True, env=env)
        built = list(Path(d).glob("*.whl"))
        if len(built) != 1:
            die(f"pip wheel wrote {built}")
        for old in out.glob("armc_fmi-*.whl"):
            old.unlink()
        dest = out / built[0].name
        shutil.move(built[0], dest)
    # pip leaves a build directory in the source tree.
    for junk in (ROOT / "python" / "build", *(ROOT / "python").glob("*.egg-info")):
        shutil.rmtree(junk, ignore_errors=True)
    return dest


def main():
    a = argparse.ArgumentParser()
    a.add_argument("--target-dir", type=Path, required=True)
    a.add_argument("--out", type=Path, required=True)
    a.add_argument("--epoch", type=int, required=True)
    a.add_argument("--python", required=True)
    o = a.parse_args()
    ver = version()
    o.out = o.out.resolve()
    o.out.mkdir(parents=True, exist_ok=True)
    st, glibc = stage(o.target_dir, o.out, ver)
    bundle = o.out / f"{st.name}.tar.gz"
    for old in o.out.glob("armc-fmi-*.tar.gz"):
        old.unlink()
    tar_gz(st, bundle, o.epoch)
    whl = wheel(st, glibc, o.out, o.epoch, o.python)
    sums = "".join(f"{hashlib.sha256(p.read_bytes()).hexdigest()}  {p.name}\n"
                   for p in (bundle, whl))
    (o.out / "SHA256SUMS").write_text(sums)
    for p in (bundle, whl):
        print(f"{p}  {p.stat().st_size / 1e6:.1f} MB")


if __name__ == "__main__":
    main()
