// URDF loading (models/include/screwik/urdf.hpp) and the shipped URDFs (models/urdf/): FK through
// each URDF against the manufacturer's published zero pose and against an independent DH
// computation; the conversion against URDF's own joint semantics on random chains; the errors.
#include "screwik/urdf.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/paper_reference.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr double kPi = 3.14159265358979323846;
const std::string kUrdfDir = SCREWIK_URDF_DIR;

std::string urdf_path(const std::string& file) { return kUrdfDir + "/" + file; }

template <class Load>
std::string model_error_of(Load&& load) {
  try {
    load();
  } catch (const ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ModelError";
  return "";
}

Eigen::Matrix4d rot_x(double angle) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return T;
}

Eigen::Matrix4d rot_z(double angle) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

Eigen::Matrix4d translation(double x, double y, double z) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topRightCorner<3, 1>() << x, y, z;
  return T;
}

struct DhRow {
  double a, d, alpha;
};

// Standard (distal) DH: link i is Rot_z(θ_i) Trans_z(d_i) Trans_x(a_i) Rot_x(α_i).
Eigen::Matrix4d standard_dh(const std::vector<DhRow>& rows, const Eigen::VectorXd& q) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const DhRow& r = rows[i];
    T = T * rot_z(q[static_cast<Eigen::Index>(i)]) * translation(0, 0, r.d) *
        translation(r.a, 0, 0) * rot_x(r.alpha);
  }
  return T;
}

// Craig's modified (proximal) DH, rows as Franka prints them: Rot_x(α) Trans_x(a) Rot_z(θ_i)
// Trans_z(d); the last row is the flange (θ = 0).
Eigen::Matrix4d modified_dh(const std::vector<DhRow>& rows, const Eigen::VectorXd& q) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const DhRow& r = rows[i];
    const double theta =
        i < static_cast<std::size_t>(q.size()) ? q[static_cast<Eigen::Index>(i)] : 0.0;
    T = T * rot_x(r.alpha) * translation(r.a, 0, 0) * rot_z(theta) * translation(0, 0, r.d);
  }
  return T;
}

// Universal Robots' published UR5 DH parameters (standard DH, in UR's base frame).
const std::vector<DhRow> kUr5Dh = {{0, 0.089159, kPi / 2}, {-0.425, 0, 0},         {-0.39225, 0, 0},
                                   {0, 0.10915, kPi / 2},  {0, 0.09465, -kPi / 2}, {0, 0.0823, 0}};

// Franka's published Panda kinematics (Craig's DH), the last row the flange.
const std::vector<DhRow> kPandaDh = {{0, 0.333, 0},
                                     {0, 0, -kPi / 2},
                                     {0, 0.316, kPi / 2},
                                     {0.0825, 0, kPi / 2},
                                     {-0.0825, 0.384, -kPi / 2},
                                     {0, 0, kPi / 2},
                                     {0.088, 0, kPi / 2},
                                     {0, 0.107, 0}};

// The LBR iiwa 14 R820 as standard DH from KUKA's published lengths (0.36, 0.42, 0.4, 0.126 m) and
// axis directions (A2 and A6 along +y, A4 along −y at the upright zero pose).
const std::vector<DhRow> kIiwa14Dh = {{0, 0.36, -kPi / 2}, {0, 0, kPi / 2},    {0, 0.42, kPi / 2},
                                      {0, 0, -kPi / 2},    {0, 0.4, -kPi / 2}, {0, 0, kPi / 2},
                                      {0, 0.126, 0}};

// Configurations to compare at: a few by hand, then random ones within the limits.
std::vector<Eigen::VectorXd> test_configurations(const Robot& robot) {
  std::vector<Eigen::VectorXd> qs;
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) q[i] = 0.3 * (i + 1) * (i % 2 == 0 ? 1 : -1);
  qs.push_back(q);
  qs.push_back(Eigen::VectorXd::Constant(robot.dof(), kPi / 2));
  qs.push_back(robot.nominal_configuration());
  std::mt19937_64 rng(2024);
  for (int k = 0; k < 200; ++k) qs.push_back(test::random_configuration(robot, rng));
  return qs;
}

