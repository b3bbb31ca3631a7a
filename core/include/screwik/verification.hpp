// Whether a configuration reaches a target, decided by screwik's own forward kinematics and the
// joint limits, never by a solver's claim. Backend::solve, the comparison runner and the apps all
// judge a returned Θ by this one definition.
#pragma once

#include <Eigen/Core>

#include "screwik/goal.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/robot.hpp"
#include "screwik/workspace.hpp"

namespace screwik {

// Bounds on the eq-77 errors, or a goal's own measures (Goal::error): Err_R ≤ rot and
// Err_P ≤ pos (model length units).
struct PoseTolerance {
  double rot = 0.0;
  double pos = 0.0;
};

struct Verification {
  PoseError error;                // of FK(q) against the target; NaN when q has not dof() entries
  bool within_limits = false;     // q has dof() finite entries within the limits
  bool within_tolerance = false;  // both errors within the tolerance (never with a NaN)
  bool reached() const { return within_limits && within_tolerance; }
};

// FK(q) against `target` within `tolerance` and the limits. Writes only into `ws` (made for
// `robot`), so it allocates nothing: Backend::solve calls it on its hot path; ws.pose is FK(q)
// afterwards whenever q has dof() entries.
Verification verify(const Robot& robot, const Eigen::Matrix4d& target, const Eigen::VectorXd& q,
                    const PoseTolerance& tolerance, Workspace& ws);
// Convenience form with its own workspace.
Verification verify(const Robot& robot, const Eigen::Matrix4d& target, const Eigen::VectorXd& q,
                    const PoseTolerance& tolerance);
// The same against any goal, by the goal's own measures (a pose goal: the forms above).
Verification verify(const Robot& robot, const Goal& goal, const Eigen::VectorXd& q,
                    const PoseTolerance& tolerance, Workspace& ws);
Verification verify(const Robot& robot, const Goal& goal, const Eigen::VectorXd& q,
                    const PoseTolerance& tolerance);

}  // namespace screwik
