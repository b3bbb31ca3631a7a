// Robots as kinematic trees: link frames against a forward kinematics composed here from the
// tree's origins and axes with Eigen's AngleAxis (not screwik's exponentials), link Jacobians
// against finite differences, offsets, rest values and the errors that name what is wrong.
#include "screwik/kinematic_tree.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>

#include "finite_differences.hpp"
#include "screwik/error.hpp"
#include "screwik/lie_group.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/robot.hpp"
#include "screwik/workspace.hpp"

namespace screwik {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

PoseVector pose(double x, double y, double z, double angle, const Eigen::Vector3d& axis) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis.normalized()));
  PoseVector p;
  p << x, y, z, q.w(), q.x(), q.y(), q.z();
  return p;
}

TreeJoint joint(std::string name, TreeJointType type, int parent, int child, PoseVector origin,
                Eigen::Vector3d axis = Eigen::Vector3d::UnitZ()) {
  TreeJoint j;
  j.name = std::move(name);
  j.type = type;
  j.parent_link = parent;
  j.child_link = child;
  j.origin = origin;
  j.axis = axis.normalized();
  return j;
}

// base ─a─ upper ─b─ fore ─(fixed)─ hand; upper ─(fixed)─ camera; upper ─slide─ rail;
// fore ─(floating)─ marker; root ─(revolute)─ … the base is the root here.
KinematicTree arm_tree() {
  KinematicTree tree;
  tree.links = {{"base", -1},  {"upper", 0}, {"fore", 1},  {"hand", 2},
                {"camera", 3}, {"rail", 4},  {"marker", 5}};
  tree.joints = {
      joint("a", TreeJointType::kRevolute, 0, 1, pose(0, 0, 0.3, 0.2, {1, 0, 0}), {0, 0, 1}),
      joint("b", TreeJointType::kRevolute, 1, 2, pose(0.4, 0, 0, -0.5, {0, 1, 1}), {0, 1, 0}),
      joint("hand_mount", TreeJointType::kFixed, 2, 3, pose(0.25, 0.05, 0, 0.7, {0, 0, 1})),
      joint("camera_mount", TreeJointType::kFixed, 1, 4, pose(0, 0.1, 0.1, 1.0, {1, 1, 0})),
      joint("slide", TreeJointType::kPrismatic, 1, 5, pose(0.1, 0, 0, 0.3, {0, 0, 1}), {1, 0, 0}),
      joint("float", TreeJointType::kFloating, 2, 6, pose(0, 0, 0.2, 0.0, {0, 0, 1}))};
  tree.joints[4].has_limits = true;
  tree.joints[4].lower = 0.1;
  tree.joints[4].upper = 0.5;
  return tree;
}

Eigen::Isometry3d origin(const PoseVector& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized().toRotationMatrix();
  T.translation() = p.head<3>();
  return T;
}

// The frame of every link, by walking up to the root: origin · AngleAxis(value, axis) for a
// revolute joint, origin · translation(axis · value) for a prismatic one.
std::vector<Eigen::Isometry3d> independent_poses(const KinematicTree& tree,
                                                 const std::map<std::string, double>& values) {
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t l = 0; l < tree.links.size(); ++l) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int link = static_cast<int>(l);
         tree.links[static_cast<std::size_t>(link)].parent_joint >= 0;) {
      const TreeJoint& j = tree.joints[static_cast<std::size_t>(
          tree.links[static_cast<std::size_t>(link)].parent_joint)];
      const auto it = values.find(j.name);
      const double value = it == values.end() ? 0.0 : it->second;
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (j.type == TreeJointType::kRevolute)
        motion.linear() = Eigen::AngleAxisd(value, j.axis).matrix();
      if (j.type == TreeJointType::kPrismatic) motion.translation() = j.axis * value;
      T = origin(j.origin) * motion * T;
      link = j.parent_link;
    }
    poses.push_back(T);
  }
  return poses;
}

void expect_near(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tolerance) {
  EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), tolerance) << a.matrix() << "\nvs\n"
                                                                        << b.matrix();
}