void expect_pose_near(const Eigen::Matrix4d& actual, const Eigen::Matrix4d& expected,
                      double tolerance, const std::string& what) {
  EXPECT_LT((actual - expected).cwiseAbs().maxCoeff(), tolerance) << what << "\nactual:\n"
                                                                  << actual << "\nexpected:\n"
                                                                  << expected;
}

Eigen::Matrix4d pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = p;
  return T;
}

std::string text_of(const Eigen::VectorXd& q) {
  std::ostringstream out;
  out << q.transpose();
  return out.str();
}

// --- The shipped URDFs ---------------------------------------------------------------------------

TEST(ShippedUrdf, Ur5ZeroPoseIsUniversalRobotsPublishedFlangePosition) {
  // UR's DH article: with every joint at 0 the flange is at (a2 + a3, −(d4 + d6), d1 − d5)
  // = (−0.81725, −0.19145, −0.005491) m in UR's base frame ("base").
  const Robot ur5 = load_urdf(urdf_path("ur5.urdf"), "base", "tool0");
  const Eigen::Matrix4d T = forward_kinematics(ur5, Eigen::VectorXd::Zero(6));
  EXPECT_LT((T.topRightCorner<3, 1>() - Eigen::Vector3d(-0.81725, -0.19145, -0.005491)).norm(),
            1e-12);
}

TEST(ShippedUrdf, Ur5InRosBaseConventionMatchesThePapersUr5) {
  // The paper's Table 2 gives the UR5 in the ROS base_link convention, in whole millimetres:
  // the same screw axes and M to within the paper's rounding (< 1 mm).
  const Robot ur5 = load_urdf(urdf_path("ur5.urdf"), "base_link", "tool0").scaled(1000.0, "mm");
  const test::PaperRobot& paper = test::paper_robot("UR5");
  ASSERT_EQ(ur5.dof(), 6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_LT((ur5.joint(i).omega - paper.omega[static_cast<std::size_t>(i)]).norm(), 1e-12)
        << "joint " << i + 1;
    EXPECT_LT((ur5.joint(i).v - paper.v[static_cast<std::size_t>(i)]).cwiseAbs().maxCoeff(), 0.6)
        << "joint " << i + 1;
  }
  EXPECT_LT((ur5.home().topLeftCorner<3, 3>() - paper.M.topLeftCorner<3, 3>()).norm(), 1e-12);
  EXPECT_LT(
      (ur5.home().topRightCorner<3, 1>() - paper.M.topRightCorner<3, 1>()).cwiseAbs().maxCoeff(),
      0.6);
}

TEST(ShippedUrdf, Ur5MatchesStandardDhEverywhere) {
  const Robot ur5 = load_urdf(urdf_path("ur5.urdf"), "base", "tool0");
  for (const Eigen::VectorXd& q : test_configurations(ur5)) {
    expect_pose_near(forward_kinematics(ur5, q), standard_dh(kUr5Dh, q), 1e-12, text_of(q));
  }
}

TEST(ShippedUrdf, PandaZeroPoseIsFrankasPublishedFlangePose) {
  // Franka's kinematics at q = 0: the flange at (0.088, 0, 0.926) m, turned by π about x.
  const Robot panda = load_urdf(urdf_path("panda.urdf"), "panda_link0", "panda_link8");
  const Eigen::Matrix4d expected =
      pose(Eigen::Vector3d(1, -1, -1).asDiagonal(), Eigen::Vector3d(0.088, 0, 0.926));
  expect_pose_near(forward_kinematics(panda, Eigen::VectorXd::Zero(7)), expected, 1e-12, "q = 0");
}

