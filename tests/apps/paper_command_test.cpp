// `screwik paper`: a small run writes every simulation's CSV, a report with our Simulation III
// rates beside the paper's, and (with matplotlib) the figures.
#include <gtest/gtest.h>

#include <cstdlib>

#include "screwik/backends.hpp"
#include "screwik/registry.hpp"
#include "screwik_process.hpp"

namespace screwik::test {
namespace {

TEST(PaperCommand, SmallRunWritesTheDataTheReportAndTheFigures) {
  register_builtin_backends();
  for (const char* name : {"nr", "ccd", "iccd", "niccd"}) {
    if (!BackendRegistry::global().contains(name)) GTEST_SKIP() << "backend " << name << " missing";
  }
  const bool matplotlib =
      std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0;
  const std::filesystem::path dir = test_directory();
  std::vector<std::string> arguments = {"paper", "--out", dir.string(), "--targets-per-robot",
                                        "10"};
  if (!matplotlib) arguments.push_back("--no-plots");
  const ProcessResult run = run_screwik(arguments);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // The protocol it ran with, set by the command and not by the library's defaults.
  EXPECT_NE(run.out.find("protocol: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("III 100 iterations, no restarts"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("IV warm starts, 100 iterations and 0 restarts"), std::string::npos)
      << run.out;

  for (const char* csv : {"sim1_traces.csv", "sim2_traces.csv", "sim3_success.csv",
                          "sim4_trajectory.csv", "sim5_traces.csv"}) {
    ASSERT_TRUE(std::filesystem::exists(dir / csv)) << csv;
    EXPECT_GT(lines_of(read_file(dir / csv)).size(), 2u) << csv;
  }
  // Simulation II runs 150 iterations per solve: seed + 150 trace rows, 2 robots x 2 backends.
  EXPECT_EQ(lines_of(read_file(dir / "sim2_traces.csv")).size(), 1u + 4u * 151u);
  // Simulation III: 5 robots, every registered backend, 10 targets each.
  const std::vector<std::string> success = lines_of(read_file(dir / "sim3_success.csv"));
  EXPECT_EQ(success.size(), 1u + 5u * BackendRegistry::global().list().size());
  EXPECT_NE(read_file(dir / "sim3_success.csv").find("ur5,niccd,10,"), std::string::npos);

  const std::string report = read_file(dir / "report.md");
  for (const char* text : {"Simulation I", "Simulation II", "Simulation III", "Simulation IV",
                           "Simulation V", "| ur5 | ≈ 94.5 |", "| wam7r | ≈ 93.1 |", "5.7 ms",
                           "5.8159 mm", "at most 100 iterations, 0 restarts, no time budget"}) {
    EXPECT_NE(report.find(text), std::string::npos) << text << "\n" << report;
  }
  if (matplotlib) {
    for (const char* figure :
         {"sim1_iterations", "sim1_time", "sim2_iterations", "sim3_success", "sim4_path",
          "sim4_joints", "sim5_iterations", "sim5_time", "sim5_steps"}) {
      for (const char* extension : {".svg", ".png"}) {
        EXPECT_TRUE(std::filesystem::exists(dir / (std::string(figure) + extension)))
            << figure << extension;
      }
    }
  }
}

}  // namespace
}  // namespace screwik::test
