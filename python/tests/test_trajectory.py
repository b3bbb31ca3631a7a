"""Tracking a timed path from Python (Solver.solve_trajectory), checked against the joint path the
poses were made from by FK: the same joint values, its velocity and its zero acceleration."""

import numpy as np
import pytest

import screwik
from conftest import pose_errors

# A generic UR5 configuration (no joint near a singularity) and the joint motion of the path.
Q_START = np.array([0.4, -1.1, 1.3, -0.9, 1.2, 0.3])
MOTION = np.array([0.3, -0.2, 0.25, 0.2, -0.3, 0.4])  # rad over the path


def linear_path(robot, times):
    """Poses by FK along q(t) = Q_START + (t / t_end) MOTION, and that q(t)."""
    q = Q_START + np.outer(times / times[-1], MOTION)
    return np.stack([robot.fk(row) for row in q]), q


def wrapped(d):
    return np.mod(d + np.pi, 2 * np.pi) - np.pi


def uneven_times(count, rng):
    """Increasing times about 10 ms apart, each step between 5 and 15 ms."""
    return np.concatenate([[0.0], np.cumsum(rng.uniform(0.005, 0.015, count - 1))])


def test_a_path_is_tracked_on_the_branch_it_was_made_from(ur5, rng):
    times = uneven_times(101, rng)
    poses, q_true = linear_path(ur5, times)
    solver = screwik.Solver(ur5)
    track = solver.solve_trajectory(times, poses, seed=Q_START + 0.01)
    assert len(track) == 101 and track.converged_count == 101
    assert track.converged.all() and track.status == ["converged"] * 101
    assert track.jumps == 0 and not track.jump.any() and track.branch_changes == []
    assert set(track.phase) == {"warm_start"}
    np.testing.assert_array_equal(track.t, times)
    assert np.abs(wrapped(track.q - q_true)).max() < 1e-7
    for q, pose, err_rot, err_pos in zip(track.q, poses, track.err_rot, track.err_pos):
        measured = pose_errors(ur5, q, pose)
        assert measured[0] <= 1.0001e-9 and measured[1] <= 1.0001e-9 * ur5.length_scale
        assert err_rot == pytest.approx(measured[0], abs=1e-12)
        assert err_pos == pytest.approx(measured[1], abs=1e-9)
    achieved = np.stack([ur5.fk(q)[:3, 3] for q in track.q])
    np.testing.assert_allclose(track.achieved_position, achieved, atol=1e-9)
    assert (track.solve_us > 0).all() and (track.iterations >= 0).all()
    assert track.median_solve_us > 0 and track.mean_solve_us > 0


def test_velocities_and_accelerations_are_those_of_the_joint_path(ur5, rng):
    times = uneven_times(60, rng)
    poses, _ = linear_path(ur5, times)
    track = screwik.Solver(ur5).solve_trajectory(times, poses, seed=Q_START)
    # q(t) is linear in t: a constant velocity and no acceleration, which the differences recover
    # to the solver's precision divided by the step (and its square).
    np.testing.assert_allclose(track.velocity, np.tile(MOTION / times[-1], (60, 1)), atol=1e-6)
    np.testing.assert_allclose(track.acceleration, 0.0, atol=1e-3)
    # And they are the documented differences of the q returned, on the uneven times.
    q, t = track.q, times[:, None]
    central = (q[2:] - q[:-2]) / (t[2:] - t[:-2])
    np.testing.assert_allclose(track.velocity[1:-1], central, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(track.velocity[0], (q[1] - q[0]) / (t[1] - t[0]), rtol=1e-12)
    h0, h1 = t[1:-1] - t[:-2], t[2:] - t[1:-1]
    second = 2 * ((q[2:] - q[1:-1]) / h1 - (q[1:-1] - q[:-2]) / h0) / (h0 + h1)
    np.testing.assert_allclose(track.acceleration[1:-1], second, rtol=1e-9, atol=1e-9)
    np.testing.assert_array_equal(track.acceleration[0], track.acceleration[1])
    np.testing.assert_array_equal(track.acceleration[-1], track.acceleration[-2])


def test_two_poses_have_their_velocity_and_zero_acceleration(ur5):
    times = np.array([0.0, 1.0])
    poses, _ = linear_path(ur5, times)
    track = screwik.Solver(ur5).solve_trajectory(times, poses, seed=Q_START)
    assert track.converged.all()
    np.testing.assert_allclose(track.velocity, np.tile(MOTION, (2, 1)), atol=1e-6)
    np.testing.assert_array_equal(track.acceleration, np.zeros((2, 6)))


def test_a_jump_of_the_path_is_reported_where_it_happens(ur5):
    times = np.linspace(0.0, 0.4, 41)
    poses, _ = linear_path(ur5, times)
    # From point 20 on, the path is made from configurations whose shoulder is 1.2 rad away: a
    # discontinuity of the joint path that the tracker must report, not hide.
    shifted = Q_START + np.outer(times / times[-1], MOTION) + np.array([0, 1.2, 0, 0, 0, 0])
    poses[20:] = np.stack([ur5.fk(q) for q in shifted[20:]])
    track = screwik.Solver(ur5).solve_trajectory(times, poses, seed=Q_START)
    assert track.converged.all()
    assert np.flatnonzero(track.jump).tolist() == [20] and track.jumps == 1
    assert track.branch_changes == [20] and track.branch_change[20]
    for q, pose in zip(track.q, poses):
        err_rot, err_pos = pose_errors(ur5, q, pose)
        assert err_rot <= 1.0001e-9 and err_pos <= 1.0001e-9 * ur5.length_scale


def test_positions_with_quaternions_give_the_same_track(ur5):
    times = np.linspace(0.0, 0.2, 21)
    poses, _ = linear_path(ur5, times)
    rows = []
    for pose in poses:
        R = pose[:3, :3]
        w = np.sqrt(max(0.0, 1 + np.trace(R))) / 2  # the rotations of this path are far from pi
        xyz = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (4 * w)
        rows.append([*pose[:3, 3], w, *xyz])
    solver = screwik.Solver(ur5)
    a = solver.solve_trajectory(times, poses, seed=Q_START)
    b = solver.solve_trajectory(times, np.array(rows), seed=Q_START)
    assert b.converged.all()
    np.testing.assert_allclose(a.q, b.q, atol=1e-7)


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda t, p, kw: (t[::-1], p, kw), "increas"),
        (lambda t, p, kw: (t[:5], p, kw), "one time per pose"),
        (lambda t, p, kw: (t[:1], p[:1], kw), "two"),
        (lambda t, p, kw: (np.where(np.arange(len(t)) == 3, np.nan, t), p, kw), "times[3]"),
        (lambda t, p, kw: (t, p[:, :3, :], kw), "poses must be"),
        (lambda t, p, kw: (t, np.where(np.arange(16).reshape(4, 4) == 0, 2.0, p), kw), "poses[0]"),
        (lambda t, p, kw: (t, p, dict(kw, jump_rad=0.0)), "jump"),
        (lambda t, p, kw: (t, p, dict(kw, near_restarts=-1)), "near"),
        (lambda t, p, kw: (t, p, dict(kw, seed=np.zeros(5))), "seed"),
    ],
)
def test_bad_paths_and_options_are_value_errors(ur5, change, message):
    times = np.linspace(0.0, 0.1, 11)
    poses, _ = linear_path(ur5, times)
    t, p, kwargs = change(times, poses, {})
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        screwik.Solver(ur5).solve_trajectory(t, p, **kwargs)
