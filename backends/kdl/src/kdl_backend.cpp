#include <algorithm>
#include <chrono>
#include <cmath>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string_view>

#include "kdl_chain.hpp"
#include "screwik/backend_support.hpp"
#include "screwik/backends/kdl.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/lie_group.hpp"
#include "screwik/option_check.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::kdl_backend {
namespace {

enum class Method { kNrJl, kLma };

// KDL LMA's default task-space weight on the rotation (position weight 1).
constexpr double kLmaRotationWeight = 0.01;

// LMA's task-space weights L (translation in metres, then rotation; its cost is Σ L_k² Δx_k² over
// the base-frame twist error Δx): the default for the pose, the unconstrained half 0 for a position
// or an orientation goal, and for a weighted goal √(w_k s_k) of objective.hpp, the position rows
// per metre (`metres_per_unit` k), so that LMA minimises the objective's f. An axis goal has none:
// its free spin is about a tool axis, not one of LMA's axes.
Vector6d lma_weights(const Goal& goal, double lambda, double metres_per_unit) {
  Vector6d weights;
  if (goal.kind() == GoalKind::kPosition) {
    weights << 1, 1, 1, 0, 0, 0;
  } else if (goal.kind() == GoalKind::kOrientation) {
    weights << 0, 0, 0, 1, 1, 1;
  } else if (goal.kind() == GoalKind::kWeighted) {
    const double position = std::sqrt(lambda) / metres_per_unit;
    weights << position, position, position, 1, 1, 1;
    weights = weights.cwiseProduct(goal.weights().cwiseSqrt());
  } else {
    weights << 1, 1, 1, kLmaRotationWeight, kLmaRotationWeight, kLmaRotationWeight;
  }
  return weights;
}

// A weighted goal in the tool frame is solved on the chain seen from the goal's frame: with the
// base turned by R_eᵀ, LMA's base-frame error is (R_eᵀ(P − P_e), −log(R_eᵀR)), the tool-frame
// error of log_pose_error up to its sign.
bool solves_in_goal_frame(const Goal& goal) {
  return goal.kind() == GoalKind::kWeighted && goal.error_frame() == ErrorFrame::kTool;
}

// What a slice solves for: LMA's weights and whether it runs on the goal-frame chain.
struct LmaTask {
  Vector6d weights = Vector6d::Zero();
  bool goal_frame = false;
  KDL::Rotation base_turn = KDL::Rotation::Identity();  // R_eᵀ, on the goal-frame chain
};

// The trace's step kind of an NR_JL slice (the label of the native nr's pseudoinverse step).
constexpr StepKind kPseudoinverseStep{"jacobian_pinv"};

// NR_JL does not say how many iterations it ran; it runs one forward kinematics per iteration,
// so counting those does.
class CountingFkSolver final : public KDL::ChainFkSolverPos_recursive {
 public:
  using KDL::ChainFkSolverPos_recursive::ChainFkSolverPos_recursive;
  using KDL::ChainFkSolverPos_recursive::JntToCart;
  int JntToCart(const KDL::JntArray& q_in, KDL::Frame& p_out, int segment = -1) override {
    ++calls;
    return KDL::ChainFkSolverPos_recursive::JntToCart(q_in, p_out, segment);
  }
  int calls = 0;
};

// KDL fixes maxiter and eps (and LMA its weights and chain) at construction. A solve uses at most
// three (full slices, one-iteration slices near the deadline and a last, shorter one), so the last
// three solvers built are kept.
template <class Solver>
class SolverCache {
 public:
  template <class Make>
  Solver& get(unsigned max_iterations, double eps, Make make) {
    return get(max_iterations, eps, LmaTask{}, make);
  }
  // The same for solvers that also depend on LMA's task.
  template <class Make>
  Solver& get(unsigned max_iterations, double eps, const LmaTask& task, Make make) {
    for (Slot& slot : slots_) {
      if (slot.solver && slot.max_iterations == max_iterations && slot.eps == eps &&
          slot.weights == task.weights && slot.goal_frame == task.goal_frame) {
        return *slot.solver;
      }
    }
    Slot& slot = slots_[next_];
    next_ = (next_ + 1) % kSlots;
    slot.solver = make(max_iterations, eps);
    slot.max_iterations = max_iterations;
    slot.eps = eps;
    slot.weights = task.weights;
    slot.goal_frame = task.goal_frame;
    return *slot.solver;
  }

