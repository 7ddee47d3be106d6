#include "control/nmpc.h"

#include <IpIpoptApplication.hpp>
#include <IpUtils.hpp>
#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "control/nmpc_problem.h"

namespace teleopsim::control {
namespace {

constexpr double kColdMuInit = 0.1;  // Ipopt's default
// Safe tracker's speed loop, 1/s: reaches the safe speed within a few seconds, no overshoot.
constexpr double kSafeSpeedGain = 1.0;

void SetOption(Ipopt::OptionsList& options, const std::string& name, const std::string& value) {
  CheckIpoptOption(name);
  if (!options.SetStringValue(name, value)) {
    throw std::logic_error("Ipopt rejected option " + name + " = " + value);
  }
}
void SetOption(Ipopt::OptionsList& options, const std::string& name, double value) {
  CheckIpoptOption(name);
  if (!options.SetNumericValue(name, value)) {
    throw std::logic_error("Ipopt rejected option " + name);
  }
}
void SetOption(Ipopt::OptionsList& options, const std::string& name, int value) {
  CheckIpoptOption(name);
  if (!options.SetIntegerValue(name, value)) {
    throw std::logic_error("Ipopt rejected option " + name);
  }
}

NmpcStatus Classify(Ipopt::ApplicationReturnStatus status, bool budget_stop) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return NmpcStatus::kConverged;
    case Ipopt::Maximum_Iterations_Exceeded:
      return NmpcStatus::kCapped;
    case Ipopt::User_Requested_Stop:
      // Only our budget rules stop Ipopt (the step tolerance, the realtime deadline): like the
      // iteration cap they cut the solve short and use the iterate.
      return budget_stop ? NmpcStatus::kCapped : NmpcStatus::kFailed;
    default:
      return NmpcStatus::kFailed;
  }
}

const NmpcParams& Validated(const NmpcParams& p) {
  if (p.intervals < 1 || !(p.horizon_s > 0.0) || !(p.wheelbase_m > 0.0) || p.max_iterations < 0 ||
      p.cold_max_iterations < 0 || p.max_consecutive_failures < 1 || !(p.step_tol >= 0.0) ||
      !(p.near_limit_share >= 0.0) || !(p.near_limit_step_tol >= 0.0) || !(p.warm_mu_init > 0.0) ||
      !(p.warm_start_push > 0.0)) {
    throw std::invalid_argument(
        "NmpcParams: intervals >= 1, horizon and wheelbase > 0, iteration caps >= 0, "
        "max_consecutive_failures >= 1, step tolerances and near_limit_share >= 0, warm_mu_init "
        "and warm_start_push > 0");
  }
  return p;
}

bool AllFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// An application with the options every solve shares; the per-solve ones are SetSolveOptions'.
Ipopt::SmartPtr<Ipopt::IpoptApplication> MakeApplication(const NmpcParams& p) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  SetOption(o, "print_level", 0);
  SetOption(o, "sb", "yes");
  SetOption(o, "linear_solver", "mumps");
  SetOption(o, "hessian_approximation", "exact");
  // Every solve has the same sparsity and the same finite bounds (only their values change), so
  // after the first one Ipopt keeps its structures (warm_start_same_structure, set per solve):
  // relax_bounds keeps a variable whose bounds coincide (V_ref 0) a variable, so the structure
  // never depends on the data. Gradient-based NLP scaling would evaluate the derivatives at
  // every start and is determined only when the structure is built; it scales only gradients
  // above 100, here a terminal lateral miss above ~1.7 m (w_lat 30).
  SetOption(o, "fixed_variable_treatment", "relax_bounds");
  SetOption(o, "nlp_scaling_method", "none");
  SetOption(o, "tol", p.tol);
  SetOption(o, "acceptable_tol", p.acceptable_tol);
  // Cheaper factorisations of this small banded KKT system (measured 20-35 % per solve).
  SetOption(o, "mumps_pivot_order", 0);
  SetOption(o, "mumps_permuting_scaling", 0);
  SetOption(o, "mumps_scaling", 0);
  SetOption(o, "min_refinement_steps", 0);
  // Workspace headroom: Ipopt's default 1000 % maps ~11x the estimate afresh per factorisation
  // (page faults, ~12 % of a solve here); Ipopt doubles it itself if MUMPS asks for more.
  SetOption(o, "mumps_mem_percent", 20);
  SetOption(o, "warm_start_bound_push", p.warm_start_push);
  SetOption(o, "warm_start_bound_frac", p.warm_start_push);
  SetOption(o, "warm_start_slack_bound_push", p.warm_start_push);
  SetOption(o, "warm_start_slack_bound_frac", p.warm_start_push);
  SetOption(o, "warm_start_mult_bound_push", p.warm_start_push);
  // An empty file name: no ipopt.opt from the working directory can change the results.
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("Ipopt initialisation failed");
  }
  return app;
}

