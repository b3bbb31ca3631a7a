// The robot model: validation (each error names the joint and the field), the length scale L,
// λ of eq. 75 and its unit invariance, the fingerprint, and the configuration checks.
#include "screwik/robot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// theta1 about z through the origin, theta2 about y through (0, 0, 300), d3 along x; the tool at
// (1000, 0, 300). L = ‖p_M‖ + 300 + 200.
std::vector<Joint> valid_joints() {
  return {Joint::revolute("theta1", Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()),
          Joint::revolute_through("theta2", Eigen::Vector3d::UnitY(), Eigen::Vector3d(0, 0, 300)),
          Joint::prismatic("d3", Eigen::Vector3d::UnitX()).with_limits(-200, 200)};
}

Eigen::Matrix4d valid_home() {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topRightCorner<3, 1>() = Eigen::Vector3d(1000, 0, 300);
  return M;
}

Robot make_robot(std::vector<Joint> joints, const Eigen::Matrix4d& home = valid_home()) {
  return Robot("test arm", std::move(joints), home, "mm");
}

// The ModelError message from building the robot, or a failure when it builds.
std::string model_error(const std::function<Robot()>& build) {
  try {
    build();
  } catch (const ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ModelError";
  return "";
}

void expect_message_names(const std::string& message, const std::vector<std::string>& words) {
  for (const std::string& word : words) {
    EXPECT_NE(message.find(word), std::string::npos)
        << "'" << word << "' missing from: " << message;
  }
}

TEST(Robot, AcceptsAValidChain) {
  const Robot robot = make_robot(valid_joints());
  EXPECT_EQ(robot.dof(), 3);
  EXPECT_EQ(robot.length_unit(), "mm");
  EXPECT_EQ(robot.joint(1).v, Eigen::Vector3d(-300, 0, 0));  // v = −ω × q (eq. 4)
}

TEST(Robot, RejectsNonUnitOmegaBeyondOneInABillion) {
  std::vector<Joint> joints = valid_joints();
  joints[1].omega *= 1.0 + 2e-9;
  expect_message_names(model_error([&] { return make_robot(joints); }),
                       {"theta2", ": omega", "unit"});
  joints = valid_joints();
  joints[1].omega *= 1.0 + 5e-10;
  EXPECT_NO_THROW(make_robot(joints));
}

TEST(Robot, RejectsNonUnitPrismaticDirectionBeyondOneInABillion) {
  std::vector<Joint> joints = valid_joints();
  joints[2].v *= 1.0 - 2e-9;
  expect_message_names(model_error([&] { return make_robot(joints); }), {"d3", ": v ", "unit"});
  joints = valid_joints();
  joints[2].v *= 1.0 - 5e-10;
  EXPECT_NO_THROW(make_robot(joints));
}

TEST(Robot, RejectsAPrismaticJointThatRotates) {
  std::vector<Joint> joints = valid_joints();
  joints[2].omega = Eigen::Vector3d(0, 0, 1e-6);
  expect_message_names(model_error([&] { return make_robot(joints); }),
                       {"d3", "prismatic", "omega"});
}

// Zero pitch is ω·v = 0; the tolerance is relative to the model's size, 1e-9·L.
TEST(Robot, RejectsHelicalJointBeyondOneBillionthOfTheLengthScale) {
  const double L = make_robot(valid_joints()).length_scale();
  for (double k : {1.0, 1e-3, 1e3}) {
    std::vector<Joint> joints = valid_joints();
    for (Joint& j : joints) {
      if (j.is_revolute()) j.v *= k;
    }
    joints[2].with_limits(-200 * k, 200 * k);
    Eigen::Matrix4d home = valid_home();
    home.topRightCorner<3, 1>() *= k;
    std::vector<Joint> helical = joints;
    helical[1].v += 2e-9 * k * L * helical[1].omega;
    expect_message_names(model_error([&] { return make_robot(helical, home); }),
                         {"theta2", "omega . v", "helical"});
    std::vector<Joint> nearly = joints;
    nearly[1].v += 0.5e-9 * k * L * nearly[1].omega;
    EXPECT_NO_THROW(make_robot(nearly, home)) << "k = " << k;
  }
}

TEST(Robot, RejectsNaNOrInfinityInAJointNamingJointAndField) {
  struct Case {
    std::function<void(std::vector<Joint>&)> corrupt;
    std::vector<std::string> words;
  };
  const std::vector<Case> cases = {
      {[](auto& j) { j[0].omega.x() = kNaN; }, {"theta1", ": omega", "NaN"}},
      {[](auto& j) { j[1].v.y() = kInf; }, {"theta2", ": v ", "infinity"}},
      {[](auto& j) { j[2].v.z() = -kInf; }, {"d3", ": v ", "infinity"}},
      {[](auto& j) { j[2].lower = kNaN; }, {"d3", "limits"}},
      {[](auto& j) { j[0].with_limits(-1.0, kNaN); }, {"theta1", "limits"}},
      {[](auto& j) { j[2].with_limits(-kInf, 200.0); }, {"d3", "limits"}},
      {[](auto& j) { j[0].with_limits(-1.0, kInf); }, {"theta1", "limits"}},
  };
  for (const Case& c : cases) {
    std::vector<Joint> joints = valid_joints();
    c.corrupt(joints);
    expect_message_names(model_error([&] { return make_robot(joints); }), c.words);
  }
}

TEST(Robot, RejectsNaNOrInfinityInTheHomePose) {
  for (double bad : {kNaN, kInf, -kInf}) {
    for (int entry : {0, 5, 13}) {
      Eigen::Matrix4d home = valid_home();
      home(entry % 4, entry / 4) = bad;
      expect_message_names(model_error([&] { return make_robot(valid_joints(), home); }),
                           {"home pose M", "NaN or infinity"});
    }
  }
}

TEST(Robot, RejectsAHomePoseOutsideSe3) {
  Eigen::Matrix4d stretched = valid_home();
  // ‖RᵀR − I‖ = √3 (2δ + δ²) ≈ 3.5e-9 for δ = 1e-9: beyond the 1e-9 allowed.
  stretched.topLeftCorner<3, 3>() *= 1.0 + 1e-9;
  expect_message_names(model_error([&] { return make_robot(valid_joints(), stretched); }),
                       {"home pose M", "SE(3)", "R^T R - I"});

  Eigen::Matrix4d reflected = valid_home();
  reflected(2, 2) = -1.0;
  expect_message_names(model_error([&] { return make_robot(valid_joints(), reflected); }),
                       {"home pose M", "det R"});

  Eigen::Matrix4d bottom = valid_home();
  bottom(3, 0) = 1e-3;
  expect_message_names(model_error([&] { return make_robot(valid_joints(), bottom); }),
                       {"home pose M", "last row"});

  Eigen::Matrix4d nearly = valid_home();
  nearly.topLeftCorner<3, 3>() *= 1.0 + 1e-10;  // ‖RᵀR − I‖ ≈ 3.5e-10
  EXPECT_NO_THROW(make_robot(valid_joints(), nearly));
}

TEST(Robot, RejectsLowerLimitAboveUpper) {
  std::vector<Joint> joints = valid_joints();
  joints[1].with_limits(1.0, 0.5);
  expect_message_names(model_error([&] { return make_robot(joints); }),
                       {"theta2", "limits", "lower", "upper"});
  joints = valid_joints();
  joints[1].with_limits(0.5, 0.5);  // a locked joint is allowed
  EXPECT_NO_THROW(make_robot(joints));
}

TEST(Robot, RejectsTwoJointsOfTheSameName) {
  std::vector<Joint> joints = valid_joints();
  joints.back().name = joints.front().name;
  expect_message_names(
      model_error([&] { return make_robot(joints); }),
      {"joint " + std::to_string(joints.size()), "joint 1", joints.front().name, "unique"});
  for (Joint& joint : joints) joint.name.clear();  // unnamed joints are told apart by index
  EXPECT_NO_THROW(make_robot(joints));
}

TEST(Robot, LengthScaleOfUr5IsHomeDistancePlusFarthestRevoluteAxis) {
  // Table 2: p_M = (817, 191, −6); the axes' distances from the base origin are |v_i| (|ω| = 1),
  // the largest |(−109, 817, 0)| for θ5.
  const double expected =
      std::sqrt(817.0 * 817 + 191.0 * 191 + 6.0 * 6) + std::sqrt(109.0 * 109 + 817.0 * 817);
  EXPECT_NEAR(builtin_robot("ur5").length_scale(), expected, 1e-12 * expected);
}

TEST(Robot, LengthScaleAddsTheTravelOfEveryPrismaticJoint) {
  // SCARA (Table 1): p_M = (850, 0, −420), farthest axis |(0, −850, 0)|, d3 within ±200.
  const double scara = std::sqrt(850.0 * 850 + 420.0 * 420) + 850.0 + 200.0;
  EXPECT_NEAR(builtin_robot("scara").length_scale(), scara, 1e-12 * scara);
  // 3P: p_M = (400, 400, 400), no revolute axis, three joints within ±200.
  const double cartesian = 400.0 * std::sqrt(3.0) + 3 * 200.0;
  EXPECT_NEAR(builtin_robot("3p").length_scale(), cartesian, 1e-12 * cartesian);
  // The test arm: ‖(1000, 0, 300)‖ + 300 + 200.
  const double arm = std::sqrt(1000.0 * 1000 + 300.0 * 300) + 300.0 + 200.0;
  EXPECT_NEAR(make_robot(valid_joints()).length_scale(), arm, 1e-12 * arm);
}

// Eq. 75: λ = 8 / max PErr with max PErr the squared diameter of the reachable tool positions.
TEST(Robot, DefaultLambdaIsEightOverTheSquaredWorkspaceDiameter) {
  // The sampled diameter can only fall short of the true one, so λ ≥ 8 / D²; 512 samples come
  // within a few percent on these workspaces.
  // 3P: a cube of side 400 mm, D = 400√3.
  const double cube = 8.0 / (3 * 400.0 * 400.0);
  EXPECT_GE(builtin_robot("3p").default_lambda(), cube);
  EXPECT_LE(builtin_robot("3p").default_lambda(), 1.25 * cube);
  // 3R: a disk of radius 1200 mm (links 400, 400, 400), D = 2400.
  const double disk = 8.0 / (2400.0 * 2400.0);
  EXPECT_GE(builtin_robot("3r").default_lambda(), disk);
  EXPECT_LE(builtin_robot("3r").default_lambda(), 1.05 * disk);
}

TEST(Robot, DefaultLambdaOfUr5IsAboutTwoPerMillionSquareMillimetres) {
  const double lambda = builtin_robot("ur5").default_lambda();
  EXPECT_GE(lambda, 1.5e-6);
  EXPECT_LE(lambda, 3e-6);
  RecordProperty("ur5_default_lambda", (::testing::Message() << lambda).GetString());
}

TEST(Robot, ScalingLengthsByKScalesLengthScaleByKAndLambdaByOneOverKSquared) {
  std::vector<Robot> robots;
  for (const std::string& name : builtin_robot_names()) robots.push_back(builtin_robot(name));
  std::mt19937_64 rng(21);
  for (int k = 0; k < 20; ++k) robots.push_back(test::random_chain(rng));
  for (const Robot& robot : robots) {
    for (double k : {1e-3, 25.4, 1e3}) {
      const Robot scaled = robot.scaled(k, "other");
      EXPECT_EQ(scaled.length_unit(), "other");
      EXPECT_NEAR(scaled.length_scale() / (k * robot.length_scale()), 1.0, 1e-12) << robot.name();
      EXPECT_NEAR(scaled.default_lambda() * k * k / robot.default_lambda(), 1.0, 1e-12)
          << robot.name() << " k = " << k;
    }
  }
}

TEST(Robot, NominalConfigurationIsTheMiddleOfTheLimits) {
  std::vector<Joint> joints = valid_joints();
  joints[1].with_limits(-0.5, 1.5);
  joints[2].with_limits(-100, 300);
  const Robot robot = make_robot(joints);
  EXPECT_EQ(robot.nominal_configuration(), Eigen::Vector3d(0.0, 0.5, 100.0));
}

TEST(Robot, WithinLimitsChecksSizeFinitenessAndEveryBound) {
  std::vector<Joint> joints = valid_joints();
  joints[1].with_limits(-0.5, 1.5);
  const Robot robot = make_robot(joints);
  EXPECT_TRUE(robot.within_limits(Eigen::Vector3d(10.0, 1.5, -200.0)));  // theta1 is continuous
  EXPECT_FALSE(robot.within_limits(Eigen::Vector3d(0.0, 1.5 + 1e-12, 0.0)));
  EXPECT_TRUE(robot.within_limits(Eigen::Vector3d(0.0, 1.5 + 1e-12, 0.0), 1e-9));
  EXPECT_FALSE(robot.within_limits(Eigen::Vector3d(0.0, 0.0, 200.1)));
  EXPECT_FALSE(robot.within_limits(Eigen::Vector3d(kNaN, 0.0, 0.0)));
  EXPECT_FALSE(robot.within_limits(Eigen::Vector2d(0.0, 0.0)));
}

// A length whose square overflows would leave λ (eq. 75) at 0, an error far from its cause.
TEST(Robot, LengthsTooLargeToSquareAreErrorsNamingTheJoint) {
  std::vector<Joint> joints = valid_joints();
  joints[1].v = Eigen::Vector3d(1e300, 0, 0);  // ω = y, so ω·v = 0: only the size is wrong
  expect_message_names(model_error([&] { return make_robot(joints); }), {"theta2", "too large"});
  Eigen::Matrix4d far = valid_home();
  far(0, 3) = 1e308;
  expect_message_names(model_error([&] { return make_robot(valid_joints(), far); }),
                       {"home pose M", "too far"});
}

// Two robots with the same joint count are told apart by content; the name does not count.
TEST(Robot, FingerprintDependsOnTheChainNotOnItsName) {
  const Robot robot = make_robot(valid_joints());
  EXPECT_EQ(Robot("another name", valid_joints(), valid_home(), "m").fingerprint(),
            robot.fingerprint());
  std::vector<Joint> limited = valid_joints();
  limited[0].with_limits(-1.0, 1.0);
  std::vector<Joint> tilted = valid_joints();
  tilted[2].v = Eigen::Vector3d::UnitY();
  Eigen::Matrix4d longer = valid_home();
  longer(0, 3) += 1e-9;
  for (const Robot& other : {make_robot(limited), make_robot(tilted),
                             make_robot(valid_joints(), longer), robot.scaled(2.0, "mm")}) {
    EXPECT_NE(other.fingerprint(), robot.fingerprint()) << other.name();
  }
  EXPECT_NE(builtin_robot("ur5").fingerprint(), builtin_robot("wam7r").fingerprint());
}

TEST(Robot, CheckConfigurationSaysHowManyJointsTheRobotHas) {
  const Robot robot = make_robot(valid_joints());
  try {
    robot.check_configuration(Eigen::Vector2d(0, 0));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    expect_message_names(e.what(), {"2 values", "3 joints"});
  }
  try {
    robot.check_configuration(Eigen::Vector3d(0, kInf, 0));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    expect_message_names(e.what(), {"theta2", "inf"});
  }
  EXPECT_NO_THROW(robot.check_configuration(Eigen::Vector3d(0, 1, 2)));
}

}  // namespace
}  // namespace screwik
