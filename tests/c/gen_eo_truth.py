#!/usr/bin/env python3
"""Generate tests/c/eo_truth.h: 40-digit mpmath values of the energy-optimal plan.

Cho, Park & Choi (2008), written here from the paper (eqs. 6, 16, 17, 23, 28-32) with the
errata of /work/shared/papers/README.md; it does NOT use ffcore's C binding or
python/ffcore/reference.py. Everything is evaluated with mp.dps = 40:

  Phi~ (eq. 16) with Omega = (M(theta) - M(theta0)) / (1-e^2)^(3/2) (eq. 17, unwrapped M),
  C~ (eq. 23), Phi~^-1 by a 40-digit LU inverse (mpmath), K~ (eq. 30),
  S~(theta) = int Phi~_A^T Phi~_A / rho^6 dtheta (eq. 29) by Gauss-Legendre in the eccentric
  anomaly (the integrand is entire in E): panels of at most 0.25 rad of E, 3*2^5 = 96 nodes each,
  checked against 3*2^6 nodes (the difference is printed per case as quad_check),
  Lambda~0 = -S~f^-1 C~ K~ / Gamma^6 (eq. 28), J (eq. 31), T (eq. 25), xi (eq. 32, eq. 6).

The inputs are the binary doubles the C test passes (mp.mpf(float) is exact), printed with
repr() so C reads the same doubles. Run (about a minute):

  /work/main/.venv/bin/python tests/c/gen_eo_truth.py > tests/c/eo_truth.h
"""
import math
import sys

import mpmath as mp
from mpmath.calculus.quadrature import GaussLegendre

mp.mp.dps = 40
DIGITS = 40
MU = 3.986004418e14
PI = math.pi

# name, sma [m], e, theta0, thetaf [rad] (doubles), xi0, xif (RSW, m and m/s)
XI0_PAPER = [250.0, 0.0, 500.0, 0.0, -0.539385, 0.0]
XIF_PAPER = [500.0, 0.0, 1000.0, 0.0, -1.07876, 0.0]
# a short-arc replan: small residual offsets, as near the end of a manoeuvre
XI0_REPLAN = [12.5, -40.0, 3.0, 0.02, -0.015, 0.004]
XIF_REPLAN = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
XI0_MIXED = [300.0, -1200.0, 80.0, 0.5, 0.1, -0.05]
XIF_MIXED = [-150.0, 400.0, -60.0, -0.2, 0.3, 0.01]
# two arcs of 4.5 rad through apogee at e = 0.875 (found by tests/python/test_eo_property.py):
# a unit radial offset removed, and one turned into a drift; the planned state there used to
# miss by 2e-10 of its position scale (and by 1.7e-9 m at thetaf)
XI0_UNIT = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
XIF_ZERO = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
XIF_DRIFT = [0.0, 0.0, 0.0, 0.0, 0.00112591, 0.0]
CASES = [
    ("e=0.9, 0.2 rad at perigee", 7.0e7, 0.9, -0.1, 0.1, XI0_REPLAN, XIF_REPLAN),
    ("e=0.9, 0.2 rad from 0.7", 7.0e7, 0.9, 0.7, 0.9, XI0_MIXED, XIF_MIXED),
    ("e=0.9, 0.2 rad at apogee", 7.0e7, 0.9, PI - 0.1, PI + 0.1, XI0_MIXED, XIF_MIXED),
    ("e=0.9, 0.05 rad at perigee", 7.0e7, 0.9, -0.025, 0.025, XI0_REPLAN, XIF_REPLAN),
    ("e=0.9, 0.05 rad from 2.0", 7.0e7, 0.9, 2.0, 2.05, XI0_MIXED, XIF_MIXED),
    ("e=0.5, 0.1 rad from 1.0", 1.5e7, 0.5, 1.0, 1.1, XI0_REPLAN, XIF_REPLAN),
    ("paper e=0.1, 0..2pi", 7.78e6, 0.1, 0.0, 2.0 * PI, XI0_PAPER, XIF_PAPER),
    ("e=0.7, 3 rev from 0.3", 2.6624e7, 0.7, 0.3, 0.3 + 6.0 * PI, XI0_MIXED, XIF_MIXED),
    ("e=0.875, 4.5 rad from 0.375", 6.8e6, 0.875, 0.375, 0.375 + 4.5, XI0_UNIT, XIF_ZERO),
    ("e=0.875, 4.5 rad to a drift", 6.8e6, 0.875, 0.0, 4.5, XI0_UNIT, XIF_DRIFT),
]
FRACS = [0.0, 0.1, 0.37, 0.5, 0.81, 1.0]  # thrust/state samples, fractions of the span


def two_pi_k(x):
    return mp.floor((x + mp.pi) / (2 * mp.pi))


