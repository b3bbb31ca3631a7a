"""Robots: loading, FK against independent truths (numpy PoE of the model file, closed forms, the C++
command), the space Jacobian against finite differences, and errors as ValueError."""

import json
import subprocess

import numpy as np
import pytest

import screwik
from conftest import ROBOTS, URDFS, model_fk, native_environment, random_configuration, skew


def test_builtin_robot_properties(ur5):
    assert ur5.dof == 6
    assert ur5.name == "ur5"
    assert ur5.length_unit == "mm"
    assert ur5.joint_names == [f"theta{i}" for i in range(1, 7)]
    assert ur5.limits.shape == (6, 2)
    assert np.all(ur5.limits[:, 0] == -np.inf) and np.all(ur5.limits[:, 1] == np.inf)
    assert set(screwik.builtin_robots()) >= {"3r", "scara", "3p", "ur5", "stanford", "wam7r"}


@pytest.mark.parametrize("name", ["3r", "scara", "3p", "ur5", "stanford", "wam7r"])
def test_fk_matches_numpy_product_of_exponentials(name, rng):
    model = json.loads((ROBOTS / f"{name}.json").read_text())
    robot = screwik.load_robot(name)
    np.testing.assert_array_equal(robot.fk(np.zeros(robot.dof)), np.array(model["home"]))
    for _ in range(20):
        q = random_configuration(robot, rng)
        np.testing.assert_allclose(robot.fk(q), model_fk(model, q), rtol=0, atol=1e-9)


def test_fk_of_the_planar_arm_is_its_closed_form(rng):
    robot = screwik.load_robot("3r")
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, 3)
        a = np.cumsum(q)
        T = robot.fk(q)
        np.testing.assert_allclose(T[0, 3], 400 * np.cos(a).sum(), atol=1e-9)
        np.testing.assert_allclose(T[1, 3], 400 * np.sin(a).sum(), atol=1e-9)
        np.testing.assert_allclose(T[:2, :2], [[np.cos(a[2]), -np.sin(a[2])],
                                               [np.sin(a[2]), np.cos(a[2])]], atol=1e-12)


def test_fk_matches_the_screwik_command(screwik_cli, rng):
    robot = screwik.load_robot("wam7r")
    for _ in range(5):
        q = random_configuration(robot, rng)
        out = subprocess.run([screwik_cli, "fk", "--robot", "wam7r", "--json", "--q",
                              " ".join(repr(float(v)) for v in q)],
                             check=True, capture_output=True, text=True,
                             env=native_environment()).stdout
        np.testing.assert_allclose(robot.fk(q), np.array(json.loads(out)["pose"]), rtol=0,
                                   atol=1e-9)


def test_space_jacobian_matches_finite_differences(rng):
    for name in ["ur5", "stanford", "scara"]:
        robot = screwik.load_robot(name)
        q = random_configuration(robot, rng)
        J = robot.space_jacobian(q)
        assert J.shape == (6, robot.dof)
        T = robot.fk(q)
        for i in range(robot.dof):
            h = 1e-6
            dq = np.zeros(robot.dof)
            dq[i] = h
            dT = (robot.fk(q + dq) - robot.fk(q - dq)) / (2 * h)
            twist = dT @ np.linalg.inv(T)  # [S_i] in the base frame
            omega = [twist[2, 1], twist[0, 2], twist[1, 0]]
            np.testing.assert_allclose(J[:3, i], omega, atol=1e-6)
            np.testing.assert_allclose(J[3:, i], twist[:3, 3], rtol=1e-6, atol=1e-4)


def test_urdf_robot_round_trips_through_model_json(rng):
    if not screwik.urdf_support():
        pytest.skip("built without URDF support")
    robot = screwik.load_robot(str(URDFS / "ur5.urdf"))
    assert robot.length_unit == "m" and robot.dof == 6
    np.testing.assert_allclose(robot.limits, [[-2 * np.pi, 2 * np.pi]] * 6)
    again = screwik.robot_from_model_text(robot.model_json())
    assert again.joint_names == robot.joint_names
    for _ in range(10):
        q = random_configuration(robot, rng)
        np.testing.assert_allclose(again.fk(q), robot.fk(q), atol=1e-12)
    model = json.loads(robot.model_json())
    np.testing.assert_allclose(robot.fk(q), model_fk(model, q), atol=1e-12)


def test_urdf_text_with_base_and_tip():
    if not screwik.urdf_support():
        pytest.skip("built without URDF support")
    text = (URDFS / "ur5.urdf").read_text()
    whole = screwik.robot_from_urdf_text(text)
    part = screwik.robot_from_urdf_text(text, base="base_link", tip="forearm_link")
    assert part.dof == 3 and whole.dof == 6
    assert part.joint_names == whole.joint_names[:3]
    with pytest.raises(ValueError, match="no_such_link"):
        screwik.robot_from_urdf_text(text, tip="no_such_link")
    with pytest.raises(ValueError):
        screwik.robot_from_urdf_text("<robot")


def test_library_errors_are_value_errors_with_the_library_message(tmp_path):
    with pytest.raises(ValueError, match="ur5"):  # the message lists the built-in names
        screwik.load_robot("no-such-robot")
    with pytest.raises(ValueError, match="base"):
        screwik.load_robot("ur5", base="base_link")
    with pytest.raises(ValueError):
        screwik.robot_from_model_text("{}")
    bad = tmp_path / "bad.json"
    bad.write_text('{"name": "x", "joints": [], "home": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}')
    with pytest.raises(ValueError, match="bad.json"):
        screwik.load_robot(str(bad))


