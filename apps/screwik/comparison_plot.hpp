// `screwik compare --plot out.svg|out.png`: success rate and solve-time distribution per backend,
// drawn by matplotlib (apps/plots/plot_compare.py, run with /usr/bin/python3, whose Debian
// packages include python3-matplotlib).
#pragma once

#include <string>
#include <vector>

#include "comparison.hpp"
#include "comparison_report.hpp"
#include "screwik/comparison.hpp"

namespace screwik::cli {

// Throws InputError when the script cannot be found or fails (with its exit status).
void plot_comparison(const ComparisonReport& report, const std::vector<BackendRun>& runs,
                     const std::string& output_path);

}  // namespace screwik::cli
