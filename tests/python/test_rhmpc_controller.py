"""RhmpcController's model reduction (issue 11, item 1) against scipy: the
Gramians and Hankel singular values of each PHANToM axis's stable part,
computed by scipy.linalg from the realisation the Rust code built, and that
realisation's split checked against (B.1)-(B.3) with scipy.signal.freqs."""

import json
import subprocess

import numpy as np
import pytest
from scipy import linalg, signal

from conftest import TARGET


@pytest.fixture(scope="module")
def axes():
    out = subprocess.run([str(TARGET / "release" / "model-reduction")], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def response(m, w):
    a, b, c = np.array(m["A"]), np.array(m["B"]), np.array(m["C"])
    return np.array([c @ np.linalg.solve(1j * x * np.eye(len(b)) - a, b) + m["D"] for x in w])


def test_gramians_and_hankel_singular_values_match_scipy(axes):
    for ax in axes:
        st = ax["stable"]
        a, b, c = np.array(st["A"]), np.array(st["B"])[:, None], np.array(st["C"])[None, :]
        # A P + P Aᵀ + B Bᵀ = 0 and Aᵀ Q + Q A + Cᵀ C = 0 (scipy solves A X + X Aᴴ = Q).
        p = linalg.solve_continuous_lyapunov(a, -b @ b.T)
        q = linalg.solve_continuous_lyapunov(a.T, -c.T @ c)
        np.testing.assert_allclose(np.array(ax["P"]), p, rtol=1e-8, atol=1e-8 * np.abs(p).max())
        np.testing.assert_allclose(np.array(ax["Q"]), q, rtol=1e-8, atol=1e-8 * np.abs(q).max())
        # Hankel singular values: the singular values of Loᵀ Lc (square-root factors).
        hsv = linalg.svdvals(linalg.cholesky(q, lower=True).T @ linalg.cholesky(p, lower=True))
        np.testing.assert_allclose(ax["hankel"], np.sort(hsv)[::-1], rtol=1e-8)


def test_split_reproduces_appendix_b(axes):
    w = 2 * np.pi * np.logspace(-1, 3, 200)
    for ax in axes:
        num, den = ax["num"][::-1], ax["den"][::-1]
        _, g = signal.freqs(num, den, worN=w)
        rigid = ax["c0"] / (1j * w) ** 2 + ax["c1"] / (1j * w)
        np.testing.assert_allclose(rigid + response(ax["stable"], w), g, rtol=1e-9)
        # The reduced axis: within twice the discarded Hankel singular values of it.
        err = np.abs(response(ax["reduced"], w) - g)
        assert err.max() <= ax["bound"] * (1 + 1e-9), (ax["axis"], err.max(), ax["bound"])
