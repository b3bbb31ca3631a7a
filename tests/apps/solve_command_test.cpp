// `screwik solve`: the targets JSON in and out, the one-pose form, and its input errors. Every
// converged answer is checked by screwik's FK against the target, never taken on the solver's word.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <sstream>

#include "screwik/backends.hpp"
#include "screwik/model_file.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/registry.hpp"
#include "screwik/solver.hpp"
#include "screwik_process.hpp"
#include "support/random_robots.hpp"

namespace screwik::test {
namespace {

using nlohmann::json;

json pose_json(const Eigen::Matrix4d& pose) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({pose(r, 0), pose(r, 1), pose(r, 2), pose(r, 3)});
  return rows;
}

// The --pose argument "x y z qw qx qy qz" of a pose, to full precision.
std::string pose_argument(const Eigen::Matrix4d& target) {
  const Eigen::Quaterniond rotation(Eigen::Matrix3d(target.topLeftCorner<3, 3>()));
  char pose[256];
  std::snprintf(pose, sizeof pose, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g", target(0, 3),
                target(1, 3), target(2, 3), rotation.w(), rotation.x(), rotation.y(), rotation.z());
  return pose;
}

Eigen::VectorXd vector_from(const json& values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    v[static_cast<Eigen::Index>(i)] = values[i].get<double>();
  return v;
}

class SolveCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    register_builtin_backends();
    if (!BackendRegistry::global().contains("niccd"))
      GTEST_SKIP() << "backend niccd not registered";
  }

  // Targets FK(Θ) for random Θ; seeds near Θ (so the solves are quick) on every other target.
  json reachable_targets(int count, std::vector<Eigen::Matrix4d>& poses) const {
    std::mt19937_64 rng(11);
    json targets = json::array();
    for (int k = 0; k < count; ++k) {
      const Eigen::VectorXd goal = random_configuration(robot_, rng);
      poses.push_back(forward_kinematics(robot_, goal));
      json target = {{"pose", pose_json(poses.back())}};
      if (k % 2 == 0) {
        const Eigen::VectorXd seed = goal + 0.2 * Eigen::VectorXd::Ones(robot_.dof());
        target["seed"] = std::vector<double>(seed.data(), seed.data() + seed.size());
      }
      targets.push_back(target);
    }
    return {{"targets", targets}};
  }

  ProcessResult solve_file(const json& document, std::vector<std::string> extra = {}) const {
    const std::filesystem::path file = test_directory() / "targets.json";
    write_file(file, document.dump());
    std::vector<std::string> arguments = {"solve",       "--robot",   "ur5",  "--targets",
                                          file.string(), "--backend", "niccd"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return run_screwik(arguments);
  }

  // FK of a converged q reaches the target within the default tolerances (1e-9, 1e-9·L).
  void expect_reaches(const json& result, const Eigen::Matrix4d& target) const {
    const Eigen::VectorXd q = vector_from(result.at("q"));
    ASSERT_EQ(q.size(), robot_.dof());
    const PoseError error = pose_error(forward_kinematics(robot_, q), target);
    EXPECT_LE(error.rotation, 1e-9);
    EXPECT_LE(error.position, 1e-9 * robot_.length_scale());
    EXPECT_NEAR(result.at("err_rot").get<double>(), error.rotation, 1e-12);
    EXPECT_NEAR(result.at("err_pos").get<double>(), error.position, 1e-12 * robot_.length_scale());
  }

  const Robot robot_ = builtin_robot("ur5");
};

