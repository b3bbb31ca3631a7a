// The JSON model format (models/include/screwik/model_file.hpp): the built-in robots against the
// paper's Tables 1–2, loading by name and by path, the JSON round trip, and the errors a user gets
// for every kind of invalid model.
#include "screwik/model_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>

#include "screwik/error.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/paper_reference.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kRobotsDir = SCREWIK_ROBOTS_DIR;

// The message of the ModelError that `load` throws; a test failure when it throws none.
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

const std::string kValidJoint =
    R"({"name": "j1", "type": "revolute", "omega": [0, 0, 1], "v": [0, 0, 0]})";

// A one-joint model; `joint` and `home` replace the valid defaults.
std::string model_text(const std::string& joint = kValidJoint,
                       const std::string& home = "[[1,0,0,100],[0,1,0,0],[0,0,1,0],[0,0,0,1]]") {
  return R"({"name": "test", "length_unit": "mm", "joints": [)" + joint + R"(], "home": )" + home +
         "}";
}

std::string model_error_of_text(const std::string& text) {
  return model_error_of([&] { robot_from_json_text(text, "bad.json"); });
}

void expect_same_forward_kinematics(const Robot& a, const Robot& b, std::uint64_t seed) {
  ASSERT_EQ(a.dof(), b.dof());
  std::mt19937_64 rng(seed);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = test::random_configuration(a, rng);
    EXPECT_TRUE(forward_kinematics(a, q).isApprox(forward_kinematics(b, q), 1e-14))
        << a.name() << " at q = " << q.transpose();
  }
}

TEST(BuiltinRobots, AreThePapersSixRobots) {
  const std::vector<std::string> names = builtin_robot_names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()),
            (std::set<std::string>{"3r", "scara", "3p", "ur5", "stanford", "wam7r"}));
}

TEST(BuiltinRobots, MatchThePapersTables1And2) {
  for (const test::PaperRobot& paper : test::paper_robots()) {
    SCOPED_TRACE(paper.paper_name);
    const Robot robot = builtin_robot(paper.builtin_name);
    EXPECT_EQ(robot.length_unit(), "mm");
    ASSERT_EQ(robot.dof(), static_cast<int>(paper.omega.size()));
    for (int i = 0; i < robot.dof(); ++i) {
      EXPECT_EQ(to_string(robot.joint(i).type), paper.joint_types[static_cast<std::size_t>(i)]);
      EXPECT_EQ(robot.joint(i).omega, paper.omega[static_cast<std::size_t>(i)]) << "joint " << i;
      EXPECT_EQ(robot.joint(i).v, paper.v[static_cast<std::size_t>(i)]) << "joint " << i;
      // The paper states no limits: revolute joints are continuous, prismatic ones ±200 mm.
      if (robot.joint(i).is_revolute()) {
        EXPECT_TRUE(robot.joint(i).is_continuous());
      } else {
        EXPECT_EQ(robot.joint(i).lower, -200.0);
        EXPECT_EQ(robot.joint(i).upper, 200.0);
      }
    }
    EXPECT_EQ(robot.home(), paper.M);
  }
}

TEST(BuiltinRobots, LoadByNameAndByFilePathAlike) {
  for (const std::string& name : builtin_robot_names()) {
    SCOPED_TRACE(name);
    const Robot builtin = builtin_robot(name);
    const std::string path = kRobotsDir + "/" + name + ".json";
    const Robot from_file = load_robot_file(path);
    EXPECT_EQ(from_file.name(), name);
    expect_same_forward_kinematics(builtin, from_file, 1);
    expect_same_forward_kinematics(builtin, load_robot(name), 2);
    expect_same_forward_kinematics(builtin, load_robot(path), 3);
  }
}

