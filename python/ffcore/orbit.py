"""The reference (chief) orbit and its anomalies (C ``ff_orbit.h``).

SI units; true anomalies are *unwrapped* (theta = 2 pi + 0.3 is on the second revolution) and
time is measured from the perigee passage at theta = 0.
"""

from __future__ import annotations

import math
from typing import Any

import numpy.typing as npt

from ._cdata import Scalar, elementwise as _elementwise, scalar as _scalar
from ._errors import check as _check, culprits as _culprits
from ._ffcore_cffi import ffi, lib

__all__ = ["MU_EARTH", "Orbit"]

#: Earth's gravitational parameter [m^3/s^2] (FF_MU_EARTH_M3S2, Cho et al. 2008).
MU_EARTH: float = float(lib.FF_MU_EARTH_M3S2)


class Orbit:
    """Keplerian reference (chief) orbit, the C ``FfOrbit``.

    Args:
        sma_m: semi-major axis a [m], > 0.
        ecc: eccentricity e [-], 0 <= e < 1.
        mu_m3s2: gravitational parameter mu [m^3/s^2], > 0 (default Earth's).

    Raises:
        SemiMajorAxisRangeError, EccentricityRangeError, GravParameterRangeError,
        NotFiniteError.

    The anomaly methods accept a scalar (returning a float) or an array
    (returning an array of the same shape).
    """

    __slots__ = ("_c",)

    def __new__(cls, *args: Any, **kwargs: Any) -> "Orbit":
        # Every Orbit holds an FfOrbit, zeroed until ff_orbit_init succeeds: an instance made
        # without __init__ (Orbit.__new__(Orbit), a subclass that skips it) is refused by the
        # C side's own check (FF_ERR_NOT_INITIALISED), not an AttributeError.
        self = super().__new__(cls)
        self._c = ffi.new("FfOrbit *")
        return self

    def __init__(self, sma_m: Scalar, ecc: Scalar, mu_m3s2: Scalar = MU_EARTH) -> None:
        self._c = ffi.new("FfOrbit *")
        a, e, mu = _scalar(sma_m, "sma_m"), _scalar(ecc, "ecc"), _scalar(mu_m3s2, "mu_m3s2")
        _check(lib.ff_orbit_init(self._c, a, e, mu), "a=%r m, e=%r, mu=%r m^3/s^2" % (a, e, mu),
               (("sma_m", a), ("ecc", e), ("mu_m3s2", mu)),
               _culprits(SMA_RANGE="sma_m", ECC_RANGE="ecc", MU_RANGE="mu_m3s2"))

    def check(self) -> None:
        """Raise NotInitialisedError unless this orbit was initialised (C ``ff_orbit_check``)."""
        _check(lib.ff_orbit_check(self._c), "orbit", culprits=_culprits(NOT_INITIALISED="orbit"))

    @property
    def sma_m(self) -> float:
        """Semi-major axis a [m]."""
        return float(self._c.sma_m)

    @property
    def ecc(self) -> float:
        """Eccentricity e [-]."""
        return float(self._c.ecc)

    @property
    def mu_m3s2(self) -> float:
        """Gravitational parameter mu [m^3/s^2]."""
        return float(self._c.mu_m3s2)

    @property
    def n(self) -> float:
        """Mean motion n = sqrt(mu/a^3) [rad/s]."""
        return float(self._c.n_rad_s)

    @property
    def p(self) -> float:
        """Semi-latus rectum p = a (1 - e^2) [m]."""
        return float(self._c.p_m)

    @property
    def h(self) -> float:
        """Specific angular momentum h = sqrt(mu p) [m^2/s]."""
        return float(self._c.h_m2_s)

    @property
    def gamma(self) -> float:
        """Gamma = h^(3/2) / mu [s^(1/2)] (Cho et al. 2008, eq. 1)."""
        return float(self._c.gamma_s05)

    @property
    def eta(self) -> float:
        """sqrt(1 - e^2) [-]."""
        return float(self._c.eta)

    @property
    def period(self) -> float:
        """Orbital period 2 pi / n [s] (NotInitialisedError for an orbit never initialised)."""
        self.check()
        return 2.0 * math.pi / self.n

    def __repr__(self) -> str:
        return "Orbit(sma_m=%r, ecc=%r, mu_m3s2=%r)" % (self.sma_m, self.ecc, self.mu_m3s2)

    # -- anomalies (the C functions take e only; they use this orbit's e) --
    def _ecc_fn(self, cfun, name: str):
        self.check()  # the C function sees e only, not the orbit
        ecc = float(self._c.ecc)
        culprits = _culprits(OUT_OF_RANGE=name, ECC_RANGE="orbit.ecc")

        def fn(value: float) -> float:
            out = ffi.new("double *")
            _check(cfun(ecc, value, out), "%s=%r" % (name, value), ((name, value),), culprits)
            return float(out[0])
        return fn

    def true_to_eccentric(self, theta_rad: npt.ArrayLike):
        """Unwrapped true anomaly [rad] -> unwrapped eccentric anomaly E [rad]."""
        return _elementwise(self._ecc_fn(lib.ff_true_to_eccentric, "theta_rad"), theta_rad, "theta_rad")

    def eccentric_to_true(self, ecc_anom_rad: npt.ArrayLike):
        """Unwrapped eccentric anomaly E [rad] -> unwrapped true anomaly [rad]."""
        return _elementwise(self._ecc_fn(lib.ff_eccentric_to_true, "ecc_anom_rad"), ecc_anom_rad, "ecc_anom_rad")

    def eccentric_to_mean(self, ecc_anom_rad: npt.ArrayLike):
        """Eccentric anomaly E [rad] -> mean anomaly M = E - e sin E [rad]."""
        return _elementwise(self._ecc_fn(lib.ff_eccentric_to_mean, "ecc_anom_rad"), ecc_anom_rad, "ecc_anom_rad")

    def mean_to_eccentric(self, mean_anom_rad: npt.ArrayLike):
        """Mean anomaly M [rad] -> eccentric anomaly E [rad] (bounded Newton on Kepler's equation).

        Raises NoConvergenceError if the Kepler iteration does not converge.
        """
        self.check()
        ecc = float(self._c.ecc)
        culprits = _culprits(OUT_OF_RANGE="mean_anom_rad", ECC_RANGE="orbit.ecc",
                             NO_CONVERGENCE="mean_anom_rad")

        def fn(value: float) -> float:
            out = ffi.new("double *")
            iterations = ffi.new("int *")
            _check(lib.ff_mean_to_eccentric(ecc, value, out, iterations), "mean_anom_rad=%r" % value,
                   (("mean_anom_rad", value),), culprits)
            return float(out[0])
        return _elementwise(fn, mean_anom_rad, "mean_anom_rad")

    def true_to_mean(self, theta_rad: npt.ArrayLike):
        """Unwrapped true anomaly [rad] -> unwrapped mean anomaly [rad]."""
        return _elementwise(self._ecc_fn(lib.ff_true_to_mean, "theta_rad"), theta_rad, "theta_rad")

    def mean_to_true(self, mean_anom_rad: npt.ArrayLike):
        """Unwrapped mean anomaly [rad] -> unwrapped true anomaly [rad]."""
        return _elementwise(self._ecc_fn(lib.ff_mean_to_true, "mean_anom_rad"), mean_anom_rad, "mean_anom_rad")

    def _orbit_fn(self, cfun, name: str):
        c = self._c
        culprits = _culprits(OUT_OF_RANGE=name, NOT_INITIALISED="orbit", NO_CONVERGENCE=name)

        def fn(value: float) -> float:
            out = ffi.new("double *")
            _check(cfun(c, value, out), "%s=%r" % (name, value), ((name, value),), culprits)
            return float(out[0])
        return fn

    def time_to_true(self, t_s: npt.ArrayLike):
        """Time since the perigee passage at theta = 0 [s] -> unwrapped true anomaly [rad]."""
        return _elementwise(self._orbit_fn(lib.ff_time_to_true, "t_s"), t_s, "t_s")

    def true_to_time(self, theta_rad: npt.ArrayLike):
        """Unwrapped true anomaly [rad] -> time since the perigee passage at theta = 0 [s]."""
        return _elementwise(self._orbit_fn(lib.ff_true_to_time, "theta_rad"), theta_rad, "theta_rad")

    def true_anomaly_rate(self, theta_rad: npt.ArrayLike):
        """theta_dot = h (1 + e cos theta)^2 / p^2 [rad/s]."""
        return _elementwise(self._orbit_fn(lib.ff_true_anomaly_rate, "theta_rad"), theta_rad, "theta_rad")


def _orbit_c(orbit: Orbit):
    if not isinstance(orbit, Orbit):
        raise TypeError("orbit must be an ffcore.Orbit, got %s" % type(orbit).__name__)
    return orbit._c