TEST(ShippedUrdf, PandaMatchesCraigsModifiedDhEverywhere) {
  const Robot panda = load_urdf(urdf_path("panda.urdf"), "panda_link0", "panda_link8");
  for (const Eigen::VectorXd& q : test_configurations(panda)) {
    expect_pose_near(forward_kinematics(panda, q), modified_dh(kPandaDh, q), 1e-12, text_of(q));
  }
}

TEST(ShippedUrdf, Iiwa14ZeroPoseIsKukasPublishedFlangeHeight) {
  // KUKA's dimensions: upright, the flange 0.36 + 0.42 + 0.4 + 0.126 = 1.306 m above the base,
  // parallel to it.
  const Robot iiwa = load_urdf(urdf_path("iiwa14.urdf"), "iiwa_link_0", "iiwa_link_ee");
  expect_pose_near(forward_kinematics(iiwa, Eigen::VectorXd::Zero(7)),
                   pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 1.306)), 1e-12, "q = 0");
}

TEST(ShippedUrdf, Iiwa14MatchesStandardDhEverywhere) {
  const Robot iiwa = load_urdf(urdf_path("iiwa14.urdf"), "iiwa_link_0", "iiwa_link_ee");
  for (const Eigen::VectorXd& q : test_configurations(iiwa)) {
    expect_pose_near(forward_kinematics(iiwa, q), standard_dh(kIiwa14Dh, q), 1e-12, text_of(q));
  }
}

