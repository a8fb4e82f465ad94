r"""Constrained generation of a new trajectory from a motion model (the paper's "Motion Generating").

For each degree d with constraints e_s(d) at time steps t_s (s = 1..S), the
new trajectory is

.. math:: f(d, t) = \bar g(d, t) + c_0(d) + \sum_m c_m(d)\, g_m(d, t),

with c and the offset c_0 minimising
:math:`\sum_s (e_s - \bar g(t_s) - c_0 - c^T g(t_s))^2 + \lambda (c - \mu)^T \Sigma^{-1} (c - \mu)`.
The best c_0 for a given c is the mean residual over the constraints;
putting it back centres the terms over s: with
:math:`g'_s = g(t_s) - \overline{g(t)}` and
:math:`f'_s = (e_s - \bar g(t_s)) - \overline{(e - \bar g(t))}`,

.. math:: A c = b, \quad A = \sum_s g'_s g_s'^T + \lambda \Sigma^{-1}, \quad
          b = \sum_s f'_s g'_s + \lambda \Sigma^{-1} \mu,

and then :math:`c_0 = \overline{e - \bar g(t) - c^T g(t)}` (the means over
the constraints). A degree without constraints takes c = mu and c_0 = 0.
Constraints on angles are given in radians and mapped to model space first;
angles come back through tanh.

With more constraints on a degree than it has harmonics the least-squares
fit misses some of them (a scoop's four key points in x, with three
harmonics, by up to 5 cm); :func:`meet_constraints` then bends the
generated values onto them, blending each constrained time's residual into
the next by a minimum-jerk profile.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from foonql.errors import MotionError
from foonql.motion.degrees import (
    ANGLE_SCALE,
    ANGULAR,
    DEGREES,
    angle_to_feature,
    degree_index,
    from_model_space,
)
from foonql.motion.demonstrations import minimum_jerk
from foonql.motion.model import MotionModel
from foonql.motion.trajectory import Trajectory

__all__ = ["MAX_CONDITION", "check_constraints", "solve_weights", "generate_trajectory", "meet_constraints"]

MAX_CONDITION = 1e12
"""A system A c = b whose condition number exceeds this counts as singular."""

Constraints = Mapping[int, Mapping[str, float]]


def check_constraints(constraints: Constraints, length: int) -> dict[int, dict[int, float]]:
    """Validate ``{t: {degree: value}}`` and return it as ``{degree column: {t: value}}``.

    Times are integer steps in 1..``length``; degrees are names of
    :data:`~foonql.motion.degrees.DEGREES`; values are finite numbers, angles
    inside (-pi, pi).
    """
    by_degree: dict[int, dict[int, float]] = {}
    for t, pose in constraints.items():
        if isinstance(t, bool) or not isinstance(t, (int, np.integer)) or not 1 <= t <= length:
            raise MotionError(f"Expected a constraint time step in 1..{length}, got {t!r}.")
        if not isinstance(pose, Mapping):
            raise MotionError(f"Expected a mapping degree -> value at t={t}, got {type(pose).__name__}.")
        for name, value in pose.items():
            column = degree_index(name)
            try:
                value = float(value)
            except (TypeError, ValueError):
                raise MotionError(f"Expected a number for {name} at t={t}, got {value!r}.") from None
            if not np.isfinite(value):
                raise MotionError(f"Expected a finite value for {name} at t={t}, got {value}.")
            if ANGULAR[column] and abs(value) >= ANGLE_SCALE:
                raise MotionError(f"Expected {name} at t={t} inside (-pi, pi) rad, got {value}.")
            by_degree.setdefault(column, {})[int(t)] = value
    return by_degree


def solve_weights(
    mean: np.ndarray,
    harmonics: np.ndarray,
    weight_mean: np.ndarray,
    weight_cov: np.ndarray,
    times: np.ndarray,
    targets: np.ndarray,
    lam: float,
) -> tuple[np.ndarray, float]:
    """Solve one degree's A c = b and its offset c_0 (see the module's notes).

    Parameters
    ----------
    mean : array, shape (T,)
        g_bar of the degree.
    harmonics : array, shape (M, T)
    weight_mean : array, shape (M,)
    weight_cov : array, shape (M, M)
    times : array of int, shape (S,)
        0-based time steps of the constraints.
    targets : array, shape (S,)
        e_s in model space.
    lam : float
        lambda > 0.

    Returns
    -------
    c : array, shape (M,)
    c0 : float
    """
    at_times = harmonics[:, times]
    residual = targets - mean[times]
    g_prime = at_times - at_times.mean(axis=1, keepdims=True)
    f_prime = residual - residual.mean()
    if not at_times.size:
        return np.zeros(0), float(np.mean(residual))
    try:
        precision = np.linalg.inv(weight_cov)
    except np.linalg.LinAlgError:
        raise MotionError("The weights' covariance is singular; refit the model.") from None
    a = g_prime @ g_prime.T + lam * precision
    b = g_prime @ f_prime + lam * precision @ weight_mean
    condition = np.linalg.cond(a)
    if not condition <= MAX_CONDITION:
        raise MotionError(
            f"The constraint system is singular (condition number {condition:.3g}); "
            "raise lambda or use fewer harmonics."
        )
    c = np.linalg.solve(a, b)
    c0 = float(np.mean(residual - c @ at_times))
    return c, c0


def generate_trajectory(model: MotionModel, constraints: Constraints, lam: float = 1e-6) -> Trajectory:
    """Generate a trajectory of ``model`` that meets ``constraints``.

    Parameters
    ----------
    model : MotionModel
    constraints : mapping
        ``{t: {degree: value}}``: at time step t (1..T), the degree takes the
        value (metres or radians). Any subset of degrees and times.
    lam : float
        lambda > 0, the weight of the demonstrations' prior N(mu, Sigma);
        small values meet the constraints more closely.

    Returns
    -------
    Trajectory
        T poses in demonstration units.

    Examples
    --------
    >>> from foonql.motion import default_library
    >>> pour = default_library().lookup("pour")
    >>> path = generate_trajectory(pour, {1: {"x": 1.0, "y": 0.5}, 490: {"x": 0.3, "y": 0.3}})
    >>> path.values[[0, 489], :2].round(3).tolist()
    [[1.0, 0.5], [0.3, 0.3]]
    """
    if isinstance(lam, bool) or not isinstance(lam, (int, float)) or not (np.isfinite(lam) and lam > 0.0):
        raise MotionError(f"Expected lambda > 0, got {lam!r}.")
    by_degree = check_constraints(constraints, model.length)
    features = model.mean + np.einsum("dm,dmt->td", model.weight_mean, model.harmonics)
    for column, points in by_degree.items():
        m = int(model.n_harmonics[column])
        times = np.array(sorted(points)) - 1
        targets = np.array([points[t + 1] for t in times])
        if ANGULAR[column]:
            targets = angle_to_feature(targets)
        c, c0 = solve_weights(
            model.mean[:, column], model.harmonics[column, :m], model.weight_mean[column, :m],
            model.weight_cov[column, :m, :m], times, targets, lam,
        )
        features[:, column] = model.mean[:, column] + c0 + c @ model.harmonics[column, :m]
    return Trajectory(
        motion_type=model.motion_type,
        times=np.arange(1, model.length + 1),
        values=from_model_space(features),
        degrees=DEGREES,
        constraints={int(t): {str(k): float(v) for k, v in pose.items()} for t, pose in constraints.items()},
        lam=lam,
    )


def meet_constraints(values: np.ndarray, constraints: Constraints) -> np.ndarray:
    """``values`` (T, 6), generated for ``constraints``, bent to meet each of them exactly.

    Per degree, the residual at each constrained time (value wanted less
    value generated) is blended into the next constrained time's by a
    minimum-jerk profile, held before the first and after the last, and
    added; between constraints the path keeps the model's shape. Returns a
    new array.

    >>> bent = meet_constraints(np.zeros((5, 6)), {1: {"x": 1.0}, 5: {"x": 0.0, "z": 2.0}})
    >>> bent[:, 0].round(3).tolist(), bent[:, 2].tolist()
    ([1.0, 0.896, 0.5, 0.104, 0.0], [2.0, 2.0, 2.0, 2.0, 2.0])
    """
    bent = np.array(values, dtype=float, copy=True)
    steps = np.arange(len(bent))
    for column, points in check_constraints(constraints, len(bent)).items():
        times = np.array(sorted(points)) - 1
        residual = np.array([points[t + 1] for t in times]) - bent[times, column]
        after = np.clip(np.searchsorted(times, steps, side="right"), 1, len(times) - 1) if len(times) > 1 else None
        if after is None:
            bent[:, column] += residual[0]
            continue
        before = after - 1
        span = np.maximum(times[after] - times[before], 1)
        blend = minimum_jerk((steps - times[before]) / span)
        bent[:, column] += residual[before] + blend * (residual[after] - residual[before])
    return bent