TEST_F(SolveCommand, OutputHasEveryFieldAndConvergedAnswersReachTheirTargets) {
  std::vector<Eigen::Matrix4d> poses;
  const ProcessResult run = solve_file(reachable_targets(6, poses));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json doc = json::parse(run.out);
  EXPECT_EQ(doc.at("robot"), "ur5");
  EXPECT_EQ(doc.at("backend"), "niccd");
  const json& results = doc.at("results");
  ASSERT_EQ(results.size(), poses.size());
  int converged = 0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const json& r = results[k];
    for (const char* field : {"q", "status", "iterations", "f", "err_rot", "err_angle", "err_pos",
                              "time_us", "backend", "restart", "message"}) {
      EXPECT_TRUE(r.contains(field)) << "result " << k << " lacks " << field;
    }
    // The angle between the reached and the target rotation, from screwik's FK by Eigen's
    // angle-axis, independently of Err_R.
    const Eigen::Matrix3d reached =
        forward_kinematics(robot_, vector_from(r.at("q"))).topLeftCorner<3, 3>();
    const double angle =
        Eigen::AngleAxisd(Eigen::Matrix3d(poses[k].topLeftCorner<3, 3>().transpose() * reached))
            .angle();
    EXPECT_NEAR(r.at("err_angle").get<double>(), angle, 1e-12 + 1e-9 * angle) << "result " << k;
    EXPECT_FALSE(r.contains("trace")) << "a trace without --trace";
    if (r.at("status") == "converged") {
      ++converged;
      expect_reaches(r, poses[k]);
    }
  }
  EXPECT_GE(converged, 3) << "the seeded targets should converge";
}