TEST(ShippedUrdf, KeepNamesUnitsAndPublishedLimits) {
  const Robot ur5 = load_urdf(urdf_path("ur5.urdf"));
  EXPECT_EQ(ur5.name(), "ur5");
  EXPECT_EQ(ur5.length_unit(), "m");
  EXPECT_EQ(ur5.joint(0).name, "shoulder_pan_joint");
  EXPECT_EQ(ur5.joint(5).name, "wrist_3_joint");
  for (const Joint& j : ur5.joints()) {
    EXPECT_TRUE(j.has_limits) << j.name;
    EXPECT_DOUBLE_EQ(j.lower, -2 * kPi) << j.name;
    EXPECT_DOUBLE_EQ(j.upper, 2 * kPi) << j.name;
  }

  const Robot panda = load_urdf(urdf_path("panda.urdf"));
  EXPECT_EQ(panda.name(), "panda");
  const std::array<double, 7> q_min = {-2.8973, -1.7628, -2.8973, -3.0718,
                                       -2.8973, -0.0175, -2.8973};
  const std::array<double, 7> q_max = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  ASSERT_EQ(panda.dof(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(panda.joint(i).name, "panda_joint" + std::to_string(i + 1));
    EXPECT_EQ(panda.joint(i).lower, q_min[static_cast<std::size_t>(i)]);
    EXPECT_EQ(panda.joint(i).upper, q_max[static_cast<std::size_t>(i)]);
  }

  const Robot iiwa = load_urdf(urdf_path("iiwa14.urdf"));
  EXPECT_EQ(iiwa.name(), "iiwa14");
  const std::array<double, 7> range_deg = {170, 120, 170, 120, 170, 120, 175};
  ASSERT_EQ(iiwa.dof(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(iiwa.joint(i).upper, range_deg[static_cast<std::size_t>(i)] * kPi / 180);
    EXPECT_DOUBLE_EQ(iiwa.joint(i).lower, -range_deg[static_cast<std::size_t>(i)] * kPi / 180);
  }
}

TEST(ShippedUrdf, DefaultChainIsRootToTheOnlyLeaf) {
  const Robot by_default = load_urdf(urdf_path("ur5.urdf"));
  const Robot named = load_urdf(urdf_path("ur5.urdf"), "base_link", "tool0");
  EXPECT_EQ(by_default.home(), named.home());
  EXPECT_EQ(by_default.dof(), named.dof());
}

TEST(ShippedUrdf, LoadRobotAcceptsUrdfPathsWithBaseAndTip) {
  const Robot panda = load_robot(urdf_path("panda.urdf"), "panda_link0", "panda_link8");
  EXPECT_EQ(panda.dof(), 7);
  const Robot forearm = load_robot(urdf_path("panda.urdf"), "panda_link0", "panda_link4");
  EXPECT_EQ(forearm.dof(), 4);
  // The first four Craig DH rows end in frame 4: panda_link4.
  const Eigen::VectorXd q = (Eigen::VectorXd(4) << 0.4, -0.7, 1.1, -1.9).finished();
  expect_pose_near(forward_kinematics(forearm, q),
                   modified_dh({kPandaDh.begin(), kPandaDh.begin() + 4}, q), 1e-12, "link4");
  EXPECT_EQ(load_robot(urdf_path("iiwa14.urdf")).dof(), 7);
}

// --- The conversion, on random chains ----------------------------------------------------------

// URDF's joint semantics, independently of the PoE conversion: child frame = parent frame ·
// origin (xyz, then rpy as R = Rz(yaw) Ry(pitch) Rx(roll)) · motion (rotation about, or
// translation along, the axis in the joint frame).
struct UrdfJointSpec {
  std::string type;  // revolute, continuous, prismatic, fixed
  Eigen::Vector3d xyz, rpy, axis;
  Eigen::Matrix4d origin() const {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    T.topRightCorner<3, 1>() = xyz;
    return T;
  }
  Eigen::Matrix4d motion(double q) const {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    if (type == "prismatic") {
      T.topRightCorner<3, 1>() = axis.normalized() * q;
    } else if (type != "fixed") {
      T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(q, axis.normalized()).toRotationMatrix();
    }
    return T;
  }
};

std::string xml_vector(const Eigen::Vector3d& x) {
  std::ostringstream out;
  out.precision(17);
  out << x.x() << " " << x.y() << " " << x.z();
  return out.str();
}

// A chain link0 … linkN with a floating side branch off link1 (off the path: ignored).
std::string random_chain_urdf(std::mt19937_64& rng, std::vector<UrdfJointSpec>& specs) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const char* types[] = {"revolute", "continuous", "prismatic", "fixed"};
  std::uniform_int_distribution<int> type_of(0, 3);
  std::uniform_int_distribution<int> count_of(2, 8);
  const int n = count_of(rng);
  std::string xml = "<robot name='random'><link name='link0'/><link name='side'/>";
  specs.clear();
  for (int i = 0; i < n; ++i) {
    UrdfJointSpec s;
    s.type = types[type_of(rng)];
    s.xyz = 0.5 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    s.rpy = kPi * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    // Not normalised: the loader must normalise it.
    s.axis =
        Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized() * (0.5 + unit(rng) * 0.4);
    specs.push_back(s);
    const std::string parent = "link" + std::to_string(i), child = "link" + std::to_string(i + 1);
    xml += "<link name='" + child + "'/><joint name='j" + std::to_string(i + 1) + "' type='" +
           s.type + "'><parent link='" + parent + "'/><child link='" + child + "'/><origin xyz='" +
           xml_vector(s.xyz) + "' rpy='" + xml_vector(s.rpy) + "'/><axis xyz='" +
           xml_vector(s.axis) + "'/>";
    if (s.type == "revolute" || s.type == "prismatic") {
      xml += "<limit lower='-2' upper='2' effort='1' velocity='1'/>";
    }
    xml += "</joint>";
  }
  xml +=
      "<joint name='side_joint' type='floating'><parent link='link1'/><child link='side'/>"
      "</joint></robot>";
  return xml;
}

TEST(UrdfConversion, RandomChainsMatchUrdfJointSemantics) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  int chains = 0;
  while (chains < 100) {
    std::vector<UrdfJointSpec> specs;
    const std::string xml = random_chain_urdf(rng, specs);
    const bool movable = std::any_of(specs.begin(), specs.end(),
                                     [](const UrdfJointSpec& s) { return s.type != "fixed"; });
    if (!movable) continue;
    ++chains;
    const std::string tip = "link" + std::to_string(specs.size());
    const Robot robot = robot_from_urdf_text(xml, "link0", tip, "random.urdf");
    for (int k = 0; k < 10; ++k) {
      Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
      Eigen::VectorXd q(robot.dof());
      int i = 0;
      for (const UrdfJointSpec& s : specs) {
        const double value =
            s.type == "fixed" ? 0.0 : angle(rng) * (s.type == "prismatic" ? 0.6 : 1);
        if (s.type != "fixed") q[i++] = value;
        expected = expected * s.origin() * s.motion(value);
      }
      ASSERT_EQ(i, robot.dof());
      expect_pose_near(forward_kinematics(robot, q), expected, 1e-12, xml + "\nq = " + text_of(q));
      if (HasFailure()) return;  // one chain's XML in the log is enough
    }
  }
}

