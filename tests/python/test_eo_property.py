"""Property test: the C energy-optimal planner against the independent reference.

Expected values: python/ffcore/reference.py in its extended-precision mode (numpy long
double, local basis; agrees with a 40-digit mpmath truth to ~1e-16, see
tests/python/test_reference.py and docs/reference.md), so the reference's own error is
negligible and the comparison measures the C code's. Tolerance: the issue's 1e-10 relative,
on J, on Lambda~0 (relative to max|Lambda~0|, since components can be ~0), on sampled thrust
(relative to max|T|) and on sampled states (relative to the trajectory's position scale and
velocity scale). Domain per the issue: e in [0, 0.9], spans from 0.2 rad to 3 revolutions,
any start anomaly, states from metres to ~10 km; the default node count, as a user calls it.
"""
import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

import ffcore
from ffcore import reference

MU = 3.986004418e14
TOL = 1e-10
# 60 examples in the default run; FFCORE_PROPERTY_EXAMPLES=1500 for a long sweep.
MAX_EXAMPLES = int(os.environ.get("FFCORE_PROPERTY_EXAMPLES", "60"))


@st.composite
def _cases(draw):
    ecc = draw(st.floats(0.0, 0.9))
    sma = draw(st.floats(6.8e6, 4.2e7))
    theta0 = draw(st.floats(-2.0 * math.pi, 2.0 * math.pi))
    span = draw(st.floats(0.2, 6.0 * math.pi))
    n = math.sqrt(MU / sma ** 3)

    def state():
        scale = 10.0 ** draw(st.floats(0.0, 4.0))  # metres to ~10 km
        pos = [draw(st.floats(-1.0, 1.0)) * scale for _ in range(3)]
        vel = [draw(st.floats(-1.0, 1.0)) * scale * n for _ in range(3)]
        return np.array(pos + vel)

    x0, xf = state(), state()
    if np.max(np.abs(x0[:3])) < 1e-3 and np.max(np.abs(xf[:3])) < 1e-3:
        xf[0] = 1.0  # keep the manoeuvre non-trivial
    return sma, ecc, theta0, span, x0, xf


@settings(max_examples=MAX_EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_cases())
def test_plan_matches_extended_reference(case):
    sma, ecc, theta0, span, x0, xf = case
    thetaf = theta0 + span
    mine = ffcore.plan(ffcore.Orbit(sma, ecc, MU), theta0, thetaf, x0, xf)
    ref = reference.plan(sma, ecc, MU, theta0, thetaf, x0, xf, precision="extended")

    assert mine.cost == pytest.approx(ref.cost, rel=TOL)
    assert np.max(np.abs(mine.lambda0 - ref.lambda0)) <= TOL * np.max(np.abs(ref.lambda0))
    th = np.linspace(theta0, thetaf, 7)
    t_ref = ref.thrust(th)
    assert np.max(np.abs(mine.thrust(th) - t_ref)) <= TOL * np.max(np.abs(t_ref))
    x_mine, x_ref = mine.state(th), ref.state(th)
    pos_scale = np.max(np.abs(x_ref[:, :3]))
    vel_scale = np.max(np.abs(x_ref[:, 3:]))
    assert np.max(np.abs(x_mine[:, :3] - x_ref[:, :3])) <= TOL * pos_scale
    assert np.max(np.abs(x_mine[:, 3:] - x_ref[:, 3:])) <= TOL * vel_scale
