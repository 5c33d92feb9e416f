"""The PEP 517 backend of the armc-fmi wheel (python/pyproject.toml).

It packages what build-scripts/release already built and staged, the
release bundle's tree named by ARMC_RELEASE_STAGE (bin/, fmus/, systems/,
the README, the licences, VERSION), with the Python packages armc_fmi and
armc_dask from this directory. It needs no other package and no network.

The wheel is reproducible: entries sorted, every timestamp
SOURCE_DATE_EPOCH (the commit's time; 1980-01-01 without it), fixed
permissions. Its tag is py3-none-manylinux_2_<N>_x86_64, where glibc 2.N is
the newest symbol version the staged binaries import (ARMC_MANYLINUX_GLIBC,
which build-scripts/release reads with objdump).
"""

import base64
import csv
import hashlib
import io
import os
import re
import time
import tomllib
import zipfile
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent  # python/

__all__ = ["build_wheel", "build_sdist", "get_requires_for_build_wheel",
           "get_requires_for_build_sdist", "prepare_metadata_for_build_wheel"]


def get_requires_for_build_wheel(config_settings=None):
    """Nothing: the backend uses the standard library only."""
    return []


def get_requires_for_build_sdist(config_settings=None):
    """Nothing (there is no sdist; see build_sdist)."""
    return []


def build_sdist(sdist_directory, config_settings=None):
    """There is no source distribution: the FMUs and programs are Rust,
    built by the repository's build-scripts (build-scripts/release)."""
    raise RuntimeError("armc-fmi has no sdist: build the wheel with build-scripts/release "
                       "from a checkout of the repository (it needs Rust)")


def _stage() -> Path:
    s = os.environ.get("ARMC_RELEASE_STAGE")
    if not s:
        raise RuntimeError("ARMC_RELEASE_STAGE is not set: build the wheel with "
                           "build-scripts/release, which stages the bundle and sets it")
    stage = Path(s).resolve()
    for need in ("VERSION", "bin/armc", "bin/armc-experiments", "bin/phantom-device", "fmus",
                 "systems/armc_loop.ssd"):
        if not (stage / need).exists():
            raise RuntimeError(f"ARMC_RELEASE_STAGE={stage}: no {need} (not a release stage)")
    return stage


def _epoch():
    t = int(os.environ.get("SOURCE_DATE_EPOCH", "315532800"))
    return time.gmtime(max(t, 315532800))[:6]


class _Wheel:
    def __init__(self, path, date_time):
        self.zip = zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED, compresslevel=9)
        self.date_time = date_time
        self.records = []

    def add(self, name, data: bytes, executable=False):
        info = zipfile.ZipInfo(name, self.date_time)
        info.compress_type = zipfile.ZIP_DEFLATED
        info.external_attr = (0o100755 if executable else 0o100644) << 16
        info.create_system = 3
        self.zip.writestr(info, data, compresslevel=9)
        digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
        self.records.append((name, f"sha256={digest}", str(len(data))))

    def close(self, record_name):
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        for r in self.records:
            w.writerow(r)
        w.writerow((record_name, "", ""))
        info = zipfile.ZipInfo(record_name, self.date_time)
        info.compress_type = zipfile.ZIP_DEFLATED
        info.external_attr = 0o100644 << 16
        info.create_system = 3
        self.zip.writestr(info, buf.getvalue().encode(), compresslevel=9)
        self.zip.close()


def _files(root: Path):
    return sorted((p for p in root.rglob("*") if p.is_file() and "__pycache__" not in p.parts),
                  key=lambda p: p.relative_to(root).as_posix())