 private:
  struct Slot {
    std::unique_ptr<Solver> solver;
    unsigned max_iterations = 0;
    double eps = 0.0;
    Vector6d weights = Vector6d::Zero();
    bool goal_frame = false;
  };
  static constexpr int kSlots = 3;
  Slot slots_[kSlots];
  int next_ = 0;
};

struct SliceOutcome {
  int code = 0;        // KDL's error code
  int iterations = 0;  // iterations the slice ran
};

class KdlWorkspace : public BackendWorkspace {
 public:
  explicit KdlWorkspace(const Robot& robot)
      : BackendWorkspace(robot),
        length_factor(metres_per_model_unit(robot)),
        chain(to_kdl_chain(robot, length_factor)),
        q_in(robot.dof()),
        q_out(robot.dof()) {}

  // Runs at most `max_iterations` iterations from q_in towards `target`, leaving the last iterate
  // in q_out.
  virtual SliceOutcome run_slice(const KDL::Frame& target, const LmaTask& task,
                                 unsigned max_iterations, double eps) = 0;
  virtual const char* describe(int code) const = 0;

  // The iterations of the next slice: `longest`, unless what is left of the budget may not hold
  // that many, then one (also before any slice has been timed), so that a run overruns its
  // budget by at most one iteration.
  int slice_length(int longest, std::optional<double> remaining_seconds) const {
    if (!remaining_seconds) return longest;
    if (seconds_per_iteration == 0.0) return 1;
    return *remaining_seconds >= longest * seconds_per_iteration ? longest : 1;
  }
  // Learns the time of one iteration from a slice; it falls slowly and rises at once, so that
  // slice_length errs towards short slices.
  void time_slice(double seconds, int iterations) {
    if (iterations <= 0) return;
    seconds_per_iteration = std::max(seconds / iterations, 0.75 * seconds_per_iteration);
  }

  const double length_factor;  // metres per model unit
  const KDL::Chain chain;      // the KDL solvers hold references to it
  KDL::JntArray q_in, q_out;
  double seconds_per_iteration = 0.0;  // 0: no slice timed yet
};

class NrJlWorkspace final : public KdlWorkspace {
 public:
  explicit NrJlWorkspace(const Robot& robot)
      : KdlWorkspace(robot), fk(chain), velocity(chain), lower(robot.dof()), upper(robot.dof()) {
    constexpr double kNone = std::numeric_limits<double>::max();
    for (int i = 0; i < robot.dof(); ++i) {
      const Joint& joint = robot.joint(i);
      const double k = joint.is_prismatic() ? length_factor : 1.0;
      lower(i) = joint.has_limits ? k * joint.lower : -kNone;
      upper(i) = joint.has_limits ? k * joint.upper : kNone;
    }
  }

  SliceOutcome run_slice(const KDL::Frame& target, const LmaTask&, unsigned max_iterations,
                         double eps) override {
    KDL::ChainIkSolverPos_NR_JL& solver =
        solvers.get(max_iterations, eps, [this](unsigned iterations, double e) {
          return std::make_unique<KDL::ChainIkSolverPos_NR_JL>(chain, lower, upper, fk, velocity,
                                                               iterations, e);
        });
    fk.calls = 0;
    const int code = solver.CartToJnt(q_in, target, q_out);
    // The call that found KDL's eps met made no step.
    return {code, fk.calls - (code == KDL::SolverI::E_NOERROR ? 1 : 0)};
  }

  const char* describe(int code) const override {
    return code == KDL::ChainIkSolverPos_NR_JL::E_IKSOLVERVEL_FAILED
               ? "the pseudoinverse velocity solver failed"
               : "NR_JL failed";
  }

