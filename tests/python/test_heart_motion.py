"""HeartMotion through the master (armc run) against Bebek (2008) section 2.2,
its statistics recomputed here with numpy and scipy (independently of the Rust
heart-stats), and the replay of MIT-BIH record 119 against the record decoded
here from its format-212 bytes."""

import subprocess

import numpy as np
import pytest
from scipy import signal

from conftest import DATA, ROOT, TARGET, read_212
AXES = "XYZ"


def armc(args, out):
    subprocess.run([str(TARGET / "release" / "armc"), "run", *map(str, args), "--out", str(out)],
                   check=True, capture_output=True)
    with open(out / "results.csv") as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(out / "results.csv", delimiter=",", skiprows=1)
    return {h: data[:, i] for i, h in enumerate(header)}


def record(names):
    return [a for n in names for a in ("--record", f"heart.{n}")]


def rms_peak(v):
    d = np.linalg.norm(v - v.mean(axis=0), axis=1)
    return np.sqrt(np.mean(d ** 2)), d.max()


def test_sixty_seconds_reproduce_section_2_2(tmp_path):
    cols = [f"{k}{a}" for k in ("position", "breathing", "heartbeat") for a in AXES] + ["lastRTime"]
    r = armc([ROOT / "systems" / "heart_motion.ssd", *record(cols)], tmp_path)
    fs = 1.0 / (r["time"][1] - r["time"][0])
    assert abs(fs - 257.0) < 1e-6
    pos = np.column_stack([r[f"heart.position{a}"] for a in AXES])
    br = np.column_stack([r[f"heart.breathing{a}"] for a in AXES])
    hb = np.column_stack([r[f"heart.heartbeat{a}"] for a in AXES])
    rms, peak = rms_peak(pos)
    r_times = np.unique(r["heart.lastRTime"][r["heart.lastRTime"] >= 0])
    hr = 60.0 * (len(r_times) - 1) / (r_times[-1] - r_times[0])
    f, p = signal.periodogram(pos, fs=fs, axis=0)
    p = p.sum(axis=1)

    def peak_in(lo, hi):
        m = (f >= lo) & (f <= hi)
        return f[m][np.argmax(p[m])]

    # Above 26 Hz: a zero-phase 8th-order Butterworth low-pass (scipy), not the
    # FFT mask of the Rust side.
    sos = signal.butter(8, 26.0, fs=fs, output="sos")
    low = signal.sosfiltfilt(sos, pos, axis=0)
    residual = np.sqrt(np.mean(np.sum((pos - low) ** 2, axis=1)))
    measured = {
        "mean heart rate (bpm)": (hr, 120.0),
        "peak displacement (mm)": (peak, 12.1),
        "RMS (mm)": (rms, 5.1),
        "breathing RMS (mm)": (rms_peak(br)[0], 2.86),
        "heartbeat RMS (mm)": (rms_peak(hb)[0], 4.18),
        "breathing peak (Hz)": (peak_in(0.1, 1.0), 0.37),
        "heartbeat peak (Hz)": (peak_in(1.5, 2.5), 2.0),
        "harmonic peak (Hz)": (peak_in(3.5, 4.5), 4.0),
        "above 26 Hz (mm)": (residual, 0.273),
    }
    for name, (m, target) in measured.items():
        assert abs(m / target - 1.0) <= 0.10, f"{name}: {m} against {target}"
    # The Rust table says the same (exit code 0: every row within 10 %).
    out = subprocess.run([str(TARGET / "release" / "heart-stats"), str(tmp_path / "results.csv")],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr


def test_mitdb_119_replay_gives_the_record_and_its_beats(tmp_path):
    hea = DATA / "mitdb-ds1" / "119.hea"
    if not hea.is_file():
        pytest.skip(f"no test data at {DATA} (set ARMC_DATA_DIR)")
    r = armc([ROOT / "systems" / "heart_motion.ssd", "--set", f"heart.replayFile={hea}", "--set", "heart.ecgChannel=MLII",
              "--step", repr(1 / 360), "--stop-time", "20",
              *record(["ecg", "lastRTime", "ectopic", "heartbeatZ", "beatIndex"])], tmp_path)
    n = len(r["time"])
    assert n == 7201
    # The header: gain 200 adu/mV, baseline 1024.
    expected = (read_212(hea.with_suffix(".dat"), n)[:, 0] - 1024) / 200.0
    np.testing.assert_array_equal(r["heart.ecg"], expected)
    # Record 119 is ventricular bigeminy in stretches: R peaks alternate short
    # and long intervals, and PVCs are flagged.
    r_times = np.unique(r["heart.lastRTime"][r["heart.lastRTime"] >= 0])
    assert len(r_times) > 15
    assert r["heart.ectopic"].max() == 1.0
    # Motion follows the beats: each beat moves the heart, a PVC less.
    hb = r["heart.heartbeatZ"]
    excursions, flags = [], []
    for t0, t1 in zip(r_times[:-1], r_times[1:]):
        m = (r["time"] >= t0) & (r["time"] < t1)
        excursions.append(np.ptp(hb[(r["time"] >= t0 + 0.175) & (r["time"] < t1 + 0.175)]))
        flags.append(r["heart.ectopic"][m][0])
    excursions, flags = np.array(excursions), np.array(flags)
    if flags.any() and (~flags.astype(bool)).any():
        assert excursions[flags == 1].mean() < excursions[flags == 0].mean()


def test_playback_rate_and_causal_extrapolation_under_fmpy():
    """fmpy's simulate_fmu on the FMU alone. At playbackRate 0.5 the motion at
    simulated time 2t is the motion at t in real time, and the ground-truth R
    times are in simulated time (twice as late). Extrapolation (interpolation
    3) between samples j and j + 1 continues the line through samples j - 1
    and j (the samples are read with hold at the data rate)."""
    from fmpy import simulate_fmu

    from conftest import fmu_path

    fmu = str(fmu_path("HeartMotion"))
    out = ["positionX", "positionY", "positionZ", "lastRTime"]
    hold = {"interpolation": 0, "outlierRate": 0.0}
    fs = 2055.5 / 8
    real = simulate_fmu(fmu, stop_time=4.0, step_size=1.0 / fs, output_interval=1.0 / fs, output=out,
                        start_values=hold)
    slow = simulate_fmu(fmu, stop_time=8.0, step_size=2.0 / fs, output_interval=2.0 / fs, output=out,
                        start_values={**hold, "playbackRate": 0.5})
    assert len(real) == len(slow) > 1000
    for c in out[:3]:
        np.testing.assert_allclose(slow[c], real[c], rtol=0, atol=1e-12)
    np.testing.assert_allclose(slow["lastRTime"][slow["lastRTime"] >= 0],
                               2 * real["lastRTime"][real["lastRTime"] >= 0], rtol=1e-12)
    # Extrapolation at a quarter of the way between samples, against the
    # line through the two samples before.
    ext = simulate_fmu(fmu, stop_time=4.0, step_size=0.25 / fs, output_interval=0.25 / fs, output=out[:3],
                       start_values={"interpolation": 3, "outlierRate": 0.0})
    x = real["positionX"]
    j = np.arange(2, len(x) - 1)
    np.testing.assert_allclose(ext["positionX"][4 * j + 1], x[j] + 0.25 * (x[j] - x[j - 1]), atol=1e-9)


def test_the_measured_preview_is_the_future_of_the_measured_position():
    """fmpy on the FMU alone, 2 kHz: with previewMeasured the preview j steps
    ahead is the measured position (noise and the outliers included) j steps
    later, as the thesis's exact reference was the future of its measured
    data; without it, the noise-free breathing + heartbeat j steps later.
    The two differ by the measurement noise (noiseStd 0.17 mm per sample)."""
    from fmpy import simulate_fmu

    from conftest import fmu_path

    fmu = str(fmu_path("HeartMotion"))
    h = 0.0005
    common = {"previewLength": 40, "previewStep": h, "outlierRate": 2.0}
    cols = ["positionY", "breathingY", "heartbeatY", "previewY1", "previewY40"]
    measured = simulate_fmu(fmu, stop_time=3.0, step_size=h, output_interval=h, output=cols,
                            start_values={**common, "previewMeasured": True})
    truth = simulate_fmu(fmu, stop_time=3.0, step_size=h, output_interval=h, output=cols,
                         start_values=common)
    y = measured["positionY"]
    for j in (1, 40):
        np.testing.assert_allclose(measured[f"previewY{j}"][:-j], y[j:], rtol=0, atol=1e-12)
        clean = truth["breathingY"] + truth["heartbeatY"]
        np.testing.assert_allclose(truth[f"previewY{j}"][:-j], clean[j:], rtol=0, atol=1e-12)
    noise = measured["previewY1"] - truth["previewY1"]
    # Noise of 0.17 mm per raw sample, cubic-interpolated (which smooths it),
    # and about six 5 mm outliers in 3 s at outlierRate 2.
    assert 0.08 < np.median(np.abs(noise)) / 0.6745 < 0.25, np.median(np.abs(noise))
    assert np.abs(noise).max() > 3.0, np.abs(noise).max()