// Without --backend and --max-restarts: the default chain (lm) with 100 restarts. From the
// nominal seed one attempt misses about 1 in 9 reachable UR5 targets; the restarts reach all of
// them, and say so in "restart". Observed on these 40: 40 converged, 5 after restarts (at most 4).
TEST_F(SolveCommand, DefaultSolverWithItsRestartsReachesEveryReachableTarget) {
  std::mt19937_64 rng(5);
  std::vector<Eigen::Matrix4d> poses;
  json targets = json::array();
  for (int k = 0; k < 40; ++k) {
    poses.push_back(forward_kinematics(robot_, random_configuration(robot_, rng)));
    targets.push_back({{"pose", pose_json(poses.back())}});
  }
  const std::filesystem::path file = test_directory() / "unseeded.json";
  write_file(file, json{{"targets", targets}}.dump());
  const ProcessResult run = run_screwik({"solve", "--robot", "ur5", "--targets", file.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json doc = json::parse(run.out);
  EXPECT_EQ(doc.at("backend"), "lm");
  const json& results = doc.at("results");
  ASSERT_EQ(results.size(), poses.size());
  int restarted = 0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    ASSERT_EQ(results[k].at("status"), "converged") << "target " << k;
    expect_reaches(results[k], poses[k]);
    restarted += results[k].at("restart").get<int>() > 0;
  }
  EXPECT_GT(restarted, 0) << "no target needed a restart: the test shows nothing";
}

TEST_F(SolveCommand, RestartsDefaultToTheLibrarys) {
  const ProcessResult help = run_screwik({"solve", "--help"});
  ASSERT_EQ(help.exit_code, 0) << help.err;
  EXPECT_EQ(help_default(help.out, "--max-restarts"), std::to_string(SolverOptions{}.max_restarts))
      << help.out;
}

TEST_F(SolveCommand, TraceAndOutputFileAreWrittenWhenAsked) {
  std::vector<Eigen::Matrix4d> poses;
  const std::filesystem::path out = test_directory() / "out.json";
  const ProcessResult run =
      solve_file(reachable_targets(2, poses), {"--trace", "--output", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.out.empty()) << "results go to --output, not stdout";
  const json doc = json::parse(read_file(out));
  for (const json& r : doc.at("results")) {
    ASSERT_TRUE(r.contains("trace"));
    ASSERT_FALSE(r.at("trace").empty());
    for (const char* field : {"iteration", "f", "err_rot", "err_pos", "time_us", "step"}) {
      EXPECT_TRUE(r.at("trace")[0].contains(field)) << field;
    }
  }
}

// A run killed while it writes --output leaves the old file or the whole new one, never a torn
// file: the results stream into a temporary file beside it, which replaces it once finished.
TEST_F(SolveCommand, AKilledRunLeavesTheOldOutputOrTheWholeNewOne) {
  std::vector<Eigen::Matrix4d> poses;
  const std::filesystem::path dir = test_directory();
  const std::filesystem::path targets = dir / "many.json", out = dir / "out.json";
  constexpr int kTargets = 2000;
  write_file(targets, reachable_targets(kTargets, poses).dump());
  write_file(out, "old\n");
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().filename().string().starts_with(".out.tmp-")) {
      std::filesystem::remove(entry.path());  // left by an earlier run of this test
    }
  }
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(SCREWIK_EXECUTABLE, "screwik", "solve", "--robot", "ur5", "--backend", "niccd",
            "--targets", targets.c_str(), "--output", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it once it has written part of its results: into its temporary file, or (writing in
  // place) into out.json.
  const auto under_way = [&] {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      // The temporary file may be renamed between the listing and its size: 0 then.
      std::error_code gone;
      if (entry.path().filename().string().starts_with(".out.tmp-") && entry.file_size(gone) > 0) {
        return true;
      }
    }
    return read_file(out) != "old\n";
  };
  int status = 0;
  pid_t waited = 0;
  while ((waited = ::waitpid(pid, &status, WNOHANG)) == 0 || (waited < 0 && errno == EINTR)) {
    if (waited == 0 && under_way()) {
      ::kill(pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      break;
    }
    ::usleep(1000);
  }
  // Killed, or done before the kill: never an early exit, which would leave "old" untested.
  ASSERT_TRUE((WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) ||
              (WIFEXITED(status) && WEXITSTATUS(status) == 0))
      << "screwik ended with status " << status;
  const std::string text = read_file(out);
  if (text != "old\n") {
    ASSERT_TRUE(json::accept(text)) << "a torn file of " << text.size() << " bytes";
    EXPECT_EQ(json::parse(text).at("results").size(), static_cast<std::size_t>(kTargets));
  }
}

TEST_F(SolveCommand, MalformedTargetsFilesFailWithOneLineNamingTheProblem) {
  const std::filesystem::path dir = test_directory();
  const json good_pose = pose_json(forward_kinematics(robot_, Eigen::VectorXd::Zero(6)));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"targets\": [", "not valid JSON"},
      {"[1, 2]", "expected"},
      {"{\"targets\": [{\"seed\": [0,0,0,0,0,0]}]}", "missing field 'pose'"},
      {"{\"targets\": [{\"pose\": [[1,0,0,0],[0,1,0,0],[0,0,1,0]]}]}", "4x4"},
      {"{\"targets\": [{\"pose\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,\"x\"]]}]}", "number"},
      {json{{"targets", {{{"pose", good_pose}, {"seed", {0, 0, 0}}}}}}.dump(), "6 joints"},
      {json{{"targets", {{{"pose", good_pose}, {"guess", {0, 0, 0}}}}}}.dump(),
       "unknown key 'guess'"},
      {"{\"targets\": [{\"pose\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]}]}", "last row"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const std::filesystem::path file = dir / ("bad" + std::to_string(k) + ".json");
    write_file(file, cases[k].first);
    const ProcessResult run =
        run_screwik({"solve", "--robot", "ur5", "--targets", file.string(), "--backend", "niccd"});
    EXPECT_NE(run.exit_code, 0) << cases[k].first;
    EXPECT_TRUE(run.out.empty()) << cases[k].first;
    EXPECT_EQ(lines_of(run.err).size(), 1u) << run.err;
    EXPECT_NE(run.err.find(cases[k].second), std::string::npos)
        << "case " << k << ": expected '" << cases[k].second << "' in: " << run.err;
  }
  const ProcessResult missing = run_screwik({"solve", "--robot", "ur5", "--targets",
                                             (dir / "absent.json").string(), "--backend", "niccd"});
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.err.find("cannot read"), std::string::npos) << missing.err;
}

