"""PhantomPlant run by fmpy against scipy's zero-order-hold discretisation of
the dissertation's transfer functions (Bebek 2008, Appendix B, B.1-B.3).

scipy's reference is the state-space route: tf2ss, then cont2discrete('zoh')
(the matrix exponential of the augmented matrix), then the recursion
x[k+1] = Ad x[k] + Bd u. Its transfer-function route (cont2discrete on (num,
den), then dstep) differs from it by about 1e-7 on these badly conditioned
coefficients; the tolerance below, 1e-7 of the response's peak, is that size.
"""

import numpy as np
import pytest
from scipy import signal

import fmpy

from conftest import fmu_path

H = 5e-4  # the default internal step, the dissertation's 0.5 ms sampling time

# (B.1), (B.2), (B.3): numerator and denominator, descending powers of s.
G = [
    ([983.6, 3.037e4, 1.154e8, 1.502e9, 2.402e12], [1, 214, 3.544e5, 1.036e7, 9.179e9, 0, 0]),
    ([2146, 2.611e5, 3.777e8, 9.557e9, 9.735e12], [1, 263.7, 6.486e5, 1.841e7, 2.344e10, 0, 0]),
    ([4874, 2.265e6, 2.862e9, 1.455e11, 9.968e13], [1, 465.8, 2.136e6, 5.575e7, 9.542e10, 0, 0]),
]


def scipy_zoh_step(num, den, n, amplitude):
    """y[k], k = 0..n-1, for a held step of `amplitude` applied at k = 0."""
    A, B, C, D = signal.tf2ss(num, den)
    Ad, Bd, Cd, _, _ = signal.cont2discrete((A, B, C, D), H, method="zoh")
    x = np.zeros((A.shape[0], 1))
    y = np.empty(n)
    for k in range(n):
        y[k] = (Cd @ x).item()
        x = Ad @ x + Bd * amplitude
    return y


def simulate(start_values, stop_time=0.5, output_interval=H, outputs=None):
    return fmpy.simulate_fmu(
        str(fmu_path("PhantomPlant")), fmi_type="CoSimulation", stop_time=stop_time,
        output_interval=output_interval, start_values=start_values, output=outputs,
    )


@pytest.mark.parametrize("axis", [1, 2, 3])
def test_step_response_matches_scipy_zoh(axis):
    amplitude = 2.0
    r = simulate({f"torque{axis}": amplitude}, outputs=[f"position{axis}", f"velocity{axis}"])
    num, den = G[axis - 1]
    n = len(r)
    y = scipy_zoh_step(num, den, n, amplitude)
    # velocity = s G(s)
    v = scipy_zoh_step(np.polymul(num, [1, 0]), den, n, amplitude)
    assert np.max(np.abs(r[f"position{axis}"] - y)) <= 1e-7 * np.max(np.abs(y))
    assert np.max(np.abs(r[f"velocity{axis}"] - v)) <= 1e-7 * np.max(np.abs(v))


@pytest.mark.filterwarnings("ignore::scipy.signal.BadCoefficients")
def test_scipy_routes_disagree_by_about_the_tolerance():
    """Documents where 1e-7 comes from: scipy's tf route against its ss route."""
    num, den = G[0]
    n = 1001
    y_ss = scipy_zoh_step(num, den, n, 1.0)
    dnum, dden, _ = signal.cont2discrete((num, den), H, method="zoh")
    _, (y_tf,) = signal.dstep((dnum, dden, H), n=n)
    rel = np.max(np.abs(y_tf.ravel() - y_ss)) / np.max(np.abs(y_ss))
    assert 1e-10 < rel < 1e-6


def test_coarser_communication_steps_give_the_same_samples():
    fine = simulate({"torque1": 1.0, "torque3": -1.0}, output_interval=H)
    coarse = simulate({"torque1": 1.0, "torque3": -1.0}, output_interval=10 * H)
    idx = np.arange(0, len(fine), 10)
    for name in ["position1", "velocity1", "position3"]:
        np.testing.assert_allclose(coarse[name], fine[name][idx], rtol=1e-12, atol=0)


def test_initial_position_is_a_rest_position():
    r = simulate({"initialPosition2": 5.0})
    assert np.all(r["position2"] == 5.0)
    assert np.all(np.abs(r["velocity2"]) < 1e-12)


def test_a_step_size_that_is_not_a_multiple_is_refused():
    with pytest.raises(Exception, match="fmi2DoStep|Error|3"):
        simulate({}, output_interval=7e-4)