TEST(UrdfConversion, ContinuousJointsHaveNoLimitsAndPrismaticOnesKeepTheirs) {
  const Robot robot = robot_from_urdf_text(
      "<robot name='mixed'><link name='a'/><link name='b'/><link name='c'/><link name='d'/>"
      "<joint name='spin' type='continuous'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
      "<limit effort='10' velocity='1'/></joint>"
      "<joint name='slide' type='prismatic'><parent link='b'/><child link='c'/>"
      "<origin xyz='1 0 0' rpy='0 0 1.5707963267948966'/><axis xyz='1 0 0'/>"
      "<limit lower='-0.2' upper='0.5' effort='10' velocity='1'/></joint>"
      "<joint name='tool' type='fixed'><parent link='c'/><child link='d'/>"
      "<origin xyz='0 0 0.5'/></joint></robot>",
      "a", "d", "mixed.urdf");
  ASSERT_EQ(robot.dof(), 2);
  EXPECT_EQ(robot.joint(0).name, "spin");
  EXPECT_TRUE(robot.joint(0).is_continuous());
  EXPECT_EQ(robot.joint(1).name, "slide");
  EXPECT_TRUE(robot.joint(1).is_prismatic());
  EXPECT_EQ(robot.joint(1).lower, -0.2);
  EXPECT_EQ(robot.joint(1).upper, 0.5);
  // The slide's x axis is turned onto the base's y by the origin's yaw: at (0, 0.3) the tool is
  // at (1, 0.3, 0.5).
  const Eigen::Matrix4d T = forward_kinematics(robot, Eigen::Vector2d(0.0, 0.3));
  EXPECT_LT((T.topRightCorner<3, 1>() - Eigen::Vector3d(1, 0.3, 0.5)).norm(), 1e-15);
}

// --- Errors ------------------------------------------------------------------------------------

std::string revolute(const std::string& name, const std::string& parent, const std::string& child,
                     const std::string& extra = "") {
  return "<joint name='" + name + "' type='revolute'><parent link='" + parent + "'/><child link='" +
         child + "'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/>" +
         extra + "</joint>";
}

std::string robot_xml(const std::string& joints,
                      const std::vector<std::string>& links = {"a", "b", "c"}) {
  std::string xml = "<robot name='small'>";
  for (const std::string& link : links) xml += "<link name='" + link + "'/>";
  return xml + joints + "</robot>";
}

std::string urdf_error_of(const std::string& xml, const std::string& base, const std::string& tip) {
  return model_error_of([&] { robot_from_urdf_text(xml, base, tip, "small.urdf"); });
}