TEST_F(SolveCommand, RotationOffSo3IsRejectedUnlessOrthonormalizeProjectsIt) {
  const Eigen::VectorXd goal = (Eigen::VectorXd(6) << 0.3, -0.8, 1.1, 0.4, 0.9, -0.2).finished();
  const Eigen::Matrix4d exact = forward_kinematics(robot_, goal);
  Eigen::Matrix4d scaled = exact;
  scaled.topLeftCorner<3, 3>() *= 1.001;  // ‖RᵀR − I‖ ≈ 3.5e-3; its SVD projection is R again
  const json document = {
      {"targets", {{{"pose", pose_json(scaled)}, {"seed", {0.35, -0.7, 1.0, 0.5, 0.8, -0.1}}}}}};

  const ProcessResult rejected = solve_file(document);
  EXPECT_NE(rejected.exit_code, 0);
  EXPECT_EQ(lines_of(rejected.err).size(), 1u) << rejected.err;
  EXPECT_NE(rejected.err.find("SO(3)"), std::string::npos) << rejected.err;
  EXPECT_NE(rejected.err.find("--orthonormalize"), std::string::npos) << rejected.err;

  const ProcessResult accepted = solve_file(document, {"--orthonormalize"});
  ASSERT_EQ(accepted.exit_code, 0) << accepted.err;
  EXPECT_NE(accepted.err.find("projected"), std::string::npos) << accepted.err;
  // How far it moved: ‖1.001 R − R‖_F = 0.001·√3.
  char moved[32];
  std::snprintf(moved, sizeof moved, "%.3g", 0.001 * std::sqrt(3.0));
  EXPECT_NE(accepted.err.find(moved), std::string::npos) << accepted.err;
  const json result = json::parse(accepted.out).at("results")[0];
  ASSERT_EQ(result.at("status"), "converged") << result.dump();
  expect_reaches(result, exact);
}

