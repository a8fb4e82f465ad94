"""A figure like the seed paper's: per degree, the aligned demonstrations, their mean and a new trajectory.

The figure is drawn on a bare :class:`matplotlib.figure.Figure`, which
renders PNG with the Agg canvas, so no pyplot state or GUI backend is touched.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from foonql.errors import MotionError
from foonql.motion.degrees import DEGREES
from foonql.motion.model import MotionModel
from foonql.motion.trajectory import Trajectory

__all__ = ["plot_generation"]

_UNITS = {"x": "m", "y": "m", "z": "m", "phi": "rad", "theta": "rad", "psi": "rad"}


def plot_generation(model: MotionModel, trajectory: Trajectory, path: str | Path, dpi: int = 110) -> Path:
    """Draw the model's aligned demonstrations (grey), mean (black) and ``trajectory`` (red).

    One panel per degree, over the time steps 1..T, in demonstration units;
    the trajectory's constraints are marked. The PNG goes to ``path``.
    """
    if trajectory.values.shape != model.mean.shape:
        raise MotionError(
            f"Expected a trajectory of shape {model.mean.shape} for the {model.motion_type!r} "
            f"model, got {trajectory.values.shape}."
        )
    from matplotlib.collections import LineCollection  # imported when first drawn: matplotlib takes 0.4 s
    from matplotlib.figure import Figure

    demonstrations = model.aligned_demonstrations()
    mean = model.mean_trajectory()
    times = trajectory.times
    figure = Figure(figsize=(8, 11))
    figure.subplots_adjust(left=0.11, right=0.97, bottom=0.05, top=0.965, hspace=0.12)  # fixed: no layout pass
    axes = figure.subplots(len(DEGREES), 1, sharex=True)
    for column, (axis, name) in enumerate(zip(axes, DEGREES)):
        # the demonstrations as one artist, not a line each: fewer objects to draw and to collect
        curves = demonstrations[:, :, column]
        segments = np.stack([np.broadcast_to(times, curves.shape), curves], axis=-1)
        axis.add_collection(LineCollection(segments, colors="0.7", linewidths=0.6))
        axis.plot(times, mean[:, column], color="black", linewidth=1.4, label="mean")
        axis.plot(times, trajectory.values[:, column], color="tab:red", linewidth=1.4,
                  label="generated")
        points = [(t, pose[name]) for t, pose in trajectory.constraints.items() if name in pose]
        if points:
            axis.plot(*zip(*points), "o", color="tab:red", markerfacecolor="none", markersize=8,
                      label="constraint")
        axis.set_ylabel(f"{name} ({_UNITS[name]})")
        axis.grid(True, linewidth=0.3)
    axes[0].legend(loc="upper right", fontsize="small", ncol=3)
    weight = "" if trajectory.lam is None else f" (lambda = {trajectory.lam:g})"
    axes[0].set_title(f"{model.motion_type}: {model.n_trials} aligned demonstrations, "
                      f"mean and a generated trajectory{weight}")
    axes[-1].set_xlabel("time step t")
    path = Path(path)
    figure.savefig(path, dpi=dpi)
    return path
