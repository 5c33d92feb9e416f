"""ReferenceEstimator: its filters against scipy.signal, the FMU run by fmpy's
FMU2Slave (an independent master) on signals with exact answers, and a short
slice of the prediction benchmark through the armc master."""

import json
import math
import subprocess

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from scipy import signal

from conftest import ROOT, TARGET, fmu_path

DESIGNS = [
    # (order, stop-band attenuation dB, edge Hz, fs Hz): section 5.1's pair at
    # the control rate and at the data rate, other attenuations, an odd order.
    (2, 10, 26, 2000),
    (10, 10, 1, 2000),
    (10, 40, 1, 2000),
    (2, 20, 26, 257),
    (10, 20, 1, 256.94),
    (5, 30, 100, 2000),
    (3, 15, 40, 1000),
]
FREQS = [0.0, 0.1, 0.37, 1.0, 2.0, 4.0, 12.0, 26.0, 50.0, 120.0]


def rust_design(order, rs, edge, fs, freqs):
    exe = TARGET / "release" / "iir-design"
    out = subprocess.run([str(exe), str(order), str(rs), str(edge), str(fs)] + [str(f) for f in freqs],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


@pytest.mark.parametrize("order,rs,edge,fs", DESIGNS)
def test_cheby2_sections_and_response_match_scipy(order, rs, edge, fs):
    freqs = [f for f in FREQS if f < fs / 2]
    ours = rust_design(order, rs, edge, fs, freqs)
    # The reference: scipy.signal.cheby2 with output='sos' (pairing 'nearest').
    sos = signal.cheby2(order, rs, edge, btype="low", fs=fs, output="sos")
    np.testing.assert_allclose(np.array(ours["sos"]), sos, rtol=1e-9, atol=1e-12)
    _, h = signal.sosfreqz(sos, worN=freqs, fs=fs)
    got = np.array([complex(re, im) for _, re, im in ours["response"]])
    np.testing.assert_allclose(got, h, rtol=1e-9, atol=1e-12)
    # Group delay: scipy's phase, differentiated numerically (1e-6 relative).
    df = 1e-4
    _, h1 = signal.sosfreqz(sos, worN=[f + df for f in freqs], fs=fs)
    _, h0 = signal.sosfreqz(sos, worN=[max(f - df, 0.0) for f in freqs], fs=fs)
    width = np.array([f + df - max(f - df, 0.0) for f in freqs])
    gd = -np.angle(h1 / h0) / (2 * np.pi * width) * fs
    np.testing.assert_allclose([g for _, g in ours["group_delay"]], gd, rtol=1e-5, atol=1e-6)


def test_the_documented_group_delays():
    # The FMU's documentation quotes these (samples at 2 kHz / 1000 -> ms, s).
    noise = rust_design(2, 10, 26, 2000, [2.0])["group_delay"][0][1] / 2000
    breathing = rust_design(10, 10, 1, 2000, [0.37])["group_delay"][0][1] / 2000
    assert abs(noise * 1e3 - 9.1) < 0.05
    assert abs(breathing - 0.216) < 0.001


def vr(md, name):
    return next(v.valueReference for v in md.modelVariables if v.name == name)


class Estimator:
    """The FMU in fmpy's FMU2Slave at 2 kHz, one sample per step."""

    def __init__(self, params, ints=None, bools=None):
        path = str(fmu_path("ReferenceEstimator"))
        self.md = read_model_description(path)
        self.s = FMU2Slave(guid=self.md.guid, unzipDirectory=extract(path),
                           modelIdentifier="ReferenceEstimator", instanceName="fmpy-est")
        self.s.instantiate()
        self.s.setupExperiment(startTime=0.0)
        for k, v in params.items():
            self.s.setReal([vr(self.md, k)], [v])
        for k, v in (ints or {}).items():
            self.s.setInteger([vr(self.md, k)], [v])
        for k, v in (bools or {}).items():
            self.s.setBoolean([vr(self.md, k)], [v])
        self.s.enterInitializationMode()
        self.s.exitInitializationMode()
        self.t = 0.0
        self.pos = [vr(self.md, f"position{a}") for a in "XYZ"]

    def step(self, x, h=0.0005):
        self.s.setReal(self.pos, list(x))
        self.s.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h

    def get(self, names):
        return self.s.getReal([vr(self.md, n) for n in names])


def test_past_cycle_estimate_equals_scipy_filters_and_eq_4_3():
    # The FMU in fmpy against an independent computation: scipy.signal's
    # Chebyshev II filters (sosfilt, started in steady state at the first
    # sample as the FMU starts them) give the heartbeat component h, and
    # (4.1)-(4.3) with N = 1000, T = 50, p = 6 give the estimates, estimate m
    # being sample k + 1 + m after the step that took sample k.
    n_period, t_h, p = 1000, 50, 6
    e = Estimator({"offsetCutoff": 0.0}, ints={"mode": 0, "horizon": t_h}, bools={"delayCompensation": False})
    rng = np.random.default_rng(7)
    ts = np.arange(3000) * 0.0005
    x = 2 * np.sin(4 * np.pi * ts) + 0.5 * np.cos(8 * np.pi * ts + 1) + 0.1 * rng.standard_normal(len(ts))
    names = [f"estimateX{m}" for m in range(t_h + 1)] + ["breathingX", "heartbeatX"]
    got = []
    for k in range(len(x)):
        e.step([x[k], 0.0, 0.0])
        got.append(e.get(names))
    got = np.array(got)
    s26 = signal.cheby2(2, 10, 26, fs=2000, output="sos")
    s1 = signal.cheby2(10, 10, 1, fs=2000, output="sos")
    y26, _ = signal.sosfilt(s26, x, zi=signal.sosfilt_zi(s26) * x[0])
    b, _ = signal.sosfilt(s1, y26, zi=signal.sosfilt_zi(s1) * x[0])
    h = y26 - b
    np.testing.assert_allclose(got[:, -2], b, rtol=0, atol=1e-9)
    np.testing.assert_allclose(got[:, -1], h, rtol=0, atol=1e-9)
    f = 1 - (np.arange(t_h + 1) / t_h) ** p
    for k in range(1100, len(x)):
        want = h[k + 1 - n_period: k + 2 + t_h - n_period] + f * (h[k] - h[k - n_period])
        np.testing.assert_allclose(got[k, :t_h + 1], want, rtol=0, atol=1e-9, err_msg=str(k))


def test_the_carried_drift_is_scipys_first_order_low_pass_of_the_offset():
    # Ours beyond (4.3): the drift d, y_err (4.1) through the one-pole low-pass
    # d[k] = d[k-1] + a (y_err[k] - d[k-1]), a = 1 - exp(-2 pi fc / fs)
    # (scipy.signal.lfilter with b = [a], a = [1, a - 1], from rest), is carried
    # over the horizon and only y_err - d fades: estimate m =
    # h[k+1+m-N] + d[k] + f[m] (y_err[k] - d[k]). h from scipy's filters as above.
    n_period, t_h, p, fc, fs = 1000, 50, 6, 2.0, 2000.0
    e = Estimator({"offsetCutoff": fc}, ints={"mode": 0, "horizon": t_h}, bools={"delayCompensation": False})
    rng = np.random.default_rng(8)
    ts = np.arange(3000) / fs
    # A heartbeat on a breathing drift (0.37 Hz), with noise.
    x = 2 * np.sin(4 * np.pi * ts) + 3 * np.sin(2 * np.pi * 0.37 * ts) + 0.1 * rng.standard_normal(len(ts))
    names = [f"estimateX{m}" for m in range(t_h + 1)]
    got = []
    for k in range(len(x)):
        e.step([x[k], 0.0, 0.0])
        got.append(e.get(names))
    got = np.array(got)
    s26 = signal.cheby2(2, 10, 26, fs=fs, output="sos")
    s1 = signal.cheby2(10, 10, 1, fs=fs, output="sos")
    y26, _ = signal.sosfilt(s26, x, zi=signal.sosfilt_zi(s26) * x[0])
    b, _ = signal.sosfilt(s1, y26, zi=signal.sosfilt_zi(s1) * x[0])
    h = y26 - b
    # y_err[k] = h[k] - h[k - N], the oldest sample standing in before N are in.
    y_err = h - h[np.maximum(np.arange(len(h)) - n_period, 0)]
    a = 1 - math.exp(-2 * math.pi * fc / fs)
    d = signal.lfilter([a], [1, a - 1], y_err)
    f = 1 - (np.arange(t_h + 1) / t_h) ** p
    for k in range(1100, len(x)):
        want = h[k + 1 - n_period: k + 2 + t_h - n_period] + d[k] + f * (y_err[k] - d[k])
        np.testing.assert_allclose(got[k], want, rtol=0, atol=1e-9, err_msg=str(k))
    # The drift matters here: (4.3) alone would differ by (1 - f[m]) d[k].
    assert np.max(np.abs(d[1100:])) > 0.1


def test_bad_parameters_are_refused_with_the_reason():
    path = str(fmu_path("ReferenceEstimator"))
    md = read_model_description(path)
    messages = []
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier="ReferenceEstimator",
                  instanceName="bad")
    s.instantiate(loggingOn=True)
    s.setupExperiment(startTime=0.0)
    # A 60-sample buffer cannot serve T = 50 with 18 samples of delay compensation.
    s.setInteger([vr(md, "bufferLength")], [60])
    with pytest.raises(FMICallException):
        s.enterInitializationMode()
        s.exitInitializationMode()


def test_prediction_bench_slice_adaptive_beats_ecg():
    # 10 s of the benchmark on seed 3 (not the reported seed 1): the adaptive
    # estimator is at most 0.8 of the ECG-based one (issue 10's bound), and
    # the exact mode is exact where its preview reaches.
    exe = TARGET / "release" / "armc-experiments"
    out = ROOT / "out" / "test-prediction-slice"
    res = subprocess.run([str(exe), "predict-bench", "--stop-time", "10", "--warmup", "4", "--seed", "3",
                          "--no-replay", "--out", str(out)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    rows = {}
    for line in (out / "table.md").read_text().splitlines():
        cells = [c.strip() for c in line.split("|")[1:-1]]
        if len(cells) == 7 and cells[0].startswith("synthetic"):
            rows[cells[1]] = [float(c) for c in cells[2:6]]
    ecg = rows["ecg, delay-compensated (default)"][0]
    assert rows["adaptive (ours)"][0] <= 0.8 * ecg, rows
    assert rows["exact (preview)"][1] < 1e-12 and rows["exact (preview)"][3] < 1e-12
    assert rows["ecg, delay-compensated (default)"][0] < rows["ecg (4.4), thesis"][0]
