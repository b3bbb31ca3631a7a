// Workspaces of one Solver for one Robot, lent to whichever thread solves next: what a caller that
// solves from several threads at once keeps (the Python Solver does), so that each solve has a
// workspace of its own and none is made twice. Thread-safe: take and give back from any thread.
// Once the pool holds as many workspaces as threads ever solved at once, a lease allocates
// nothing. Refers to the solver and robot, which must outlive it.
#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "screwik/robot.hpp"
#include "screwik/solver.hpp"

namespace screwik {

class WorkspacePool {
 public:
  // A workspace taken from the pool, given back when the lease ends (also when the solve that
  // used it threw: a hook's exception leaves the workspace usable, search.hpp).
  class Lease {
   public:
    explicit Lease(WorkspacePool& pool) : pool_(pool), workspace_(pool.take()) {}
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    ~Lease() { pool_.give_back(std::move(workspace_)); }

    Solver::Workspace& operator*() const { return *workspace_; }

   private:
    WorkspacePool& pool_;
    std::unique_ptr<Solver::Workspace> workspace_;
  };

  // Makes the first workspace now, so that a robot a backend of the chain does not take is refused
  // here (InputError) rather than at the first solve.
  WorkspacePool(const Solver& solver, const Robot& robot);
  WorkspacePool(const Solver&&, const Robot&) = delete;
  WorkspacePool(const Solver&, const Robot&&) = delete;

  // How many workspaces the pool holds now (not lent).
  std::size_t idle() const;

 private:
  std::unique_ptr<Solver::Workspace> take();
  void give_back(std::unique_ptr<Solver::Workspace> workspace);

  const Solver& solver_;
  const Robot& robot_;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<Solver::Workspace>> idle_;
};

}  // namespace screwik
