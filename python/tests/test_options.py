"""Python accepts exactly the option values the library and the CLI accept: the one table of
tests/data/option_rules.json (docs/options.md), then what only Python can be given: integers
beyond the C++ field, bools as numbers, and strings. And the goal a result knows."""

import json
import math

import numpy as np
import pytest

import screwik
from conftest import REPOSITORY

TABLE = json.loads((REPOSITORY / "tests" / "data" / "option_rules.json").read_text())
KEYWORD = {"lambda": "lambda_"}


def table_value(value):
    return float(value) if isinstance(value, str) else value


def rows(group):
    for name, _flag, entries in TABLE[group]:
        for value, valid in entries:
            yield KEYWORD.get(name, name), table_value(value), valid


@pytest.mark.parametrize("keyword, value, valid", list(rows("solver")))
def test_solver_keywords_follow_the_table(ur5, keyword, value, valid):
    if valid:
        screwik.Solver(ur5, **{keyword: value})
    else:
        with pytest.raises(ValueError, match=f"option '{keyword}'"):
            screwik.Solver(ur5, **{keyword: value})


@pytest.mark.parametrize("keyword, value, valid", list(rows("tracking")))
def test_tracking_keywords_follow_the_table(ur5, keyword, value, valid):
    # One time for two poses: a valid option passes, and the path is refused after it.
    times, poses = np.array([0.0]), np.stack([ur5.home, ur5.home])
    expected = "one time per pose" if valid else f"option '{keyword}'"
    with pytest.raises(ValueError, match=expected):
        screwik.Solver(ur5).solve_trajectory(times, poses, **{keyword: value})


@pytest.mark.parametrize(
    "keyword, value",
    [
        ("max_iterations", 2**32),
        ("max_iterations", 2**64),
        ("max_restarts", 2**31),
        ("max_posture_steps", -(2**31) - 1),
        ("random_seed", 2**64),
        ("random_seed", -1),
        ("max_iterations", True),
        ("time_budget_ms", True),
        ("time_budget_ms", np.True_),
        ("max_restarts", np.bool_(False)),
        ("tol_rot", False),
        ("max_iterations", 2.0),
        ("tol_pos", "0.1"),
        ("time_budget_ms", 10**400),
    ],
)
def test_values_python_alone_can_give_are_value_errors_naming_the_option(ur5, keyword, value):
    with pytest.raises(ValueError, match=f"option '{keyword}'"):
        screwik.Solver(ur5, **{keyword: value})


def test_the_largest_values_of_each_field_are_kept_whole(ur5):
    options = screwik.Solver(ur5, max_iterations=2**31 - 1, random_seed=2**64 - 1).options
    assert options["max_iterations"] == 2**31 - 1
    assert options["random_seed"] == 2**64 - 1


def test_numpy_numbers_are_numbers(ur5):
    options = screwik.Solver(ur5, max_restarts=np.int64(7), time_budget_ms=np.float32(2.5)).options
    assert options["max_restarts"] == 7
    assert options["time_budget_ms"] == 2.5


def test_an_axis_goal_tilted_by_ninety_degrees_reads_half_pi(ur5):
    seed = ur5.nominal_configuration()
    pose = ur5.fk(seed)
    goal = screwik.Goal.axis(pose[:3, 3], [0.0, 0.0, 1.0], pose[:3, 0])
    result = screwik.Solver(ur5, "lm", max_iterations=0, max_restarts=0).solve(goal, seed)
    assert result.goal_label == "axis"
    assert result.err_rot == pytest.approx(math.sqrt(2.0), abs=1e-9)
    assert result.err_angle == pytest.approx(math.pi / 2, abs=1e-9)
    assert screwik.Solver(ur5).solve(pose).goal_label == "pose"