// The options that differ between warm and cold solves.
void SetSolveOptions(Ipopt::OptionsList& o, const NmpcParams& p, bool warm, int max_iterations) {
  SetOption(o, "warm_start_init_point", warm ? "yes" : "no");
  SetOption(o, "mu_init", warm ? p.warm_mu_init : kColdMuInit);
  SetOption(o, "max_iter", max_iterations);
}

// The step tolerance of a warm solve from the problem's start (NmpcParams: step_tol, tighter
// near the friction limit).
double StepTolerance(const NmpcParams& p, const NmpcProblem& problem, const NmpcIterate& start) {
  return problem.GripShare(start) >= p.near_limit_share ? p.near_limit_step_tol : p.step_tol;
}

// The shifted warm start (`plan` aged `plan_age` intervals) or the cold rollout into
// problem->start(); the problem holds the solve's data already.
void PrepareStart(bool warm, const NmpcIterate& plan, int plan_age,
                  const NmpcMeasurement& measurement, NmpcProblem* problem) {
  NmpcIterate& start = problem->start();
  if (!warm) {
    problem->Rollout({0.0, 0.0}, &start);
    return;
  }
  problem->Shift(plan, plan_age, &start);
  // The plan's yaw is continuous; follow the measurement's wrapping by whole turns.
  const double turn = 2.0 * std::numbers::pi;
  const double turns = std::round((measurement.X_WV.yaw - start.w[NmpcProblem::kYaw]) / turn);
  if (turns != 0.0) {
    for (int k = 0; k <= problem->intervals(); ++k) {
      start.w[NmpcProblem::StateIndex(k) + NmpcProblem::kYaw] += turns * turn;
    }
  }
  const NmpcProblem::State& x0 = problem->initial_state();
  std::copy(x0.begin(), x0.end(), start.w.begin());
}

}  // namespace

struct Nmpc::Impl {
  explicit Impl(const NmpcParams& p);

  // Commands and path from `iterate` shifted by `shift` intervals, applied to the measurement.
  void FromPlan(const NmpcIterate& iterate, int shift, const NmpcMeasurement& measurement,
                NmpcOutput* out) const;
  void SafeTracker(const NmpcMeasurement& measurement, const NmpcReference& reference,
                   NmpcOutput* out) const;
  // The options that differ between warm and cold solves and between a first and a repeated
  // structure; Ipopt keeps them between solves.
  void Configure(bool warm);

  NmpcParams params;
  NmpcProblem* problem;               // owned by tnlp
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp;  // the same object, as Ipopt holds it
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  bool optimized_once = false;  // ReOptimizeTNLP needs a first OptimizeTNLP
  NmpcIterate plan;             // the last good solution
  bool have_plan = false;
  int plan_age = 0;  // intervals since the plan was computed
  int consecutive_failures = 0;
  bool cold_pending = false;  // the next solve restarts cold (after the safe tracker)
  int forced_failures = 0;
  // Ipopt's spaces, index maps and linear-solver structure from the last solve can be reused
  // (warm_start_same_structure): that solve got through at least one iteration.
  bool structure_ready = false;
  // The per-solve options as last set, so that only a change is set again.
  std::optional<std::pair<bool, bool>> configured;  // (warm, structure_ready)
  NmpcStats stats;
};

Nmpc::Impl::Impl(const NmpcParams& p)
    : params(Validated(p)),
      problem(new NmpcProblem(params)),
      tnlp(problem),
      app(MakeApplication(params)) {
  plan = problem->start();
}

