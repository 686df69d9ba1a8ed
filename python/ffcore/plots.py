"""Figures of ``ffcore validate --plots`` and ``ffcore gc --plots`` (matplotlib, Agg canvas, no display).

The functions take plain numpy arrays (RSW frame, SI units) and write one PNG
each; they do not call the C core, so they can plot any source of data. The
figures follow Cho, Park & Choi (2008): Fig. 1 (3-D trajectory with the
initial and final formations), Fig. 2 (thrust profiles) and, in place of
their Fig. 3 (closed form vs Fourier-series solution), the difference between
the closed-form thrust and an independent numerical solution of the same
optimal-control problem. The closed-loop figures (``plot_gc_*``) follow Dumitriu, Lima &
Udrea (2005), Figs. 2-4, plus the final-error history.
"""

from __future__ import annotations

import os
from typing import Sequence

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

# PNG metadata without the matplotlib version string: same data -> same file.
_PNG_METADATA = {"Software": None}
_AXES = ("x (radial)", "y (along-track)", "z (normal)")


def _save(fig: Figure, path: str) -> str:
    FigureCanvasAgg(fig)
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    fig.savefig(path, dpi=110, metadata=_PNG_METADATA)
    return path


def plot_trajectory_3d(path: str, reconfiguration_rsw: np.ndarray, initial_formation_rsw: np.ndarray,
                       final_formation_rsw: np.ndarray, title: str = "") -> str:
    """Fig. 1: 3-D RSW trajectory [m].

    Args:
        path: PNG file to write.
        reconfiguration_rsw: (K, >=3) planned states during the manoeuvre (solid line).
        initial_formation_rsw: (K, >=3) uncontrolled initial relative orbit (thin line).
        final_formation_rsw: (K, >=3) uncontrolled final relative orbit (thin line).
        title: figure title.

    The square marks the initial position (first row of reconfiguration_rsw),
    the circle the final one (last row).
    """
    rec = np.asarray(reconfiguration_rsw, dtype=float)
    ini = np.asarray(initial_formation_rsw, dtype=float)
    fin = np.asarray(final_formation_rsw, dtype=float)
    fig = Figure(figsize=(7.0, 6.0))
    ax = fig.add_subplot(projection="3d")
    ax.plot(ini[:, 0], ini[:, 1], ini[:, 2], lw=0.8, color="tab:gray", label="initial formation")
    ax.plot(fin[:, 0], fin[:, 1], fin[:, 2], lw=0.8, color="tab:blue", label="final formation")
    ax.plot(rec[:, 0], rec[:, 1], rec[:, 2], lw=2.0, color="tab:red", label="reconfiguration")
    ax.scatter([rec[0, 0]], [rec[0, 1]], [rec[0, 2]], marker="s", s=50, color="k", label="initial position")
    ax.scatter([rec[-1, 0]], [rec[-1, 1]], [rec[-1, 2]], marker="o", s=50, color="k",
               facecolors="none", label="final position")
    ax.set_xlabel(_AXES[0] + " [m]")
    ax.set_ylabel(_AXES[1] + " [m]")
    ax.set_zlabel(_AXES[2] + " [m]")
    ax.legend(loc="upper left", fontsize="small")
    if title:
        ax.set_title(title)
    return _save(fig, path)


def _three_panels(path: str, theta_rad: np.ndarray, values: np.ndarray, ylabel: Sequence[str],
                  title: str) -> str:
    theta = np.asarray(theta_rad, dtype=float)
    vals = np.asarray(values, dtype=float)
    fig = Figure(figsize=(7.0, 7.0))
    axes = fig.subplots(3, 1, sharex=True)
    for i, ax in enumerate(axes):
        ax.plot(theta, vals[:, i], lw=1.2)
        ax.set_ylabel(ylabel[i])
        ax.grid(True, lw=0.3)
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
    axes[-1].set_xlabel("true anomaly theta [rad]")
    if title:
        axes[0].set_title(title)
    fig.tight_layout()
    return _save(fig, path)


def plot_thrust(path: str, theta_rad: np.ndarray, thrust_rsw: np.ndarray, title: str = "") -> str:
    """Fig. 2: thrust acceleration components Tx, Ty, Tz [m/s^2] (RSW) against theta [rad]."""
    return _three_panels(path, theta_rad, thrust_rsw,
                         ("Tx [m/s^2]", "Ty [m/s^2]", "Tz [m/s^2]"), title)


def plot_thrust_difference(path: str, theta_rad: np.ndarray, difference_rsw: np.ndarray,
                           title: str = "") -> str:
    """Fig. 3 replacement: closed-form minus numerical thrust, per RSW axis [m/s^2]."""
    return _three_panels(path, theta_rad, difference_rsw,
                         ("dTx [m/s^2]", "dTy [m/s^2]", "dTz [m/s^2]"), title)


