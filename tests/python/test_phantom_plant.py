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

from conftest import fmu_path, initialised_slave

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


def run_steps(steps, torque, start=None, outputs=("position1", "position2", "position3")):
    """Drives the FMU through fmpy's FMU2Slave with the given communication
    steps (as any master may send them); the outputs after each step."""
    with initialised_slave(fmu_path("PhantomPlant"), "steps", start) as (fmu, _, vr):
        t, out = 0.0, []
        tv = [vr[f"torque{i}"] for i in (1, 2, 3)]
        ov = [vr[n] for n in outputs]
        for k, h in enumerate(steps):
            fmu.setReal(tv, list(torque(k)))
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
            out.append(fmu.getReal(ov))
        fmu.terminate()
    return np.array(out)


def scipy_exact(steps, torque):
    """The exact response to torques held over the given steps: tf2ss, then
    cont2discrete('zoh') for each step's own length (scipy's matrix
    exponential of the augmented matrix), x <- Ad x + Bd u."""
    y = np.empty((len(steps), 3))
    for axis, (num, den) in enumerate(G):
        A, B, C, D = signal.tf2ss(num, den)
        x = np.zeros((A.shape[0], 1))
        cache = {}
        for k, h in enumerate(steps):
            if h not in cache:
                cache[h] = signal.cont2discrete((A, B, C, D), h, method="zoh")[:2]
            Ad, Bd = cache[h]
            x = Ad @ x + Bd * torque(k)[axis]
            y[k, axis] = (C @ x).item()
    return y


def odd_steps():
    """0.3 ms and 1 ms steps, a varying step, and the last step of an
    accumulated clock (OMSimulator's 1.6e-13 s, and 1e-13 s)."""
    steps = [3e-4] * 300 + [1e-3] * 100 + [1e-4 + 7e-5 * (k % 7) for k in range(300)]
    return steps + [1.6e-13, 2.3e-4, 1e-13]


def torque_pattern(k):
    return (5.0 * np.sin(0.37 * k), 3.0 * np.cos(0.21 * k), 2.0 * np.sin(0.05 * k + 1.0))


def test_any_step_size_matches_scipy_exact_solution():
    steps = odd_steps()
    got = run_steps(steps, torque_pattern)
    want = scipy_exact(steps, torque_pattern)
    for axis in range(3):
        peak = np.max(np.abs(want[:, axis]))
        # 1e-7 of the peak: scipy's own routes disagree by that much (above).
        assert np.max(np.abs(got[:, axis] - want[:, axis])) <= 1e-7 * peak


def test_a_whole_run_with_an_accumulated_clock_ends_cleanly():
    """As OMSimulator runs it: 0.5 ms steps to 2 s on an accumulated clock,
    the last step whatever remains."""
    steps, t = [], 0.0
    while 2.0 - t > 1e-15:
        h = min(5e-4, 2.0 - t)
        steps.append(h)
        t += h
    y = run_steps(steps, lambda k: (1.0, 0.0, 0.0), outputs=("position1",))
    assert np.all(np.isfinite(y))


def test_an_unknown_model_is_refused():
    with pytest.raises(Exception):
        simulate({"model": "flexible"}, stop_time=0.01)


# NOTES §5 (Cavusoglu et al.'s published PHANToM 1.5 parameters), written out
# again here, independently of the Rust code.
L1, L2, L3, L5, L6 = 0.215, 0.170, 0.0325, -0.0368, 0.0527
MA, MC, MBE, MDF = 0.0202, 0.0249, 0.2359, 0.1906
IBE_XX, IC_XX, IA_XX, IDF_XX = 11.09e-4, 0.959e-4, 0.4864e-4, 7.11e-4
GRAV = 9.81
RIGID = {"model": "rigid_body", "coulombFriction1": 0.0, "coulombFriction2": 0.0,
         "coulombFriction3": 0.0}


@pytest.mark.parametrize("payload", [0.0, 0.010])
def test_rigid_body_falls_as_the_published_model_predicts(payload):
    """From rest in the zero configuration gravity moves the tip along y by
    l1 (-N2/M22) t^2 / 2 (M23 = N3 = dN2/dq2 = 0 there: the next term is
    O(t^4), below 1e-4 at 20 ms). The counterweight lifts the bare arm; 10 g
    at the tip outweighs it."""
    t = 0.02
    r = simulate({**RIGID, "payloadMass": payload}, stop_time=t, outputs=["position2"])
    n2 = GRAV * (2 * L1 * MA + 2 * L5 * MBE + L1 * MC) / 2 + payload * GRAV * L1
    m22 = (4 * (IBE_XX + IC_XX + L1**2 * MA) + L1**2 * MC) / 4 + payload * L1**2
    want = 1e3 * L1 * (-n2 / m22) * t**2 / 2
    assert r["time"][-1] == pytest.approx(t)
    assert r["position2"][-1] == pytest.approx(want, rel=1e-4)
    assert (want > 0) == (payload == 0.0)


@pytest.mark.parametrize("axis", [1, 2, 3])
def test_rigid_body_small_signal_is_the_identified_double_integrator(axis):
    """Without gravity, a small torque moves the tip as (b0/a2) u t^2/2, the
    rigid-body term of (B.i) (torqueUnit identified). 1e-3: the kinematics'
    second-order terms at 1 mm (|q| < 5e-3 rad)."""
    num, den = G[axis - 1]
    gain = num[-1] / den[-3]
    t = 0.2
    u = 2.0 / (gain * t * t)
    r = simulate({**RIGID, "gravity": 0.0, f"torque{axis}": u}, stop_time=t,
                 outputs=[f"position{axis}"])
    assert r[f"position{axis}"][-1] == pytest.approx(gain * u * t * t / 2, rel=1e-3)


def test_encoder_quantisation_and_torque_saturation():
    # One count of joint 1: 2 pi / (4096 * 13.3) rad, times l1 at the tip (mm).
    count = 1e3 * L1 * 2 * np.pi / (4096 * 13.3)
    r = simulate({"torque1": 3.0, "encoderQuantization": True}, stop_time=0.1,
                 outputs=["position1"])
    k = r["position1"] / count
    assert np.max(np.abs(k - np.round(k))) < 1e-6 and np.max(k) > 10
    # Saturated at 1700 N.mm, 5000 N.mm does what 1700 does.
    a = simulate({"torque1": 5000.0, "torqueSaturation": True}, stop_time=0.05,
                 outputs=["position1"])
    b = simulate({"torque1": 1700.0}, stop_time=0.05, outputs=["position1"])
    np.testing.assert_array_equal(a["position1"], b["position1"])