  CountingFkSolver fk;
  KDL::ChainIkSolverVel_pinv velocity;
  KDL::JntArray lower, upper;
  SolverCache<KDL::ChainIkSolverPos_NR_JL> solvers;
};

class LmaWorkspace final : public KdlWorkspace {
 public:
  explicit LmaWorkspace(const Robot& robot) : KdlWorkspace(robot) {
    goal_frame_chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None)));
    goal_frame_chain.addChain(chain);
  }

  SliceOutcome run_slice(const KDL::Frame& target, const LmaTask& task, unsigned max_iterations,
                         double eps) override {
    if (task.goal_frame) {
      goal_frame_chain.segments[0] =
          KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(task.base_turn));
    }
    const KDL::Chain& solved = task.goal_frame ? goal_frame_chain : chain;
    KDL::ChainIkSolverPos_LMA& solver =
        solvers.get(max_iterations, eps, task, [&](unsigned iterations, double e) {
          return std::make_unique<KDL::ChainIkSolverPos_LMA>(solved, task.weights, e,
                                                             static_cast<int>(iterations));
        });
    const int code = solver.CartToJnt(q_in, target, q_out);
    // lastNrOfIter is the index of the iteration that met eps; 0 also when the seed did.
    const bool stepped = code == KDL::SolverI::E_NOERROR && q_out.data != q_in.data;
    return {code, solver.lastNrOfIter + (stepped ? 1 : 0)};
  }

  const char* describe(int code) const override {
    if (code == KDL::ChainIkSolverPos_LMA::E_GRADIENT_JOINTS_TOO_SMALL) {
      return "LMA stopped: the gradient is too small";
    }
    if (code == KDL::ChainIkSolverPos_LMA::E_INCREMENT_JOINTS_TOO_SMALL) {
      return "LMA stopped: the joint increments are too small";
    }
    return "LMA failed";
  }

  // A fixed first segment turning the base by R_eᵀ, then the chain (solves_in_goal_frame).
  KDL::Chain goal_frame_chain;
  SolverCache<KDL::ChainIkSolverPos_LMA> solvers;
};

// Moves revolute joints by whole turns, which does not change the pose: continuous joints to
// (−π, π], limited joints outside their limits into them where a turn lands inside.
void turn_into_limits(const Robot& robot, Eigen::VectorXd& q) {
  constexpr double kTurn = 2.0 * std::numbers::pi;
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joint(i);
    if (!joint.is_revolute()) continue;
    if (joint.is_continuous()) {
      q[i] = wrap_angle(q[i]);
    } else if (q[i] < joint.lower || q[i] > joint.upper) {
      const double turned = q[i] + kTurn * std::ceil((joint.lower - q[i]) / kTurn);
      if (turned <= joint.upper) q[i] = turned;
    }
  }
}

class KdlBackend final : public Backend {
 public:
  KdlBackend(const BackendInfo& info, const BackendOptions& options, Method method)
      : Backend(info),
        parameters_(resolve_options<KdlOptions>(info, options, "KdlOptions",
                                                [](SettingsReader& s, KdlOptions& o) {
                                                  s.integer("slice_iterations", o.slice_iterations);
                                                })),
        method_(method) {
    require_valid_options(name(), parameters_.problem());
  }

  std::string goal_problem(GoalKind kind) const override {
    const bool takes = method_ == Method::kNrJl
                           ? kind == GoalKind::kPose
                           : kind != GoalKind::kAxis && kind != GoalKind::kBounded;
    if (takes) return {};
    return "backend '" + name() + "' cannot solve the '" + to_string(kind) + "' goal: " +
           (method_ == Method::kNrJl
                ? "it solves only the pose goal (kdl-lma takes position, orientation and weighted "
                  "goals)"
                : "it solves the pose, position, orientation and weighted goals (its task-space "
                  "weights cannot free a spin about a tool axis nor hold a bound)");
  }

 protected:
  std::unique_ptr<BackendWorkspace> create_workspace(const Robot& robot) const override {
    if (method_ == Method::kNrJl) return std::make_unique<NrJlWorkspace>(robot);
    return std::make_unique<LmaWorkspace>(robot);
  }

  RunEnd run(const Objective& objective, const Eigen::VectorXd& seed, const RunOptions& options,
             BackendWorkspace& workspace, SolveMonitor& monitor, Eigen::VectorXd& q) const override;

 private:
  // KDL's eps (in metres and radians) that implies the goal's tolerances. NR_JL stops when every
  // component of its twist error is below eps; LMA when the norm of its weighted error is, which
  // bounds each component by eps / L_k: eps = min L_k tol_k over the weighted components.
  double kdl_eps(const Vector6d& lma_weights, double tol_rot, double tol_pos_m) const {
    if (method_ == Method::kNrJl) {
      return std::min(tol_pos_m / std::sqrt(3.0), tol_rot / std::sqrt(6.0));
    }
    double eps = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 6; ++k) {
      const double tolerance = k < 3 ? tol_pos_m : rotation_angle(tol_rot);
      if (lma_weights[k] > 0.0) eps = std::min(eps, lma_weights[k] * tolerance);
    }
    return eps;
  }

  KdlOptions parameters_;
  Method method_;
};

