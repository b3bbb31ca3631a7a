#include "comparison_report.hpp"

#include <algorithm>
#include <cstdio>

namespace screwik::cli {
namespace {

using json = nlohmann::ordered_json;

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// Columns on a terminal: UTF-8 continuation bytes take no column.
std::size_t display_width(const std::string& text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

std::string failures_text(const BackendSummary& summary) {
  std::string text;
  for (const auto& [status, count] : summary.failures) {
    text += (text.empty() ? "" : " ") + status + ":" + std::to_string(count);
  }
  return text.empty() ? "none" : text;
}

const BackendSummary* find_peer(const ComparisonReport& report) {
  for (const BackendSummary& summary : report.backends) {
    if (summary.name == report.peer) return &summary;
  }
  return nullptr;
}

std::string ratio_text(double numerator, double denominator) {
  if (denominator <= 0.0) return numerator > 0.0 ? "inf" : "-";
  return format("%.2f\u00d7", numerator / denominator);
}

std::vector<std::string> header_lines(const ComparisonReport& report) {
  const SolverOptions& options = report.options;
  std::vector<std::string> lines;
  std::string targets = std::to_string(report.targets) + " targets ";
  targets += report.targets_source == "random"
                 ? "FK(\u0398) with \u0398 uniform within limits (random seed " +
                       std::to_string(report.random_seed) + ")"
                 : "from " + report.targets_source;
  lines.push_back("screwik compare: " + report.robot + " (" + std::to_string(report.dof) +
                  " joints), " + targets + ", " + report.start + " start" +
                  (report.goal == "pose" ? "" : ", goal " + report.goal));
  char line[256];
  std::snprintf(line, sizeof line,
                "success: Err_R <= %g and Err_P <= %g %s (%s tolerance) and within limits, by "
                "screwik's FK of the returned q",
                report.tolerance.rot, report.tolerance.pos, report.tolerance.unit.c_str(),
                report.tolerance.name.c_str());
  lines.emplace_back(line);
  std::snprintf(line, sizeof line,
                "per target: %s budget, %d iterations per backend run, up to %d restarts, "
                "solution selected by %s; times in \u00b5s include failures",
                options.time_budget_ms ? format("%g ms", *options.time_budget_ms).c_str() : "no",
                options.max_iterations, options.max_restarts, to_string(options.select));
  lines.emplace_back(line);
  lines.push_back("machine: " + report.machine + "; build: " + report.build_type);
  return lines;
}

std::vector<std::vector<std::string>> table_rows(const ComparisonReport& report) {
  const BackendSummary* peer = find_peer(report);
  std::vector<std::string> header = {"backend",     "success",     "mean \u00b5s", "median \u00b5s",
                                     "p95 \u00b5s", "max \u00b5s", "mean iter",    "mean restarts"};
  if (peer) {
    header.push_back("success vs " + peer->name);
    header.push_back("faster than " + peer->name);
  }
  header.emplace_back("failures");
  std::vector<std::vector<std::string>> rows = {header};
  for (const BackendSummary& s : report.backends) {
    std::vector<std::string> row = {s.name,
                                    format("%.2f %%", 100.0 * s.success_rate),
                                    format("%.1f", s.time_us.mean),
                                    format("%.1f", s.time_us.median),
                                    format("%.1f", s.time_us.p95),
                                    format("%.1f", s.time_us.max),
                                    format("%.1f", s.mean_iterations),
                                    format("%.2f", s.mean_restarts)};
    if (peer) {
      row.push_back(ratio_text(s.success_rate, peer->success_rate));
      row.push_back(ratio_text(peer->time_us.mean, s.time_us.mean));
    }
    row.push_back(failures_text(s));
    rows.push_back(std::move(row));
  }
  return rows;
}

json statistics_to_json(const TimeStatistics& t) {
  return {
      {"mean", t.mean}, {"median", t.median}, {"p95", t.p95}, {"p99.9", t.p999}, {"max", t.max}};
}

}  // namespace

void print_table(const ComparisonReport& report, TableStyle style, std::ostream& out) {
  for (const std::string& line : header_lines(report)) {
    out << line << (style == TableStyle::kMarkdown ? "  \n" : "\n");
  }
  out << '\n';
  const std::vector<std::vector<std::string>> rows = table_rows(report);
  std::vector<std::size_t> widths(rows.front().size(), 0);
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c)
      widths[c] = std::max(widths[c], display_width(row[c]));
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::string line = style == TableStyle::kMarkdown ? "|" : "";
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      const std::string& cell = rows[r][c];
      const bool last = c + 1 == rows[r].size();
      // Names and failures read left-aligned, numbers right-aligned; no trailing blanks.
      const bool left = c == 0 || last;
      const std::string pad(
          last && style == TableStyle::kAligned ? 0 : widths[c] - display_width(cell), ' ');
      const std::string padded = left ? cell + pad : pad + cell;
      line += style == TableStyle::kMarkdown ? " " + padded + " |" : (c ? "  " : "") + padded;
    }
    out << line << '\n';
    if (r == 0 && style == TableStyle::kMarkdown) {
      std::string rule = "|";
      for (std::size_t c = 0; c < widths.size(); ++c) {
        const bool left = c == 0 || c + 1 == widths.size();
        rule += left ? " :" + std::string(widths[c] - 1, '-') + " |"
                     : " " + std::string(widths[c] - 1, '-') + ": |";
      }
      out << rule << '\n';
    }
  }
}

