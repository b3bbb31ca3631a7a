"""Robots as kinematic trees: every link's frame against a forward kinematics written here from the
URDF's <origin> and <axis> elements (not screwik's product of exponentials), link Jacobians
against finite differences, tool and base offsets, rest values, info()."""

import hashlib
import json
import pickle
import xml.etree.ElementTree as ElementTree

import numpy as np
import pytest

import screwik
from conftest import REPOSITORY, random_configuration

TEST_ROBOTS = REPOSITORY / "tests" / "data" / "robots"
URDF_FILES = sorted(TEST_ROBOTS.glob("*.urdf"))

pytestmark = pytest.mark.skipif(not screwik.urdf_support(), reason="built without URDF support")


def numbers(text, default):
    return np.array([float(v) for v in text.split()]) if text else np.array(default, float)


def rpy_matrix(r, p, y):
    """URDF's fixed-axis roll, pitch, yaw: Rz(y) Ry(p) Rx(r)."""
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def axis_rotation(axis, angle):
    k = axis / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


class UrdfTree:
    """The URDF's joints, read with ElementTree: parent, child, origin, axis, type, limits."""

    def __init__(self, path):
        root = ElementTree.parse(path).getroot()
        self.links = [link.get("name") for link in root.findall("link")]
        self.joints = {}
        for joint in root.findall("joint"):
            origin = joint.find("origin")
            axis = joint.find("axis")
            limit = joint.find("limit")
            T = np.eye(4)
            if origin is not None:
                T[:3, :3] = rpy_matrix(*numbers(origin.get("rpy"), [0, 0, 0]))
                T[:3, 3] = numbers(origin.get("xyz"), [0, 0, 0])
            kind = joint.get("type")
            lower, upper = -np.inf, np.inf
            if kind in ("revolute", "prismatic") and limit is not None:
                lower, upper = float(limit.get("lower", 0)), float(limit.get("upper", 0))
            self.joints[joint.get("name")] = {
                "type": kind, "parent": joint.find("parent").get("link"),
                "child": joint.find("child").get("link"), "origin": T,
                "axis": numbers(axis.get("xyz") if axis is not None else None, [1, 0, 0]),
                "lower": lower, "upper": upper, "mimic": joint.find("mimic") is not None}
        self.parent_joint = {j["child"]: name for name, j in self.joints.items()}
        self.root = next(link for link in self.links if link not in self.parent_joint)

    def joint_transform(self, name, value):
        j = self.joints[name]
        motion = np.eye(4)
        if j["type"] in ("revolute", "continuous"):
            motion[:3, :3] = axis_rotation(j["axis"], value)
        elif j["type"] == "prismatic":
            motion[:3, 3] = j["axis"] / np.linalg.norm(j["axis"]) * value
        return j["origin"] @ motion

    def held_value(self, name):
        j = self.joints[name]
        if j["type"] not in ("revolute", "continuous", "prismatic"):
            return 0.0
        return float(np.clip(0.0, j["lower"], j["upper"]))

    def pose_in_root(self, link, values):
        T = np.eye(4)
        while link in self.parent_joint:
            name = self.parent_joint[link]
            value = values.get(name, self.held_value(name))
            T = self.joint_transform(name, value) @ T
            link = self.joints[name]["parent"]
        return T

    def movable_above(self, link):
        """The movable joints above link, or -1 when one of them mimics another."""
        count = 0
        while link in self.parent_joint:
            j = self.joints[self.parent_joint[link]]
            if j["type"] in ("revolute", "continuous", "prismatic"):
                if j["mimic"]:
                    return -1
                count += 1
            link = j["parent"]
        return count

    def deepest_leaf(self):
        """The leaf with the most movable joints above it (none of them a mimic joint)."""
        parents = {j["parent"] for j in self.joints.values()}
        leaves = [link for link in self.links if link not in parents]
        return max(sorted(leaves), key=self.movable_above)


def independent_link_poses(tree, robot, q, base):
    values = dict(zip(robot.joint_names, q))
    to_base = np.linalg.inv(tree.pose_in_root(base, values))
    return np.array([to_base @ tree.pose_in_root(link, values) for link in robot.link_names])


@pytest.mark.parametrize("path", URDF_FILES, ids=lambda p: p.stem)
def test_every_link_matches_an_independent_urdf_fk(path, rng):
    tree = UrdfTree(path)
    tip = tree.deepest_leaf()
    robot = screwik.load_robot(str(path), tip=tip)
    assert sorted(robot.link_names) == sorted(tree.links)
    for _ in range(5):
        q = random_configuration(robot, rng)
        poses = robot.link_poses(q)
        expected = independent_link_poses(tree, robot, q, tree.root)
        np.testing.assert_allclose(poses, expected, atol=1e-10)
        np.testing.assert_allclose(robot.frame_pose(tip, q), robot.fk(q), atol=1e-12)


