"""Choosing among solutions from Python: select, solve_all and posture, each checked by FK and by
measures computed here with numpy (wrapped joint distances, Liegeois' joint-limit cost)."""

import numpy as np
import pytest

import screwik
from conftest import URDFS, pose_errors, random_configuration

UNBOUNDED = float("inf")  # no time budget: restarts alone bound a search, which is reproducible


def wrapped_distance(a, b):
    """The joint-space distance with every difference taken modulo 2 pi (UR5's joints are all
    revolute, and a whole turn is the same posture)."""
    d = np.mod(np.asarray(a) - np.asarray(b) + np.pi, 2 * np.pi) - np.pi
    return float(np.linalg.norm(d))


def assert_reached(robot, q, target):
    err_rot, err_pos = pose_errors(robot, q, target)
    assert err_rot <= 1.0001e-9 and err_pos <= 1.0001e-9 * robot.length_scale, (err_rot, err_pos)


def panda():
    if not screwik.urdf_support():
        pytest.skip("built without urdfdom")
    return screwik.load_robot(str(URDFS / "panda.urdf"))  # 7 joints, every one limited


def liegeois_cost(robot, q):
    lower, upper = robot.limits[:, 0], robot.limits[:, 1]
    return float(np.mean(((q - (lower + upper) / 2) / (upper - lower)) ** 2))


def test_closest_is_never_farther_from_the_seed_than_first(ur5, rng):
    first = screwik.Solver(ur5, time_budget_ms=UNBOUNDED, max_restarts=60)
    closest = screwik.Solver(ur5, time_budget_ms=UNBOUNDED, max_restarts=60, select="closest")
    d_first, d_closest = [], []
    for _ in range(8):
        target = ur5.fk(random_configuration(ur5, rng))
        seed = random_configuration(ur5, rng)
        a, b = first.solve(target, seed), closest.solve(target, seed)
        assert a.converged and b.converged
        assert_reached(ur5, b.q, target)
        assert a.selected_by == "first" and b.selected_by == "closest"
        assert a.solutions_seen == 1 and b.solutions_seen >= 1
        d_first.append(wrapped_distance(a.q, seed))
        d_closest.append(wrapped_distance(b.q, seed))
    # first's solution is among those closest searched (the same restarts, in the same order).
    assert all(c <= f + 1e-3 for c, f in zip(d_closest, d_first)), (d_closest, d_first)
    assert sum(d_closest) < sum(d_first)


def test_solve_all_returns_distinct_solutions_of_the_target(ur5, rng):
    solver = screwik.Solver(ur5, time_budget_ms=UNBOUNDED, max_restarts=200)
    for _ in range(3):
        target = ur5.fk(random_configuration(ur5, rng))
        solutions = solver.solve_all(target)
        # A generic UR5 pose has 8 branches (Hawkins' closed form; tests/core compares them).
        assert 6 <= len(solutions) <= 8, len(solutions)
        for q in solutions:
            assert_reached(ur5, q, target)
        for i in range(len(solutions)):
            for j in range(i):
                assert wrapped_distance(solutions[i], solutions[j]) > 1e-3
    far = np.eye(4)
    far[0, 3] = 1e5
    assert screwik.Solver(ur5, max_restarts=3).solve_all(far) == []


def test_preferred_posture_lowers_the_joint_limit_cost_and_keeps_the_pose(rng):
    arm = panda()
    plain = screwik.Solver(arm, time_budget_ms=UNBOUNDED)
    posture = screwik.Solver(arm, time_budget_ms=UNBOUNDED, posture="preferred")
    steps = 0
    for _ in range(6):
        target = arm.fk(random_configuration(arm, rng))
        a, b = plain.solve(target), posture.solve(target)
        assert a.converged and b.converged
        assert_reached(arm, b.q, target)
        assert liegeois_cost(arm, b.q) <= liegeois_cost(arm, a.q) + 1e-12
        steps += b.posture_steps
    assert steps > 0


def test_a_preferred_configuration_is_approached(rng):
    arm = panda()
    preferred = random_configuration(arm, rng)
    target = arm.fk(random_configuration(arm, rng))
    plain = screwik.Solver(arm, time_budget_ms=UNBOUNDED).solve(target)
    toward = screwik.Solver(arm, time_budget_ms=UNBOUNDED, posture="preferred", preferred=preferred,
                            posture_weights=np.ones(arm.dof)).solve(target)
    assert toward.converged
    assert_reached(arm, toward.q, target)
    assert np.linalg.norm(toward.q - preferred) <= np.linalg.norm(plain.q - preferred) + 1e-12


@pytest.mark.parametrize("options, match", [
    ({"select": "best"}, "select must be one of 'first', 'closest'"),
    ({"select": 3}, "select must be one of"),
    ({"posture": "upright"}, "posture must be one of 'none', 'preferred', 'manipulability'"),
    ({"preferred": [0.0, 0.0]}, "preferred needs 6 joint values"),
    ({"preferred": [0.0, 0.0, 0.0, np.nan, 0.0, 0.0]}, "preferred: value 3 is NaN"),
    ({"posture_weights": [1.0, 1.0, -1.0, 1.0, 1.0, 1.0]}, "option 'posture_weights' value 3"),
    ({"max_posture_steps": -1}, "option 'max_posture_steps' must be an integer >= 0"),
])
def test_bad_selection_and_posture_options_are_value_errors(ur5, options, match):
    with pytest.raises(ValueError, match=match):
        screwik.Solver(ur5, **options)