TEST(UrdfErrors, MissingLinkIsNamedAndTheLinksListed) {
  const std::string xml = robot_xml(revolute("j1", "a", "b") + revolute("j2", "b", "c"));
  EXPECT_THAT(urdf_error_of(xml, "a", "tool0"),
              AllOf(HasSubstr("small.urdf"), HasSubstr("no link named 'tool0'"), HasSubstr("tip"),
                    HasSubstr("a, b, c")));
  EXPECT_THAT(urdf_error_of(xml, "world", "c"),
              AllOf(HasSubstr("no link named 'world'"), HasSubstr("base")));
}

TEST(UrdfErrors, TipNotBelowBaseIsAnError) {
  // c hangs off a beside b: neither is below the other, and a is above, not below, c.
  const std::string xml = robot_xml(revolute("j1", "a", "b") + revolute("j2", "a", "c"));
  EXPECT_THAT(urdf_error_of(xml, "b", "c"),
              AllOf(HasSubstr("small.urdf"), HasSubstr("tip link 'c' is not below base link 'b'")));
  EXPECT_THAT(urdf_error_of(xml, "c", "a"), HasSubstr("tip link 'a' is not below base link 'c'"));
  EXPECT_THAT(urdf_error_of(xml, "b", "b"), HasSubstr("same link 'b'"));
}

TEST(UrdfErrors, FloatingOrPlanarJointOnThePathIsNamed) {
  for (const std::string type : {"floating", "planar"}) {
    const std::string xml =
        robot_xml(revolute("j1", "a", "b") + "<joint name='free' type='" + type +
                  "'><parent link='b'/><child link='c'/>"
                  "<axis xyz='0 0 1'/></joint>");
    EXPECT_THAT(urdf_error_of(xml, "a", "c"),
                AllOf(HasSubstr("small.urdf"), HasSubstr("joint 'free'"),
                      HasSubstr("a " + type + " joint")));
    // Off the path it does not matter.
    EXPECT_EQ(robot_from_urdf_text(xml, "a", "b", "small.urdf").dof(), 1);
  }
}

TEST(UrdfErrors, MimicJointOnThePathIsNamed) {
  const std::string xml = robot_xml(revolute("j1", "a", "b") +
                                    revolute("j2", "b", "c", "<mimic joint='j1' multiplier='2'/>"));
  EXPECT_THAT(urdf_error_of(xml, "a", "c"),
              AllOf(HasSubstr("small.urdf"), HasSubstr("joint 'j2' mimics joint 'j1'"),
                    HasSubstr("not supported")));
  EXPECT_EQ(robot_from_urdf_text(xml, "a", "b", "small.urdf").dof(), 1);
}

TEST(UrdfErrors, MalformedXmlIsReportedWithUrdfdomsReason) {
  EXPECT_THAT(urdf_error_of("<robot name='x'><link name='a'>", "a", "b"),
              AllOf(HasSubstr("small.urdf"), HasSubstr("malformed XML")));
  EXPECT_THAT(urdf_error_of("<robot name='x'>\n<link name='a'>\n</joint></robot>", "a", "b"),
              AllOf(HasSubstr("small.urdf"), HasSubstr("malformed XML at line 3")));
  // Well-formed XML that urdfdom rejects: a revolute joint without <limit>.
  EXPECT_THAT(urdf_error_of(robot_xml("<joint name='j1' type='revolute'><parent link='a'/>"
                                      "<child link='b'/></joint>",
                                      {"a", "b"}),
                            "a", "b"),
              AllOf(HasSubstr("not a valid URDF model"), HasSubstr("j1")));
}

