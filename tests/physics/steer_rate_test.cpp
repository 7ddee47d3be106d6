// The paper's steer-rate property (fig:10_steerRateRequirement, docs/design.md section 3).
#include "physics/steer_rate.h"

#include <gtest/gtest.h>

#include "physics/units.h"

namespace teleopsim::physics {
namespace {

using units::kDegPerRad;
using units::kMpsPerKmh;

const std::filesystem::path kAssets = TELEOPSIM_ASSET_DIR;

TEST(SteerRate, GradientOfAClothoidThroughZero) {
  const SteerRateParams params;
  CenterlinePoint p;
  p.sharpness = 0.02;
  EXPECT_NEAR(SteeringWheelGradient(p, params), 16.0 * 2.7 * 0.02 * kDegPerRad, 1e-12);
  p.curvature = 0.1;  // 1 + (L k)^2 = 1.0729
  EXPECT_NEAR(SteeringWheelGradient(p, params), 16.0 * 2.7 * 0.02 * kDegPerRad / 1.0729, 1e-9);
}

TEST(SteerRate, PaperTrackExceedsTheActuatorOnlyInCAndHAbove22Kmh) {
  const Track track = Track::Load(kAssets / "tracks/paper.toml");
  const SteerRateParams params;
  for (const TrackRegion& r : track.regions()) {
    const double g = MaxSteeringWheelGradient(track, r.s_start, r.s_end, params);
    // the exact maximum and the maximum over the 0.1 m samples agree
    double g_samples = 0.0;
    for (const CenterlinePoint& p : track.samples()) {
      if (p.s >= r.s_start && p.s < r.s_end) {
        g_samples = std::max(g_samples, SteeringWheelGradient(p, params));
      }
    }
    EXPECT_NEAR(g_samples, g, 1e-3 * g + 1e-12) << r.name;
    if (r.name == "C" || r.name == "H") {
      EXPECT_LE(SteerRateRequirement(g, 22.0 * kMpsPerKmh), params.limit_dps) << r.name;
      EXPECT_GT(SteerRateRequirement(g, 24.0 * kMpsPerKmh), params.limit_dps) << r.name;
    } else {
      EXPECT_LT(SteerRateRequirement(g, 26.0 * kMpsPerKmh), params.limit_dps) << r.name;
    }
  }
}

}  // namespace
}  // namespace teleopsim::physics