void Nmpc::Impl::Configure(bool warm) {
  Ipopt::OptionsList& o = *app->Options();
  if (!configured || configured->first != warm) {
    SetSolveOptions(o, params, warm, warm ? params.max_iterations : params.cold_max_iterations);
  }
  if (!configured || configured->second != structure_ready) {
    SetOption(o, "warm_start_same_structure", structure_ready ? "yes" : "no");
  }
  configured = {warm, structure_ready};
}

void Nmpc::Impl::FromPlan(const NmpcIterate& iterate, int shift, const NmpcMeasurement& measurement,
                          NmpcOutput* out) const {
  const int n = problem->intervals();
  const int u = NmpcProblem::InputIndex(std::min(shift, n - 1));
  const double rate =
      std::clamp(iterate.w[u], -params.max_steer_rate_radps, params.max_steer_rate_radps);
  out->road_wheel_cmd = std::clamp(measurement.road_wheel + problem->dt() * rate,
                                   -params.max_road_wheel_rad, params.max_road_wheel_rad);
  out->accel_cmd = std::clamp(iterate.w[u + 1], -params.max_decel_mps2, params.max_accel_mps2);
  out->path.resize(static_cast<std::size_t>(n + 1));
  for (int k = 0; k <= n; ++k) {
    const double* x = iterate.w.data() + NmpcProblem::StateIndex(std::min(k + shift, n));
    out->path[static_cast<std::size_t>(k)] = {x[NmpcProblem::kX], x[NmpcProblem::kY],
                                              x[NmpcProblem::kYaw]};
  }
}

void Nmpc::Impl::SafeTracker(const NmpcMeasurement& measurement, const NmpcReference& reference,
                             NmpcOutput* out) const {
  const Pose2& X = measurement.X_WV;
  const double c = std::cos(X.yaw);
  const double s = std::sin(X.yaw);
  const double dx = c * (reference.X_WR.x - X.x) + s * (reference.X_WR.y - X.y);
  const double dy = -s * (reference.X_WR.x - X.x) + c * (reference.X_WR.y - X.y);
  const double d2 = dx * dx + dy * dy;
  // Pure pursuit: the circle through the reference point tangent to the heading.
  const double curvature = d2 > 1e-6 ? 2.0 * dy / d2 : 0.0;
  const double max_delta = params.max_road_wheel_rad;
  const double target =
      std::clamp(std::atan(curvature * params.wheelbase_m), -max_delta, max_delta);
  const double dt = problem->dt();
  const double max_step = params.max_steer_rate_radps * dt;
  const double delta0 = measurement.road_wheel;
  const double delta1 =
      std::clamp(delta0 + std::clamp(target - delta0, -max_step, max_step), -max_delta, max_delta);
  const double v_safe = std::clamp(params.safe_speed_mps, 0.0, std::max(reference.v_ref, 0.0));
  const auto accel = [&](double v) {
    return std::clamp(kSafeSpeedGain * (v_safe - v), -params.safe_accel_mps2,
                      params.safe_accel_mps2);
  };
  out->road_wheel_cmd = delta1;
  out->accel_cmd = accel(measurement.speed);
  // Its path: the steer step, then held, with the speed loop.
  const int n = problem->intervals();
  out->path.resize(static_cast<std::size_t>(n + 1));
  NmpcProblem::State x = problem->initial_state();
  for (int k = 0; k <= n; ++k) {
    out->path[static_cast<std::size_t>(k)] = {x[NmpcProblem::kX], x[NmpcProblem::kY],
                                              x[NmpcProblem::kYaw]};
    const double rate = k == 0 ? (delta1 - delta0) / dt : 0.0;
    x = problem->Step(x, {rate, accel(x[NmpcProblem::kV])});
  }
}

Nmpc::Nmpc(const NmpcParams& params) : impl_(std::make_unique<Impl>(params)) {}

Nmpc::~Nmpc() = default;

