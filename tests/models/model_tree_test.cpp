// The model JSON of a robot with a tree: links, every joint, rest values, the tool and base
// offsets round-trip through model_json, and model_sha256 is the SHA-256 of that text.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/urdf.hpp"
#include "screwik/workspace.hpp"

namespace screwik {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kRobots = std::string(SCREWIK_TEST_DATA_DIR) + "/robots/";

PoseVector pose(double x, double y, double z, double w, double a, double b, double c) {
  PoseVector p;
  p << x, y, z, w, a, b, c;
  return p;
}

Robot panda_with_everything() {
  return load_urdf(kRobots + "panda.urdf", "", "panda_hand")
      .with_rest("panda_finger_joint1", 0.02)
      .with_tool(pose(0, 0, 0.1034, 0.9238795325112867, 0, 0, -0.3826834323650898))
      .with_base(pose(0.5, 0, 0.8, 0, 0, 0, 1));
}

TEST(ModelTree, JsonRoundTripsTheTreeRestValuesAndOffsets) {
  const Robot robot = panda_with_everything();
  const std::string text = robot_to_json_text(robot);
  const Robot again = robot_from_json_text(text, "round trip");
  EXPECT_EQ(robot_to_json_text(again), text);
  EXPECT_EQ(again.fingerprint(), robot.fingerprint());
  EXPECT_EQ(again.link_names(), robot.link_names());
  Eigen::VectorXd q(7);
  q << 0.1, -0.5, 0.3, -2.0, 0.2, 1.5, 0.7;
  Workspace a(robot), b(again);
  const auto poses = link_poses(robot, q, a);
  const auto copies = link_poses(again, q, b);
  for (std::size_t l = 0; l < poses.size(); ++l) {
    EXPECT_EQ(poses[l].matrix(), copies[l].matrix()) << robot.link_names()[l];
  }
  const nlohmann::json doc = nlohmann::json::parse(text);
  EXPECT_EQ(doc.at("tip_link"), "panda_hand");
  EXPECT_EQ(doc.at("tool").size(), 7u);
  EXPECT_EQ(doc.at("base"), nlohmann::json::parse("[0.5, 0, 0.8, 0, 0, 0, 1]"));
  bool rest_found = false;
  for (const auto& link : doc.at("links")) {
    if (link.contains("parent_joint") && link["parent_joint"]["name"] == "panda_finger_joint1") {
      EXPECT_EQ(link["parent_joint"]["rest"], 0.02);
      rest_found = true;
    }
  }
  EXPECT_TRUE(rest_found);
}

TEST(ModelTree, HomeStaysTheChainsPoseWithoutTheOffsets) {
  const Robot plain = load_urdf(kRobots + "panda.urdf", "", "panda_hand");
  const nlohmann::json doc = nlohmann::json::parse(robot_to_json_text(panda_with_everything()));
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) EXPECT_EQ(doc["home"][r][c].get<double>(), plain.home()(r, c));
  }
}

// python/tests/test_tree.py checks the digest against hashlib's.
TEST(ModelTree, ModelSha256IsTheSha256OfTheModelText) {
  const Robot robot = builtin_robot("3r");
  const std::string sha = model_sha256(robot);
  EXPECT_EQ(sha.size(), 64u);
  EXPECT_NE(sha, model_sha256(robot.with_tool(pose(0, 0, 1, 1, 0, 0, 0))));
  EXPECT_EQ(sha, model_sha256(robot_from_json_text(robot_to_json_text(robot))));
}

std::string with_field(const std::string& text, const std::string& key, const std::string& value) {
  nlohmann::json doc = nlohmann::json::parse(text);
  doc[key] = nlohmann::json::parse(value);
  return doc.dump();
}

TEST(ModelTree, BadFieldsAreNamed) {
  const std::string text = robot_to_json_text(load_urdf(kRobots + "panda.urdf", "", "panda_hand"));
  EXPECT_THAT(
      [&] { robot_from_json_text(with_field(text, "tool", "[0, 0, 0, 1, 1, 0, 0]"), "m"); },
      ::testing::ThrowsMessage<ModelError>(AllOf(HasSubstr("m: 'tool'"), HasSubstr("not rigid"))));
  EXPECT_THAT([&] { robot_from_json_text(with_field(text, "base", "[0, 0, 1]"), "m"); },
              ::testing::ThrowsMessage<ModelError>(HasSubstr("'base' must be an array of 7")));
  EXPECT_THAT([&] { robot_from_json_text(with_field(text, "tip_link", "\"nowhere\""), "m"); },
              ::testing::ThrowsMessage<ModelError>(HasSubstr("no link named 'nowhere'")));
  nlohmann::json doc = nlohmann::json::parse(text);
  for (auto& link : doc["links"]) {
    if (link.contains("parent_joint") && link["parent_joint"]["name"] == "panda_finger_joint1") {
      link["parent_joint"]["rest"] = 0.5;
    }
  }
  EXPECT_THAT([&] { robot_from_json_text(doc.dump(), "m"); },
              ::testing::ThrowsMessage<ModelError>(AllOf(HasSubstr("'panda_finger_joint1'"),
                                                         HasSubstr("rest value 0.5 is outside"))));
  doc = nlohmann::json::parse(text);
  doc["joints"][1]["v"][0] = 0.5;
  EXPECT_THAT([&] { robot_from_json_text(doc.dump(), "m"); },
              ::testing::ThrowsMessage<ModelError>(
                  HasSubstr("joint 2 ('panda_joint2'): differs from the chain's joint")));
}

}  // namespace
}  // namespace screwik
