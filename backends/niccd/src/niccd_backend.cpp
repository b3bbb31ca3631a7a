#include "native_backends.hpp"
#include "newton_step.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::niccd {

std::string NiccdBackend::description() const {
  return "Newton + improved CCD (paper Algorithm 2) with the lambda-rescaling escape from "
         "local minima";
}

// One pass of Algorithm 2, lines 3–34. Line 18's test on f is the eq-77 test of the outer loop;
// here, when that test fails, lines 19–34 decide the next step.
StepKind NiccdBackend::iterate(const Objective& objective, const NativeParameters& parameters,
                               NativeWorkspace& ws, IterationState& state) const {
  const Robot& robot = objective.robot();
  Workspace& kin = ws.kinematics;

  forward_kinematics(robot, ws.q, kin);
  const double f = objective.value(kin);
  objective.gradient(kin, ws.gradient);
  objective.hessian(kin, ws.hessian);
  const NewtonMode mode = parameters.iccd.newton;
  newton_step(robot, ws.q, 0, ws.hessian, ws.gradient, mode, ws.newton_solvers, ws.newton);
  const double f_newton =
      take_newton_step(objective, ws.q, f, ws.newton, 0, mode, ws.q_newton, kin);

  StepKind step = StepKind::kNewton;
  bool compared = false;  // flag₂ == 2
  const DofVector* next = &ws.q_newton;
  if (!(ws.newton.positive_definite && state.newton_allowed)) {
    // Lines 8–16: the better of Newton and one ICCD pass.
    compared = true;
    ws.q_iccd = ws.q;
    iccd_pass(objective, parameters.iccd, ws.q_iccd, ws);
    if (objective.value(ws.q_iccd, kin) < f_newton) {
      next = &ws.q_iccd;
      step = StepKind::kIccd;
    }
  }

  forward_kinematics(robot, *next, kin);
  const PoseError error = objective.pose_error(kin);
  if (!state.monitor->converged(error)) {
    if (configuration_distance(robot, *next, ws.q) <= parameters.epsilon_2) {
      if (!compared) {
        // Lines 20–21: Newton stalled; compare it with ICCD next time. (t is not reset here: see
        // below.)
        state.newton_allowed = false;
      } else {
        // Lines 23–30: stuck with both; one ICCD pass with λ scaled by t to leave the basin.
        // Two changes to the printed rule, both measured on Simulation III (UR5, 500 random
        // targets and seeds): the error that is still large gets the weight (t grows when
        // RErr < λ·PErr; the printed rule shrinks it, and compares RErr with the unweighted
        // PErr, which depends on the length unit), by a factor of 1000 rather than 2, and t
        // carries over from one escape to the next instead of returning to 1 when Newton
        // stalls. Printed rule: 89.8 % success; this one: 95.4 %.
        const double rotation = objective.rotation_error_sq(kin);
        const double position = objective.lambda() * objective.position_error_sq(kin);
        state.t = rotation < position ? state.t * parameters.rescale_factor
                                      : state.t / parameters.rescale_factor;
        ws.q_iccd = *next;
        iccd_pass(objective.with_lambda(state.t * objective.lambda()), parameters.iccd, ws.q_iccd,
                  ws);
        next = &ws.q_iccd;
        step = StepKind::kRescaledIccd;
      }
    } else {
      state.newton_allowed = true;  // line 33
    }
  }
  ws.q = *next;
  return step;
}

}  // namespace screwik::niccd
