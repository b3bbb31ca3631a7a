// A backend for tests of what runs solvers (trajectories, comparisons): it knows the answers. A
// run returns, plus a fixed offset, the known configuration whose FK is nearest the target, and
// claims convergence, which Backend::solve then checks by screwik's FK like any backend's claim.
// It logs the seed of every run, so a test can see where each solve started.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "screwik/backend.hpp"
#include "screwik/objective.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::test {

class OracleBackend final : public Backend {
 public:
  OracleBackend(std::string name, std::vector<Eigen::VectorXd> answers, double offset = 0.0)
      : Backend(BackendInfo{std::move(name), "returns the known answer nearest the target"}),
        answers_(std::move(answers)),
        offset_(offset) {}

  // The seed of every run, in order (tests are single-threaded).
  mutable std::vector<Eigen::VectorXd> seeds;

 protected:
  std::unique_ptr<BackendWorkspace> create_workspace(const Robot& robot) const override {
    return std::make_unique<BackendWorkspace>(robot);
  }

  RunEnd run(const Objective& objective, const Eigen::VectorXd& seed, const RunOptions&,
             BackendWorkspace& workspace, SolveMonitor&, Eigen::VectorXd& q) const override {
    seeds.push_back(seed);
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::VectorXd& answer : answers_) {
      forward_kinematics(objective.robot(), answer, workspace.kinematics);
      const PoseError error = objective.pose_error(workspace.kinematics);
      const double distance = error.rotation + error.position;
      if (distance < best) {
        best = distance;
        q = answer;
      }
    }
    q[0] += offset_;
    return {SolveStatus::kConverged, 1, ""};
  }

 private:
  std::vector<Eigen::VectorXd> answers_;
  double offset_;
};

}  // namespace screwik::test
