// The C API of NLopt rather than nlopt.hpp: the C++ wrapper throws an exception for every forced
// stop (our normal way out) and copies vectors on every call.
#include <nlopt.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <memory>
#include <new>
#include <numbers>
#include <string>

#include "screwik/backend_support.hpp"
#include "screwik/backends/nlopt.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/option_check.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::nlopt_backend {
namespace {

// How one NLopt algorithm is run (measured on random UR5 and WAM7R targets, see the header).
struct Algorithm {
  nlopt_algorithm id;
  // |bound| on continuous joints: HUGE_VAL for none.
  double continuous_bound;
  // The factor on f handed to NLopt when NloptOptions::objective_scale is unset.
  double objective_scale;
};

// L-BFGS memory (NLopt's vector storage). NLopt's default sizes it from a 10 MB budget, and
// allocates and clears all of it on every run.
constexpr unsigned kVectorStorage = 10;

enum class StopReason { kNone, kConverged, kTimeLimit, kIterationLimit, kStopped };

double evaluate(unsigned n, const double* x, double* gradient, void* data);

// Scratch space of one run, and NLopt's optimiser object, which is not thread-safe (one per
// workspace, so one per thread).
class NloptWorkspace final : public BackendWorkspace {
 public:
  NloptWorkspace(const Robot& robot, nlopt_algorithm algorithm)
      : BackendWorkspace(robot),
        opt(nlopt_create(algorithm, static_cast<unsigned>(robot.dof()))),
        x(robot.dof()),
        lower(robot.dof()),
        upper(robot.dof()),
        best_q(robot.dof()) {
    if (opt == nullptr) throw std::bad_alloc();
    nlopt_set_min_objective(opt, evaluate, this);
    nlopt_set_vector_storage(opt, kVectorStorage);
  }
  ~NloptWorkspace() override { nlopt_destroy(opt); }

  nlopt_opt opt;
  Eigen::VectorXd x, lower, upper;

  // The run in progress, read by the objective callback. objective and monitor are set only for
  // the duration of run() (RunBinding).
  const Objective* objective = nullptr;
  SolveMonitor* monitor = nullptr;
  double scale = 1.0;  // the factor on f
  int max_iterations = 0;
  int evaluations = 0;
  double best_f = 0.0;
  Eigen::VectorXd best_q;  // the converged point, or the evaluated point with the lowest f
  StopReason reason = StopReason::kNone;
  std::string message;  // the last run's RunEnd::message, when it needs NLopt's text
};

// Binds the run's objective and monitor into the workspace for the duration of one run, and
// unbinds them on every exit path, so that the workspace never keeps a pointer to a finished
// run's objects.
class RunBinding {
 public:
  RunBinding(NloptWorkspace& ws, const Objective& objective, SolveMonitor& monitor) : ws_(ws) {
    ws_.objective = &objective;
    ws_.monitor = &monitor;
  }
  ~RunBinding() {
    ws_.objective = nullptr;
    ws_.monitor = nullptr;
  }
  RunBinding(const RunBinding&) = delete;
  RunBinding& operator=(const RunBinding&) = delete;

 private:
  NloptWorkspace& ws_;
};

// NLopt's objective: f and ∇f at x (both scaled), plus the stopping rules of the header.
double evaluate(unsigned n, const double* x, double* gradient, void* data) {
  auto& ws = *static_cast<NloptWorkspace*>(data);
  const Eigen::Map<const Eigen::VectorXd> q(x, n);
  forward_kinematics(ws.objective->robot(), q, ws.kinematics);
  const double f = ws.objective->value(ws.kinematics);
  if (gradient != nullptr) {
    Eigen::Map<Eigen::VectorXd> g(gradient, n);
    ws.objective->gradient(ws.kinematics, g);
    g *= ws.scale;
  }
  // After a forced stop some algorithms finish their line search first: those points no longer
  // count.
  if (ws.reason != StopReason::kNone) return f * ws.scale;

  const int iteration = ws.evaluations++;
  const PoseError error = ws.objective->pose_error(ws.kinematics);
  ws.monitor->record(iteration, f, error, iteration == 0 ? steps::kNone : steps::kOther);
  if (iteration == 0 || f < ws.best_f) {
    ws.best_f = f;
    ws.best_q = q;
  }
  if (ws.monitor->converged(error)) {
    ws.best_q = q;
    ws.reason = StopReason::kConverged;
  } else if (ws.monitor->stop_requested()) {
    ws.reason = StopReason::kStopped;
  } else if (ws.monitor->out_of_time()) {
    ws.reason = StopReason::kTimeLimit;
  } else if (iteration >= ws.max_iterations) {
    ws.reason = StopReason::kIterationLimit;
  }
  if (ws.reason != StopReason::kNone) nlopt_force_stop(ws.opt);
  return f * ws.scale;
}

NloptOptions read_options(const BackendInfo& info, const BackendOptions& options) {
  return resolve_options<NloptOptions>(info, options, "NloptOptions",
                                       [](SettingsReader& s, NloptOptions& o) {
                                         s.number("ftol_rel", o.ftol_rel);
                                         s.number("xtol_rel", o.xtol_rel);
                                         s.number("objective_scale", o.objective_scale);
                                       });
}

class NloptBackend final : public Backend {
 public:
  NloptBackend(const BackendInfo& info, const BackendOptions& options, Algorithm algorithm)
      : Backend(info), parameters_(read_options(info, options)), algorithm_(algorithm) {
    require_valid_options(name(), parameters_.problem());
  }

 protected:
  std::unique_ptr<BackendWorkspace> create_workspace(const Robot& robot) const override {
    return std::make_unique<NloptWorkspace>(robot, algorithm_.id);
  }

