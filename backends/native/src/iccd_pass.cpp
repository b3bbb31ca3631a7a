#include "iccd_pass.hpp"

#include <limits>

#include "coordinate_descent.hpp"
#include "newton_step.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::native {
// Err_g and flag_ca2 start afresh for every group (the printed Algorithm 1 sets them once in
// line 1, which would skip every group after the first one).
int iccd_update_group(const Objective& objective, const NiccdOptions& parameters,
                      const JointGroup& group, Eigen::Ref<Eigen::VectorXd> q, NativeWorkspace& ws,
                      const Deadline& deadline) {
  const Robot& robot = objective.robot();
  const int first = group.first;
  const int size = group.size;
  Workspace& kin = ws.kinematics;
  bool flag_ca1 = true;   // true: a Newton step alone may be taken
  bool compared = false;  // flag_ca2 == 2: the last step compared Newton with the sweep
  double err_g = std::numeric_limits<double>::infinity();

  int inner = 0;
  for (; inner < parameters.max_inner && (err_g > parameters.epsilon_ca || !compared) &&
         (inner == 0 || !deadline.passed());
       ++inner) {
    forward_kinematics(robot, q, kin);
    const double f = objective.value(kin);
    auto g = ws.gradient.head(size);
    auto H = ws.hessian.topLeftCorner(size, size);
    objective.gradient(kin, g, first);
    objective.hessian(kin, H, first);
    newton_step(robot, q, first, H, g, parameters.newton, ws.newton_solvers, ws.group_candidates);
    const double f_newton = take_newton_step(objective, q, f, ws.group_candidates, first,
                                             parameters.newton, ws.group_newton, kin);

    // Lines 15–17, taken only when the step does not raise f; else lines 19–32.
    compared = !(ws.group_candidates.positive_definite && flag_ca1 && f_newton <= f);
    const DofVector* chosen = &ws.group_newton;
    if (compared) {
      ws.group_sweep = q;
      coordinate_sweep(objective, ws.group_sweep, first, size, kin, ws.suffix);
      if (objective.value(ws.group_sweep, kin) < f_newton) chosen = &ws.group_sweep;
    }
    err_g =
        configuration_distance(robot, chosen->segment(first, size), q.segment(first, size), first);
    if (err_g <= parameters.epsilon_ca) {
      if (!compared) flag_ca1 = false;  // lines 35–38: confirm with a comparison step
    } else {
      flag_ca1 = true;
    }
    q.segment(first, size) = chosen->segment(first, size);
  }
  return inner;
}

int iccd_pass(const Objective& objective, const NiccdOptions& parameters,
              Eigen::Ref<Eigen::VectorXd> q, NativeWorkspace& ws, const Deadline& deadline) {
  int steps = 0;
  for (const JointGroup& group : ws.groups) {
    if (steps > 0 && deadline.passed()) break;
    if (group.size == 1) {
      coordinate_sweep(objective, q, group.first, 1, ws.kinematics, ws.suffix);  // eq. 55 or eq. 54
      ++steps;
    } else {
      steps += iccd_update_group(objective, parameters, group, q, ws, deadline);
    }
  }
  return steps;
}

}  // namespace screwik::native