void print_csv(const ComparisonReport& report, std::ostream& out) {
  static const char* statuses[] = {"iteration_limit", "time_limit", "local_minimum",
                                   "invalid_input", "rejected_by_fk"};
  out << "robot,backend,targets,successes,success_rate,time_us_mean,time_us_median,time_us_p95,"
         "time_us_max,mean_iterations,mean_restarts";
  for (const char* status : statuses) out << ",failures_" << status;
  out << ",tol_rot,tol_pos,unit\n";
  for (const BackendSummary& s : report.backends) {
    char line[512];
    std::snprintf(line, sizeof line, "%s,%s,%d,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g",
                  report.robot.c_str(), s.name.c_str(), s.targets, s.successes, s.success_rate,
                  s.time_us.mean, s.time_us.median, s.time_us.p95, s.time_us.max, s.mean_iterations,
                  s.mean_restarts);
    out << line;
    for (const char* status : statuses) {
      const auto it = s.failures.find(status);
      out << ',' << (it == s.failures.end() ? 0 : it->second);
    }
    std::snprintf(line, sizeof line, ",%g,%g,%s\n", report.tolerance.rot, report.tolerance.pos,
                  report.tolerance.unit.c_str());
    out << line;
  }
}

json report_to_json(const ComparisonReport& report) {
  const SolverOptions& options = report.options;
  json backends = json::array();
  for (const BackendSummary& s : report.backends) {
    backends.push_back({{"name", s.name},
                        {"success_rate", s.success_rate},
                        {"successes", s.successes},
                        {"time_us", statistics_to_json(s.time_us)},
                        {"cpu_time_us", statistics_to_json(s.cpu_time_us)},
                        {"disturbed_solves", s.disturbed},
                        {"undisturbed_cpu_time_us", statistics_to_json(s.undisturbed_cpu_time_us)},
                        {"mean_iterations", s.mean_iterations},
                        {"mean_restarts", s.mean_restarts},
                        {"mean_distance_to_seed", s.mean_distance_to_seed},
                        {"failures", s.failures}});
  }
  json document = {
      {"robot", report.robot},
      {"targets", report.targets},
      {"targets_source", report.targets_source},
      {"random_seed", report.random_seed},
      {"start", report.start},
      {"goal", report.goal},
      {"tolerance",
       {{"name", report.tolerance.name},
        {"rot", report.tolerance.rot},
        {"pos", report.tolerance.pos},
        {"unit", report.tolerance.unit}}},
      {"time_budget_ms", options.time_budget_ms ? json(*options.time_budget_ms) : json(nullptr)},
      {"max_iterations", options.max_iterations},
      {"max_restarts", options.max_restarts},
      {"select", to_string(options.select)},
      {"peer", report.peer.empty() ? json(nullptr) : json(report.peer)},
      {"machine", report.machine},
      {"build_type", report.build_type},
      {"backends", backends}};
  return document;
}

}  // namespace screwik::cli