TEST_F(SolveCommand, UnreachableTargetStillGetsItsBestPoseAndStatus) {
  Eigen::Matrix4d far = Eigen::Matrix4d::Identity();
  far(0, 3) = 10.0 * robot_.length_scale();
  const ProcessResult run =
      solve_file({{"targets", {{{"pose", pose_json(far)}}}}}, {"--max-iterations", "20"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json result = json::parse(run.out).at("results")[0];
  EXPECT_NE(result.at("status"), "converged");
  const Eigen::VectorXd q = vector_from(result.at("q"));
  ASSERT_EQ(q.size(), robot_.dof());
  const PoseError error = pose_error(forward_kinematics(robot_, q), far);
  EXPECT_NEAR(result.at("err_pos").get<double>(), error.position, 1e-9 * error.position);
  EXPECT_GT(error.position, 8.0 * robot_.length_scale()) << "the target is out of reach";
}

TEST_F(SolveCommand, PoseFormPrintsAReadableAnswerThatReachesThePose) {
  const Eigen::VectorXd goal = (Eigen::VectorXd(6) << -0.4, 0.7, 0.9, -1.2, 0.5, 0.3).finished();
  const Eigen::Matrix4d target = forward_kinematics(robot_, goal);
  const std::string pose = pose_argument(target);
  const ProcessResult run = run_screwik({"solve", "--robot", "ur5", "--pose", pose, "--backend",
                                         "niccd", "--seed", "-0.3 0.6 1.0 -1.1 0.4 0.2"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("converged"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("theta6"), std::string::npos) << run.out;
  const std::size_t q_line = run.out.find("--q \"");
  ASSERT_NE(q_line, std::string::npos) << run.out;
  std::vector<double> q;
  std::istringstream values(run.out.substr(q_line + 5));
  for (double v; q.size() < 6 && values >> v;) q.push_back(v);
  ASSERT_EQ(q.size(), 6u) << run.out;
  const PoseError error =
      pose_error(forward_kinematics(robot_, Eigen::Map<Eigen::VectorXd>(q.data(), 6)), target);
  EXPECT_LE(error.rotation, 1e-9);
  EXPECT_LE(error.position, 1e-9 * robot_.length_scale());
}

// A quaternion pasted with 4 digits (norm 0.99998) is normalised and the solve goes on, with a
// note on stderr; a norm further than 1e-3 from 1 still needs --orthonormalize.
TEST_F(SolveCommand, QuaternionWithFewDigitsIsNormalisedWithANote) {
  const Eigen::VectorXd goal = (Eigen::VectorXd(6) << 0.2, -0.9, 1.2, 0.3, 0.8, -0.4).finished();
  Eigen::Matrix4d target = forward_kinematics(robot_, goal);
  const Eigen::Quaterniond exact(Eigen::Matrix3d(target.topLeftCorner<3, 3>()));
  const auto four_digits = [](double x) { return std::round(x * 1e4) / 1e4; };
  const Eigen::Quaterniond pasted(four_digits(exact.w()), four_digits(exact.x()),
                                  four_digits(exact.y()), four_digits(exact.z()));
  ASSERT_GT(std::abs(pasted.norm() - 1.0), 1e-6) << "the rounding must move the norm off 1";
  char pose[256];
  std::snprintf(pose, sizeof pose, "%.17g %.17g %.17g %.4f %.4f %.4f %.4f", target(0, 3),
                target(1, 3), target(2, 3), pasted.w(), pasted.x(), pasted.y(), pasted.z());
  const ProcessResult run = run_screwik({"solve", "--robot", "ur5", "--pose", pose});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("normalised the --pose quaternion"), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("converged"), std::string::npos) << run.out;
}

TEST_F(SolveCommand, PoseNotReachedExitsWithThree) {
  const ProcessResult run = run_screwik(
      {"solve", "--robot", "ur5", "--pose", "90000 0 0 1 0 0 0", "--max-restarts", "2"});
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_EQ(run.out.find("converged"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("--q"), std::string::npos) << "the best answer is still printed";
}

// A goal the chain cannot take is an input error with the backend's reason, as Python's
// ValueError, not a NaN answer "not reached" (exit 3).
TEST_F(SolveCommand, AGoalTheBackendCannotTakeExitsWithOneAndItsReason) {
  if (!BackendRegistry::global().contains("kdl-nr-jl")) GTEST_SKIP() << "KDL not built";
  const ProcessResult run = run_screwik(
      {"solve", "--robot", "ur5", "--backend", "kdl-nr-jl", "--position", "400 200 300"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  ASSERT_EQ(lines_of(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find("kdl-nr-jl"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("'position' goal"), std::string::npos) << run.err;
}

// --tol-angle A is the bound Err_R ≤ 2√2 sin(A/2): the same solve as that --tol-rot, and a
// result within it.
TEST_F(SolveCommand, AngleToleranceIsTheRotationBoundOfThatAngle) {
  std::vector<Eigen::Matrix4d> poses;
  const json document = reachable_targets(4, poses);
  const double angle = 0.05;
  char tol_rot[32];
  std::snprintf(tol_rot, sizeof tol_rot, "%.17g", 2.0 * std::sqrt(2.0) * std::sin(angle / 2));
  const ProcessResult by_angle = solve_file(document, {"--tol-angle", "0.05", "--tol-pos", "1"});
  const ProcessResult by_rot = solve_file(document, {"--tol-rot", tol_rot, "--tol-pos", "1"});
  ASSERT_EQ(by_angle.exit_code, 0) << by_angle.err;
  ASSERT_EQ(by_rot.exit_code, 0) << by_rot.err;
  const json a = json::parse(by_angle.out).at("results");
  const json b = json::parse(by_rot.out).at("results");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].at("q"), b[k].at("q")) << "target " << k;
    if (a[k].at("status") == "converged") {
      EXPECT_LE(a[k].at("err_angle").get<double>(), angle * (1 + 1e-12)) << "target " << k;
    }
  }
}

TEST_F(SolveCommand, NonUnitQuaternionIsRejectedUnlessOrthonormalize) {
  const ProcessResult rejected = run_screwik(
      {"solve", "--robot", "ur5", "--pose", "300 100 400 1.1 0 0 0", "--backend", "niccd"});
  EXPECT_NE(rejected.exit_code, 0);
  EXPECT_NE(rejected.err.find("--orthonormalize"), std::string::npos) << rejected.err;
  const ProcessResult accepted =
      run_screwik({"solve", "--robot", "ur5", "--pose", "300 100 400 1.1 0 0 0", "--backend",
                   "niccd", "--orthonormalize", "--max-iterations", "5"});
  EXPECT_EQ(accepted.exit_code, 0) << accepted.err;
  EXPECT_NE(accepted.err.find("1.1"), std::string::npos) << accepted.err;
}

TEST_F(SolveCommand, UnknownBackendAndUnknownSettingFailNamingThem) {
  std::vector<Eigen::Matrix4d> poses;
  const json document = reachable_targets(1, poses);
  const std::filesystem::path file = test_directory() / "targets.json";
  write_file(file, document.dump());
  const ProcessResult backend =
      run_screwik({"solve", "--robot", "ur5", "--targets", file.string(), "--backend", "nosuch"});
  EXPECT_NE(backend.exit_code, 0);
  EXPECT_NE(backend.err.find("nosuch"), std::string::npos) << backend.err;
  EXPECT_NE(backend.err.find("niccd"), std::string::npos) << "lists the registered backends";
  const ProcessResult setting = solve_file(document, {"--set", "bogus_key=1"});
  EXPECT_NE(setting.exit_code, 0);
  EXPECT_NE(setting.err.find("bogus_key"), std::string::npos) << setting.err;
}

// --set key=value goes to every backend of the chain, --set backend.key=value to that backend
// only; either way the backend parses it when the solver is made, before any solve.
TEST_F(SolveCommand, ScopedSettingGoesToItsBackendOnly) {
  std::vector<Eigen::Matrix4d> poses;
  const json document = reachable_targets(1, poses);
  auto solve_chain = [&](const std::string& setting) {
    const std::filesystem::path file = test_directory() / "targets.json";
    write_file(file, document.dump());
    return run_screwik({"solve", "--robot", "ur5", "--targets", file.string(), "--backend",
                        "lm+niccd", "--set", setting});
  };
  const ProcessResult scoped = solve_chain("niccd.max_inner=5");
  ASSERT_EQ(scoped.exit_code, 0) << scoped.err;
  EXPECT_EQ(json::parse(scoped.out).at("backend"), "lm+niccd");

  // Unscoped, lm gets it too, and lm has no max_inner.
  const ProcessResult unscoped = solve_chain("max_inner=5");
  EXPECT_EQ(unscoped.exit_code, 1);
  EXPECT_TRUE(unscoped.out.empty());
  EXPECT_EQ(lines_of(unscoped.err).size(), 1u) << unscoped.err;
  EXPECT_NE(unscoped.err.find("'lm'"), std::string::npos) << unscoped.err;
  EXPECT_NE(unscoped.err.find("max_inner"), std::string::npos) << unscoped.err;

  // Scoped to lm, it goes to lm alone; scoped to niccd, its value reaches niccd.
  const ProcessResult to_lm = solve_chain("lm.max_inner=5");
  EXPECT_EQ(to_lm.exit_code, 1);
  EXPECT_NE(to_lm.err.find("'lm'"), std::string::npos) << to_lm.err;
  const ProcessResult bad_value = solve_chain("niccd.max_inner=0");
  EXPECT_EQ(bad_value.exit_code, 1);
  EXPECT_NE(bad_value.err.find("'niccd'"), std::string::npos) << bad_value.err;
  EXPECT_NE(bad_value.err.find("max_inner"), std::string::npos) << bad_value.err;
}

TEST_F(SolveCommand, SettingScopedToABackendOutsideTheChainFailsNamingIt) {
  std::vector<Eigen::Matrix4d> poses;
  const ProcessResult run =
      solve_file(reachable_targets(1, poses), {"--set", "nr.stall_iterations=3"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_TRUE(run.out.empty());
  EXPECT_EQ(lines_of(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find("'nr'"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("nr.stall_iterations"), std::string::npos) << run.err;
}

// NaN or negative budgets, NaN tolerances and λ, and signed seeds are a malformed command line
// (exit 2) naming the flag; CLI11's own range checks let NaN through and read "-1" into an
// unsigned seed as 2^64 − 1. (A budget of 0 is one step, as in the library and Python:
// options_command_test.cpp checks the whole table of rules.)
TEST_F(SolveCommand, NonFiniteOrNegativeNumbersAreRejectedNamingTheFlag) {
  const std::vector<std::string> pose = {"solve", "--robot", "ur5", "--pose",
                                         "400 100 300 1 0 0 0"};
  for (const auto& [flag, value] :
       std::vector<std::pair<std::string, std::string>>{{"--time-budget-ms", "nan"},
                                                        {"--time-budget-ms", "-1"},
                                                        {"--tol-rot", "nan"},
                                                        {"--tol-pos", "-1"},
                                                        {"--lambda", "nan"},
                                                        {"--lambda", "inf"},
                                                        {"--random-seed", "-1"}}) {
    std::vector<std::string> arguments = pose;
    arguments.insert(arguments.end(), {flag, value});
    const ProcessResult run = run_screwik(arguments);
    EXPECT_EQ(run.exit_code, 2) << flag << " " << value;
    EXPECT_NE(run.err.find(flag), std::string::npos) << run.err;
  }
}

// --consistency-limits: every converged answer is within the bounds of its seed (the builtin
// UR5's joints are continuous: compared modulo 2π), and the refusals are in the results.
TEST_F(SolveCommand, ConsistencyLimitsHoldForEveryTargetAndTheRefusalsAreReported) {
  std::vector<Eigen::Matrix4d> poses;
  const json document = reachable_targets(8, poses);
  const ProcessResult run =
      solve_file(document, {"--consistency-limits", "0.5 0.5 0.5 0.5 0.5 inf"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json doc = json::parse(run.out);
  const json& results = doc.at("results");
  ASSERT_EQ(results.size(), poses.size());
  int converged = 0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const json& r = results[k];
    EXPECT_TRUE(r.contains("rejected_by_accept") && r.contains("rejected_by_limits"));
    if (r.at("status") != "converged") {
      EXPECT_EQ(r.at("status"), "rejected") << r.dump();
      continue;
    }
    ++converged;
    expect_reaches(r, poses[k]);
    const json& target = document.at("targets")[k];
    const Eigen::VectorXd seed =
        target.contains("seed") ? vector_from(target.at("seed")) : robot_.nominal_configuration();
    const Eigen::VectorXd q = vector_from(r.at("q"));
    for (int j = 0; j < 5; ++j) {
      EXPECT_LE(std::abs(std::remainder(q[j] - seed[j], 2 * std::numbers::pi)), 0.5)
          << "target " << k << ", joint " << j + 1;
    }
  }
  // The four seeded targets have a solution within the limits; niccd, whose coordinate steps can
  // leave for another branch, reaches three of them on these targets.
  EXPECT_GE(converged, 3) << "the seeded targets are within the limits of their seeds";
}

// A pose whose every solution lies outside the limits is not reached: "rejected", exit status 3.
TEST_F(SolveCommand, APoseEveryCandidateOfWhichIsRefusedExitsWithThreeAsRejected) {
  const Eigen::VectorXd goal = (Eigen::VectorXd(6) << -0.4, 0.7, 0.9, -1.2, 0.5, 0.3).finished();
  const Eigen::Matrix4d target = forward_kinematics(robot_, goal);
  const std::string pose = pose_argument(target);
  const ProcessResult run =
      run_screwik({"solve", "--robot", "ur5", "--pose", pose, "--max-restarts", "5", "--seed",
                   "1 1 1 1 1 1", "--consistency-limits", "0 0 0 0 0 0"});
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_NE(run.out.find("rejected"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("outside the consistency limits"), std::string::npos) << run.out;
}

TEST_F(SolveCommand, BadConsistencyLimitsAreInputErrorsNamingTheFlag) {
  for (const char* limits : {"1 2", "1 1 1 -1 1 1", "1 1 1 nan 1 1", "a b c d e f"}) {
    const ProcessResult run = run_screwik({"solve", "--robot", "ur5", "--pose",
                                           "400 100 300 1 0 0 0", "--consistency-limits", limits});
    EXPECT_EQ(run.exit_code, 1) << limits;  // an input error
    EXPECT_NE(run.err.find("--consistency-limits"), std::string::npos) << run.err;
  }
}

// A budget too long for the clock is no budget, not an instant time limit.
TEST_F(SolveCommand, AnEnormousBudgetIsNoBudget) {
  const ProcessResult run = run_screwik(
      {"solve", "--robot", "ur5", "--pose", "400 100 300 1 0 0 0", "--time-budget-ms", "1e300"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("converged"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace screwik::test
