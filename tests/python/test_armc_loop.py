"""A short slice of the whole ARMC loop (systems/armc_loop.ssd) through the
armc master: HeartMotion, EcgDetector, ReferenceEstimator, RhmpcController,
PhantomPlant at 2 kHz. With the exact reference (the estimator's exact mode)
the 3-D RMS of end effector minus heart stays below the dissertation's
simulated RHMPC-exact figure, 0.276 mm (Table 5.4, 10 s)."""

import subprocess

import numpy as np

from conftest import ROOT, TARGET


def test_exact_reference_loop_tracks_the_heart():
    out = ROOT / "out" / "test-armc-loop"
    rec = []
    for i, a in zip("123", "XYZ"):
        rec += ["--record", f"plant.position{i}", "--record", f"heart.heartbeat{a}", "--record", f"heart.breathing{a}"]
    res = subprocess.run([str(TARGET / "release" / "armc"), "run", str(ROOT / "systems" / "armc_loop.ssd"),
                          "--stop-time", "4", "--set", "est.mode=3", "--out", str(out)] + rec,
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    d = np.genfromtxt(out / "results.csv", delimiter=",", names=True)
    k = d["time"] >= 2.0
    e2 = sum((d[f"plantposition{i}"] - d[f"heartheartbeat{a}"] - d[f"heartbreathing{a}"])[k] ** 2
             for i, a in zip("123", "XYZ"))
    rms = np.sqrt(np.mean(e2))
    assert rms < 0.276, rms
