"""WhiskerSensor (Bebek 2008, chapter 6) run by fmpy, and HeartMotion ->
WhiskerSensor with the tool held still run by the armc master.

Expected numbers: a still tip is reported within one resolution step (6.3's
ideal resolutions, about 10 um) plus the noise; beyond the range (12 mm peak
to peak for design 1) the flag rises and the reading stays at the edge; the
transducer's reading is the normal displacement to its 5.7 um resolution."""

import subprocess

import numpy as np
import pytest

import fmpy

from conftest import ROOT, TARGET, fmu_path


def simulate(start_values, stop_time=0.05):
    return fmpy.simulate_fmu(str(fmu_path("WhiskerSensor")), fmi_type="CoSimulation",
                             stop_time=stop_time, output_interval=5e-4, start_values=start_values)


@pytest.mark.parametrize("design, p", [(1, (2.0, -3.0, 4.0)), (2, (0.8, -0.6, 2.0))])
def test_a_still_tip_is_reported_where_it_is(design, p):
    r = simulate({"design": design, "heartPositionX": p[0], "heartPositionY": p[1],
                  "heartPositionZ": p[2], "noise": False})
    for a, x in zip("XYZ", p):
        assert np.all(np.abs(r[f"position{a}"] - x) < 0.011), (a, r[f"position{a}"][-1])
    assert not np.any(r["outOfRange"])
    # The transducer reads d_z on its 5.7 / 4.5 um grid.
    res = 5.7e-3 if design == 1 else 4.5e-3
    k = r["transducerZ"] / res
    assert np.max(np.abs(k - np.round(k))) < 1e-9
    # Variances positive, covariance symmetric-consistent: xx zz >= xz^2.
    assert np.all(r["covarianceXX"] > 0) and np.all(r["covarianceZZ"] > 0)
    assert np.all(r["covarianceXX"] * r["covarianceZZ"] >= r["covarianceXZ"] ** 2)


def test_beyond_the_range_the_reading_saturates_and_the_flag_rises():
    r = simulate({"heartPositionX": 9.0, "toolPositionY": 8.0, "noise": False})
    assert np.all(r["outOfRange"])
    assert r["positionX"][-1] == pytest.approx(6.0, abs=0.02)
    assert r["positionY"][-1] == pytest.approx(-6.0, abs=0.02)


def test_an_unknown_design_is_refused():
    with pytest.raises(Exception):
        simulate({"design": 3})


def test_heart_motion_touched_by_a_still_whisker_runs_in_the_master():
    out = ROOT / "out" / "test-heart-whisker"
    res = subprocess.run([str(TARGET / "release" / "armc"), "run", str(ROOT / "systems" / "heart_whisker.ssd"),
                          "--stop-time", "2", "--set", "whisker.resonanceFrequency=1000",
                          "--set", "whisker.dampingRatio=0.7", "--out", str(out)],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    d = np.genfromtxt(out / "results.csv", delimiter=",", names=True)
    # After the start (the sensor rests where the heart was at initialisation).
    ok = (d["whiskeroutOfRange"] == 0) & (d["time"] > 0.1)
    assert ok.mean() > 0.85
    # Without the resonance the error is the co-simulation's one-step hold
    # (the heart moves up to ~0.1 mm in 0.5 ms) plus about 10 um of resolution.
    for a in "XYZ":
        err = (d[f"whiskerposition{a}"] - d[f"heartposition{a}"])[ok]
        assert np.sqrt(np.mean(err ** 2)) < 0.1, a