// tinyxml parses nested elements by recursion: deeper than 128 levels is refused before it runs,
// naming the line. Empty elements count; comments, CDATA and a quoted '>' do not.
TEST(UrdfErrors, NestingDeeperThan128LevelsIsAnErrorNamingTheLine) {
  const auto nested = [](int levels) {
    std::string xml = "<?xml version='1.0'?>\n<robot name='d'>\n<!-- <a> -->";
    for (int i = 1; i < levels; ++i) xml += "<c/><a note='>'><![CDATA[<b>]]>";
    for (int i = 1; i < levels; ++i) xml += "</a>";
    return xml + "</robot>";
  };
  EXPECT_THAT(urdf_error_of(nested(128), "a", "b"), Not(HasSubstr("nested")));
  EXPECT_THAT(urdf_error_of(nested(129), "a", "b"),
              AllOf(HasSubstr("small.urdf"), HasSubstr("line 3"),
                    HasSubstr("nested deeper than 128 levels")));
  EXPECT_THAT(urdf_error_of(nested(50000), "a", "b"), HasSubstr("nested deeper than 128 levels"));
}

// The scan splits the text as tinyxml does: nothing tinyxml reads as elements hides from it in a
// processing instruction, a node that is no element, an XML declaration or end tags outside every
// element.
TEST(UrdfErrors, NestingHiddenFromTheScanIsStillFound) {
  const auto repeated = [](const std::string& text, int times) {
    std::string out;
    for (int i = 0; i < times; ++i) out += text;
    return out;
  };
  const std::string deep = repeated("<a>", 50000) + repeated("</a>", 50000);
  // 200 end tags first would have let a scan that counts them go 200 levels deeper unnoticed.
  const std::string after_stray_ends =
      repeated("</x>", 200) + "<robot name='d'>" + repeated("<a>", 250) + "</robot>";
  for (const std::string& xml :
       {"<robot name='d'><?x >" + deep + "?></robot>",
        "<robot name='d'><1 q=\">" + deep + "\"></robot>", after_stray_ends}) {
    EXPECT_THAT(urdf_error_of(xml, "a", "b"), HasSubstr("nested deeper than 128 levels"))
        << xml.substr(0, 40);
  }
  EXPECT_THAT(urdf_error_of("<?xml x\"y version=\">" + deep + "\"?><robot name='d'/>", "a", "b"),
              HasSubstr("the XML declaration at line 1 is not of the form"));
  EXPECT_THAT(
      urdf_error_of("<?xml version=\"1.0\" encoding='UTF-8' ?>\n<robot name='d'/>", "a", "b"),
      Not(HasSubstr("declaration")));
}

TEST(UrdfErrors, InvalidJointDataIsNamed) {
  EXPECT_THAT(urdf_error_of(robot_xml("<joint name='j1' type='continuous'><parent link='a'/>"
                                      "<child link='b'/><axis xyz='0 0 0'/></joint>",
                                      {"a", "b"}),
                            "a", "b"),
              AllOf(HasSubstr("joint 'j1'"), HasSubstr("<axis xyz>")));
  EXPECT_THAT(urdf_error_of(robot_xml("<joint name='j1' type='revolute'><parent link='a'/>"
                                      "<child link='b'/><axis xyz='0 0 1'/>"
                                      "<limit lower='1' upper='-1' effort='1' velocity='1'/>"
                                      "</joint>",
                                      {"a", "b"}),
                            "a", "b"),
              AllOf(HasSubstr("small.urdf"), HasSubstr("'j1'"), HasSubstr("lower 1 > upper -1")));
}

TEST(UrdfErrors, ChainWithoutMovableJointsIsAnError) {
  EXPECT_THAT(urdf_error_of(robot_xml("<joint name='f' type='fixed'><parent link='a'/>"
                                      "<child link='b'/></joint>",
                                      {"a", "b"}),
                            "a", "b"),
              HasSubstr("no movable joint"));
}

TEST(UrdfErrors, AmbiguousDefaultTipListsTheLeaves) {
  const std::string xml = robot_xml(revolute("j1", "a", "b") + revolute("j2", "a", "c"));
  EXPECT_THAT(urdf_error_of(xml, "", ""),
              AllOf(HasSubstr("no tip link given"), HasSubstr("b, c"), HasSubstr("name the tip")));
  EXPECT_EQ(robot_from_urdf_text(xml, "", "c", "small.urdf").dof(), 1);
}