  RunEnd run(const Objective& objective, const Eigen::VectorXd& seed, const RunOptions& options,
             BackendWorkspace& workspace, SolveMonitor& monitor, Eigen::VectorXd& q) const override;

 private:
  double objective_scale() const {
    return parameters_.objective_scale.value_or(algorithm_.objective_scale);
  }

  NloptOptions parameters_;
  Algorithm algorithm_;
};

RunEnd NloptBackend::run(const Objective& objective, const Eigen::VectorXd& seed,
                         const RunOptions& options, BackendWorkspace& workspace,
                         SolveMonitor& monitor, Eigen::VectorXd& q) const {
  auto& ws = static_cast<NloptWorkspace&>(workspace);
  const Robot& robot = objective.robot();
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joint(i);
    const double wide = joint.is_continuous() ? algorithm_.continuous_bound : HUGE_VAL;
    ws.lower[i] = joint.has_limits ? joint.lower : -wide;
    ws.upper[i] = joint.has_limits ? joint.upper : wide;
  }
  ws.x = seed;
  normalize(robot, ws.x);
  ws.scale = objective_scale();
  ws.max_iterations = options.max_iterations;
  ws.evaluations = 0;
  ws.reason = StopReason::kNone;

  nlopt_opt opt = ws.opt;
  nlopt_set_lower_bounds(opt, ws.lower.data());
  nlopt_set_upper_bounds(opt, ws.upper.data());
  nlopt_set_ftol_rel(opt, parameters_.ftol_rel);
  nlopt_set_xtol_rel(opt, parameters_.xtol_rel);
  nlopt_set_maxeval(opt, options.max_iterations < INT_MAX ? options.max_iterations + 1 : INT_MAX);
  // maxtime 0 would mean "no limit": a spent budget is caught by the callback instead.
  const std::optional<double> remaining = monitor.remaining_seconds();
  nlopt_set_maxtime(opt, remaining ? std::max(1e-9, *remaining) : 0.0);
  nlopt_set_force_stop(opt, 0);
  double f_min = 0.0;
  nlopt_result code;
  {
    const RunBinding binding(ws, objective, monitor);
    code = nlopt_optimize(opt, ws.x.data(), &f_min);
  }

  const int iterations = std::max(0, ws.evaluations - 1);
  // The bounds kept every evaluated point within the limits; Backend::solve wraps the continuous
  // joints.
  q = ws.best_q;
  switch (ws.reason) {
    case StopReason::kConverged:
      return {SolveStatus::kConverged, iterations, {}};
    case StopReason::kTimeLimit:
      return {SolveStatus::kTimeLimit, iterations, {}};
    case StopReason::kIterationLimit:
      return {SolveStatus::kIterationLimit, iterations, {}};
    case StopReason::kStopped:
      return {SolveStatus::kStopped, iterations, {}};
    case StopReason::kNone:
      break;
  }
  if (code == NLOPT_MAXEVAL_REACHED) return {SolveStatus::kIterationLimit, iterations, {}};
  if (code == NLOPT_MAXTIME_REACHED) return {SolveStatus::kTimeLimit, iterations, {}};
  if (code == NLOPT_INVALID_ARGS || ws.evaluations == 0) {
    const char* detail = nlopt_get_errmsg(opt);
    ws.message = std::string("NLopt rejected the problem: ") + nlopt_result_to_string(code) +
                 (detail ? std::string(" (") + detail + ")" : std::string());
    return {SolveStatus::kInvalidInput, 0, ws.message};
  }
  ws.message = std::string("NLopt stopped (") + nlopt_result_to_string(code) +
               ") before the tolerances were met";
  return {SolveStatus::kLocalMinimum, iterations, ws.message};
}

}  // namespace
}  // namespace screwik::nlopt_backend

namespace screwik {

std::string NloptOptions::problem() const {
  return OptionCheck()
      .require(is_finite_non_negative(ftol_rel), "ftol_rel", "a finite number >= 0", ftol_rel)
      .require(is_finite_non_negative(xtol_rel), "xtol_rel", "a finite number >= 0", xtol_rel)
      .require_if_set(objective_scale, objective_scale && is_finite_positive(*objective_scale),
                      "objective_scale", "a finite number > 0")
      .problem();
}

void register_nlopt_backends(BackendRegistry& registry) {
  // Lukšan's L-BFGS and truncated Newton stop on an absolute gradient norm of 1e-8, which f
  // reaches short of strict tolerances: they get 100·f (larger factors break their line
  // searches). SLSQP does best on f itself, and needs bounds on continuous joints: unbounded, its
  // first quasi-Newton steps fly to 1e6 rad, where an angle has only 1e-10 rad of resolution; ±4π
  // still reaches every angle from a seed wrapped to (−π, π].
  constexpr double kUnbounded = HUGE_VAL;
  registry.add<nlopt_backend::NloptBackend>(
      "nlopt-lbfgs", "NLopt L-BFGS (LD_LBFGS, \"NLopt BFGS\") on f with the analytic gradient",
      nlopt_backend::Algorithm{NLOPT_LD_LBFGS, kUnbounded, 100.0});
  registry.add<nlopt_backend::NloptBackend>(
      "nlopt-slsqp", "NLopt SLSQP (LD_SLSQP) on f with the analytic gradient",
      nlopt_backend::Algorithm{NLOPT_LD_SLSQP, 4.0 * std::numbers::pi, 1.0});
  registry.add<nlopt_backend::NloptBackend>(
      "nlopt-tnewton",
      "NLopt truncated Newton with restarts (LD_TNEWTON_RESTART) on f with the "
      "analytic gradient",
      nlopt_backend::Algorithm{NLOPT_LD_TNEWTON_RESTART, kUnbounded, 100.0});
}

}  // namespace screwik
