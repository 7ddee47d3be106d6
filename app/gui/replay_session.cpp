#include "app/gui/replay_session.h"

#include <algorithm>

namespace teleopsim::app::gui {

namespace {
constexpr double kTrailStep_s = 0.1;  // the trail is rebuilt from samples this far apart
}  // namespace

ReplaySession::ReplaySession(const std::filesystem::path& dir)
    : dir_(dir), run_(RecordedRun::Read(dir)) {
  Rebuild();
}

void ReplaySession::Seek(double t) {
  t_ = std::clamp(t, 0.0, duration());
  Rebuild();
}

void ReplaySession::Play(double wall_s, double rate) {
  Seek(t_ + wall_s * rate);
}

void ReplaySession::Rebuild() {
  // the trail and plots are rebuilt from the start after a jump backwards, otherwise extended
  if (t_ < trail_t_) {
    trail_ = TrailState{};
    trail_t_ = 0.0;
  }
  for (double t = trail_t_; t < t_; t += kTrailStep_s) {
    BuildFrameScene(run_.SampleAt(t), run_.vehicle(), run_.mode(), run_.track(), &trail_);
    trail_t_ = t + kTrailStep_s;
  }
  plots_.Clear();
  const double step = 1.0 / PlotHistory::kRate_hz;
  const long first = std::max(0L, static_cast<long>((t_ - PlotHistory::kSpan_s) / step));
  for (long k = first; static_cast<double>(k) * step <= t_; ++k) {
    const FrameSample s = run_.SampleAt(static_cast<double>(k) * step);
    plots_.Add(s, run_.SolveMsAt(s.t));
  }
  sample_ = run_.SampleAt(t_);
}

}  // namespace teleopsim::app::gui
