#pragma once
// When a run hands its frame hook a frame: at k / rate_hz of simulated time and at the hook's
// extra times, each at the first plant step at or past it (FrameDue), once per step.

#include <cstddef>

#include "app/sim/closed_loop.h"

namespace teleopsim::app {

class FrameSchedule {
 public:
  explicit FrameSchedule(FrameHook hook);

  // Whether a frame falls due in the step ending at t.
  bool Due(double t) const;
  // Hands the hook `sample`, the frame of the step ending at t (Due(t)), and moves past every
  // time it covers.
  void Emit(double t, const FrameSample& sample);

 private:
  bool GridDue(double t) const;
  bool ExtraDue(double t) const;

  const FrameHook hook_;
  long next_frame_ = 0;
  std::size_t next_extra_ = 0;
};

}  // namespace teleopsim::app