# ---------------------------------------------------------------------------
# Closed-loop figures of ``ffcore gc --plots`` (Dumitriu, Lima & Udrea 2005, Figs. 2-4)
# ---------------------------------------------------------------------------
def plot_gc_trajectories_xy(path: str, positions_ipq: np.ndarray, names: Sequence[str],
                            targets_ipq: np.ndarray = None, title: str = "") -> str:
    """Fig. 2: relative trajectories projected on the x-y plane of the inertial IPQ (ECI) axes.

    Args:
        positions_ipq: (K, N, >=2) positions relative to the LVLH origin [m], IPQ axes.
        names: N labels.
        targets_ipq: optional (N, >=2) final target positions [m], IPQ axes (crosses).
    """
    pos = np.asarray(positions_ipq, dtype=float)
    fig = Figure(figsize=(7.0, 6.0))
    ax = fig.add_subplot()
    for i, name in enumerate(names):
        line, = ax.plot(pos[:, i, 0], pos[:, i, 1], lw=1.2, label=name)
        ax.plot(pos[0, i, 0], pos[0, i, 1], "s", color=line.get_color(), ms=5)
        ax.plot(pos[-1, i, 0], pos[-1, i, 1], "o", color=line.get_color(), ms=5, mfc="none")
        if targets_ipq is not None:
            ax.plot(targets_ipq[i, 0], targets_ipq[i, 1], "x", color=line.get_color(), ms=8)
    ax.plot([0.0], [0.0], "k+", ms=10, label="LVLH origin (VSC4)")
    ax.set_xlabel("x_IPQ [m]")
    ax.set_ylabel("y_IPQ [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize="small")
    ax.set_title(title or ("Relative trajectories, x-y projection in IPQ\n(square: start, circle: end"
                           + (", cross: target)" if targets_ipq is not None else ")")))
    return _save(fig, path)


def plot_gc_distances(path: str, time_s: np.ndarray, distances_m: np.ndarray,
                      labels: Sequence[str], rho_min_m: float = None, title: str = "") -> str:
    """Fig. 3: inter-spacecraft distances [m] against time [s], with rho_min if given."""
    t = np.asarray(time_s, dtype=float)
    d = np.asarray(distances_m, dtype=float)
    fig = Figure(figsize=(7.0, 4.5))
    ax = fig.add_subplot()
    for k, label in enumerate(labels):
        ax.plot(t, d[:, k], lw=1.2, label=label)
    if rho_min_m is not None:
        ax.axhline(rho_min_m, color="k", ls=":", lw=1.0, label="rho_min = %g m" % rho_min_m)
    ax.set_xlabel("time since perigee [s]")
    ax.set_ylabel("distance [m]")
    ax.set_yscale("log")
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize="small")
    ax.set_title(title or "Inter-spacecraft distances")
    fig.tight_layout()
    return _save(fig, path)


def plot_gc_controls(path: str, time_s: np.ndarray, controls_mps2: np.ndarray, axes_names: Sequence[str],
                     title: str = "") -> str:
    """Fig. 4: one spacecraft's applied control accelerations [m/s^2] against time (step plot).

    Args:
        time_s: (K,) truth-step boundaries [s]; controls_mps2: (K-1, 3) held on each interval.
    """
    t = np.asarray(time_s, dtype=float)
    u = np.asarray(controls_mps2, dtype=float)
    fig = Figure(figsize=(7.0, 7.0))
    axes = fig.subplots(3, 1, sharex=True)
    for i, ax in enumerate(axes):
        ax.step(t[:-1], u[:, i], where="post", lw=0.9)
        ax.set_ylabel(axes_names[i])
        ax.grid(True, lw=0.3)
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
    axes[-1].set_xlabel("time since perigee [s]")
    axes[0].set_title(title)
    fig.tight_layout()
    return _save(fig, path)


def plot_gc_error_history(path: str, time_s: np.ndarray, position_error_m: np.ndarray,
                          velocity_error_mps: np.ndarray, names: Sequence[str], title: str = "") -> str:
    """Final-error history: each spacecraft's distance to its target relative orbit [m] and the
    velocity difference [m/s] against time (log scale), ending at the final errors."""
    t = np.asarray(time_s, dtype=float)
    ep = np.asarray(position_error_m, dtype=float)
    ev = np.asarray(velocity_error_mps, dtype=float)
    fig = Figure(figsize=(7.0, 6.0))
    ax1, ax2 = fig.subplots(2, 1, sharex=True)
    for i, name in enumerate(names):
        ax1.plot(t, np.maximum(ep[:, i], 1e-12), lw=1.1, label=name)
        ax2.plot(t, np.maximum(ev[:, i], 1e-15), lw=1.1, label=name)
    ax1.axhline(0.1, color="k", ls=":", lw=1.0, label="0.1 m (paper)")
    ax2.axhline(0.05e-3, color="k", ls=":", lw=1.0, label="0.05 mm/s (paper)")
    for ax, lab in ((ax1, "position error [m]"), (ax2, "velocity error [m/s]")):
        ax.set_yscale("log")
        ax.set_ylabel(lab)
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize="small")
    ax2.set_xlabel("time since perigee [s]")
    ax1.set_title(title or "Error against the target relative orbit")
    fig.tight_layout()
    return _save(fig, path)