// urdfdom would link the cycle's links to each other and leak them; the loader rejects the cycle
// first, naming its links and joints.
TEST(UrdfErrors, JointCycleIsNamedAndRejected) {
  const std::string two =
      robot_xml(revolute("ab", "a", "b") + revolute("ba", "b", "a"), {"a", "b"});
  EXPECT_THAT(urdf_error_of(two, "", ""),
              AllOf(HasSubstr("small.urdf"), HasSubstr("cycle"),
                    HasSubstr("link 'a' -> joint 'ab' -> link 'b' -> joint 'ba' -> link 'a'")));
  // Below a root, from a link off the cycle; and a joint whose child is its own parent.
  const std::string below =
      robot_xml(revolute("j0", "a", "b") + revolute("j1", "b", "c") + revolute("j2", "c", "b"));
  EXPECT_THAT(urdf_error_of(below, "a", "c"),
              HasSubstr("link 'b' -> joint 'j1' -> link 'c' -> joint 'j2' -> link 'b'"));
  EXPECT_THAT(
      urdf_error_of(robot_xml(revolute("j0", "a", "b") + revolute("self", "b", "b")), "a", "b"),
      HasSubstr("(link 'b' -> joint 'self' -> link 'b')"));
  // A tree passes the check (j1 and j2 share no link twice on a path).
  EXPECT_EQ(robot_from_urdf_text(robot_xml(revolute("j1", "a", "b") + revolute("j2", "b", "c")),
                                 "a", "c", "small.urdf")
                .dof(),
            2);
}

// tinyxml reads past the end of a text whose last UTF-8 character is cut short (found by the
// urdf fuzz target): such text, and a NUL byte, are rejected before it is parsed, naming the byte.
TEST(UrdfErrors, TextThatIsNotUtf8IsRejectedNamingTheByte) {
  const std::string valid = robot_xml(revolute("j1", "a", "b") + revolute("j2", "b", "c"));
  EXPECT_EQ(robot_from_urdf_text(valid + "<!-- \xc3\xa9 -->", "a", "c", "small.urdf").dof(), 2);
  const std::string cut = valid + "\xd9";
  EXPECT_THAT(urdf_error_of(cut, "a", "c"),
              AllOf(HasSubstr("small.urdf"), HasSubstr("not valid UTF-8"),
                    HasSubstr("byte " + std::to_string(valid.size() + 1))));
  EXPECT_THAT(urdf_error_of(valid + "\xe2\x82", "a", "c"), HasSubstr("not valid UTF-8"));
  EXPECT_THAT(urdf_error_of(std::string("<robot\0/>", 9), "", ""), HasSubstr("not valid UTF-8"));
}

// URDFs are often saved as .xml: load_robot recognises one by its content (XML), not its name.
TEST(ShippedUrdf, AUrdfSavedUnderAnotherNameIsLoadedAsUrdf) {
  const std::filesystem::path copy =
      std::filesystem::temp_directory_path() / "screwik_urdf_test_ur5.xml";
  std::filesystem::copy_file(urdf_path("ur5.urdf"), copy,
                             std::filesystem::copy_options::overwrite_existing);
  const Robot from_xml = load_robot(copy.string(), "base", "tool0");
  const Robot from_urdf = load_urdf(urdf_path("ur5.urdf"), "base", "tool0");
  std::filesystem::remove(copy);
  EXPECT_EQ(from_xml.fingerprint(), from_urdf.fingerprint());
  EXPECT_EQ(from_xml.dof(), 6);
}

TEST(UrdfErrors, MissingFileIsNamed) {
  EXPECT_THAT(model_error_of([] { load_robot("no/such/arm.urdf", "base_link", "tool0"); }),
              HasSubstr("cannot read URDF file 'no/such/arm.urdf'"));
}

}  // namespace
}  // namespace screwik
