// The outputs of `screwik compare`: an aligned table, a Markdown table, CSV, or JSON of the schema
//   {"robot": "ur5", "targets": 1000, "random_seed": 1, "start": "random",
//    "tolerance": {"rot": 1e-5, "pos": 0.01, "unit": "mm"},
//    "backends": [{"name": "niccd", "success_rate": 0.999, "time_us": {"mean": 0, "median": 0,
//      "p95": 0, "max": 0}, "mean_iterations": 0, "mean_restarts": 0,
//      "failures": {"iteration_limit": 1}}]}
// plus fields that say how the run was made (budget, limits, machine, build type, peer).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "comparison.hpp"
#include "screwik/comparison.hpp"
#include "screwik/solver.hpp"

namespace screwik::cli {

struct ComparisonReport {
  std::string robot;
  int dof = 0;
  std::string targets_source;  // "random" or the targets file
  int targets = 0;
  std::uint64_t random_seed = 0;
  std::string start;          // "nominal" or "random"
  std::string goal = "pose";  // the goal kind of random targets (goal.hpp); "file": the file's
  ComparisonTolerance tolerance;
  SolverOptions options;
  std::string peer;  // the backend the ratios are taken against; empty when none ran
  std::string machine;
  std::string build_type;
  std::vector<BackendSummary> backends;
};

enum class TableStyle { kAligned, kMarkdown };

void print_table(const ComparisonReport& report, TableStyle style, std::ostream& out);
void print_csv(const ComparisonReport& report, std::ostream& out);
nlohmann::ordered_json report_to_json(const ComparisonReport& report);

}  // namespace screwik::cli