TEST(KinematicTreeTest, EveryLinkMatchesAnIndependentForwardKinematics) {
  const Robot robot("arm", arm_tree(), "", "hand", "m");
  ASSERT_EQ(robot.dof(), 2);
  EXPECT_EQ(robot.link_names().size(), 7u);
  for (int i = 0; i < robot.dof(); ++i) {
    EXPECT_EQ(robot.tree().joints[static_cast<std::size_t>(robot.tree_joint_of(i))].name,
              robot.joint(i).name);
    EXPECT_EQ(robot.chain_index_of(robot.tree_joint_of(i)), i);
  }
  EXPECT_EQ(robot.chain_index_of(4), -1);  // slide
  const auto home = independent_poses(arm_tree(), {{"slide", 0.1}});
  for (int l = 0; l < robot.link_count(); ++l) {
    EXPECT_LT((robot.joint_origin(l) - home[static_cast<std::size_t>(l)].translation()).norm(),
              1e-12)
        << robot.link_names()[static_cast<std::size_t>(l)];
  }
  Workspace ws(robot);
  for (const Eigen::Vector2d q :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.7, -1.2), Eigen::Vector2d(-2.5, 0.4)}) {
    // The slide is held at 0 clamped into [0.1, 0.5].
    const auto expected = independent_poses(arm_tree(), {{"a", q[0]}, {"b", q[1]}, {"slide", 0.1}});
    const auto poses = link_poses(robot, q, ws);
    ASSERT_EQ(poses.size(), expected.size());
    for (std::size_t l = 0; l < poses.size(); ++l) {
      SCOPED_TRACE(robot.link_names()[l]);
      expect_near(poses[l], expected[l], 1e-12);
    }
    expect_near(Eigen::Isometry3d(forward_kinematics(robot, q)), expected[3], 1e-12);
  }
}

TEST(KinematicTreeTest, RestValuesPlaceTheLinksBelowOffChainJoints) {
  const Robot robot = Robot("arm", arm_tree(), "", "hand", "m").with_rest("slide", 0.35);
  const Eigen::Vector2d q(0.3, 0.9);
  const auto expected = independent_poses(arm_tree(), {{"a", q[0]}, {"b", q[1]}, {"slide", 0.35}});
  Workspace ws(robot);
  expect_near(frame_pose(robot, robot.link_index("rail"), q, ws), expected[5], 1e-12);
  EXPECT_EQ(robot.rest_value(4), 0.35);
}

TEST(KinematicTreeTest, ABaseBelowTheRootPlacesLinksAboveItInItsFrame) {
  const Robot robot("arm", arm_tree(), "upper", "hand", "m");
  ASSERT_EQ(robot.dof(), 1);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.8);
  const auto truth = independent_poses(arm_tree(), {{"a", 0.0}, {"b", 0.8}, {"slide", 0.1}});
  Workspace ws(robot);
  const auto poses = link_poses(robot, q, ws);
  for (std::size_t l = 0; l < poses.size(); ++l) {
    SCOPED_TRACE(robot.link_names()[l]);
    expect_near(poses[l], truth[1].inverse() * truth[l], 1e-12);
  }
}

TEST(KinematicTreeTest, LinkJacobiansMatchFiniteDifferences) {
  const Robot robot =
      Robot("arm", arm_tree(), "", "hand", "m").with_base(pose(1, 2, 3, 0.4, {1, 2, 0}));
  Workspace ws(robot);
  const Eigen::Vector2d q(0.4, -0.7);
  for (const char* name : {"upper", "fore", "hand", "camera", "rail", "marker", "base"}) {
    SCOPED_TRACE(name);
    const int link = robot.link_index(name);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> Js = space_jacobian(robot, link, q, ws);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> Jb = body_jacobian(robot, link, q, ws);
    const Eigen::Matrix4d T = frame_pose(robot, link, q, ws).matrix();
    for (int i = 0; i < robot.dof(); ++i) {
      Workspace fd(robot);
      const Eigen::Matrix4d dT = test::central_difference(
          [&](const Eigen::VectorXd& x) {
            return Eigen::Matrix4d(frame_pose(robot, link, x, fd).matrix());
          },
          q, i, 1e-6);
      const Eigen::Matrix4d twist = dT * inverse_se3(T);
      Vector6d expected;
      expected << vee(twist.topLeftCorner<3, 3>()), twist.topRightCorner<3, 1>();
      EXPECT_LT((Js.col(i) - expected).norm(), 1e-7)
          << Js.col(i).transpose() << " vs " << expected.transpose();
      // The body twist T⁻¹ dT, from the same differences, not from Js.
      const Eigen::Matrix4d body = inverse_se3(T) * dT;
      Vector6d expected_body;
      expected_body << vee(body.topLeftCorner<3, 3>()), body.topRightCorner<3, 1>();
      EXPECT_LT((Jb.col(i) - expected_body).norm(), 1e-7)
          << Jb.col(i).transpose() << " vs " << expected_body.transpose();
    }
  }
}