TEST(ModelFile, JsonRoundTripKeepsTheModel) {
  std::vector<Robot> robots;
  for (const std::string& name : builtin_robot_names()) robots.push_back(builtin_robot(name));
  std::mt19937_64 rng(7);
  for (int k = 0; k < 20; ++k) robots.push_back(test::random_chain(rng));
  for (const Robot& robot : robots) {
    SCOPED_TRACE(robot.name());
    const Robot copy = robot_from_json_text(robot_to_json_text(robot), "round trip");
    EXPECT_EQ(copy.name(), robot.name());
    EXPECT_EQ(copy.length_unit(), robot.length_unit());
    ASSERT_EQ(copy.dof(), robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
      EXPECT_EQ(copy.joint(i).name, robot.joint(i).name);
      EXPECT_EQ(copy.joint(i).type, robot.joint(i).type);
      EXPECT_EQ(copy.joint(i).has_limits, robot.joint(i).has_limits);
      EXPECT_EQ(copy.joint(i).lower, robot.joint(i).lower);
      EXPECT_EQ(copy.joint(i).upper, robot.joint(i).upper);
    }
    expect_same_forward_kinematics(robot, copy, 11);
  }
}

TEST(ModelFile, RevoluteJointMayGiveAPointOnItsAxisInsteadOfV) {
  // Home at the point q on the axis: turning the joint leaves the tool's position where it is.
  const Robot robot = robot_from_json_text(
      model_text(R"({"name": "j1", "type": "revolute", "omega": [0, 0, 1], "q": [1, 2, 3]})",
                 "[[1,0,0,1],[0,1,0,2],[0,0,1,3],[0,0,0,1]]"),
      "q.json");
  EXPECT_EQ(robot.joint(0).v, Eigen::Vector3d(2, -1, 0));  // −ω × q
  for (const double theta : {0.3, 1.7, -2.9}) {
    const Eigen::Matrix4d T = forward_kinematics(robot, Eigen::VectorXd::Constant(1, theta));
    EXPECT_TRUE((T.topRightCorner<3, 1>().isApprox(Eigen::Vector3d(1, 2, 3), 1e-14)));
  }
}

TEST(ModelFileErrors, MalformedJsonNamesTheSource) {
  EXPECT_THAT(model_error_of_text(R"({"name": "test", "joints": [)"),
              AllOf(HasSubstr("bad.json"), HasSubstr("not valid JSON")));
}

TEST(ModelFileErrors, MissingFieldsAreNamed) {
  EXPECT_THAT(model_error_of_text(R"({"name": "test", "home": [[1,0,0,0],[0,1,0,0],[0,0,1,0],
                                     [0,0,0,1]]})"),
              AllOf(HasSubstr("bad.json"), HasSubstr("missing field 'joints'")));
  EXPECT_THAT(model_error_of_text(R"({"name": "test", "joints": []})"),
              AllOf(HasSubstr("bad.json"), HasSubstr("missing field 'home'")));
  EXPECT_THAT(
      model_error_of_text(model_text(R"({"name": "j1", "omega": [0,0,1], "v": [0,0,0]})")),
      AllOf(HasSubstr("bad.json"), HasSubstr("joint 1 ('j1')"), HasSubstr("missing field 'type'")));
  EXPECT_THAT(
      model_error_of_text(model_text(R"({"name": "j1", "type": "revolute", "v": [0,0,0]})")),
      AllOf(HasSubstr("joint 1 ('j1')"), HasSubstr("missing field 'omega'")));
  EXPECT_THAT(model_error_of_text(model_text(R"({"name": "j1", "type": "prismatic"})")),
              AllOf(HasSubstr("joint 1 ('j1')"), HasSubstr("missing field 'v'")));
  EXPECT_THAT(
      model_error_of_text(model_text(R"({"name": "j1", "type": "revolute", "omega": [0,0,1]})")),
      AllOf(HasSubstr("joint 1 ('j1')"), HasSubstr("'v' and 'q'")));
}

TEST(ModelFileErrors, UnknownKeysAreNamedWithTheAllowedOnes) {
  const std::string text = model_text();
  EXPECT_THAT(
      model_error_of_text(text.substr(0, text.size() - 1) + R"(, "colour": "red"})"),
      AllOf(HasSubstr("bad.json"), HasSubstr("unknown key 'colour'"), HasSubstr("length_unit")));
  EXPECT_THAT(
      model_error_of_text(model_text(R"({"name": "j1", "type": "revolute",
                  "omega": [0,0,1], "v": [0,0,0], "lmits": [-1, 1]})")),
      AllOf(HasSubstr("joint 1 ('j1')"), HasSubstr("unknown key 'lmits'"), HasSubstr("limits")));
}

