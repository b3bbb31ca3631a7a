"""Goals from Python: every kind solved and checked by numpy against its definition (FK by
Robot.fk), lists of goals in solve_batch, the goal's own measures in the results, and bad values
and unsupported backends as ValueError."""

import numpy as np
import pytest

import screwik
from conftest import random_configuration


def rotation_vector(R):
    """The rotation vector of R (angle in [0, pi)), by numpy."""
    angle = np.arccos(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0))
    if angle < 1e-12:
        return np.zeros(3)
    axis = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return angle * axis / np.linalg.norm(axis)


def turn_about_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@pytest.fixture(scope="module")
def ur5():
    return screwik.load_robot("ur5")


@pytest.fixture(scope="module")
def reachable(ur5):
    rng = np.random.default_rng(21)
    return [ur5.fk(random_configuration(ur5, rng)) for _ in range(5)]


def test_position_orientation_and_axis_goals_are_met(ur5, reachable):
    solver = screwik.Solver(ur5)
    tol_pos = 1e-9 * ur5.length_scale
    for T in reachable:
        p, R = T[:3, 3], T[:3, :3]
        result = solver.solve(screwik.Goal.position(p))
        assert result.converged
        assert np.linalg.norm(ur5.fk(result.q)[:3, 3] - p) <= tol_pos * 1.0001
        result = solver.solve(screwik.Goal.orientation(R))
        assert result.converged
        assert np.linalg.norm(ur5.fk(result.q)[:3, :3] - R) <= 1e-9 * 1.0001
        goal = screwik.Goal.axis(p, [0, 0, 1], R[:, 2])
        result = solver.solve(goal)
        assert result.converged
        reached = ur5.fk(result.q)
        assert np.linalg.norm(reached[:3, :3] @ [0, 0, 1] - R[:, 2]) <= 1e-9 * 1.0001
        assert np.linalg.norm(reached[:3, 3] - p) <= tol_pos * 1.0001
        assert goal.kind == "axis"


def test_bounded_and_weighted_goals_meet_their_component_test(ur5, reachable):
    """A pose turned by 1 rad about the tool's z: reached with that rotation free, in the tool
    frame (bounds and weights), checked by numpy's log-map error."""
    solver = screwik.Solver(ur5)
    tol = 1e-9
    for T in reachable:
        goal_pose = T.copy()
        goal_pose[:3, :3] = T[:3, :3] @ turn_about_z(1.0)
        for goal in (screwik.Goal.bounded(goal_pose, [0, 0, 0, 0, 0, np.inf]),
                     screwik.Goal.weighted(goal_pose, [1, 1, 1, 1, 1, 0])):
            result = solver.solve(goal)
            assert result.converged, goal
            reached = ur5.fk(result.q)
            R_e = goal_pose[:3, :3]
            e_position = R_e.T @ (reached[:3, 3] - goal_pose[:3, 3])
            e_rotation = rotation_vector(R_e.T @ reached[:3, :3])
            assert np.all(np.abs(e_position) <= tol * ur5.length_scale * 1.0001), e_position
            assert np.all(np.abs(e_rotation[:2]) <= 1e-9), e_rotation
            # The results carry the goal's own measures.
            assert (result.err_rot, result.err_pos) == pytest.approx(goal.error(reached), abs=1e-15)
        # The same pose as a full pose goal is not met by the turned solution.
        assert screwik.Goal.pose(goal_pose).error(T)[0] > 0.5


def test_solve_batch_takes_a_list_of_goals(ur5, reachable):
    solver = screwik.Solver(ur5)
    goals = [screwik.Goal.position(T[:3, 3]) for T in reachable]
    goals += [screwik.Goal.bounded(T, [1.0, 1.0, 1.0, 0.01, 0.01, 0.01], "base") for T in reachable]
    batch = solver.solve_batch(goals, threads=2)
    assert batch.converged.all()
    for i, goal in enumerate(goals):
        err_rot, err_pos = goal.error(ur5.fk(batch.q[i]))
        assert batch.err_rot[i] == pytest.approx(err_rot, abs=1e-15)
        assert batch.err_pos[i] == pytest.approx(err_pos, abs=1e-12)
    with pytest.raises(ValueError, match=r"targets\[1\] is not a Goal"):
        solver.solve_batch([goals[0], reachable[0]])


def test_goal_fields_round_trip(ur5, reachable):
    T = reachable[0]
    goal = screwik.Goal.weighted(T, [1, 2, 3, 0, 0.5, 1], frame="base")
    assert goal.kind == "weighted" and goal.frame == "base"
    np.testing.assert_array_equal(goal.weights, [1, 2, 3, 0, 0.5, 1])
    np.testing.assert_array_equal(goal.bounds, [0, 0, 0, np.inf, 0, 0])
    np.testing.assert_allclose(goal.transform, T)
    box = screwik.Goal.bounded(T, [1, 1, 1, 0, 0, np.inf])
    np.testing.assert_array_equal(box.weights, [1, 1, 1, 1, 1, 0])
    assert "bounded" in repr(box)


def test_bad_goals_and_unsupported_backends_are_value_errors(ur5, reachable):
    T = reachable[0]
    with pytest.raises(ValueError, match=r"bounds\[2\] \(z\)"):
        screwik.Goal.bounded(T, [1, 1, -1, 0, 0, 0])
    with pytest.raises(ValueError, match="NaN"):
        screwik.Goal.bounded(T, [1, 1, np.nan, 0, 0, 0])
    with pytest.raises(ValueError, match="infinite"):
        screwik.Goal.weighted(T, [1, 1, np.inf, 0, 0, 0])
    with pytest.raises(ValueError, match="6 values"):
        screwik.Goal.weighted(T, [1, 1, 1])
    with pytest.raises(ValueError, match="'tool' or 'base'"):
        screwik.Goal.weighted(T, [1] * 6, frame="world")
    with pytest.raises(ValueError, match="unit vector"):
        screwik.Goal.axis(T[:3, 3], [0, 0, 2], [0, 0, 1])
    with pytest.raises(ValueError, match="SO\\(3\\)"):
        screwik.Goal.orientation(2 * np.eye(3))
    with pytest.raises(ValueError, match="'ccd' cannot solve the 'bounded' goal"):
        screwik.Solver(ur5, "ccd").solve(screwik.Goal.bounded(T, [1, 1, 1, 0, 0, 0]))