NmpcOutput Nmpc::Solve(const NmpcMeasurement& measurement, const NmpcReference& reference) {
  const auto wall_start = std::chrono::steady_clock::now();
  Impl& s = *impl_;
  NmpcProblem& problem = *s.problem;
  problem.SetData(measurement, reference);
  if (s.have_plan) {
    ++s.plan_age;
  }
  const bool warm = s.have_plan && !s.cold_pending;
  const bool cold_restart = s.cold_pending;
  PrepareStart(warm, s.plan, s.plan_age, measurement, &problem);

  s.Configure(warm);
  problem.set_deadline(
      s.params.realtime_deadline_ms > 0.0
          ? wall_start +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double, std::milli>(s.params.realtime_deadline_ms))
          : std::chrono::steady_clock::time_point::max());
  problem.set_step_tolerance(warm ? StepTolerance(s.params, problem, problem.start()) : 0.0);
  problem.set_fail_evaluations(s.forced_failures > 0);
  s.forced_failures = std::max(0, s.forced_failures - 1);

  const Ipopt::ApplicationReturnStatus ipopt_status =
      s.optimized_once ? s.app->ReOptimizeTNLP(s.tnlp) : s.app->OptimizeTNLP(s.tnlp);
  s.optimized_once = true;
  problem.set_fail_evaluations(false);

  NmpcOutput out;
  out.status = Classify(ipopt_status, problem.deadline_hit() || problem.settled());
  if (out.status != NmpcStatus::kFailed &&
      (!problem.has_solution() || !AllFinite(problem.solution().w))) {
    out.status = NmpcStatus::kFailed;
  }
  out.iterations = problem.iterations();
  // After a failure Ipopt sets everything up afresh, as for the first solve.
  s.structure_ready = out.status != NmpcStatus::kFailed && out.iterations > 0;

  NmpcStats& st = s.stats;
  ++st.solves;
  st.iterations += out.iterations;
  st.max_iterations_seen = std::max(st.max_iterations_seen, out.iterations);
  st.cold_starts += cold_restart ? 1 : 0;
  if (out.status != NmpcStatus::kFailed) {
    ++(out.status == NmpcStatus::kConverged ? st.converged : st.capped);
    s.plan = problem.solution();
    s.have_plan = true;
    s.plan_age = 0;
    s.consecutive_failures = 0;
    s.cold_pending = false;
    s.FromPlan(s.plan, 0, measurement, &out);
    out.fallback = cold_restart ? NmpcFallback::kColdStart : NmpcFallback::kNone;
  } else {
    ++st.failed;
    ++s.consecutive_failures;
    if (s.have_plan && s.consecutive_failures < s.params.max_consecutive_failures &&
        s.plan_age < problem.intervals()) {
      s.FromPlan(s.plan, s.plan_age, measurement, &out);
      out.fallback = NmpcFallback::kShiftedPlan;
      ++st.shifted_plan;
    } else {
      s.SafeTracker(measurement, reference, &out);
      out.fallback = NmpcFallback::kSafeTracker;
      ++st.safe_tracker;
      s.have_plan = false;
      s.cold_pending = true;
    }
  }
  out.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start)
          .count();
  return out;
}

NmpcOutput Nmpc::ProbeConverged(const NmpcMeasurement& measurement, const NmpcReference& reference,
                                int max_iterations, ProbeStop stop) const {
  if (max_iterations < 0) {
    throw std::invalid_argument("ProbeConverged: max_iterations >= 0");
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const Impl& s = *impl_;
  // A problem and an application of its own, both fresh: the controller's keep the start, the
  // solution and Ipopt's reused structures (MUMPS' workspace among them), which must not change.
  auto* problem = new NmpcProblem(s.params);
  const Ipopt::SmartPtr<Ipopt::TNLP> tnlp(problem);
  problem->SetData(measurement, reference);
  // As Solve: the plan ages by this interval first.
  const bool warm = s.have_plan && !s.cold_pending;
  PrepareStart(warm, s.plan, s.plan_age + 1, measurement, problem);
  const Ipopt::SmartPtr<Ipopt::IpoptApplication> app = MakeApplication(s.params);
  SetSolveOptions(*app->Options(), s.params, warm, max_iterations);
  problem->set_step_tolerance(warm && stop == ProbeStop::kStepRules
                                  ? StepTolerance(s.params, *problem, problem->start())
                                  : 0.0);
  const Ipopt::ApplicationReturnStatus ipopt_status = app->OptimizeTNLP(tnlp);

  NmpcOutput out;
  out.status = Classify(ipopt_status, problem->settled());
  if (out.status != NmpcStatus::kFailed &&
      (!problem->has_solution() || !AllFinite(problem->solution().w))) {
    out.status = NmpcStatus::kFailed;
  }
  out.iterations = problem->iterations();
  if (out.status != NmpcStatus::kFailed) {
    s.FromPlan(problem->solution(), 0, measurement, &out);
  }
  out.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start)
          .count();
  return out;
}

