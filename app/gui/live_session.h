#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "app/config/config.h"
#include "app/config/run_setup.h"
#include "app/gui/plot_history.h"
#include "app/sim/closed_loop.h"

namespace teleopsim::app::gui {

// A run driven from the GUI: the closed loop advanced in slices of wall-clock time at a chosen
// ratio of simulated to wall time. Wall time only paces the stepping; every step is the same as
// in `teleopsim run`, so a model-driven run matches the batch run of its configuration, and a
// human run is repeatable from its human_input.csv.
class LiveSession {
 public:
  // Throws std::runtime_error naming the file or key of a configuration problem.
  explicit LiveSession(Config config);
  // the loop refers to the setup's track: the session stays where it was made
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  // Advances simulated time by wall_s * rate (rate <= 0: as fast as possible), spending at most
  // budget_s of wall time; a slice that cannot keep up is dropped, never caught up later.
  void Advance(double wall_s, double rate, double budget_s);
  // Single step: one operator period (1 / operator rate) of simulated time.
  void StepOperatorPeriod();

  // The person's steering value in [-1, 1], read at the next operator ticks (human modes).
  void SetHumanSteer(double u) { *steer_ = u; }
  bool human() const { return setup_.settings.mode.human; }

  bool done() const { return run_ == nullptr || run_->done(); }
  double time() const { return latest_.t; }
  const FrameSample& latest() const { return latest_; }
  const PlotHistory& plots() const { return plots_; }
  const RunSetup& setup() const { return setup_; }
  const Config& config() const { return config_; }
  // Simulated over wall time of the last Advance, for the "running slower than asked" hint.
  double achieved_rate() const { return achieved_rate_; }

  // Ends the run (whether or not it finished) and writes its run directory to `dir`; returns the
  // lap line of the run summary. Throws std::runtime_error when the directory is not writable.
  std::string Save(const std::filesystem::path& dir);
  bool saved() const { return run_ == nullptr; }

 private:
  bool StepOnce();

  Config config_;
  RunSetup setup_;
  std::shared_ptr<double> steer_ = std::make_shared<double>(0.0);
  std::unique_ptr<ClosedLoopRun> run_;
  FrameSample latest_;
  PlotHistory plots_;
  double achieved_rate_ = 0.0;
  double target_t_ = 0.0;  // simulated time Advance is working toward, s
};

}  // namespace teleopsim::app::gui