def ecc_anom(e, th):
    k = two_pi_k(th)
    tp = th - 2 * mp.pi * k
    E = 2 * mp.atan(mp.sqrt((1 - e) / (1 + e)) * mp.tan(tp / 2))
    return E + 2 * mp.pi * k


def true_anom(e, E):
    k = two_pi_k(E)
    ep = E - 2 * mp.pi * k
    return 2 * mp.atan(mp.sqrt((1 + e) / (1 - e)) * mp.tan(ep / 2)) + 2 * mp.pi * k


def phi(e, th, om):
    """Eq. (16) with Omega = om."""
    rho = 1 + e * mp.cos(th)
    s, c = rho * mp.sin(th), rho * mp.cos(th)
    cp = -(mp.sin(th) + e * mp.sin(2 * th))
    sp = mp.cos(th) + e * mp.cos(2 * th)
    return mp.matrix([
        [0, -c, 0, -s, 3 * e * s * om - 2, 0],
        [1, s * (1 + 1 / rho), 0, -c * (1 + 1 / rho), 3 * rho ** 2 * om, 0],
        [0, 0, mp.cos(th), 0, 0, mp.sin(th)],
        [0, -cp, 0, -sp, 3 * e * (sp * om + s / rho ** 2), 0],
        [0, 2 * c - e, 0, 2 * s, 3 * (1 - 2 * e * s * om), 0],
        [0, 0, -mp.sin(th), 0, 0, mp.cos(th)]])


def c_tilde(e):
    """Eq. (23)."""
    c = mp.matrix(6, 6)
    c[0, 1], c[0, 4], c[1, 0], c[1, 3], c[2, 5] = -e, -1, e, 1, 1
    c[3, 1], c[3, 4], c[4, 0], c[4, 3], c[5, 2] = -1, -e, 1, e, -1
    return c


class Case:
    def __init__(self, sma, e, th0, thf, xi0, xif):
        self.e = mp.mpf(e)
        mu = mp.mpf(MU)
        p = mp.mpf(sma) * (1 - self.e ** 2)
        h = mp.sqrt(mu * p)
        self.gam = h * mp.sqrt(h) / mu  # Gamma = h^(3/2) / mu [s^1/2]
        self.th0, self.thf = mp.mpf(th0), mp.mpf(thf)
        self.E0 = ecc_anom(self.e, self.th0)
        self.M0 = self.E0 - self.e * mp.sin(self.E0)
        self.eta3 = (1 - self.e ** 2) ** mp.mpf(1.5)
        a0 = mp.lu_solve(self.phi_at(self.th0), self.to_pseudo(self.th0, xi0))
        af = mp.lu_solve(self.phi_at(self.thf), self.to_pseudo(self.thf, xif))
        self.a0 = a0
        self.ck = c_tilde(self.e) * (af - a0)
        self.sf, self.quad_check = self.s_matrix(self.thf, check=True)
        self.lam0 = -mp.lu_solve(self.sf, self.ck) / self.gam ** 6
        self.cost = -(self.ck.T * self.lam0)[0] / 2  # (C K)^T S^-1 (C K) / (2 Gamma^6)

    def omega(self, th):
        E = ecc_anom(self.e, th)
        return (E - self.e * mp.sin(E) - self.M0) / self.eta3

    def phi_at(self, th):
        return phi(self.e, th, self.omega(th))

    def to_pseudo(self, th, x):
        """Eq. (6) inverted: r~ = (rho/Gamma) r, r~' = (Gamma/rho) v - (e sin th/Gamma) r
        (from d/dtheta of r~ with dtheta/dt = rho^2 / Gamma^2; r, v physical)."""
        rho = 1 + self.e * mp.cos(th)
        r = [mp.mpf(v) for v in x[:3]]
        rt = [rho / self.gam * r[i] for i in range(3)]
        vt = [(self.gam / rho) * mp.mpf(x[3 + i]) - self.e * mp.sin(th) / self.gam * r[i]
              for i in range(3)]
        return mp.matrix(rt + vt)

    def s_matrix(self, th, check=False):
        E1 = ecc_anom(self.e, th)

        def gl(degree):
            nodes = GaussLegendre(mp.mp).get_nodes(-1, 1, degree, mp.mp.prec)
            panels = max(1, int(mp.ceil((E1 - self.E0) / mp.mpf("0.25"))))
            s = mp.matrix(6, 6)
            for pnl in range(panels):
                a = self.E0 + (E1 - self.E0) * pnl / panels
                b = self.E0 + (E1 - self.E0) * (pnl + 1) / panels
                for x, w in nodes:
                    E = (a + b) / 2 + (b - a) / 2 * x
                    t = true_anom(self.e, E)
                    rho = 1 + self.e * mp.cos(t)
                    pa = phi(self.e, t, (E - self.e * mp.sin(E) - self.M0) / self.eta3)[0:3, :]
                    # dtheta = eta / (1 - e cos E) dE
                    f = w * (b - a) / 2 * mp.sqrt(1 - self.e ** 2) / (1 - self.e * mp.cos(E))
                    s += (pa.T * pa) * (f / rho ** 6)
            return s

        s = gl(6)
        err = mp.mpf(0)
        if check:
            s7 = gl(7)
            err = max(abs(s7[i, j] - s[i, j]) / abs(s7[i, i] * s7[j, j]) ** mp.mpf(0.5)
                      for i in range(6) for j in range(6) if s7[i, i] * s7[j, j] != 0)
        return s, err

    def thrust(self, th):
        rho = 1 + self.e * mp.cos(th)
        return -(self.gam ** 3 / rho ** 3) * (self.phi_at(th)[0:3, :] * self.lam0)

    def state(self, th):
        if th == self.th0:
            s_th = mp.matrix(6, 6)
        else:
            s_th, _ = self.s_matrix(th)
        coef = self.a0 - self.gam ** 6 * mp.inverse(c_tilde(self.e)) * (s_th * self.lam0)
        xt = self.phi_at(th) * coef
        rho = 1 + self.e * mp.cos(th)
        es = self.e * mp.sin(th)
        return [self.gam / rho * xt[i] for i in range(3)] + \
               [es / self.gam * xt[i] + rho / self.gam * xt[i + 3] for i in range(3)]