def test_a_base_below_the_root_places_every_link_in_its_frame(rng):
    path = TEST_ROBOTS / "talos_reduced.urdf"
    tree = UrdfTree(path)
    robot = screwik.load_robot(str(path), base="torso_2_link", tip="gripper_left_base_link")
    q = random_configuration(robot, rng)
    expected = independent_link_poses(tree, robot, q, "torso_2_link")
    np.testing.assert_allclose(robot.link_poses(q), expected, atol=1e-10)


def finite_difference_jacobian(robot, link, q, step=1e-6):
    """Columns (omega, v) of the space twist dT T^-1 per joint, by central differences."""
    T = robot.frame_pose(link, q)
    J = np.zeros((6, robot.dof))
    for i in range(robot.dof):
        dq = np.zeros(robot.dof)
        dq[i] = step
        dT = (robot.frame_pose(link, q + dq) - robot.frame_pose(link, q - dq)) / (2 * step)
        twist = dT @ np.linalg.inv(T)
        J[:, i] = [twist[2, 1], twist[0, 2], twist[1, 0], *twist[:3, 3]]
    return J


@pytest.mark.parametrize("link", ["panda_link4", "panda_hand", "panda_leftfinger", "panda_link0"])
def test_link_jacobians_match_finite_differences(link, rng):
    robot = screwik.load_robot(str(TEST_ROBOTS / "panda.urdf"), tip="panda_link8")
    robot = robot.with_base([0.3, -0.2, 0.5, np.cos(0.4), 0, np.sin(0.4), 0])
    for _ in range(3):
        q = random_configuration(robot, rng)
        Js = robot.space_jacobian(q, link)
        np.testing.assert_allclose(Js, finite_difference_jacobian(robot, link, q), atol=1e-6)
        T = robot.frame_pose(link, q)
        R, p = T[:3, :3], T[:3, 3]
        # Body Jacobian: Ad(T^-1) J_s.
        skew_p = np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
        Jb = np.vstack([R.T @ Js[:3], R.T @ (Js[3:] - skew_p @ Js[:3])])
        np.testing.assert_allclose(robot.body_jacobian(q, link), Jb, atol=1e-12)


def pose_matrix(x):
    T = np.eye(4)
    w, a, b, c = np.asarray(x[3:]) / np.linalg.norm(x[3:])
    T[:3, :3] = [[1 - 2 * (b * b + c * c), 2 * (a * b - c * w), 2 * (a * c + b * w)],
                 [2 * (a * b + c * w), 1 - 2 * (a * a + c * c), 2 * (b * c - a * w)],
                 [2 * (a * c - b * w), 2 * (b * c + a * w), 1 - 2 * (a * a + b * b)]]
    T[:3, 3] = x[:3]
    return T


TOOL = [0.01, 0.02, 0.15, np.cos(0.3), np.sin(0.3), 0.0, 0.0]
BASE = [1.0, -0.5, 0.2, np.cos(0.6), 0.0, 0.0, np.sin(0.6)]


def test_offsets_compose_as_base_fk_tool(rng):
    plain = screwik.load_robot(str(TEST_ROBOTS / "ur5_robot.urdf"), tip="tool0")
    robot = plain.with_tool(TOOL).with_base(pose_matrix(BASE))
    np.testing.assert_allclose(robot.tool, pose_matrix(TOOL), atol=1e-12)
    np.testing.assert_allclose(robot.base, pose_matrix(BASE), atol=1e-12)
    for _ in range(5):
        q = random_configuration(robot, rng)
        np.testing.assert_allclose(robot.fk(q),
                                   pose_matrix(BASE) @ plain.fk(q) @ pose_matrix(TOOL), atol=1e-12)
        np.testing.assert_allclose(robot.link_poses(q),
                                   pose_matrix(BASE) @ plain.link_poses(q), atol=1e-12)
        Jb = robot.body_jacobian(q)
        assert Jb.shape == (6, 6)


def test_a_robot_with_offsets_reaches_its_goals(rng):
    robot = screwik.load_robot(str(TEST_ROBOTS / "ur5_robot.urdf"), tip="tool0").with_tool(TOOL).with_base(BASE)
    solver = screwik.Solver(robot, "lm", max_restarts=50, random_seed=3)
    for _ in range(5):
        target = robot.fk(random_configuration(robot, rng))
        result = solver.solve(target)
        assert result.converged
        np.testing.assert_allclose(robot.fk(result.q), target, atol=1e-5)