TEST(KinematicTreeTest, OffsetsComposeAsBaseTimesForwardKinematicsTimesTool) {
  const Robot plain("arm", arm_tree(), "", "hand", "m");
  const PoseVector base = pose(0.5, -1, 0.2, 0.9, {0, 0, 1});
  const PoseVector tool = pose(0, 0, 0.12, -0.4, {1, 0, 0});
  const Robot robot = plain.with_tool(tool).with_base(base);
  EXPECT_NE(robot.fingerprint(), plain.fingerprint());
  EXPECT_NE(plain.with_tool(tool).fingerprint(), plain.fingerprint());
  const Eigen::Vector2d q(-0.3, 1.1);
  const Eigen::Matrix4d expected =
      origin(base).matrix() * forward_kinematics(plain, q) * origin(tool).matrix();
  EXPECT_LT((forward_kinematics(robot, q) - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((robot.home() - origin(base).matrix() * plain.home() * origin(tool).matrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  EXPECT_EQ(robot.chain_home(), plain.chain_home());
  EXPECT_DOUBLE_EQ(robot.length_scale(), plain.with_tool(tool).length_scale());
}

TEST(KinematicTreeTest, JointListRobotsHaveOneLinkPerJointAndATool) {
  const Robot robot = builtin_robot("ur5");
  ASSERT_EQ(robot.link_count(), robot.dof() + 2);
  EXPECT_EQ(robot.link_names().back(), "tool");
  Workspace ws(robot);
  Eigen::VectorXd q(6);
  q << 0.1, -0.4, 0.8, 1.2, -0.3, 2.0;
  const auto poses = link_poses(robot, q, ws);
  EXPECT_EQ(poses.back().matrix(), forward_kinematics(robot, q));
  // Link i turns with joint i about an axis through its frame's origin.
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joint(i);
    const Eigen::Vector3d p = poses[static_cast<std::size_t>(i) + 1].translation();
    const Vector6d s = ws.space_screws[static_cast<std::size_t>(i)];
    EXPECT_LT((s.tail<3>() + s.head<3>().cross(p)).norm(), 1e-9 * robot.length_scale()) << j.name;
  }
}

TEST(KinematicTreeTest, FloatingAndPlanarJointsOffTheChainAreHeldAtIdentity) {
  const Robot robot("arm", arm_tree(), "", "hand", "m");
  Workspace ws(robot);
  const Eigen::Vector2d q(0.2, 0.3);
  expect_near(
      frame_pose(robot, robot.link_index("marker"), q, ws),
      frame_pose(robot, robot.link_index("fore"), q, ws) * origin(arm_tree().joints[5].origin),
      1e-12);
  EXPECT_THAT(
      [&] { Robot("arm", arm_tree(), "", "marker", "m"); },
      ::testing::ThrowsMessage<ModelError>(AllOf(HasSubstr("'float'"), HasSubstr("floating"))));
}

TEST(KinematicTreeTest, BadInputNamesWhatIsWrong) {
  const Robot robot("arm", arm_tree(), "", "hand", "m");
  EXPECT_THAT([&] { robot.link_index("elbow"); },
              ::testing::ThrowsMessage<InputError>(
                  AllOf(HasSubstr("no link named 'elbow'"), HasSubstr("screwik info"))));
  Eigen::Matrix4d sheared = Eigen::Matrix4d::Identity();
  sheared(0, 1) = 0.1;
  EXPECT_THAT([&] { robot.with_tool(sheared); },
              ::testing::ThrowsMessage<InputError>(
                  AllOf(HasSubstr("tool offset"), HasSubstr("not rigid"))));
  PoseVector long_quaternion = pose(0, 0, 0, 0, {0, 0, 1});
  long_quaternion[3] = 1.1;
  EXPECT_THAT([&] { robot.with_base(long_quaternion); },
              ::testing::ThrowsMessage<InputError>(
                  AllOf(HasSubstr("base offset"), HasSubstr("not rigid"))));
  EXPECT_THAT([&] { robot.with_rest("slide", 0.7); },
              ::testing::ThrowsMessage<InputError>(
                  AllOf(HasSubstr("'slide'"), HasSubstr("outside its limits [0.1, 0.5]"))));
  EXPECT_THAT(
      [&] { robot.with_rest("a", 0.0); },
      ::testing::ThrowsMessage<InputError>(AllOf(HasSubstr("'a'"), HasSubstr("on the chain"))));
  KinematicTree bad_rest = arm_tree();
  bad_rest.joints[4].rest = 0.05;
  EXPECT_THAT([&] { Robot("arm", bad_rest, "", "hand", "m"); },
              ::testing::ThrowsMessage<ModelError>(
                  AllOf(HasSubstr("'slide'"), HasSubstr("rest value 0.05 is outside"))));
  EXPECT_THAT([&] { Robot("arm", arm_tree(), "fore", "camera", "m"); },
              ::testing::ThrowsMessage<ModelError>(
                  HasSubstr("tip link 'camera' is not below base link 'fore'")));
  EXPECT_THAT([&] { Robot("arm", arm_tree(), "", "", "m"); },
              ::testing::ThrowsMessage<ModelError>(
                  AllOf(HasSubstr("4 leaf links"), HasSubstr("screwik info"))));
  Workspace ws(robot);
  EXPECT_THROW(frame_pose(robot, 7, Eigen::Vector2d(0, 0), ws), InputError);
}

}  // namespace
}  // namespace screwik
