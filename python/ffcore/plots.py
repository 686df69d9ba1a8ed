"""Figures of ``ffcore validate --plots`` (matplotlib, Agg canvas, no display).

The functions take plain numpy arrays (RSW frame, SI units) and write one PNG
each; they do not call the C core, so they can plot any source of data. The
figures follow Cho, Park & Choi (2008): Fig. 1 (3-D trajectory with the
initial and final formations), Fig. 2 (thrust profiles) and, in place of
their Fig. 3 (closed form vs Fourier-series solution), the difference between
the closed-form thrust and an independent numerical solution of the same
optimal-control problem.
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