def test_deep_nesting_and_repeated_joint_names_are_value_errors():
    # Each in its own interpreter: deep nesting overflowed the stack, which would end this one.
    script = """
import screwik
deep_json = '{"name": "d", "joints": ' + '[' * 60000 + ']' * 60000 + '}'
deep_urdf = '<robot name="d">' + '<a>' * 50000 + '</a>' * 50000 + '</robot>'
cases = [(screwik.robot_from_model_text, deep_json, "256")]
if screwik.urdf_support():
    cases.append((screwik.robot_from_urdf_text, deep_urdf, "128"))
for load, text, limit in cases:
    try:
        load(text)
    except ValueError as e:
        assert "nested deeper than " + limit in str(e), str(e)
    else:
        raise AssertionError("no ValueError")
"""
    run = subprocess.run(["/usr/bin/python3", "-c", script], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    joint = {"type": "revolute", "name": "j", "omega": [0, 0, 1], "v": [0, 0, 0]}
    model = {"name": "twice", "joints": [joint, joint],
             "home": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}
    with pytest.raises(ValueError, match="joint 2 .* unique"):
        screwik.robot_from_model_text(json.dumps(model))


@pytest.mark.parametrize("q, match", [
    (np.zeros(5), r"needs 6 joint values .* got shape \(5,\)"),
    (np.zeros((2, 6)), r"got shape \(2, 6\)"),
    ([0, 0, np.nan, 0, 0, 0], "value 2 is NaN"),
    ([0, 0, 0, np.inf, 0, 0], "value 3 is infinite"),
    (["a"] * 6, "not an array of numbers"),
    (None, "None"),
])
def test_bad_joint_vectors_are_clear_value_errors(ur5, q, match):
    with pytest.raises(ValueError, match=match):
        ur5.fk(q)
    with pytest.raises(ValueError, match=match):
        ur5.space_jacobian(q)


def test_help_reads_well():
    for item in [screwik, screwik.Robot, screwik.Solver, screwik.load_robot, screwik.Robot.fk,
                 screwik.Solver.solve, screwik.Solver.solve_batch, screwik.backends]:
        assert item.__doc__ and len(item.__doc__.strip()) > 20, item


def numpy_jacobian_measures(robot, q):
    """(manipulability, inverse_condition) by numpy: the body Jacobian Ad(T^-1) J_s(q) with its
    linear rows divided by L, its min(6, dof) largest singular values."""
    T = robot.fk(q)
    R, p = T[:3, :3], T[:3, 3]
    adjoint_inverse = np.zeros((6, 6))
    adjoint_inverse[:3, :3] = R.T
    adjoint_inverse[3:, 3:] = R.T
    adjoint_inverse[3:, :3] = -R.T @ skew(p)
    J = adjoint_inverse @ robot.space_jacobian(q)
    J[3:] /= robot.length_scale
    sigma = np.linalg.svd(J, compute_uv=False)[:min(6, robot.dof)]
    return np.prod(sigma), sigma[-1] / sigma[0]


@pytest.mark.parametrize("name", ["ur5", "wam7r", "scara", "stanford"])
def test_jacobian_measures_match_numpy_singular_values(name, rng):
    robot = screwik.load_robot(name)
    for _ in range(10):
        q = random_configuration(robot, rng)
        manipulability, inverse_condition = robot.jacobian_measures(q)
        expected = numpy_jacobian_measures(robot, q)
        # The library takes eigenvalues of J J^T (squared singular values), so near a
        # singularity a small singular value is good to about 1e-8 of the largest.
        np.testing.assert_allclose(manipulability, expected[0], rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(inverse_condition, expected[1], rtol=1e-6, atol=1e-9)


def test_jacobian_measures_do_not_depend_on_the_length_unit(rng):
    if not screwik.urdf_support():
        pytest.skip("built without URDF support")
    metres = screwik.load_robot(str(URDFS / "ur5.urdf"))
    model = json.loads(metres.model_json())
    for key in ("links", "base_link", "tip_link"):  # the chain by its screws alone
        del model[key]
    for joint in model["joints"]:
        joint["v"] = [1000.0 * v for v in joint["v"]]
    model["home"] = [[*row[:3], 1000.0 * row[3]] for row in model["home"][:3]] + [model["home"][3]]
    model["length_unit"] = "mm"
    millimetres = screwik.robot_from_model_text(json.dumps(model))
    q = random_configuration(metres, rng)
    np.testing.assert_allclose(millimetres.fk(q)[:3, 3], 1000.0 * metres.fk(q)[:3, 3], rtol=1e-12)
    np.testing.assert_allclose(millimetres.jacobian_measures(q), metres.jacobian_measures(q),
                               rtol=1e-9)


def test_jacobian_measures_vanish_at_a_singularity(ur5):
    q = np.zeros(6)  # UR5 at zero: the wrist axes 4 and 6 are parallel
    manipulability, inverse_condition = ur5.jacobian_measures(q)
    assert manipulability < 1e-9 and inverse_condition < 1e-9
    with pytest.raises(ValueError, match="needs 6 joint values"):
        ur5.jacobian_measures(np.zeros(5))
