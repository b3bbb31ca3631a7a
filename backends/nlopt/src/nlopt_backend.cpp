// The C API of NLopt rather than nlopt.hpp: the C++ wrapper throws an exception for every forced
// stop (our normal way out) and copies vectors on every call.
#include <nlopt.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <map>
#include <memory>
#include <new>
#include <numbers>
#include <string>
#include <utility>

#include "screwik/backends/nlopt.hpp"
#include "screwik/error.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::nlopt_backend {
namespace {

// How one NLopt algorithm is run (measured on random UR5 and WAM7R targets, see the header).
struct Algorithm {
  nlopt_algorithm id;
  // |bound| on continuous joints: HUGE_VAL for none.
  double continuous_bound;
  // The factor on f handed to NLopt.
  double objective_scale;
};

struct NloptSettings {
  double ftol_rel = 1e-14;
  double xtol_rel = 1e-14;
  double objective_scale = 1.0;
};

NloptSettings read_settings(const std::string& backend, const Algorithm& algorithm,
                            const std::map<std::string, std::string>& given) {
  const Settings settings(backend, given);
  settings.allow_only({"ftol_rel", "xtol_rel", "objective_scale"});
  NloptSettings out;
  out.ftol_rel = settings.number("ftol_rel", out.ftol_rel);
  out.xtol_rel = settings.number("xtol_rel", out.xtol_rel);
  out.objective_scale = settings.number("objective_scale", algorithm.objective_scale);
  for (const auto& [key, value] :
       {std::pair{"ftol_rel", out.ftol_rel}, {"xtol_rel", out.xtol_rel}}) {
    if (value < 0.0) {
      throw InputError("backend '" + backend + "': setting '" + key + "' must be >= 0, got " +
                       std::to_string(value));
    }
  }
  if (!(out.objective_scale > 0.0)) {
    throw InputError("backend '" + backend + "': setting 'objective_scale' must be > 0, got " +
                     std::to_string(out.objective_scale));
  }
  return out;
}

// L-BFGS memory (NLopt's vector storage). NLopt's default sizes it from a 10 MB budget, and
// allocates and clears all of it on every solve.
constexpr unsigned kVectorStorage = 10;

enum class StopReason { kNone, kConverged, kTimeLimit, kIterationLimit };

double evaluate(unsigned n, const double* x, double* gradient, void* data);

// Scratch space of one solve, and NLopt's optimiser object, which is not thread-safe (one per
// workspace, so one per thread).
class NloptWorkspace final : public BackendWorkspace {
 public:
  NloptWorkspace(const Robot& robot, nlopt_algorithm algorithm)
      : opt(nlopt_create(algorithm, static_cast<unsigned>(robot.dof()))),
        kinematics(robot),
        x(robot.dof()),
        lower(robot.dof()),
        upper(robot.dof()),
        best_q(robot.dof()) {
    if (opt == nullptr) throw std::bad_alloc();
    nlopt_set_min_objective(opt, evaluate, this);
    nlopt_set_vector_storage(opt, kVectorStorage);
  }
  ~NloptWorkspace() override { nlopt_destroy(opt); }
  NloptWorkspace(const NloptWorkspace&) = delete;
  NloptWorkspace& operator=(const NloptWorkspace&) = delete;

  nlopt_opt opt;
  Workspace kinematics;
  Eigen::VectorXd x, lower, upper;

  // The solve in progress, read by the objective callback.
  const Objective* objective = nullptr;
  SolveMonitor* monitor = nullptr;
  double scale = 1.0;  // the factor on f
  int max_iterations = 0;
  int evaluations = 0;
  double best_f = 0.0;
  Eigen::VectorXd best_q;  // the converged point, or the evaluated point with the lowest f
  StopReason reason = StopReason::kNone;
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
  ws.monitor->record(iteration, f, error, iteration == 0 ? StepKind::kNone : StepKind::kOther);
  if (iteration == 0 || f < ws.best_f) {
    ws.best_f = f;
    ws.best_q = q;
  }
  if (ws.monitor->converged(error)) {
    ws.best_q = q;
    ws.reason = StopReason::kConverged;
  } else if (ws.monitor->out_of_time()) {
    ws.reason = StopReason::kTimeLimit;
  } else if (iteration >= ws.max_iterations) {
    ws.reason = StopReason::kIterationLimit;
  }
  if (ws.reason != StopReason::kNone) nlopt_force_stop(ws.opt);
  return f * ws.scale;
}

class NloptBackend final : public Backend {
 public:
  NloptBackend(std::string name, std::string description, Algorithm algorithm)
      : name_(std::move(name)), description_(std::move(description)), algorithm_(algorithm) {}

  std::string name() const override { return name_; }
  std::string description() const override { return description_; }

  void check_settings(const std::map<std::string, std::string>& settings) const override {
    read_settings(name_, algorithm_, settings);
  }

  std::unique_ptr<BackendWorkspace> make_workspace(const Robot& robot) const override {
    return std::make_unique<NloptWorkspace>(robot, algorithm_.id);
  }

  void solve(const Objective& given, const Eigen::VectorXd& seed, const SolveOptions& options,
             BackendWorkspace& workspace, SolveResult& result) const override;