TEST(ModelFileErrors, UnknownJointTypeListsTheSupportedOnes) {
  EXPECT_THAT(model_error_of_text(model_text(R"({"name": "j1", "type": "spherical",
                                                 "omega": [0,0,1], "v": [0,0,0]})")),
              AllOf(HasSubstr("bad.json"), HasSubstr("joint 1 ('j1')"),
                    HasSubstr("unknown joint type 'spherical'"), HasSubstr("revolute, prismatic")));
}

TEST(ModelFileErrors, NonUnitRevoluteOmegaIsNamed) {
  EXPECT_THAT(model_error_of_text(model_text(R"({"name": "j1", "type": "revolute",
                                                 "omega": [0,0,2], "v": [0,0,0]})")),
              AllOf(HasSubstr("bad.json"), HasSubstr("joint 1 ('j1')"), HasSubstr("omega"),
                    HasSubstr("not a unit vector")));
  // Within 1e-9 of unit length is accepted.
  EXPECT_NO_THROW(robot_from_json_text(model_text(R"({"name": "j1", "type": "revolute",
                                                      "omega": [0,0,1.0000000001], "v": [0,0,0]})"),
                                       "ok.json"));
}

TEST(ModelFileErrors, NonUnitPrismaticDirectionIsNamed) {
  EXPECT_THAT(model_error_of_text(model_text(R"({"name": "d1", "type": "prismatic",
                                                 "v": [0,0.5,0], "limits": [-1, 1]})")),
              AllOf(HasSubstr("bad.json"), HasSubstr("joint 1 ('d1')"), HasSubstr("v"),
                    HasSubstr("not a unit vector")));
}

TEST(ModelFileErrors, HelicalJointIsRejected) {
  EXPECT_THAT(model_error_of_text(model_text(R"({"name": "j1", "type": "revolute",
                                                 "omega": [0,0,1], "v": [0,0,5]})")),
              AllOf(HasSubstr("bad.json"), HasSubstr("joint 1 ('j1')"), HasSubstr("omega . v"),
                    HasSubstr("helical")));
}

TEST(ModelFileErrors, NonNumbersWhereNumbersBelongAreNamed) {
  // JSON has no NaN: a model cannot hold one except as a string or null, both rejected.
  EXPECT_THAT(model_error_of_text(model_text(R"({"name": "j1", "type": "revolute",
                                                 "omega": [0,"NaN",1], "v": [0,0,0]})")),
              AllOf(HasSubstr("bad.json"), HasSubstr("joint 1 ('j1')"), HasSubstr("'omega'"),
                    HasSubstr("must be a number")));
  EXPECT_THAT(model_error_of_text(model_text(R"({"name": "j1", "type": "revolute",
                                                 "omega": [0,0,1], "v": [0,null,0]})")),
              AllOf(HasSubstr("joint 1 ('j1')"), HasSubstr("'v'"), HasSubstr("must be a number")));
  EXPECT_THAT(model_error_of_text(
                  model_text(kValidJoint, R"([[1,0,0,100],[0,1,0,"x"],[0,0,1,0],[0,0,0,1]])")),
              AllOf(HasSubstr("home"), HasSubstr("must be a number")));
}

TEST(ModelFileErrors, NumbersBeyondDoubleRangeAreNamedNotTurnedIntoInfinity) {
  EXPECT_THAT(model_error_of_text(model_text(R"({"name": "j1", "type": "revolute",
                                                 "omega": [0,0,1], "v": [0,1e400,0]})")),
              AllOf(HasSubstr("bad.json"), HasSubstr("joint 1"), HasSubstr("'v[1]'"),
                    HasSubstr("1e400"), HasSubstr("finite")));
  EXPECT_THAT(model_error_of_text(
                  model_text(kValidJoint, "[[1,0,0,100],[0,1,0,0],[0,0,1,-1e400],[0,0,0,1]]")),
              AllOf(HasSubstr("bad.json"), HasSubstr("'home[2][3]'"), HasSubstr("finite")));
}

