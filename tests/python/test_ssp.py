"""Every system description we write validates against the SSP 1.0 schema,
checked by pyssp-standard (an independent implementation of the standard)."""

import pathlib

import pytest
from pyssp_standard.ssd import SSD

from conftest import ROOT

SYSTEMS = sorted((ROOT / "tests" / "systems").glob("*.ssd")) + sorted((ROOT / "systems").glob("**/*.ssd")) \
    + sorted((ROOT / "experiments" / "systems").glob("*.ssd"))


@pytest.mark.parametrize("path", SYSTEMS, ids=lambda p: p.name)
def test_ssd_validates_against_the_ssp_schema(path):
    with SSD(str(path)) as ssd:
        ssd.__check_compliance__()


def test_the_validation_can_fail(tmp_path):
    """A document with its elements out of schema order is refused."""
    text = (ROOT / "tests" / "systems" / "feedback.ssd").read_text()
    start, end = text.index("    <ssd:Connections>"), text.index("    </ssd:Connections>\n") + len("    </ssd:Connections>\n")
    connections = text[start:end]
    broken = text[:start] + text[end:]
    broken = broken.replace("    <ssd:Elements>\n", connections + "    <ssd:Elements>\n", 1)
    bad = tmp_path / "bad.ssd"
    bad.write_text(broken)
    with pytest.raises(Exception):
        with SSD(str(bad)) as ssd:
            ssd.__check_compliance__()
