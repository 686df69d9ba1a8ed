"""The validation cases of ``ffcore validate``: each a list of checks of a computed quantity
against the paper's printed value or an independent computation.

* ``cho2008``: the worked example of Cho, Park & Choi (2008) (paper values, the periodic
  relative orbit, boundary conditions, the numerically integrated thrust, the numpy reference
  and a numerical BVP of the same optimal-control problem);
* ``gto``: the closed loop of Dumitriu, Lima & Udrea (2005) on the built-in gto scenario (the
  paper's anomalies and final accuracy, the closest approach with and without avoidance).

:data:`CASES` lists them; :func:`run_cases` runs them, a case that raises being a failed case.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import Callable, List, Optional, Sequence

import numpy as np

@dataclass
class Check:
    """One validated quantity.

    ``kind`` is "rel" (|computed - expected| / |expected|) or "abs"
    (|computed - expected|, for quantities that are zero or whose scale is given
    by ``scale``: |computed - expected| / scale when scale is set), or a bound:
    "min" passes when computed >= expected, "max" when computed < expected
    (difference = computed - expected; tolerance unused, 0).

    ``pending`` (a reason) marks a check that cannot be evaluated yet (for
    example, a capability the C core does not have): it never counts as passed,
    is shown as PENDING in the table and JSON, and is counted separately.
    """

    quantity: str
    source: str
    expected: float
    computed: float
    tolerance: float
    kind: str = "rel"
    scale: Optional[float] = None
    note: str = ""
    pending: Optional[str] = None

    @property
    def difference(self) -> float:
        if self.kind in ("min", "max"):
            return self.computed - self.expected
        diff = abs(self.computed - self.expected)
        if self.kind == "rel":
            return diff / abs(self.expected) if self.expected != 0.0 else math.inf
        if self.scale is not None:
            return diff / self.scale
        return diff

    @property
    def passed(self) -> bool:
        if self.pending is not None:
            return False
        if self.kind == "min":
            return bool(np.isfinite(self.computed) and self.computed >= self.expected)
        if self.kind == "max":
            return bool(np.isfinite(self.computed) and self.computed < self.expected)
        return bool(np.isfinite(self.difference) and self.difference <= self.tolerance)

    def as_dict(self) -> dict:
        """JSON-ready form; non-finite numbers become null (strict JSON)."""
        def num(x: float) -> Optional[float]:
            return float(x) if math.isfinite(x) else None

        return {"quantity": self.quantity, "source": self.source, "expected": num(self.expected),
                "computed": num(self.computed), "difference": num(self.difference), "kind": self.kind,
                "scale": self.scale, "tolerance": self.tolerance, "passed": self.passed,
                "pending": self.pending, "note": self.note}


@dataclass
class CaseResult:
    name: str
    title: str
    checks: List[Check] = field(default_factory=list)
    plots: List[str] = field(default_factory=list)
    error: Optional[str] = None

    @property
    def passed(self) -> bool:
        """No error and every check passed, pending checks apart (they are reported, see Check)."""
        return self.error is None and bool(self.checks) and all(
            c.passed for c in self.checks if c.pending is None)

    @property
    def pending(self) -> List[Check]:
        return [c for c in self.checks if c.pending is not None]


@dataclass
class ValidationCase:
    """A validation case: ``run(plots_dir) -> CaseResult`` (plots_dir None: no figures)."""

    name: str
    title: str
    run: Callable[[Optional[str]], CaseResult]


def _propagate_uncontrolled(core, orbit, theta0: float, state0, thetas) -> np.ndarray:
    """RSW states along the uncontrolled relative orbit through state0 at theta0 (ffcore STM)."""
    pseudo0 = core.physical_to_pseudo(orbit, theta0, state0)
    return np.array([core.pseudo_to_physical(orbit, th, core.stm(orbit, th, theta0) @ pseudo0)
                     for th in thetas])


# Cho, Park & Choi (2008), section 3: worked example (eq. 34) and printed results.
CHO2008 = {
    "mu": 3.986004418e14, "sma": 7.78e6, "ecc": 0.1, "theta0": 0.0, "thetaf": 2.0 * math.pi,
    "xi0": [250.0, 0.0, 500.0, 0.0, -0.539385, 0.0],
    "xif": [500.0, 0.0, 1000.0, 0.0, -1.07876, 0.0],
    "cost": 3.61816e-8,
    "lambda0": [1.13538e-10, -5.72925e-14, 0.0, -3.84234e-10, -2.19623e-14, 4.13561e-9],
}


def _run_cho2008(plots_dir: Optional[str]) -> CaseResult:
    """The worked example planned by the C core, checked against the paper, identities and the
    independent reference (each stage below is one group of checks, in this order)."""
    from . import core, reference

    case = CHO2008
    res = CaseResult("cho2008", "Cho, Park & Choi (2008) worked example: a = 7780 km, e = 0.1, one revolution")
    orbit = core.Orbit(case["sma"], case["ecc"], case["mu"])
    xi0, xif = np.array(case["xi0"]), np.array(case["xif"])
    plan = core.plan(orbit, case["theta0"], case["thetaf"], xi0, xif)
    thetas = np.linspace(case["theta0"], case["thetaf"], 401)
    thrust_c = plan.thrust(thetas)
    res.checks += _cho2008_paper_values(plan)
    res.checks += _cho2008_periodic_states(core, orbit, xi0, xif)
    res.checks += _cho2008_boundary_conditions(plan, xi0, xif)
    res.checks += _cho2008_integrated(reference, plan, xi0, xif)
    res.checks += _cho2008_vs_reference(reference, plan, xi0, xif, thetas, thrust_c)
    bvp = reference.solve_ocp_bvp(case["sma"], case["ecc"], case["mu"], case["theta0"], case["thetaf"], xi0, xif)
    thrust_bvp = np.asarray(bvp.thrust(thetas), dtype=float)
    res.checks += _cho2008_vs_bvp(thrust_c, thrust_bvp)
    if plots_dir is not None:
        res.plots += _cho2008_plots(plots_dir, core, orbit, plan, xi0, xif, thetas, thrust_c, thrust_bvp)
    return res


def _cho2008_paper_values(plan) -> List[Check]:
    """The paper's printed values. Printed to 6 digits: 1e-5 relative. lambda2 and lambda5 are
    small differences sensitive to the rounding of ydot0 in eq. (34a) (papers/README.md): 1e-3.
    lambda3 is 0 (z decouples): checked in absolute terms against 1e-12 max|lambda0|, i.e. zero
    to rounding."""
    case, paper = CHO2008, "paper"
    checks = [Check("J [m^2/s^4]", paper, case["cost"], plan.cost, 1e-5)]
    lam_scale = max(abs(v) for v in case["lambda0"])
    lam_tol = [1e-5, 1e-3, 1e-12, 1e-5, 1e-3, 1e-5]
    for i in range(6):
        if case["lambda0"][i] == 0.0:
            checks.append(Check("lambda~%d" % (i + 1), paper, 0.0, float(plan.lambda0[i]), lam_tol[i],
                                kind="abs", scale=lam_scale, note="|value| / max|lambda~0|"))
        else:
            checks.append(Check("lambda~%d" % (i + 1), paper, case["lambda0"][i],
                                float(plan.lambda0[i]), lam_tol[i]))
    return checks


def _cho2008_periodic_states(core, orbit, xi0, xif) -> List[Check]:
    """The paper's states are periodic relative orbits (README: ydot0 =
    -x0 n (2+e)/sqrt((1+e)(1-e)^3) at perigee), printed to 6 digits. The formula gives
    -0.5393848 and -1.0787696: the paper's -1.07876 is one unit off in its last digit, hence 2
    units of the 6th digit, 2e-5 relative. The exactly periodic state returns to itself after
    one revolution under the ffcore STM: a closed form, so rounding level; 1e-10 relative to
    |x0|."""
    th0 = CHO2008["theta0"]
    ydot_factor = -orbit.n * (2.0 + orbit.ecc) / math.sqrt((1.0 + orbit.ecc) * (1.0 - orbit.ecc) ** 3)
    checks = [Check("periodic ydot0 [m/s]", "x0 n(2+e)/sqrt((1+e)(1-e)^3)", ydot_factor * xi0[0], xi0[4], 2e-5),
              Check("periodic ydotf [m/s]", "x0 n(2+e)/sqrt((1+e)(1-e)^3)", ydot_factor * xif[0], xif[4], 2e-5)]
    xi0_exact = xi0.copy()
    xi0_exact[4] = ydot_factor * xi0[0]
    back = _propagate_uncontrolled(core, orbit, th0, xi0_exact, [th0 + 2.0 * math.pi])[0]
    checks.append(Check("STM one-rev return [m]", "periodic state", 0.0,
                        float(np.max(np.abs(back[:3] - xi0_exact[:3]))), 1e-10, kind="abs",
                        scale=float(np.linalg.norm(xi0_exact[:3])), note="/ |r0|"))
    return checks


def _cho2008_boundary_conditions(plan, xi0, xif) -> List[Check]:
    """Boundary conditions met by the planned state (eq. 32): quadrature and solve accuracy;
    1e-9 relative to the state size."""
    checks = []
    for label, th, target in (("state(theta0)", CHO2008["theta0"], xi0), ("state(thetaf)", CHO2008["thetaf"], xif)):
        got = plan.state(th)
        checks.append(Check(label + " position [m]", "boundary condition", 0.0,
                            float(np.max(np.abs(got[:3] - target[:3]))), 1e-9, kind="abs",
                            scale=float(np.max(np.abs(target[:3]))), note="/ max|r|"))
        checks.append(Check(label + " velocity [m/s]", "boundary condition", 0.0,
                            float(np.max(np.abs(got[3:] - target[3:]))), 1e-9, kind="abs",
                            scale=float(np.max(np.abs(target[3:]))), note="/ max|v|"))
    return checks


def _cho2008_integrated(reference, plan, xi0, xif) -> List[Check]:
    """Independent: integrate the Tschauner-Hempel equations numerically (reference.integrate_th,
    scipy ODE solver) with the C thrust from xi0 and compare with xif. Tolerance 1e-9 relative
    to the state size: the integrator runs at rtol 1e-12 (DOP853), and over one revolution its
    global error stays within a few hundred times that."""
    case = CHO2008
    final = np.asarray(reference.integrate_th(case["sma"], case["ecc"], case["mu"], case["theta0"], case["thetaf"],
                                              xi0, plan.thrust), dtype=float)
    return [Check("integrated miss position [m]", "reference.integrate_th", 0.0,
                  float(np.max(np.abs(final[:3] - xif[:3]))), 1e-9, kind="abs",
                  scale=float(np.max(np.abs(xif[:3]))), note="/ max|r_f|"),
            Check("integrated miss velocity [m/s]", "reference.integrate_th", 0.0,
                  float(np.max(np.abs(final[3:] - xif[3:]))), 1e-9, kind="abs",
                  scale=float(np.max(np.abs(xif[3:]))), note="/ max|v_f|")]


def _cho2008_vs_reference(reference, plan, xi0, xif, thetas, thrust_c) -> List[Check]:
    """Independent numpy/scipy implementation of the same closed form: double rounding only,
    1e-10 relative (delta-v 1e-7: |T| has kinks, quadrature-limited)."""
    case = CHO2008
    ref = reference.plan(case["sma"], case["ecc"], case["mu"], case["theta0"], case["thetaf"], xi0, xif)
    ref_lam = np.asarray(ref.lambda0, dtype=float)
    thrust_ref = np.asarray(ref.thrust(thetas), dtype=float)
    return [Check("J vs reference", "reference.plan", float(ref.cost), plan.cost, 1e-10),
            Check("lambda~0 vs reference", "reference.plan", 0.0,
                  float(np.max(np.abs(plan.lambda0 - ref_lam))), 1e-10, kind="abs",
                  scale=float(np.max(np.abs(ref_lam))), note="max diff / max|lambda~0|"),
            Check("thrust vs reference", "reference.plan", 0.0,
                  float(np.max(np.abs(thrust_c - thrust_ref))), 1e-10, kind="abs",
                  scale=float(np.max(np.abs(thrust_ref))), note="max diff / max|T|"),
            Check("delta-v vs reference [m/s]", "reference.plan", float(ref.delta_v()),
                  plan.delta_v, 1e-7, note="|T| has kinks: quadrature-limited")]


def _cho2008_vs_bvp(thrust_c, thrust_bvp) -> List[Check]:
    """Independent numerical solution of the optimal-control BVP (scipy solve_bvp on state +
    costate, residual tolerance 1e-9): collocation-limited, 1e-7 of max|T| leaves two orders of
    magnitude for the error of the interpolant between residual and solution."""
    return [Check("thrust vs BVP", "reference.solve_ocp_bvp", 0.0,
                  float(np.max(np.abs(thrust_c - thrust_bvp))), 1e-7, kind="abs",
                  scale=float(np.max(np.abs(thrust_c))), note="max diff / max|T|")]


def _cho2008_plots(plots_dir, core, orbit, plan, xi0, xif, thetas, thrust_c, thrust_bvp) -> List[str]:
    """Figures 1-3 of the paper (figure 3 replaced by closed form minus BVP); their paths."""
    from . import plots

    th0, thf = CHO2008["theta0"], CHO2008["thetaf"]
    theta_traj = np.linspace(th0, thf, 721)
    rev = np.linspace(0.0, 2.0 * math.pi, 361)
    reconf = plan.state(theta_traj)
    ini = _propagate_uncontrolled(core, orbit, th0, xi0, th0 + rev)
    fin = _propagate_uncontrolled(core, orbit, thf, xif, thf + rev)
    return [plots.plot_trajectory_3d(os.path.join(plots_dir, "cho2008_fig1_trajectory.png"), reconf, ini, fin,
                                     "Fig. 1: optimal reconfiguration, e = 0.1 (RSW)"),
            plots.plot_thrust(os.path.join(plots_dir, "cho2008_fig2_thrust.png"), thetas, thrust_c,
                              "Fig. 2: thrust profiles (closed form)"),
            plots.plot_thrust_difference(os.path.join(plots_dir, "cho2008_fig3_thrust_vs_bvp.png"), thetas,
                                         thrust_c - thrust_bvp,
                                         "Fig. 3 (replacement): closed form minus numerical BVP")]


# Dumitriu, Lima & Udrea (2005), section 4: printed anomalies and closed-loop accuracy.
DUMITRIU2005 = {"theta1_deg": 165.5566, "theta2_deg": 194.4434,
                "final_position_error_m": 0.1, "final_velocity_error_mps": 0.05e-3,
                "min_distance_fraction": 0.85}


def _run_gto(plots_dir: Optional[str]) -> CaseResult:
    """Closed loop on the built-in gto scenario: every perturbation on, no navigation error."""
    from . import closedloop, core, scenario

    res = CaseResult("gto", "Dumitriu, Lima & Udrea (2005) GTO formation acquisition, closed loop")
    sc = scenario.gto()
    paper = DUMITRIU2005
    # theta1/theta2 from t1/t2 through the C Kepler solver (eq. 1); the paper's half period
    # differs from ours by 0.03 s, hence 1e-3 deg (papers/README.md errata).
    orbit = core.Orbit(sc.orbit.sma, sc.orbit.ecc, sc.mu)
    for label, t, key in (("theta1 [deg]", sc.window.t1, "theta1_deg"), ("theta2 [deg]", sc.window.t2, "theta2_deg")):
        res.checks.append(Check(label, "paper sec. 4", paper[key], math.degrees(orbit.time_to_true(t)),
                                1e-3, kind="abs", note="errata: half period"))
    # both runs: the on-board guidance object decides (closedloop's default back end)
    runs = {"off": closedloop.run(sc, avoidance=False), "on": closedloop.run(sc, avoidance=True)}
    main = runs["on"]
    for i, name in enumerate(main.names):
        res.checks.append(Check("%s final position error [m]" % name, "paper sec. 4: 0.1 m",
                                paper["final_position_error_m"], float(main.final_position_error[i]), 0.0,
                                kind="max", note="avoidance on, guidance %s" % main.guidance))
        res.checks.append(Check("%s final velocity error [m/s]" % name, "paper sec. 4: 0.05 mm/s",
                                paper["final_velocity_error_mps"], float(main.final_velocity_error[i]), 0.0,
                                kind="max", note="delta-v %.4f m/s" % main.delta_v[i]))
    rho_min = sc.avoidance.rho_min
    off = runs["off"]
    res.checks.append(Check("closest approach, no avoidance [m]", "scenario: violates rho_min", rho_min,
                            off.min_distance, 0.0, kind="max",
                            note="%s-%s at t = %.0f s" % (off.min_distance_pair + (off.min_distance_time,))))
    on = runs["on"]
    res.checks.append(Check("closest approach, avoidance [m]", "issue 3: >= 0.85 rho_min",
                            paper["min_distance_fraction"] * rho_min, on.min_distance, 0.0, kind="min",
                            note="%s-%s at t = %.0f s; %d of %d replans converged"
                            % (on.min_distance_pair + (on.min_distance_time,
                                                       on.replans - on.unconverged_avoidance_replans,
                                                       on.replans))))
    if plots_dir is not None:
        for key, r in runs.items():
            res.plots.extend(closedloop.write_gc_plots(plots_dir, sc, r, prefix="gto_avoid_%s" % key))
    return res


#: The validation cases, run in order by ``ffcore validate``.
CASES: List[ValidationCase] = [
    ValidationCase("cho2008", "Cho, Park & Choi (2008) worked example", _run_cho2008),
    ValidationCase("gto", "Dumitriu, Lima & Udrea (2005) GTO formation acquisition, closed loop", _run_gto),
]


def run_cases(plots_dir: Optional[str] = None, cases: Optional[Sequence[ValidationCase]] = None
              ) -> List[CaseResult]:
    """Run validation cases (all of CASES by default); a case that raises is a failed case."""
    results = []
    for case in (CASES if cases is None else cases):
        try:
            results.append(case.run(plots_dir))
        except Exception as err:  # noqa: BLE001 - reported as a failed case, never hidden
            results.append(CaseResult(case.name, case.title, error="%s: %s" % (type(err).__name__, err)))
    return results


def format_table(results: Sequence[CaseResult]) -> str:
    """The table ``ffcore validate`` prints: every check of every case, then the verdict."""
    header = "%-34s %-30s %15s %15s %10s %8s  %s" % (
        "quantity", "paper / expected (source)", "expected", "computed", "rel.diff", "tol", "result")
    lines = []
    for res in results:
        lines.append("== %s: %s" % (res.name, res.title))
        if res.error is not None:
            lines.append("   ERROR %s" % res.error)
            continue
        lines.append(header)
        for chk in res.checks:
            verdict = ("PENDING: %s" % chk.pending) if chk.pending is not None else (
                "pass" if chk.passed else "FAIL")
            lines.append("%-34s %-30s %15.6e %15.6e %10.2e %8.0e  %s%s" % (
                chk.quantity, chk.source, chk.expected, chk.computed, chk.difference, chk.tolerance,
                verdict, ("  (%s)" % chk.note) if chk.note else ""))
        for path in res.plots:
            lines.append("wrote %s" % path)
    passed = all(r.passed for r in results)
    n_pending = sum(len(r.pending) for r in results)
    lines.append("%s: %d case(s), %d check(s) failed%s" % (
        "PASS" if passed else "FAIL", len(results),
        sum(1 for r in results for c in r.checks if not c.passed and c.pending is None)
        + sum(1 for r in results if r.error),
        (", %d PENDING (not passed, not failed)" % n_pending) if n_pending else ""))
    return "\n".join(lines)


def results_json(results: Sequence[CaseResult]) -> dict:
    """The JSON object ``ffcore validate --json`` prints."""
    return {
        "passed": all(r.passed for r in results),
        "pending": [{"case": r.name, "quantity": c.quantity, "reason": c.pending}
                    for r in results for c in r.pending],
        "cases": [{"name": r.name, "title": r.title, "passed": r.passed, "error": r.error,
                   "pending": len(r.pending),
                   "checks": [c.as_dict() for c in r.checks], "plots": r.plots} for r in results],
    }