def test_model_json_round_trips_the_tree_and_offsets(rng):
    robot = (screwik.load_robot(str(TEST_ROBOTS / "panda.urdf"), tip="panda_hand")
             .with_tool(TOOL).with_base(BASE).with_rest("panda_finger_joint1", 0.03))
    model = json.loads(robot.model_json())
    assert model["tool"] == pytest.approx(TOOL) and model["base"] == pytest.approx(BASE)
    assert len(model["links"]) == len(robot.link_names)
    again = screwik.robot_from_model_text(robot.model_json())
    assert again.model_json() == robot.model_json()
    assert again.model_sha256() == robot.model_sha256()
    assert robot.model_sha256() == hashlib.sha256(robot.model_json().encode()).hexdigest()
    assert screwik.load_robot("3r").model_sha256() == hashlib.sha256(
        screwik.load_robot("3r").model_json().encode()).hexdigest()
    copy = pickle.loads(pickle.dumps(robot))
    assert copy.link_names == robot.link_names
    q = random_configuration(robot, rng)
    np.testing.assert_array_equal(again.link_poses(q), robot.link_poses(q))
    np.testing.assert_array_equal(copy.fk(q), robot.fk(q))


def test_rest_values_place_the_links_below_off_chain_joints(rng):
    path = TEST_ROBOTS / "panda.urdf"
    tree = UrdfTree(path)
    robot = screwik.load_robot(str(path), tip="panda_hand").with_rest("panda_finger_joint1", 0.03)
    q = random_configuration(robot, rng)
    values = dict(zip(robot.joint_names, q))
    values["panda_finger_joint1"] = 0.03
    finger = robot.link_names.index("panda_leftfinger")
    np.testing.assert_allclose(robot.link_poses(q)[finger],
                               tree.pose_in_root("panda_leftfinger", values), atol=1e-12)
    info = robot.info()
    rests = {j["name"]: j["rest"] for j in info["joints"]}
    assert rests["panda_finger_joint1"] == 0.03 and rests["panda_joint1"] is None
    with pytest.raises(ValueError, match="panda_finger_joint1.*outside its limits"):
        robot.with_rest("panda_finger_joint1", 1.0)
    with pytest.raises(ValueError, match="panda_joint1.*on the chain"):
        robot.with_rest("panda_joint1", 0.0)


def test_bad_input_names_the_thing():
    robot = screwik.load_robot(str(TEST_ROBOTS / "ur5_robot.urdf"), tip="tool0")
    with pytest.raises(ValueError, match="no link named 'no_such_link'.*screwik info"):
        robot.frame_pose("no_such_link", np.zeros(6))
    with pytest.raises(ValueError, match="not rigid"):
        robot.with_tool(np.diag([1.0, 2.0, 1.0, 1.0]))
    with pytest.raises(ValueError, match="with_base: T: the quaternion .* has norm 2"):
        robot.with_base([0, 0, 0, 2.0, 0, 0, 0])
    with pytest.raises(ValueError, match="'wrist_3_link' is not below base link 'tool0'"):
        screwik.load_robot(str(TEST_ROBOTS / "ur5_robot.urdf"), base="tool0", tip="wrist_3_link")
    with pytest.raises(ValueError, match="leaf links below it.*screwik info"):
        screwik.load_robot(str(TEST_ROBOTS / "baxter.urdf"))


def test_info_lists_the_tree_chain_and_leaves():
    robot = screwik.load_robot(str(TEST_ROBOTS / "ur5_robot.urdf"), tip="tool0")
    info = robot.info()
    assert [link["name"] for link in info["links"]] == robot.link_names
    assert info["chain"]["dof"] == 6 and info["chain"]["tip"] == "tool0"
    assert info["leaves"] == ["base", "ee_link", "tool0"]
    assert info["chain"]["joints"] == robot.joint_names
    assert info["chain"]["length_scale"] == pytest.approx(robot.length_scale)


FLOATING_URDF = """<robot name="floaty">
  <link name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="e"/>
  <joint name="ab" type="revolute"><parent link="a"/><child link="b"/>
    <origin xyz="0 0 1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="bc" type="revolute"><parent link="b"/><child link="c"/>
    <origin xyz="1 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="bd" type="floating"><parent link="b"/><child link="d"/><origin xyz="0 1 0"/></joint>
  <joint name="be" type="planar"><parent link="b"/><child link="e"/><origin xyz="0 2 0"/>
    <axis xyz="0 0 1"/></joint>
</robot>"""


def test_floating_and_planar_joints_off_the_chain_are_held_at_identity(rng):
    robot = screwik.robot_from_urdf_text(FLOATING_URDF, tip="c")
    q = random_configuration(robot, rng)
    b = robot.frame_pose("b", q)
    np.testing.assert_allclose(robot.frame_pose("d", q), b @ pose_matrix([0, 1, 0, 1, 0, 0, 0]),
                               atol=1e-12)
    np.testing.assert_allclose(robot.frame_pose("e", q), b @ pose_matrix([0, 2, 0, 1, 0, 0, 0]),
                               atol=1e-12)
    assert any("'bd' is floating" in note for note in robot.info()["notes"])
    with pytest.raises(ValueError, match="'bd' is a floating joint"):
        screwik.robot_from_urdf_text(FLOATING_URDF, tip="d")
