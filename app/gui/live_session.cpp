#include "app/gui/live_session.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "app/io/atomic_file.h"
#include "app/io/run_output.h"

namespace teleopsim::app::gui {

LiveSession::LiveSession(Config config) : config_(std::move(config)), setup_(PrepareRun(config_)) {
  HumanSteer person;
  if (setup_.settings.mode.human)
    person = [steer = steer_](double) { return *steer; };
  run_ = std::make_unique<ClosedLoopRun>(setup_.track, setup_.vehicle, setup_.settings, false,
                                         FrameHook{}, std::move(person));
  latest_ = run_->Sample();
  plots_.Add(latest_, std::nullopt);
}

bool LiveSession::StepOnce() {
  const bool more = run_->Step();
  // the plots' grid is coarser than the plant step: sample only when a point is due
  const double t = run_->time();
  if (plots_.Due(t)) {
    latest_ = run_->Sample();
    const std::vector<double>& solves = run_->solve_ms();
    plots_.Add(latest_, solves.empty() ? std::nullopt : std::optional(solves.back()));
  }
  return more;
}

void LiveSession::Advance(double wall_s, double rate, double budget_s) {
  if (done())
    return;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const double t0 = run_->time();
  // the simulated time owed is kept across frames, so 1 ms steps do not round every frame up
  // (re-anchored after a single step moved the run past it)
  if (target_t_ < t0 - setup_.settings.dt)
    target_t_ = t0;
  target_t_ = rate > 0.0 ? target_t_ + wall_s * rate : 1e300;
  // the wall clock is read every few steps: a plant step is microseconds, a solve ~1.5 ms
  constexpr int kCheckEvery = 8;
  bool behind = false;
  for (int n = 0; run_->time() < target_t_ - 1e-9; ++n) {
    if (!StepOnce())
      break;
    if (n % kCheckEvery == 0 &&
        std::chrono::duration<double>(Clock::now() - start).count() > budget_s) {
      behind = true;
      break;
    }
  }
  if (behind || rate <= 0.0)
    target_t_ = run_->time();  // what could not be done in time is dropped
  latest_ = run_->Sample();
  achieved_rate_ = wall_s > 0.0 ? (run_->time() - t0) / wall_s : 0.0;
}

void LiveSession::StepOperatorPeriod() {
  if (done())
    return;
  const double target = run_->time() + 1.0 / setup_.settings.operator_rate_hz;
  while (run_->time() < target - 1e-9 && StepOnce()) {
  }
  latest_ = run_->Sample();
}

std::string LiveSession::Save(const std::filesystem::path& dir) {
  if (run_ == nullptr)
    throw std::runtime_error("this run has been saved already");
  RequireWritableDirectory(dir);
  const RunResult result = run_->Finish();
  run_.reset();
  const RunOutput output = DescribeRun(result, setup_.settings, setup_.track, setup_.vehicle.name);
  WriteRunDirectory(dir, output, result, config_);
  char line[200];
  std::snprintf(line, sizeof line, "lap RMS cte %.3f m, max %.3f m, %d reset(s), %s",
                result.lap.rms_cte_m, result.lap.max_cte_m, result.resets,
                result.finished ? "finished" : "not finished");
  return line;
}

}  // namespace teleopsim::app::gui