RunEnd KdlBackend::run(const Objective& objective, const Eigen::VectorXd& seed,
                       const RunOptions& options, BackendWorkspace& workspace,
                       SolveMonitor& monitor, Eigen::VectorXd& q) const {
  auto& ws = static_cast<KdlWorkspace&>(workspace);
  const Robot& robot = objective.robot();
  const double k = ws.length_factor;
  const Goal& goal = objective.goal();
  LmaTask task;
  KDL::Frame target = to_kdl_frame(objective.target(), k);
  if (method_ == Method::kLma) {
    task.weights = lma_weights(goal, objective.lambda(), k);
    task.goal_frame = solves_in_goal_frame(goal);
    if (task.goal_frame) {
      task.base_turn = target.M.Inverse();
      target = KDL::Frame(task.base_turn) * target;
    }
  }
  const double eps = kdl_eps(task.weights, monitor.tol_rot(), monitor.tol_pos() * k);
  const StepKind step = method_ == Method::kNrJl ? kPseudoinverseStep : steps::kOther;
  q = seed;
  normalize(robot, q);

  PoseError error = objective.pose_error(q, ws.kinematics);
  monitor.record(0, objective.value(ws.kinematics), error, steps::kNone);
  int iterations = 0;
  SolveStatus status = SolveStatus::kLocalMinimum;
  std::string_view message;
  const int longest_slice = options.stop.stop_possible()
                                ? std::min(parameters_.slice_iterations, kStoppableSliceIterations)
                                : parameters_.slice_iterations;
  while (true) {
    if (monitor.converged(error)) {
      status = SolveStatus::kConverged;
      break;
    }
    if (monitor.stop_requested()) {
      status = SolveStatus::kStopped;
      break;
    }
    if (monitor.out_of_time()) {
      status = SolveStatus::kTimeLimit;
      break;
    }
    if (iterations >= options.max_iterations) {
      status = SolveStatus::kIterationLimit;
      break;
    }
    const int slice = std::min(ws.slice_length(longest_slice, monitor.remaining_seconds()),
                               options.max_iterations - iterations);
    to_kdl_joints(robot, q, k, ws.q_in);
    const auto slice_start = std::chrono::steady_clock::now();
    const SliceOutcome outcome = ws.run_slice(target, task, static_cast<unsigned>(slice), eps);
    ws.time_slice(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - slice_start).count(),
        outcome.iterations);
    iterations += outcome.iterations;
    from_kdl_joints(robot, ws.q_out, k, q);
    error = objective.pose_error(q, ws.kinematics);
    monitor.record(iterations, objective.value(ws.kinematics), error, step);
    if (monitor.converged(error)) continue;  // the loop's first test ends the run
    if (outcome.code == KDL::SolverI::E_NOERROR) {
      message =
          "KDL met its eps but the eq-77 errors are above tolerance (KDL reads rotations below "
          "about 5e-7 rad as none)";
      break;
    }
    if (outcome.code != KDL::SolverI::E_MAX_ITERATIONS_EXCEEDED) {
      message = ws.describe(outcome.code);
      break;
    }
    if (ws.q_out.data == ws.q_in.data) {
      message = "no progress in a whole slice (stalled against the joint limits)";
      break;
    }
  }
  turn_into_limits(robot, q);
  if (status == SolveStatus::kConverged && !robot.within_limits(q)) {
    status = SolveStatus::kLocalMinimum;
    message = "converged outside the joint limits (KDL's LMA does not handle them)";
  }
  return {status, iterations, message};
}

}  // namespace
}  // namespace screwik::kdl_backend

namespace screwik {

std::string KdlOptions::problem() const {
  return OptionCheck()
      .require(slice_iterations >= 1, "slice_iterations", "an integer >= 1", slice_iterations)
      .problem();
}

void register_kdl_backends(BackendRegistry& registry) {
  registry.add<kdl_backend::KdlBackend>(
      "kdl-nr-jl",
      "Orocos KDL ChainIkSolverPos_NR_JL: Newton-Raphson with pseudoinverse, clamped "
      "to the joint limits",
      kdl_backend::Method::kNrJl);
  registry.add<kdl_backend::KdlBackend>(
      "kdl-lma",
      "Orocos KDL ChainIkSolverPos_LMA: Levenberg-Marquardt, ignores joint limits "
      "(reported as a failure)",
      kdl_backend::Method::kLma);
}

}  // namespace screwik
