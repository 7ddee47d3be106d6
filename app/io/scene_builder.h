#pragma once

#include <deque>
#include <string>
#include <vector>

#include "app/sim/closed_loop.h"
#include "physics/track.h"
#include "physics/vehicle_params.h"
#include "render/scene.h"

namespace teleopsim::app {

// The one translation from the simulation's types to the renderer's plain scene, used alike by a
// live run (FrameSamples from RunClosedLoop) and a re-render (FrameSamples read back from a run
// directory).

// What a video carries from frame to frame. Feed it every sample in time order.
struct TrailState {
  std::vector<render::Point2> trail;  // the CG's path, at most kTrailSpacing_m apart
  struct CteSample {
    double t = 0.0;    // s
    double cte = 0.0;  // m
  };
  std::deque<CteSample> cte;  // the last kCteHistory_s, for the HUD's strip plot
  double last_t = -1.0;       // time of the previous sample, s (< 0: none yet)
  render::Point2 last_p;      // CG of the previous sample, m
  double s_hint = 0.0;        // arc length of the previous sample, for the road's direction

  static constexpr double kTrailSpacing_m = 0.25;
  static constexpr double kCteHistory_s = 10.0;
};

// The renderer's reference point for the car's CG pose: the middle of the wheelbase.
render::Pose2 MidWheelbase(const control::Pose2& X_WV, const physics::VehicleParams& vehicle);

// Centreline, paved edges at +-width/2, mu per sample, region letters beside each region's
// middle, cones and gust markers.
render::TrackScene BuildTrackScene(const physics::Track& track);

// The scene of one sample; appends it to `trail` first. Poses move from the CG (FrameSample) to
// the middle of the wheelbase (render::Pose2). A reset (a jump of the car) starts a new trail.
render::FrameScene BuildFrameScene(const FrameSample& sample, const physics::VehicleParams& vehicle,
                                   const std::string& mode_name, const physics::Track& track,
                                   TrailState* trail);

}  // namespace teleopsim::app
