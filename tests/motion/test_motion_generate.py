"""Constrained generation, the paper's example and its error cases."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from foonql.errors import MotionError
from foonql.motion import DEGREES, default_library, generate_trajectory
from foonql.motion.generate import meet_constraints

PAPER = {1: {"x": 1.0, "y": 0.5}, 490: {"x": 0.3, "y": 0.3}}


@pytest.fixture(scope="module")
def pour():
    return default_library().lookup("pour")


def test_the_papers_example_meets_both_constraints(pour):
    assert pour.length == 500 and pour.n_trials == 20
    path = generate_trajectory(pour, PAPER, lam=1e-6)
    assert path.values.shape == (500, 6) and path.times.tolist() == list(range(1, 501))
    np.testing.assert_allclose(path.values[0, :2], [1.0, 0.5], atol=1e-3)
    np.testing.assert_allclose(path.values[489, :2], [0.3, 0.3], atol=1e-3)
    assert path.constraint_error() < 1e-3


def test_unconstrained_degrees_equal_the_mean_trajectory(pour):
    path = generate_trajectory(pour, PAPER, lam=1e-6)
    np.testing.assert_allclose(path.values[:, 2:], pour.mean_trajectory()[:, 2:], atol=1e-12)
    assert not np.allclose(path.values[:, :2], pour.mean_trajectory()[:, :2], atol=1e-2)


def test_no_constraints_give_the_mean(pour):
    np.testing.assert_allclose(generate_trajectory(pour, {}).values, pour.mean_trajectory(), atol=1e-12)


def test_one_constraint_shifts_the_mean_by_a_constant(pour):
    path = generate_trajectory(pour, {250: {"z": 0.4}})
    shift = path.values[:, 2] - pour.mean_trajectory()[:, 2]
    np.testing.assert_allclose(shift, shift[0], atol=1e-12)
    assert path.values[249, 2] == pytest.approx(0.4)


def test_an_angle_constraint_is_met_in_radians(pour):
    path = generate_trajectory(pour, {1: {"theta": 0.0}, 400: {"theta": 1.5}})
    assert path.values[399, 4] == pytest.approx(1.5, abs=1e-3)
    assert np.abs(path.values[:, 3:]).max() < np.pi


def test_a_larger_lambda_trades_the_constraints_for_the_prior(pour):
    tight = generate_trajectory(pour, PAPER, lam=1e-6)
    loose = generate_trajectory(pour, PAPER, lam=10.0)
    assert loose.constraint_error() > 10 * tight.constraint_error()
    mean = pour.mean_trajectory()[:, :2]
    shape_change = lambda path: np.ptp(path.values[:, :2] - mean, axis=0).sum()  # noqa: E731
    assert shape_change(loose) < shape_change(tight)


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(sorted(default_library().types)), st.floats(0.0, 1.0), st.floats(0.0, 1.0),
       st.floats(0.0, 1.0))
def test_start_and_target_positions_inside_the_demonstrated_range_are_met(name, a, b, c):
    model = default_library().lookup(name)
    demos = model.aligned_demonstrations()
    low_start, high_start = demos[:, 0, :3].min(axis=0), demos[:, 0, :3].max(axis=0)
    low_end, high_end = demos[:, -1, :3].min(axis=0), demos[:, -1, :3].max(axis=0)
    start = low_start + np.array([a, b, c]) * (high_start - low_start)
    end = low_end + np.array([c, a, b]) * (high_end - low_end)
    path = generate_trajectory(model, {1: dict(zip(DEGREES, start)), model.length: dict(zip(DEGREES, end))})
    assert path.constraint_error() < 5e-3


@pytest.mark.parametrize("constraints, lam, message", [
    ({0: {"x": 1.0}}, 1e-6, r"time step in 1\.\.500, got 0"),
    ({501: {"x": 1.0}}, 1e-6, r"time step in 1\.\.500, got 501"),
    ({2.5: {"x": 1.0}}, 1e-6, r"got 2\.5"),
    ({True: {"x": 1.0}}, 1e-6, r"got True"),
    ({1: {"w": 1.0}}, 1e-6, r"Unknown degree 'w'"),
    ({1: {"x": float("nan")}}, 1e-6, r"finite value for x"),
    ({1: {"phi": 3.2}}, 1e-6, r"phi at t=1 inside \(-pi, pi\)"),
    (PAPER, 0.0, r"lambda > 0, got 0\.0"),
    (PAPER, -1e-6, r"lambda > 0"),
    (PAPER, float("inf"), r"lambda > 0"),
])
def test_bad_constraints_or_lambda_raise(pour, constraints, lam, message):
    with pytest.raises(MotionError, match=message):
        generate_trajectory(pour, constraints, lam)


def test_a_singular_system_raises(pour):
    vague = dataclasses.replace(pour, weight_cov=pour.weight_cov * 1e30)
    with pytest.raises(MotionError, match="singular"):
        generate_trajectory(vague, PAPER, lam=1e-6)


def test_the_trajectory_is_read_only_and_gives_poses(pour):
    path = generate_trajectory(pour, PAPER)
    with pytest.raises(ValueError):
        path.values[0, 0] = 0.0
    assert path.pose(490)["x"] == pytest.approx(0.3, abs=1e-3)
    with pytest.raises(IndexError):
        path.pose(501)


def test_constraint_values_must_be_numbers_in_mappings(pour):
    with pytest.raises(MotionError, match="a number for x at t=1, got 'far'"):
        generate_trajectory(pour, {1: {"x": "far"}})
    with pytest.raises(MotionError, match="a mapping degree -> value at t=1, got list"):
        generate_trajectory(pour, {1: [("x", 1.0)]})


def test_a_degree_without_harmonics_is_shifted_to_meet_its_constraint():
    from foonql.motion import fit_motion_model, generate_demonstrations

    trials = [trial[::5].copy() for trial in generate_demonstrations("pour", n_trials=6)]
    for trial in trials:
        trial[:, 5] = 0.1
    model = fit_motion_model(trials, "pour", length=80)
    assert model.n_harmonics[5] == 0
    path = generate_trajectory(model, {40: {"psi": 0.3}})
    np.testing.assert_allclose(path.values[:, 5], 0.3, atol=1e-12)


def test_meet_constraints_bends_an_overconstrained_scoop_onto_every_key_point_and_keeps_its_shape_between():
    model = default_library().lookup("scoop")
    keys = {1: {"x": 0.0, "z": 0.0}, 150: {"x": 0.05, "z": -0.06}, 195: {"x": 0.0, "z": -0.06},
            235: {"x": -0.05, "z": -0.06}, 500: {"x": 0.0, "z": 0.1}}
    fitted = generate_trajectory(model, keys).values
    misses = [abs(fitted[t - 1, 0] - pose["x"]) for t, pose in keys.items()]
    assert max(misses) > 0.005  # three harmonics of x cannot meet five points
    bent = meet_constraints(fitted, keys)
    for t, pose in keys.items():
        assert bent[t - 1, 0] == pytest.approx(pose["x"], abs=1e-9)
        assert bent[t - 1, 2] == pytest.approx(pose["z"], abs=1e-9)
    assert np.array_equal(bent[:, 1], fitted[:, 1])  # an unconstrained degree is untouched
    between = np.diff(bent[150:195, 0] - fitted[150:195, 0])
    assert np.all(between >= -1e-12) or np.all(between <= 1e-12)  # the correction blends monotonically
