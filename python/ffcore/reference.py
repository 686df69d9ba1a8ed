"""Independent numpy/scipy reference ("oracle") for ffcore's energy-optimal planner.

This module re-implements, from the paper only and never from the C sources, the method of
Cho, Park & Choi (2008), *Application of Analytic Solution in Relative Motion to Spacecraft
Formation Flying in Elliptic Orbit*, JASS 25(3): the Tschauner-Hempel (TH) equations in pseudo
coordinates (eqs. 1-6), the Yamanaka-Ankersen fundamental matrix (16), the adjoint matrix
Psi~ (22), the constant C~ (23), the inverse-free Phi~^-1 = C~^-1 Psi~^T (24), the optimal
thrust (25), S~ (29), K~ (30), J (31) and the state (32).  It also provides checks that do not
use the closed form at all: the physical TH equations integrated with DOP853, a numerical
solution of the Euler-Lagrange two-point boundary-value problem in physical coordinates
(scipy.integrate.solve_bvp), and a direct-transcription QP (OSQP, benchmark only).

It imports only numpy and scipy (osqp lazily, inside :func:`qp_transcription`) and nothing
else from ffcore, so it works without the C extension.

This module gathers the names of the subpackage ``ffcore._reference``, one subject per module:

* ``anomalies``: orbit constants, anomalies, Omega (eq. 17);
* ``pseudo``: the TH model in pseudo coordinates, A~, Phi~, Psi~, C~, Phi~^-1, pseudo states
  (eqs. 2-6, 16, 22-24; the errata applied are listed there);
* ``s_tilde``: S~ (eq. 29) by Gauss-Legendre or adaptive quadrature;
* ``closed_form``: :func:`plan` and :class:`RefPlan` (eqs. 25-32, delta-v);
* ``extended``: the same closed form in numpy.longdouble (``plan(..., precision="extended")``);
* ``physical``: the physical TH equations (eq. 1) and their DOP853 integration;
* ``bvp``: the Euler-Lagrange two-point boundary-value problem and solve_bvp;
* ``qp``: the direct-transcription QP (OSQP).

Conventions (everywhere in ffcore.reference)
--------------------------------------------
* Frame: RSW / Hill / LVLH of the chief: x radial (outward), y along-track, z along the orbital
  angular momentum.
* Physical state ``xi = [x, y, z, vx, vy, vz]`` in m and m/s, velocities being time derivatives
  in the rotating frame.  Thrust ``T`` (acceleration) in m/s^2, RSW axes.
* Independent variable: true anomaly theta [rad] of the chief, unwrapped (theta may exceed 2 pi
  for multi-revolution manoeuvres).  Time is measured from perigee passage (theta = 0).
* Pseudo state ``xi~ = [r~, r~']`` with r~ = (rho/Gamma) r, ' = d/dtheta (eqs. 2, 6).
* rho = 1 + e cos(theta), Gamma = h^{3/2}/mu [s^{1/2}], theta_dot = rho^2/Gamma^2,
  Omega(theta) = int_{theta0}^{theta} dphi/rho^2 = (M(theta) - M(theta0)) / (1-e^2)^{3/2}.
* Cost J = 1/2 int_{theta0}^{thetaf} T.T dtheta, an integral over TRUE ANOMALY, unit
  m^2/s^4 (per radian).
"""
from __future__ import annotations

from ._reference.anomalies import (  # noqa: F401  (private helpers too: the whole oracle in one namespace)
    _TWO_PI, MU_EARTH, _check_ecc, _kepler_E, _split_rev, ecc_to_true, mean_to_true, omega,
    orbit_constants, time_to_true, true_to_ecc, true_to_mean, true_to_time)
from ._reference.bvp import (BVPSolution, ocp_costate_rhs, ocp_hamiltonian,  # noqa: F401
                             ocp_optimal_thrust, solve_ocp_bvp)
from ._reference.closed_form import RefPlan, plan  # noqa: F401
from ._reference.extended import (  # noqa: F401
    _EXT_NODES, _EXT_PANEL_FRAC, _LD, _c_inverse_ld, _c_matrix_ld, _cho_solve_ld, _cholesky_ld,
    _ExtendedData, _from_pseudo_ld, _ld, _ld_constants, _leggauss_ld, _omega_ld, _phi_inverse_ld,
    _phi_ld, _plan_extended, _psi_ld, _s_increments_ld, _s_matrix_ld, _scaled_cond, _split_rev_ld,
    _to_pseudo_ld, _true_to_ecc_ld, _true_to_mean_ld)
from ._reference.physical import _ThetaDense, integrate_th, th_matrix, th_rhs_physical  # noqa: F401
from ._reference.pseudo import (_phi_core, a_tilde, c_inverse, c_matrix, from_pseudo,  # noqa: F401
                                phi, phi_inverse, psi, to_pseudo)
from ._reference.qp import QPResult, qp_transcription  # noqa: F401
from ._reference.s_tilde import (_TRUTH, _gl_increments, _leggauss, _s_integrand_E,  # noqa: F401
                                 _s_integrand_theta, s_matrix)

__all__ = [
    "MU_EARTH",
    "orbit_constants",
    "true_to_ecc",
    "ecc_to_true",
    "true_to_mean",
    "mean_to_true",
    "time_to_true",
    "true_to_time",
    "omega",
    "a_tilde",
    "phi",
    "psi",
    "c_matrix",
    "c_inverse",
    "phi_inverse",
    "to_pseudo",
    "from_pseudo",
    "s_matrix",
    "RefPlan",
    "plan",
    "th_matrix",
    "th_rhs_physical",
    "integrate_th",
    "ocp_hamiltonian",
    "ocp_costate_rhs",
    "ocp_optimal_thrust",
    "BVPSolution",
    "solve_ocp_bvp",
    "QPResult",
    "qp_transcription",
]
