#include "screwik/workspace_pool.hpp"

#include <utility>

namespace screwik {

WorkspacePool::WorkspacePool(const Solver& solver, const Robot& robot)
    : solver_(solver), robot_(robot) {
  idle_.push_back(solver_.make_workspace(robot_));
}

std::size_t WorkspacePool::idle() const {
  const std::lock_guard lock(mutex_);
  return idle_.size();
}

std::unique_ptr<Solver::Workspace> WorkspacePool::take() {
  {
    const std::lock_guard lock(mutex_);
    if (!idle_.empty()) {
      std::unique_ptr<Solver::Workspace> workspace = std::move(idle_.back());
      idle_.pop_back();
      return workspace;
    }
  }
  return solver_.make_workspace(robot_);  // outside the lock: making one is slow
}

void WorkspacePool::give_back(std::unique_ptr<Solver::Workspace> workspace) {
  const std::lock_guard lock(mutex_);
  idle_.push_back(std::move(workspace));  // within the capacity of earlier leases: no allocation
}

}  // namespace screwik
