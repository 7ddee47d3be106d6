#pragma once

#include <cstdint>

namespace teleopsim::render {

// An 8-bit sRGB colour with straight alpha.
struct Rgba {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;

  friend bool operator==(const Rgba&, const Rgba&) = default;
};

// One place for every colour, so the legend always matches the drawing. The overlay colours are
// saturated and far apart in hue so that probes and viewers tell them apart at a glance.
namespace palette {

inline constexpr Rgba kSky{170, 196, 222, 255};
inline constexpr Rgba kGround{92, 128, 76, 255};
inline constexpr Rgba kRoadHighMu{72, 72, 78, 255};    // mu >= 1
inline constexpr Rgba kRoadLowMu{150, 196, 232, 255};  // mu <= 0.3 (ice-like)
inline constexpr Rgba kEdge{245, 245, 245, 255};
inline constexpr Rgba kCenterline{245, 245, 245, 255};
inline constexpr Rgba kCone{255, 110, 20, 255};
inline constexpr Rgba kGust{160, 230, 255, 100};
inline constexpr Rgba kWind{160, 230, 255, 255};
inline constexpr Rgba kCarBody{200, 30, 40, 255};
inline constexpr Rgba kCarCabin{60, 70, 90, 255};
inline constexpr Rgba kWheel{20, 20, 20, 255};

// overlays, shown in the legend
inline constexpr Rgba kDelayedPose{255, 0, 255, 255};     // magenta
inline constexpr Rgba kPredictedPose{0, 255, 255, 255};   // cyan
inline constexpr Rgba kReferencePose{255, 230, 0, 255};   // yellow
inline constexpr Rgba kNmpcPath{0, 230, 60, 255};         // green
inline constexpr Rgba kTrail{40, 80, 255, 255};           // blue
inline constexpr Rgba kComparedPose{255, 255, 255, 255};  // white

}  // namespace palette
}  // namespace teleopsim::render