def fmt(x):
    return mp.nstr(mp.mpf(x), 20, min_fixed=1, max_fixed=0)


def main():
    out = sys.stdout
    out.write("/* Generated by tests/c/gen_eo_truth.py (mpmath, mp.dps = %d); do not edit.\n" % DIGITS)
    out.write(" * Energy-optimal plan of Cho, Park & Choi (2008) evaluated independently of ffcore.\n")
    out.write(" * Values printed to 20 significant digits; quad_check is the relative change of\n")
    out.write(" * the equilibrated S~f between 96 and 192 GL nodes per panel (40-digit truth). */\n")
    out.write("#ifndef FFCORE_TESTS_EO_TRUTH_H\n#define FFCORE_TESTS_EO_TRUTH_H\n\n")
    out.write("#define EO_TRUTH_NSAMP (%d)\n\n" % len(FRACS))
    out.write("typedef struct {\n    const char *name;\n    double sma_m, ecc, mu_m3s2, theta0_rad, thetaf_rad;\n")
    out.write("    double xi0_rsw[6], xif_rsw[6];\n    double cost_j;\n    double lambda0[6];\n")
    out.write("    double theta_rad[EO_TRUTH_NSAMP];\n    double thrust_rsw[EO_TRUTH_NSAMP][3];\n")
    out.write("    double state_rsw[EO_TRUTH_NSAMP][6];\n    double quad_check;\n} EoTruthCase;\n\n")
    out.write("static const EoTruthCase eo_truth_cases[] = {\n")
    for name, sma, e, th0, thf, xi0, xif in CASES:
        c = Case(sma, e, th0, thf, xi0, xif)
        # sample angles: doubles (what C evaluates at), the ends exactly
        ths = [th0 + fr * (thf - th0) for fr in FRACS]
        ths[0], ths[-1] = th0, thf
        out.write("    {%s,\n" % ('"' + name + '"'))
        out.write("     %r, %r, %r, %r, %r,\n" % (sma, e, MU, th0, thf))
        out.write("     {%s},\n" % ", ".join(repr(v) for v in xi0))
        out.write("     {%s},\n" % ", ".join(repr(v) for v in xif))
        out.write("     %s,\n" % fmt(c.cost))
        out.write("     {%s},\n" % ", ".join(fmt(c.lam0[i]) for i in range(6)))
        out.write("     {%s},\n" % ", ".join(repr(v) for v in ths))
        out.write("     {%s},\n" % ", ".join(
            "{" + ", ".join(fmt(v) for v in c.thrust(mp.mpf(t))) + "}" for t in ths))
        out.write("     {%s},\n" % ",\n      ".join(
            "{" + ", ".join(fmt(v) for v in c.state(mp.mpf(t))) + "}" for t in ths))
        out.write("     %s},\n" % mp.nstr(c.quad_check, 3))
        sys.stderr.write("%s: J = %s, quad_check %s\n" % (name, mp.nstr(c.cost, 12), mp.nstr(c.quad_check, 3)))
    out.write("};\n\n#endif /* FFCORE_TESTS_EO_TRUTH_H */\n")


if __name__ == "__main__":
    main()
