"""The version: the workspace's, `[workspace.package] version` in Cargo.toml
(one version for the crates, the FMUs and the wheel). In the repository it is
read from there; the wheel's backend writes this file with the version."""

import re
from pathlib import Path


def _workspace_version() -> str:
    cargo = Path(__file__).resolve().parents[2] / "Cargo.toml"
    m = re.search(r'\[workspace\.package\][^\[]*?^version = "([^"]+)"', cargo.read_text(), re.M)
    if not m:
        raise RuntimeError(f"{cargo}: no [workspace.package] version")
    return m.group(1)


__version__ = _workspace_version()
