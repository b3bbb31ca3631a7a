// `screwik compare`: the JSON report's schema, its tolerance presets, the other formats, a
// targets file, no progress bar in a pipe, and the plot.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "screwik/backends.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/registry.hpp"
#include "screwik_process.hpp"

namespace screwik::test {
namespace {

using nlohmann::json;

class CompareCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    register_builtin_backends();
    if (!BackendRegistry::global().contains("niccd"))
      GTEST_SKIP() << "backend niccd not registered";
  }
};

TEST_F(CompareCommand, JsonReportHasTheSchemaForEveryBackend) {
  const ProcessResult run =
      run_screwik({"compare", "--robot", "ur5", "--targets", "20", "--backends",
                   "niccd,niccd+niccd", "--random-seed", "3", "--format", "json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << "no progress bar into a file: " << run.err;
  const json doc = json::parse(run.out);
  EXPECT_EQ(doc.at("robot"), "ur5");
  EXPECT_EQ(doc.at("targets"), 20);
  EXPECT_EQ(doc.at("random_seed"), 3);
  EXPECT_EQ(doc.at("start"), "nominal");
  EXPECT_DOUBLE_EQ(doc.at("tolerance").at("rot").get<double>(), 1e-5);
  EXPECT_DOUBLE_EQ(doc.at("tolerance").at("pos").get<double>(), 0.01) << "1e-5 m in mm";
  EXPECT_EQ(doc.at("tolerance").at("unit"), "mm");
  const json& backends = doc.at("backends");
  ASSERT_EQ(backends.size(), 2u);
  EXPECT_EQ(backends[0].at("name"), "niccd");
  EXPECT_EQ(backends[1].at("name"), "niccd+niccd");
  for (const json& b : backends) {
    const double rate = b.at("success_rate").get<double>();
    EXPECT_GE(rate, 0.0);
    EXPECT_LE(rate, 1.0);
    const json& t = b.at("time_us");
    const double mean = t.at("mean"), median = t.at("median"), p95 = t.at("p95"), max = t.at("max");
    EXPECT_GT(median, 0.0);
    EXPECT_LE(median, p95);
    EXPECT_LE(p95, max);
    EXPECT_LE(mean, max);
    EXPECT_GE(b.at("mean_iterations").get<double>(), 0.0);
    EXPECT_GE(b.at("mean_restarts").get<double>(), 0.0);
    ASSERT_TRUE(b.at("failures").is_object()) << b.dump();
    int failures = 0;
    for (const auto& [status, count] : b.at("failures").items()) failures += count.get<int>();
    EXPECT_EQ(failures, 20 - b.at("successes").get<int>()) << b.dump();
    EXPECT_NEAR(rate, b.at("successes").get<int>() / 20.0, 1e-12);
  }
}

TEST_F(CompareCommand, StrictToleranceIsOneBillionthOfTheLengthScale) {
  const ProcessResult run =
      run_screwik({"compare", "--robot", "scara", "--targets", "3", "--backends", "niccd",
                   "--tolerance", "strict", "--start", "random", "--format", "json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json doc = json::parse(run.out);
  EXPECT_EQ(doc.at("start"), "random");
  EXPECT_DOUBLE_EQ(doc.at("tolerance").at("rot").get<double>(), 1e-9);
  EXPECT_DOUBLE_EQ(doc.at("tolerance").at("pos").get<double>(),
                   1e-9 * builtin_robot("scara").length_scale());
}

TEST_F(CompareCommand, TolerancesCanBeOverridden) {
  const ProcessResult run =
      run_screwik({"compare", "--robot", "3r", "--targets", "2", "--backends", "niccd", "--tol-rot",
                   "1e-3", "--tol-pos", "0.5", "--format", "json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json tolerance = json::parse(run.out).at("tolerance");
  EXPECT_DOUBLE_EQ(tolerance.at("rot").get<double>(), 1e-3);
  EXPECT_DOUBLE_EQ(tolerance.at("pos").get<double>(), 0.5);
}

TEST_F(CompareCommand, CsvAndMarkdownHaveOneRowPerBackend) {
  const std::vector<std::string> common = {"compare",    "--robot",          "3p", "--targets", "4",
                                           "--backends", "niccd,niccd+niccd"};
  std::vector<std::string> csv = common, markdown = common;
  csv.insert(csv.end(), {"--format", "csv"});
  markdown.insert(markdown.end(), {"--format", "markdown"});
  const ProcessResult csv_run = run_screwik(csv);
  ASSERT_EQ(csv_run.exit_code, 0) << csv_run.err;
  const std::vector<std::string> rows = lines_of(csv_run.out);
  ASSERT_EQ(rows.size(), 3u) << csv_run.out;
  EXPECT_EQ(rows[0].rfind("robot,backend,targets,successes,success_rate", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("3p,niccd,4,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("3p,niccd+niccd,4,", 0), 0u) << rows[2];

  const ProcessResult md_run = run_screwik(markdown);
  ASSERT_EQ(md_run.exit_code, 0) << md_run.err;
  int table_rows = 0;
  for (const std::string& line : lines_of(md_run.out)) table_rows += line.rfind("| ", 0) == 0;
  EXPECT_EQ(table_rows, 4) << "header, rule and two backends:\n" << md_run.out;
}

// The protocol (TRAC-IK's: 5 ms budget, restarts until it binds) is compare's own, not the
// library's defaults, and every format says what it was.
TEST_F(CompareCommand, EveryFormatStatesTheBudgetAndTheRestarts) {
  const std::vector<std::string> common = {"compare", "--robot",    "3r",    "--targets",
                                           "2",       "--backends", "niccd", "--format"};
  for (const char* format : {"table", "markdown"}) {
    std::vector<std::string> arguments = common;
    arguments.emplace_back(format);
    const ProcessResult run = run_screwik(arguments);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("5 ms budget"), std::string::npos) << format << ":\n" << run.out;
    EXPECT_NE(run.out.find("up to 1000 restarts"), std::string::npos) << format << ":\n" << run.out;
  }
  std::vector<std::string> arguments = common;
  arguments.emplace_back("json");
  const ProcessResult run = run_screwik(arguments);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json doc = json::parse(run.out);
  EXPECT_DOUBLE_EQ(doc.at("time_budget_ms").get<double>(), 5.0);
  EXPECT_EQ(doc.at("max_restarts"), 1000);
  EXPECT_EQ(doc.at("max_iterations"), 100);
}

// Compared side by side, a chain gets the unscoped settings and those scoped to its backends.
TEST_F(CompareCommand, ScopedSettingTunesTheChainsThatHaveItsBackend) {
  const std::vector<std::string> common = {"compare", "--robot",    "3r",       "--targets",
                                           "2",       "--backends", "lm,niccd", "--format",
                                           "json",    "--set"};
  std::vector<std::string> scoped = common, unscoped = common, elsewhere = common;
  scoped.emplace_back("niccd.max_inner=5");
  unscoped.emplace_back("max_inner=5");
  elsewhere.emplace_back("nr.stall_iterations=3");
  const ProcessResult accepted = run_screwik(scoped);
  ASSERT_EQ(accepted.exit_code, 0) << accepted.err;
  EXPECT_EQ(json::parse(accepted.out).at("backends").size(), 2u);

  const ProcessResult rejected = run_screwik(unscoped);
  EXPECT_EQ(rejected.exit_code, 1);
  EXPECT_TRUE(rejected.out.empty());
  EXPECT_NE(rejected.err.find("'lm'"), std::string::npos) << rejected.err;
  EXPECT_NE(rejected.err.find("max_inner"), std::string::npos) << rejected.err;

  const ProcessResult absent = run_screwik(elsewhere);
  EXPECT_EQ(absent.exit_code, 1);
  EXPECT_TRUE(absent.out.empty());
  EXPECT_NE(absent.err.find("'nr'"), std::string::npos) << absent.err;
}

TEST_F(CompareCommand, TargetsFileSetsTheTargets) {
  const Robot robot = builtin_robot("ur5");
  json targets = json::array();
  for (double a : {0.1, 0.5, -0.7}) {
    const Eigen::Matrix4d pose = forward_kinematics(robot, Eigen::VectorXd::Constant(6, a));
    json rows = json::array();
    for (int r = 0; r < 4; ++r) rows.push_back({pose(r, 0), pose(r, 1), pose(r, 2), pose(r, 3)});
    targets.push_back({{"pose", rows}});
  }
  const std::filesystem::path file = test_directory() / "targets.json";
  write_file(file, json{{"targets", targets}}.dump());
  const ProcessResult run = run_screwik({"compare", "--robot", "ur5", "--targets", file.string(),
                                         "--backends", "niccd", "--format", "json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json doc = json::parse(run.out);
  EXPECT_EQ(doc.at("targets"), 3);
  EXPECT_EQ(doc.at("targets_source"), file.string());
}

TEST_F(CompareCommand, UnknownBackendFailsBeforeAnySolve) {
  const ProcessResult run =
      run_screwik({"compare", "--robot", "ur5", "--targets", "5", "--backends", "niccd,nosuch"});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_TRUE(run.out.empty());
  EXPECT_NE(run.err.find("nosuch"), std::string::npos) << run.err;
}

TEST_F(CompareCommand, PlotWritesAnSvgFigure) {
  if (!std::filesystem::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const std::filesystem::path svg = test_directory() / "compare.svg";
  const ProcessResult run =
      run_screwik({"compare", "--robot", "3r", "--targets", "10", "--backends", "niccd,niccd+niccd",
                   "--plot", svg.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string figure = read_file(svg);
  EXPECT_NE(figure.find("<svg"), std::string::npos);
  EXPECT_NE(figure.find("success rate"), std::string::npos) << "the axis titles are in the figure";
}

}  // namespace
}  // namespace screwik::test