void Nmpc::Reset() {
  Impl& s = *impl_;
  s.have_plan = false;
  s.plan_age = 0;
  s.consecutive_failures = 0;
  s.cold_pending = false;
}

void Nmpc::ForceFailures(int count) {
  impl_->forced_failures = std::max(0, count);
}

const NmpcStats& Nmpc::stats() const {
  return impl_->stats;
}

const char* ToString(NmpcStatus status) {
  switch (status) {
    case NmpcStatus::kConverged:
      return "converged";
    case NmpcStatus::kCapped:
      return "capped";
    case NmpcStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

const char* ToString(NmpcFallback fallback) {
  switch (fallback) {
    case NmpcFallback::kNone:
      return "none";
    case NmpcFallback::kShiftedPlan:
      return "shifted_plan";
    case NmpcFallback::kSafeTracker:
      return "safe_tracker";
    case NmpcFallback::kColdStart:
      return "cold_start";
  }
  return "unknown";
}

const NmpcParams& Nmpc::params() const {
  return impl_->params;
}

void CheckIpoptOption(std::string_view name) {
  // the options that read CpuTime, which the stub below makes 0 (timing_statistics: Ipopt 3.14)
  constexpr std::array<std::string_view, 3> kCpuTimed = {"max_cpu_time", "print_timing_statistics",
                                                         "timing_statistics"};
  std::string lower(name);  // Ipopt matches option names in any case
  std::ranges::transform(lower, lower.begin(),
                         [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (std::ranges::find(kCpuTimed, lower) != kCpuTimed.end()) {
    throw std::invalid_argument(
        "Ipopt option " + std::string(name) +
        " needs Ipopt's CPU time, which control/nmpc.cpp replaces by a stub reading 0 "
        "(docs/design.md section 12), so it would never act; bound a solve's time with "
        "nmpc.realtime_deadline_ms (a wall-clock deadline) instead");
  }
}

}  // namespace teleopsim::control

// Ipopt 3.11 times every task of every solve with CpuTime and SysTime, each a getrusage system
// call: ~117 calls, ~0.2 ms of a 1.45 ms warm solve on this VM (its option timing_statistics
// came with 3.14). Nothing reads those figures (print_level 0; the realtime budget is
// wall-clock, in NmpcProblem::intermediate_callback; CheckIpoptOption refuses the options that
// would read them), so these definitions, which the dynamic linker binds in place of libipopt's
// own (the library calls them through its PLT), return 0 instead; WallclockTime stays Ipopt's.
// tests/control/nmpc_test.cpp checks the binding.
namespace Ipopt {
Number CpuTime() {
  return 0.0;
}
Number SysTime() {
  return 0.0;
}
}  // namespace Ipopt

#ifdef TELEOPSIM_MUMPS_5_5
// MUMPS 5.5 ends every call (each analysis, factorisation and solve Ipopt asks for) by sizing a
// JOB=7 save file, a walk over the instance's ~200 components by name (string compares): ~10 %
// of a lap here. Nothing saves an instance, and the sizes land only in MUMPS' informational
// KEEP8(55-58), RINFO(7-8) and RINFOG(17-18); so this definition, bound like the ones above in
// place of the library's (called through its PLT), reports 0 bytes. Arguments as in MUMPS 5.5's
// dmumps_save_restore.F: the instance, then the file and structure sizes (INTEGER(8), intent out).
// cmake/Dependencies.cmake enables it only when Ipopt links that version; tests/control/
// nmpc_test.cpp checks that MUMPS then reports a size of 0.
extern "C" void __dmumps_save_restore_MOD_dmumps_compute_memory_save(void*, std::int64_t* file_size,
                                                                     std::int64_t* struc_size) {
  *file_size = 0;
  *struc_size = 0;
}
#endif