def _metadata(project, version, readme):
    lines = [
        "Metadata-Version: 2.4",
        f"Name: {project['name']}",
        f"Version: {version}",
        f"Summary: {project['description']}",
        f"License-Expression: {project['license']}",
        "License-File: LICENSE-MIT",
        "License-File: LICENSE-APACHE",
        "License-File: THIRD-PARTY-NOTICES.md",
        f"Requires-Python: {project['requires-python']}",
        f"Keywords: {','.join(project.get('keywords', []))}",
    ]
    lines += [f"Classifier: {c}" for c in project.get("classifiers", [])]
    lines += [f"Requires-Dist: {d}" for d in project.get("dependencies", [])]
    for extra, deps in project.get("optional-dependencies", {}).items():
        lines.append(f"Provides-Extra: {extra}")
        lines += [f"Requires-Dist: {d}; extra == \"{extra}\"" for d in deps]
    lines.append("Description-Content-Type: text/markdown")
    return ("\n".join(lines) + "\n\n" + readme).encode()


class _Build:
    """What the wheel is: its stage, project table, version and tag."""

    def __init__(self):
        self.stage = _stage()
        self.project = tomllib.loads((HERE / "pyproject.toml").read_text())["project"]
        self.version = (self.stage / "VERSION").read_text().strip()
        if not re.fullmatch(r"\d+\.\d+\.\d+([.-]?\w+)?", self.version):
            raise RuntimeError(f"{self.stage / 'VERSION'}: {self.version!r} is not a version")
        glibc = os.environ.get("ARMC_MANYLINUX_GLIBC", "")
        if not re.fullmatch(r"2\.\d+", glibc):
            raise RuntimeError(f"ARMC_MANYLINUX_GLIBC={glibc!r}: set it to the newest glibc the "
                               "binaries need, 2.N (build-scripts/release reads it with objdump)")
        major, minor = glibc.split(".")
        self.dist = self.project["name"].replace("-", "_")
        self.tag = f"py3-none-manylinux_{major}_{minor}_x86_64"
        self.name = f"{self.dist}-{self.version}-{self.tag}.whl"
        self.info = f"{self.dist}-{self.version}.dist-info"

    def dist_info(self):
        """The .dist-info files but RECORD: {path in the wheel: bytes}."""
        p, info = self.project, self.info
        scripts = "".join(f"{k} = {v}\n" for k, v in p["scripts"].items())
        files = {
            f"{info}/METADATA": _metadata(p, self.version, (self.stage / "README.md").read_text()),
            f"{info}/WHEEL": (f"Wheel-Version: 1.0\nGenerator: armc_wheel {self.version}\n"
                              f"Root-Is-Purelib: false\nTag: {self.tag}\n").encode(),
            f"{info}/entry_points.txt": f"[console_scripts]\n{scripts}".encode(),
        }
        for lic in ("LICENSE-MIT", "LICENSE-APACHE", "THIRD-PARTY-NOTICES.md"):
            files[f"{info}/licenses/{lic}"] = (self.stage / lic).read_bytes()
        return files


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    """Writes the .dist-info directory alone (pip asks for it first)."""
    b = _Build()
    for rel, data in b.dist_info().items():
        path = Path(metadata_directory) / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)
    return b.info


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    """Writes the wheel into `wheel_directory`; returns its file name."""
    b = _Build()
    wheel = _Wheel(Path(wheel_directory) / b.name, _epoch())
    for package in ("armc_fmi", "armc_dask"):
        for f in _files(HERE / package):
            rel = f.relative_to(HERE).as_posix()
            data = f.read_bytes()
            if rel == "armc_fmi/_version.py":
                data = (f'"""The version (the workspace\'s, written by the wheel\'s backend)."""\n\n'
                        f'__version__ = "{b.version}"\n').encode()
            wheel.add(rel, data)
    for f in _files(b.stage):
        rel = f.relative_to(b.stage).as_posix()
        if rel != "VERSION":
            wheel.add(f"armc_fmi/data/{rel}", f.read_bytes(), executable=rel.startswith("bin/"))
    for rel, data in b.dist_info().items():
        wheel.add(rel, data)
    wheel.close(f"{b.info}/RECORD")
    return b.name
