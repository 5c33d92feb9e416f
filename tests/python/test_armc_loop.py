"""A short slice of the whole ARMC loop (systems/armc_loop.ssd) through the
armc master: HeartMotion, EcgDetector, ReferenceEstimator, RhmpcController,
PhantomPlant at 2 kHz. With the exact reference (the estimator's exact mode)
the 3-D RMS of end effector minus heart stays below the dissertation's
simulated RHMPC-exact figure, 0.276 mm (Table 5.4, 10 s)."""

import subprocess

import numpy as np

from conftest import ROOT, TARGET


def loop_rms(name, settings):
    """3-D RMS (mm) of end effector minus heart over 2-4 s of a 4 s run."""
    out = ROOT / "out" / name
    rec = []
    for i, a in zip("123", "XYZ"):
        rec += ["--record", f"plant.position{i}", "--record", f"heart.heartbeat{a}", "--record", f"heart.breathing{a}"]
    sets = sum((["--set", s] for s in settings), [])
    res = subprocess.run([str(TARGET / "release" / "armc"), "run", str(ROOT / "systems" / "armc_loop.ssd"),
                          "--stop-time", "4", "--out", str(out)] + sets + rec,
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    d = np.genfromtxt(out / "results.csv", delimiter=",", names=True)
    k = d["time"] >= 2.0
    e2 = sum((d[f"plantposition{i}"] - d[f"heartheartbeat{a}"] - d[f"heartbreathing{a}"])[k] ** 2
             for i, a in zip("123", "XYZ"))
    return np.sqrt(np.mean(e2))


def test_exact_reference_loop_tracks_the_heart():
    rms = loop_rms("test-armc-loop", ["est.mode=3"])
    assert rms < 0.276, rms


def test_rigid_body_plant_needs_the_compensation_of_5_1():
    """PhantomPlant in rigid_body mode (gravity, 10 N.mm Coulomb friction):
    with the controller's rigid-body compensation (C q' + N with friction,
    eq. 5.1) the exact-reference loop stays under Table 5.4's 0.276 mm as on
    the linear plant; without it, the counterweight and the friction at
    every reversal more than double the error."""
    rigid = ["est.mode=3", "plant.model=rigid_body"]
    compensated = loop_rms("test-armc-loop-rigid", rigid + ["ctrl.rigidBodyCompensation=true"])
    bare = loop_rms("test-armc-loop-rigid-bare", rigid)
    assert compensated < 0.276, compensated
    assert bare > 2 * compensated, (bare, compensated)