 private:
  std::string name_, description_;
  Algorithm algorithm_;
};

void NloptBackend::solve(const Objective& given, const Eigen::VectorXd& seed,
                         const SolveOptions& options, BackendWorkspace& workspace,
                         SolveResult& result) const {
  result.backend = name_;
  const Objective objective = objective_with_options(given, options);
  SolveMonitor monitor(objective, options, result);
  if (!monitor.accept_seed_and_lambda(seed)) return;
  auto* ws =
      monitor.accept_workspace<NloptWorkspace>(workspace, name_, [&](const NloptWorkspace& own) {
        return own.x.size() == seed.size() && nlopt_get_algorithm(own.opt) == algorithm_.id;
      });
  if (ws == nullptr) return;
  NloptSettings settings;
  if (!monitor.accept_settings(
          [&] { settings = read_settings(name_, algorithm_, options.settings); }))
    return;

  const Robot& robot = objective.robot();
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joint(i);
    const double wide = joint.is_continuous() ? algorithm_.continuous_bound : HUGE_VAL;
    ws->lower[i] = joint.has_limits ? joint.lower : -wide;
    ws->upper[i] = joint.has_limits ? joint.upper : wide;
  }
  ws->x = seed;
  robot.normalize(ws->x);
  ws->objective = &objective;
  ws->monitor = &monitor;
  ws->scale = settings.objective_scale;
  ws->max_iterations = options.max_iterations;
  ws->evaluations = 0;
  ws->reason = StopReason::kNone;

  nlopt_opt opt = ws->opt;
  nlopt_set_lower_bounds(opt, ws->lower.data());
  nlopt_set_upper_bounds(opt, ws->upper.data());
  nlopt_set_ftol_rel(opt, settings.ftol_rel);
  nlopt_set_xtol_rel(opt, settings.xtol_rel);
  nlopt_set_maxeval(opt, options.max_iterations < INT_MAX ? options.max_iterations + 1 : INT_MAX);
  // maxtime 0 would mean "no limit": a spent budget is caught by the callback instead.
  nlopt_set_maxtime(opt, options.time_budget_ms ? std::max(1e-9, *options.time_budget_ms * 1e-3 -
                                                                     monitor.elapsed_us() * 1e-6)
                                                : 0.0);
  nlopt_set_force_stop(opt, 0);
  double f_min = 0.0;
  const nlopt_result code = nlopt_optimize(opt, ws->x.data(), &f_min);

  SolveStatus status = SolveStatus::kLocalMinimum;
  std::string message;
  switch (ws->reason) {
    case StopReason::kConverged:
      status = SolveStatus::kConverged;
      break;
    case StopReason::kTimeLimit:
      status = SolveStatus::kTimeLimit;
      break;
    case StopReason::kIterationLimit:
      status = SolveStatus::kIterationLimit;
      break;
    case StopReason::kNone:
      if (code == NLOPT_MAXEVAL_REACHED) {
        status = SolveStatus::kIterationLimit;
      } else if (code == NLOPT_MAXTIME_REACHED) {
        status = SolveStatus::kTimeLimit;
      } else if (code == NLOPT_INVALID_ARGS || ws->evaluations == 0) {
        monitor.fail(SolveStatus::kInvalidInput,
                     std::string("NLopt rejected the problem: ") + nlopt_result_to_string(code) +
                         (nlopt_get_errmsg(opt) ? std::string(" (") + nlopt_get_errmsg(opt) + ")"
                                                : std::string()));
        return;
      } else {
        message = std::string("NLopt stopped (") + nlopt_result_to_string(code) +
                  ") before the tolerances were met";
      }
      break;
  }
  robot.normalize(ws->best_q);  // wraps continuous joints; the bounds kept the others in range
  monitor.finish(ws->best_q, std::max(0, ws->evaluations - 1), status, ws->kinematics,
                 message.c_str());
}

}  // namespace
}  // namespace screwik::nlopt_backend

namespace screwik {

void register_nlopt_backends(BackendRegistry& registry) {
  // Lukšan's L-BFGS and truncated Newton stop on an absolute gradient norm of 1e-8, which f
  // reaches short of strict tolerances: they get 100·f (larger factors break their line
  // searches). SLSQP does best on f itself, and needs bounds on continuous joints: unbounded, its
  // first quasi-Newton steps fly to 1e6 rad, where an angle has only 1e-10 rad of resolution; ±4π
  // still reaches every angle from a seed wrapped to (−π, π].
  constexpr double kUnbounded = HUGE_VAL;
  registry.add_named<nlopt_backend::NloptBackend>(
      "nlopt-lbfgs", "NLopt L-BFGS (LD_LBFGS, \"NLopt BFGS\") on f with the analytic gradient",
      nlopt_backend::Algorithm{NLOPT_LD_LBFGS, kUnbounded, 100.0});
  registry.add_named<nlopt_backend::NloptBackend>(
      "nlopt-slsqp", "NLopt SLSQP (LD_SLSQP) on f with the analytic gradient",
      nlopt_backend::Algorithm{NLOPT_LD_SLSQP, 4.0 * std::numbers::pi, 1.0});
  registry.add_named<nlopt_backend::NloptBackend>(
      "nlopt-tnewton",
      "NLopt truncated Newton with restarts (LD_TNEWTON_RESTART) on f with the "
      "analytic gradient",
      nlopt_backend::Algorithm{NLOPT_LD_TNEWTON_RESTART, kUnbounded, 100.0});
}

}  // namespace screwik
