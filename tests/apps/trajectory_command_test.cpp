// `screwik trajectory`: the built-in letter F on the UR5 (every point solved, checked by FK
// against its target), the CSV's shape, tracking past a branch end with the branch change
// reported, a --poses round trip, and malformed --poses files.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>
#include <sstream>

#include "screwik/backends.hpp"
#include "screwik/model_file.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/registry.hpp"
#include "screwik_process.hpp"

namespace screwik::test {
namespace {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double number(std::size_t row, const std::string& name) const {
    return std::stod(rows[row][static_cast<std::size_t>(column(name))]);
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

Csv read_csv(const std::filesystem::path& path) {
  const std::vector<std::string> lines = lines_of(read_file(path));
  Csv csv;
  if (lines.empty()) return csv;
  csv.header = split(lines[0]);
  for (std::size_t i = 1; i < lines.size(); ++i) csv.rows.push_back(split(lines[i]));
  return csv;
}

Eigen::Matrix4d target_pose(const Csv& csv, std::size_t row) {
  const Eigen::Quaterniond q(csv.number(row, "qw"), csv.number(row, "qx"), csv.number(row, "qy"),
                             csv.number(row, "qz"));
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<3, 3>() = q.toRotationMatrix();
  pose.topRightCorner<3, 1>() << csv.number(row, "x"), csv.number(row, "y"), csv.number(row, "z");
  return pose;
}

Eigen::VectorXd joints(const Csv& csv, std::size_t row, int dof) {
  Eigen::VectorXd q(dof);
  for (int j = 0; j < dof; ++j) q[j] = csv.number(row, "q" + std::to_string(j + 1));
  return q;
}

class TrajectoryCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    register_builtin_backends();
    if (!BackendRegistry::global().contains("niccd"))
      GTEST_SKIP() << "backend niccd not registered";
  }
};

TEST_F(TrajectoryCommand, LetterFOnUr5IsSolvedAtEveryPointWithoutBranchJumps) {
  const std::filesystem::path dir = test_directory();
  const ProcessResult run =
      run_screwik({"trajectory", "--robot", "ur5", "--shape", "letter-f", "--out", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err.find("branch jump"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("branch change"), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("5.7 ms"), std::string::npos) << "compares with the paper: " << run.out;
  const Csv csv = read_csv(dir / "trajectory.csv");
  ASSERT_EQ(csv.rows.size(), 2001u) << "20 s at 100 Hz, both ends included";
  for (const char* name : {"t",       "x",      "y",        "z",    "qw",
                           "qx",      "qy",     "qz",       "q1",   "q6",
                           "dq1",     "dq6",    "ddq1",     "ddq6", "err_rot",
                           "err_pos", "status", "solve_us", "jump", "branch_change",
                           "phase"}) {
    EXPECT_GE(csv.column(name), 0);
  }
  const Robot robot = builtin_robot("ur5");
  const double tol_pos = 1e-9 * robot.length_scale();
  std::map<std::string, int> statuses;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    ASSERT_EQ(csv.rows[i].size(), csv.header.size()) << "row " << i;
    statuses[csv.rows[i][static_cast<std::size_t>(csv.column("status"))]]++;
    EXPECT_EQ(csv.number(i, "jump"), 0.0) << "row " << i;
    const PoseError error =
        pose_error(forward_kinematics(robot, joints(csv, i, robot.dof())), target_pose(csv, i));
    EXPECT_LE(error.rotation, 1e-8) << "row " << i;
    EXPECT_LE(error.position, 10 * tol_pos) << "row " << i;
  }
  EXPECT_EQ(statuses["converged"], 2001);
  EXPECT_NEAR(csv.number(2000, "t"), 20.0, 1e-12);
  // The letter's height and width, read back from the targets.
  double z_min = 1e9, z_max = -1e9, y_min = 1e9, y_max = -1e9;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    z_min = std::min(z_min, csv.number(i, "z"));
    z_max = std::max(z_max, csv.number(i, "z"));
    y_min = std::min(y_min, csv.number(i, "y"));
    y_max = std::max(y_max, csv.number(i, "y"));
  }
  EXPECT_NEAR(z_max - z_min, 200.0, 1e-3) << "corners fall between samples";
  EXPECT_NEAR(y_max - y_min, 120.0, 1e-3);
}

// The UR5 line, 200 mm in −z from Θ = 0.3: warm starts alone stalled after 11 points. The
// command goes on past the end of the start branch, and reports the branch change with its point
// index on stderr and in the branch_change column; every other step stays below the jump
// threshold.
TEST_F(TrajectoryCommand, TracksPastTheStartBranchAndReportsTheBranchChange) {
  const Robot robot = builtin_robot("ur5");
  const Eigen::Matrix4d start = forward_kinematics(robot, Eigen::VectorXd::Constant(6, 0.3));
  const Eigen::Quaterniond rotation(Eigen::Matrix3d(start.topLeftCorner<3, 3>()));
  std::ostringstream poses;
  poses.precision(17);
  poses << "t,x,y,z,qw,qx,qy,qz\n";
  for (int k = 0; k <= 100; ++k) {
    poses << 0.01 * k << ',' << start(0, 3) << ',' << start(1, 3) << ',' << start(2, 3) - 2.0 * k
          << ',' << rotation.w() << ',' << rotation.x() << ',' << rotation.y() << ','
          << rotation.z() << '\n';
  }
  const std::filesystem::path dir = test_directory();
  write_file(dir / "line.csv", poses.str());
  const ProcessResult run =
      run_screwik({"trajectory", "--robot", "ur5", "--poses", (dir / "line.csv").string(), "--seed",
                   "0.3 0.3 0.3 0.3 0.3 0.3", "--time-budget-ms", "1e13", "--out", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Csv csv = read_csv(dir / "trajectory.csv");
  ASSERT_EQ(csv.rows.size(), 101u);
  int converged = 0;
  std::vector<std::size_t> changes;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const bool ok = csv.rows[i][static_cast<std::size_t>(csv.column("status"))] == "converged";
    converged += ok;
    if (csv.number(i, "branch_change") == 1.0) changes.push_back(i);
    if (i > 0 && ok && csv.number(i, "branch_change") == 0.0 &&
        csv.rows[i - 1][static_cast<std::size_t>(csv.column("status"))] == "converged") {
      const Eigen::VectorXd step = joints(csv, i, 6) - joints(csv, i - 1, 6);
      EXPECT_LE(step.cwiseAbs().maxCoeff(), 0.5) << "row " << i;
    }
  }
  EXPECT_GE(converged, 55) << run.out;
  ASSERT_EQ(changes.size(), 1u) << run.err;
  EXPECT_GE(changes.front(), 10u);
  EXPECT_NE(run.err.find("branch change at point " + std::to_string(changes.front())),
            std::string::npos)
      << run.err;
}

TEST_F(TrajectoryCommand, VelocitiesAreTheDerivativeOfThePositions) {
  const std::filesystem::path dir = test_directory();
  const ProcessResult run = run_screwik({"trajectory", "--robot", "ur5", "--duration-s", "2",
                                         "--rate-hz", "50", "--out", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Csv csv = read_csv(dir / "trajectory.csv");
  ASSERT_EQ(csv.rows.size(), 101u);
  for (std::size_t i = 1; i + 1 < csv.rows.size(); ++i) {
    const double dt = csv.number(i + 1, "t") - csv.number(i - 1, "t");
    EXPECT_NEAR(csv.number(i, "dq2"), (csv.number(i + 1, "q2") - csv.number(i - 1, "q2")) / dt,
                1e-9);
  }
}

TEST_F(TrajectoryCommand, PosesFileRoundTripsThroughTheSolver) {
  const std::filesystem::path dir = test_directory();
  ASSERT_EQ(run_screwik({"trajectory", "--robot", "ur5", "--duration-s", "1", "--rate-hz", "10",
                         "--out", (dir / "first").string()})
                .exit_code,
            0);
  const Csv first = read_csv(dir / "first" / "trajectory.csv");
  std::string poses = "t,x,y,z,qw,qx,qy,qz\n";
  for (const auto& row : first.rows) {
    for (int k = 0; k < 8; ++k) poses += row[static_cast<std::size_t>(k)] + (k < 7 ? "," : "\n");
  }
  write_file(dir / "poses.csv", poses);
  const ProcessResult run = run_screwik({"trajectory", "--robot", "ur5", "--poses",
                                         (dir / "poses.csv").string(), "--out", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Csv second = read_csv(dir / "trajectory.csv");
  ASSERT_EQ(second.rows.size(), first.rows.size());
  for (std::size_t i = 0; i < second.rows.size(); ++i) {
    EXPECT_EQ(second.rows[i][static_cast<std::size_t>(second.column("status"))], "converged");
    for (const char* key : {"x", "y", "z", "q1", "q4"}) {
      EXPECT_NEAR(second.number(i, key), first.number(i, key), 1e-6) << key << " row " << i;
    }
  }
}

// The shortest path, two poses, is solved and written whole: its one velocity and zero
// acceleration.
TEST_F(TrajectoryCommand, TwoPosesAreSolvedAndWritten) {
  const std::filesystem::path dir = test_directory();
  write_file(dir / "two.csv",
             "t,x,y,z,qw,qx,qy,qz\n0,400,200,300,0,1,0,0\n1,400,201,300,0,1,0,0\n");
  const ProcessResult run = run_screwik({"trajectory", "--robot", "ur5", "--poses",
                                         (dir / "two.csv").string(), "--out", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Csv csv = read_csv(dir / "trajectory.csv");
  ASSERT_EQ(csv.rows.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(csv.rows[i][static_cast<std::size_t>(csv.column("status"))], "converged");
    for (int j = 1; j <= 6; ++j) {
      const std::string k = std::to_string(j);
      EXPECT_EQ(csv.number(i, "ddq" + k), 0.0);
      EXPECT_NEAR(csv.number(i, "dq" + k), csv.number(1, "q" + k) - csv.number(0, "q" + k), 1e-12);
    }
  }
}

// --posture runs after every point's solve and keeps every point on its target (by FK); a
// --preferred without --posture preferred, or of the wrong size, is a clear error.
TEST_F(TrajectoryCommand, PostureKeepsEveryPointOnItsTarget) {
  const std::filesystem::path dir = test_directory();
  const ProcessResult run =
      run_screwik({"trajectory", "--robot", "ur5", "--duration-s", "1", "--rate-hz", "20",
                   "--posture", "manipulability", "--out", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Csv csv = read_csv(dir / "trajectory.csv");
  const Robot robot = builtin_robot("ur5");
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    EXPECT_EQ(csv.rows[i][static_cast<std::size_t>(csv.column("status"))], "converged");
    const PoseError error =
        pose_error(forward_kinematics(robot, joints(csv, i, robot.dof())), target_pose(csv, i));
    EXPECT_LE(error.position, 10 * 1e-9 * robot.length_scale()) << "row " << i;
  }
  const ProcessResult unpaired = run_screwik(
      {"trajectory", "--robot", "ur5", "--preferred", "0 0 0 0 0 0", "--out", dir.string()});
  EXPECT_EQ(unpaired.exit_code, 1);
  EXPECT_NE(unpaired.err.find("go with --posture preferred"), std::string::npos) << unpaired.err;
  const ProcessResult short_vector =
      run_screwik({"trajectory", "--robot", "ur5", "--posture", "preferred", "--preferred", "0 0",
                   "--out", dir.string()});
  EXPECT_EQ(short_vector.exit_code, 1);
  EXPECT_NE(short_vector.err.find("--preferred"), std::string::npos) << short_vector.err;
}

TEST_F(TrajectoryCommand, MalformedPosesFilesAreClearErrors) {
  const std::filesystem::path dir = test_directory();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"x,y,z\n1,2,3\n", "header"},
      {"t,x,y,z,qw,qx,qy,qz\n0,1,2,3,1,0,0\n1,1,2,3,1,0,0,0\n", "expected 8 values"},
      {"t,x,y,z,qw,qx,qy,qz\n0,1,2,3,1,0,0,0\n0,1,2,3,1,0,0,0\n", "does not increase"},
      // The time is named, not the line's last field.
      {"t,x,y,z,qw,qx,qy,qz\n1,1,2,3,1,0,0,0\n0.5,1,2,3,1,0,0,0\n",
       "line 3: time 0.5 does not increase (the pose before has t = 1)"},
      {"t,x,y,z,qw,qx,qy,qz\n0,1,2,abc,1,0,0,0\n1,1,2,3,1,0,0,0\n", "not a finite number"},
      {"t,x,y,z,qw,qx,qy,qz\n0,1,2,3,2,0,0,0\n1,1,2,3,1,0,0,0\n", "line 2"}};
  for (const auto& [text, message] : cases) {
    write_file(dir / "bad.csv", text);
    const ProcessResult run = run_screwik({"trajectory", "--robot", "ur5", "--poses",
                                           (dir / "bad.csv").string(), "--out", dir.string()});
    EXPECT_EQ(run.exit_code, 1) << text;
    EXPECT_NE(run.err.find(message), std::string::npos) << text << " gave: " << run.err;
  }
}

}  // namespace
}  // namespace screwik::test
