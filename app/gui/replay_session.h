#pragma once

#include <filesystem>

#include "app/gui/plot_history.h"
#include "app/io/scene_builder.h"
#include "app/io/timeseries_reader.h"

namespace teleopsim::app::gui {

// A finished run directory opened in the GUI: a play head over its simulated time that plays at
// a chosen rate or is dragged (scrubbed), with the scene and the plots of the recorded run at it.
class ReplaySession {
 public:
  // Throws std::runtime_error naming the file of a missing or malformed one.
  explicit ReplaySession(const std::filesystem::path& dir);

  void Seek(double t);                    // clamped to [0, duration]
  void Play(double wall_s, double rate);  // moves the play head on by wall_s * rate
  double time() const { return t_; }
  double duration() const { return run_.sim_time_s(); }
  bool at_end() const { return t_ >= duration(); }

  const RecordedRun& run() const { return run_; }
  const std::filesystem::path& dir() const { return dir_; }
  const FrameSample& sample() const { return sample_; }
  const PlotHistory& plots() const { return plots_; }
  // The trail up to the play head, for the scene.
  TrailState* trail() { return &trail_; }

 private:
  void Rebuild();

  std::filesystem::path dir_;
  RecordedRun run_;
  double t_ = 0.0;
  FrameSample sample_;
  PlotHistory plots_;
  TrailState trail_;
  double trail_t_ = 0.0;  // the trail holds the path up to here, s
};

}  // namespace teleopsim::app::gui
