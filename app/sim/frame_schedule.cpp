#include "app/sim/frame_schedule.h"

#include <utility>

namespace teleopsim::app {

FrameSchedule::FrameSchedule(FrameHook hook) : hook_(std::move(hook)) {}

bool FrameSchedule::GridDue(double t) const {
  return hook_.rate_hz > 0.0 && FrameDue(static_cast<double>(next_frame_) / hook_.rate_hz, t);
}

bool FrameSchedule::ExtraDue(double t) const {
  return next_extra_ < hook_.extra_times.size() && FrameDue(hook_.extra_times[next_extra_], t);
}

bool FrameSchedule::Due(double t) const {
  return GridDue(t) || ExtraDue(t);
}

void FrameSchedule::Emit(double t, const FrameSample& sample) {
  const bool grid_due = GridDue(t);
  hook_.on_frame(sample);
  next_frame_ += grid_due ? 1 : 0;
  while (ExtraDue(t))
    ++next_extra_;
}

}  // namespace teleopsim::app