TEST(ModelFileErrors, HomePoseOutsideSe3IsRejected) {
  // Scaled rotation: RᵀR ≠ I.
  EXPECT_THAT(
      model_error_of_text(model_text(kValidJoint, "[[2,0,0,100],[0,1,0,0],[0,0,1,0],[0,0,0,1]]")),
      AllOf(HasSubstr("bad.json"), HasSubstr("home pose M is not in SE(3)")));
  // A reflection: orthonormal, det R = −1.
  EXPECT_THAT(
      model_error_of_text(model_text(kValidJoint, "[[-1,0,0,100],[0,1,0,0],[0,0,1,0],[0,0,0,1]]")),
      AllOf(HasSubstr("not in SE(3)"), HasSubstr("det R = -1")));
  EXPECT_THAT(
      model_error_of_text(model_text(kValidJoint, "[[1,0,0,100],[0,1,0,0],[0,0,1,0],[0,0,1,1]]")),
      HasSubstr("last row [0, 0, 0, 1]"));
}

TEST(ModelFileErrors, LowerLimitAboveUpperIsNamed) {
  EXPECT_THAT(model_error_of_text(model_text(R"({"name": "j1", "type": "revolute",
                  "omega": [0,0,1], "v": [0,0,0], "limits": [1, -1]})")),
              AllOf(HasSubstr("bad.json"), HasSubstr("joint 1 ('j1')"), HasSubstr("limits"),
                    HasSubstr("lower 1 > upper -1")));
}

TEST(ModelFileErrors, UnknownRobotNameListsTheBuiltinRobots) {
  for (const auto& load : {+[] { builtin_robot("ur10"); }, +[] { load_robot("ur10"); }}) {
    const std::string message = model_error_of(load);
    EXPECT_THAT(message, HasSubstr("unknown robot 'ur10'"));
    for (const std::string& name : builtin_robot_names()) EXPECT_THAT(message, HasSubstr(name));
  }
}

// nlohmann keeps the last of two equal keys: {"joints": [...], "joints": []} would become a
// 0-joint robot. Both a key given twice and an empty chain are errors naming the field.
TEST(ModelFileErrors, DuplicateKeysAndEmptyChainsAreErrors) {
  const std::string home = R"("home": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]])";
  const std::string joint = R"({"name": "j1", "type": "revolute", "omega": [0,0,1], "v": [0,0,0]})";
  EXPECT_THAT(model_error_of_text("{\"name\": \"t\", \"joints\": [" + joint +
                                  "], \"joints\": [], " + home + "}"),
              AllOf(HasSubstr("bad.json"), HasSubstr("'joints' is given twice")));
  EXPECT_THAT(model_error_of_text(
                  "{\"name\": \"t\", \"joints\": [{\"name\": \"j1\", \"type\": \"revolute\", "
                  "\"omega\": [0,0,1], \"omega\": [1,0,0], \"v\": [0,0,0]}], " +
                  home + "}"),
              AllOf(HasSubstr("joint 1"), HasSubstr("'omega' is given twice")));
  EXPECT_THAT(model_error_of_text("{\"name\": \"t\", \"joints\": [], " + home + "}"),
              AllOf(HasSubstr("bad.json"), HasSubstr("'joints' is empty")));
}

TEST(ModelFileErrors, NestingDeeperThan256LevelsIsAnErrorNamingTheLimit) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_THAT(model_error_of_text(model_text(kValidJoint, deep)),
              AllOf(HasSubstr("bad.json"), HasSubstr("nested deeper than 256 levels")));
}

TEST(ModelFileErrors, MissingFileIsNamed) {
  EXPECT_THAT(model_error_of([] { load_robot("no/such/robot.json"); }),
              HasSubstr("cannot read model file 'no/such/robot.json'"));
}

TEST(ModelFileErrors, BaseOrTipLinkForANonUrdfModelIsAnError) {
  EXPECT_THAT(model_error_of([] { load_robot("ur5", "base_link", "tool0"); }),
              HasSubstr("apply to URDF files only"));
  EXPECT_THAT(model_error_of([] { load_robot(kRobotsDir + "/ur5.json", "", "tool0"); }),
              HasSubstr("apply to URDF files only"));
}

TEST(ModelFileErrors, XacroFileAsksToBeExpandedFirst) {
  EXPECT_THAT(model_error_of([] { load_robot("arm.urdf.xacro"); }),
              AllOf(HasSubstr("xacro"), HasSubstr("expand it first")));
}

}  // namespace
}  // namespace screwik
