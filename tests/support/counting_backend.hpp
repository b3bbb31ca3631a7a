// A backend for tests of budgets, and of what reaches a backend: each run holds the thread for at
// least `run_us` of wall-clock time (so a time budget bounds the number of runs it allows from
// above, however loaded the machine), leaves `answer` (empty: the seed) as its q and claims
// `claim`, which Backend::solve then verifies by screwik's FK like any backend's claim. It counts
// its runs and records the objective each one saw (its address and λ). Single-threaded tests only.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "screwik/backend.hpp"
#include "screwik/objective.hpp"

namespace screwik::test {

class CountingBackend final : public Backend {
 public:
  CountingBackend(std::string name, double run_us, SolveStatus claim,
                  Eigen::VectorXd answer = Eigen::VectorXd())
      : Backend(BackendInfo{std::move(name), "counts its runs"}),
        run_us_(run_us),
        claim_(claim),
        answer_(std::move(answer)) {}

  mutable int runs = 0;
  mutable std::vector<const Objective*> objectives;
  mutable std::vector<double> lambdas;

 protected:
  std::unique_ptr<BackendWorkspace> create_workspace(const Robot& robot) const override {
    return std::make_unique<BackendWorkspace>(robot);
  }

  RunEnd run(const Objective& objective, const Eigen::VectorXd& seed, const RunOptions&,
             BackendWorkspace&, SolveMonitor&, Eigen::VectorXd& q) const override {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point until =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double, std::micro>(run_us_));
    while (Clock::now() < until) {
    }
    ++runs;
    objectives.push_back(&objective);
    lambdas.push_back(objective.lambda());
    q = answer_.size() != 0 ? answer_ : seed;
    return {claim_, 1, ""};
  }

 private:
  double run_us_;
  SolveStatus claim_;
  Eigen::VectorXd answer_;
};

}  // namespace screwik::test
