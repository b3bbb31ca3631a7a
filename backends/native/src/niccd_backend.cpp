#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "native_backends.hpp"
#include "newton_step.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::native {

namespace {

// Turns ws.q_iccd's revolute joint of rank `rank` (modulo their number) in decreasing
// |∂f/∂θᵢ| of `objective` by π, then projects it into the limits.
void half_turn(const Robot& robot, const Objective& objective, int rank, NativeWorkspace& ws) {
  forward_kinematics(robot, ws.q_iccd, ws.kinematics);
  objective.gradient(ws.kinematics, ws.gradient);
  std::array<int, kMaxNativeDof> joints;
  int revolute = 0;
  for (int i = 0; i < robot.dof(); ++i) {
    if (!robot.joint(i).is_prismatic()) joints[revolute++] = i;
  }
  if (revolute == 0) return;
  const auto end = joints.begin() + revolute;
  const auto chosen = joints.begin() + rank % revolute;
  std::nth_element(joints.begin(), chosen, end, [&](int a, int b) {
    return std::abs(ws.gradient[a]) > std::abs(ws.gradient[b]);
  });
  ws.q_iccd[*chosen] += std::numbers::pi;
  normalize(robot, ws.q_iccd);
}

}  // namespace

// One pass of Algorithm 2, lines 3–34. Line 18's test on f is the eq-77 test of the outer loop;
// here, when that test fails, lines 19–34 decide the next step.
StepKind NiccdBackend::iterate(const Objective& objective, const NiccdOptions& parameters,
                               NativeWorkspace& ws, IterationState& state) const {
  const Robot& robot = objective.robot();
  Workspace& kin = ws.kinematics;

  forward_kinematics(robot, ws.q, kin);
  const double f = objective.value(kin);
  objective.gradient(kin, ws.gradient);
  objective.hessian(kin, ws.hessian);
  const NewtonMode mode = parameters.newton;
  newton_step(robot, ws.q, 0, ws.hessian, ws.gradient, mode, ws.newton_solvers, ws.newton);
  const double f_newton =
      take_newton_step(objective, ws.q, f, ws.newton, 0, mode, ws.q_newton, kin);

  StepKind step = steps::kNewton;
  bool compared = false;  // flag₂ == 2
  const DofVector* next = &ws.q_newton;
  if (!(ws.newton.positive_definite && state.newton_allowed)) {
    // Lines 8–16: the better of Newton and one ICCD pass.
    compared = true;
    ws.q_iccd = ws.q;
    iccd_pass(objective, parameters, ws.q_iccd, ws, state.monitor->deadline());
    if (objective.value(ws.q_iccd, kin) < f_newton) {
      next = &ws.q_iccd;
      step = steps::kIccd;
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
        // The error that is still large gets the weight: t grows by rescale_factor when
        // RErr < λ·PErr (a test that does not depend on the length unit) and shrinks otherwise,
        // and t carries over from one escape to the next. The printed rule differs on each
        // count and succeeds less often (docs/native-solvers.md).
        const double rotation = objective.rotation_error_sq(kin);
        const double position = objective.lambda() * objective.position_error_sq(kin);
        state.t = rotation < position ? state.t * parameters.rescale_factor
                                      : state.t / parameters.rescale_factor;
        const Objective rescaled = objective.with_lambda(state.t * objective.lambda());
        ws.q_iccd = *next;
        iccd_pass(rescaled, parameters, ws.q_iccd, ws, state.monitor->deadline());
        // Once t has grown so far that the pass minimises one error alone, a larger t lands on
        // the same point and Newton returns to the same minimum, until the iteration limit. So
        // when the pass lands where the previous one did (f within a relative 1e-6), turn one
        // revolute joint by π instead (not in the paper; docs/native-solvers.md), taking in turn
        // the joints with the largest |∂f_t/∂θᵢ|: where rotation and position pull hardest
        // against each other (at a stationary point of f, ∇f_t = (t − 1)λ∇PErr).
        const double f_escape = objective.value(ws.q_iccd, kin);
        step = steps::kRescaledIccd;
        if (std::abs(f_escape - state.f_last_escape) <= 1e-6 * f_escape) {
          ws.q_iccd = *next;
          half_turn(robot, rescaled, state.half_turns++, ws);
          state.f_last_escape = std::numeric_limits<double>::quiet_NaN();
          step = steps::kHalfTurn;
        } else {
          state.f_last_escape = f_escape;
        }
        next = &ws.q_iccd;
      }
    } else {
      state.newton_allowed = true;  // line 33
    }
  }
  ws.q = *next;
  return step;
}

}  // namespace screwik::native
