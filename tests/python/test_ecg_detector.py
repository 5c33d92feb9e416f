"""EcgDetector run by fmpy's FMU2Slave (an independent master) on MIT-BIH
record 119, decoded here from its format-212 bytes, against the record's
reference annotations (119.atr, read here from the MIT annotation format) and
against `armc-experiments ecg-bench`'s detections of the same record."""

import shutil
import subprocess

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from conftest import DATA, ROOT, TARGET, fmu_path, read_212

# MIT annotation codes that are beats (N L R a V F J A S E j / Q e n f r B ?).
BEAT_CODES = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 34, 35, 38, 41, 25, 30}


def read_atr(path):
    """(sample, code) of each annotation of an MIT-format annotation file."""
    b = np.fromfile(path, dtype="<u2")
    out, t, i = [], 0, 0
    while i < len(b):
        code, interval = int(b[i]) >> 10, int(b[i]) & 0x3FF
        i += 1
        if code == 0 and interval == 0:
            break
        if code == 59:  # SKIP: a 32-bit interval follows, high word first
            t += (int(b[i]) << 16) | int(b[i + 1])
            i += 2
        elif code == 63:  # AUX: `interval` bytes, padded to a word
            i += (interval + 1) // 2
        elif code in (60, 61, 62):  # NUM, SUB, CHN
            pass
        else:
            t += interval
            out.append((t, code))
    return out


def vr(md, name):
    return next(v.valueReference for v in md.modelVariables if v.name == name)


def run_fmpy(x, fs, x2=None):
    """The FMU on samples x at rate fs, one sample per step: (peak, decision)
    samples; with x2, the second lead too (leads = 2)."""
    path = str(fmu_path("EcgDetector"))
    md = read_model_description(path)
    d = extract(path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="fmpy-ecg")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.setReal([vr(md, "sampleRate")], [fs])
    if x2 is not None:
        s.setInteger([vr(md, "leads")], [2])
    s.enterInitializationMode()
    s.exitInitializationMode()
    ecg, count = vr(md, "ecg"), vr(md, "qrsCount")
    times = [vr(md, "rPeakTime"), vr(md, "rDecisionTime")]
    found, last = [], 0
    h = 1.0 / fs
    ecg2 = vr(md, "ecg2")
    for n, v in enumerate(x):
        s.setReal([ecg], [float(v)])
        if x2 is not None:
            s.setReal([ecg2], [float(x2[n])])
        s.doStep(currentCommunicationPoint=n * h, communicationStepSize=h)
        c = s.getInteger([count])[0]
        if c != last:
            assert c == last + 1
            peak, decided = s.getReal(times)
            found.append((round(peak * fs), round(decided * fs)))
            last = c
    s.terminate()
    s.freeInstance()
    shutil.rmtree(d, ignore_errors=True)
    return found


def test_mitdb_119_through_fmpy(tmp_path):
    hea = DATA / "mitdb-ds1" / "119.hea"
    if not hea.is_file():
        pytest.skip(f"no test data at {DATA} (set ARMC_DATA_DIR)")
    fs, seconds = 360.0, 120
    n = int(seconds * fs)
    x = (read_212(hea.with_suffix(".dat"), n)[:, 0] - 1024) / 200.0
    found = run_fmpy(x, fs)

    # Against the reference beats of the first 2 minutes (the last 0.4 s,
    # the declared latency, may be undecided): each beat found within 150 ms
    # (54 samples), nothing else.
    beats = np.array([t for t, c in read_atr(hea.with_suffix(".atr")) if c in BEAT_CODES])
    beats = beats[beats < n - 0.4 * fs]
    peaks = np.array([p for p, _ in found])
    nearest = np.min(np.abs(peaks[:, None] - beats[None, :]), axis=0)
    assert (nearest <= 54).all(), f"missed beats at {beats[nearest > 54]}"
    assert len(peaks[peaks < n - 0.4 * fs]) == len(beats)
    assert all(0 <= d - p <= 0.4 * fs for p, d in found)

    # The Rust master's bench gives the same decisions for these 2 minutes.
    out = tmp_path / "bench"
    subprocess.run([str(TARGET / "release" / "armc-experiments"), "ecg-bench", "--db", str(hea.parent),
                    "--records", "119", "--out", str(out),
                    "--system", str(ROOT / "systems" / "ecg_bench.ssd")],
                   check=True, capture_output=True)
    bench = [tuple(map(int, line.split())) for line in (out / "119.txt").read_text().splitlines()]
    assert [b for b in bench if b[1] < n] == found


def test_a_lost_first_lead_is_covered_by_the_second():
    """119's first lead lost (flat from 20 s to the end of the first minute),
    its second lead (channel 1) connected to ecg2 with leads = 2: against the
    record's reference beats of that stretch (119.atr), one lead finds none of
    them, two find at least 95 % within 150 ms."""
    hea = DATA / "mitdb-ds1" / "119.hea"
    if not hea.is_file():
        pytest.skip(f"no test data at {DATA} (set ARMC_DATA_DIR)")
    fs, n = 360.0, 60 * 360
    raw = (read_212(hea.with_suffix(".dat"), n) - 1024) / 200.0
    x, x2 = raw[:, 0].copy(), raw[:, 1]
    lost = (int(20 * fs), n)
    x[lost[0]:] = 0.0
    beats = np.array([t for t, c in read_atr(hea.with_suffix(".atr")) if c in BEAT_CODES])
    beats = beats[(beats >= lost[0] + 2 * fs) & (beats < n - 0.4 * fs)]

    def found_share(found):
        peaks = np.array([p for p, _ in found])
        return np.mean(np.min(np.abs(peaks[:, None] - beats[None, :]), axis=0) <= 54)

    one = [f for f in run_fmpy(x, fs) if f[0] >= lost[0] + 2 * fs]
    assert one == [], one[:5]
    assert found_share(run_fmpy(x, fs, x2)) >= 0.95


def test_a_sample_rate_out_of_range_is_refused_with_a_reason(capsys):
    """sampleRate has max 2000 and min 250 in the model description: 100 Hz
    is refused with fmi2Error, and the log names the variable, its value
    reference and the value."""
    path = str(fmu_path("EcgDetector"))
    md = read_model_description(path)
    d = extract(path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="fmpy-bad-rate")
    # fmpy's default logger prints each message (status, category, text).
    s.instantiate(loggingOn=True)
    s.setupExperiment(startTime=0.0)
    rate = vr(md, "sampleRate")
    with pytest.raises(FMICallException):
        s.setReal([rate], [100.0])
    printed = capsys.readouterr().out
    errors = [line for line in printed.splitlines() if "ERROR" in line]
    assert any("sampleRate" in m and "100" in m and f"vr {rate}," in m for m in errors), printed
    # Nothing was lost: the instance still takes a valid rate and runs.
    s.setReal([rate], [500.0])
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.002)
    s.terminate()
    s.freeInstance()
    shutil.rmtree(d, ignore_errors=True)
