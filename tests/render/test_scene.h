#pragma once

#include "render/scene.h"

namespace teleopsim::render::test {

// A fixed synthetic scene: a 4 m wide stadium loop (24 m straights, R 8 m half circles) with
// regions A-D, a mu 0.5 patch on B and 0.33 on D, cones on C, one gust, and a car on A with
// every overlay present. Shared by the render tests; all values are exact by construction.
inline constexpr double kStraight_m = 24.0;
inline constexpr double kRadius_m = 8.0;
inline constexpr double kWidth_m = 4.0;
inline constexpr double kSpacing_m = 0.25;  // centreline sample spacing

TrackScene StadiumTrack();
FrameScene StadiumFrame();

}  // namespace teleopsim::render::test
