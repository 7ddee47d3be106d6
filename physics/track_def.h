#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace teleopsim::physics {

// A track as written in its file (assets/tracks/*.toml): a start pose and a chain of segments.
// Curvature is signed, left turns positive, in 1/m; lengths are arc lengths in m.

enum class SegmentType { kStraight, kClothoid, kArc };

// A spatially fixed crosswind gust with the "Chinese hat" profile of EN 14067-6:
// U(s) = base + (peak - base) * exp(-|s - s_center| / length), blowing across the road as it is at
// s_center. It acts wherever the car is, decaying with the along-track distance from its centre.
struct GustDef {
  double peak_mps = 20.0;  // across-road wind speed at the centre, m/s (20-25 typ)
  double base_mps = 0.0;   // across-road wind speed far from the centre, m/s
  double length_m = 15.0;  // decay length L_g, m (15-30 typ)
  double center_m = 0.0;   // centre, arc length from the start of its segment, m
  int from_side = +1;      // +1: blows from the left of the road to the right; -1: the other way
};

// A traffic cone placed relative to the centreline.
struct ConeDef {
  double s_m = 0.0;       // arc length from the start of its segment, m
  double offset_m = 0.0;  // lateral offset from the centreline, left positive, m
};

struct SegmentDef {
  SegmentType type = SegmentType::kStraight;
  std::string region;            // one of TrackDef::regions
  double length_m = 0.0;         // > 0
  double curvature_start = 0.0;  // 1/m; equals curvature_end except for clothoids
  double curvature_end = 0.0;    // 1/m
  double mu = 1.0;               // peak tyre-road friction on this segment, (0, 1.5]
  std::optional<GustDef> gust;
  std::vector<ConeDef> cones;
};

struct TrackDef {
  std::string name;
  std::filesystem::path source;  // file it was loaded from (for messages)
  double width_m = 5.0;          // paved width, m
  double mu_base = 1.0;          // default segment mu
  double start_x_m = 0.0;        // start pose of the centreline in the world frame W
  double start_y_m = 0.0;
  double start_heading_rad = 0.0;
  std::vector<std::string> regions;  // names in driving order
  std::vector<SegmentDef> segments;
};

// Thrown for any invalid track file; the message names the file, the segment and the key.
class TrackError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Loads and validates a track file. Rejects unknown keys, non-positive lengths, curvature jumps
// between consecutive segments (> 1e-6 1/m), unknown or out-of-order regions, mu outside (0, 1.5],
// and gusts or cones that do not fit their segment.
TrackDef LoadTrackDef(const std::filesystem::path& file);

// Same, from TOML text (`source` names it in messages).
TrackDef ParseTrackDef(std::string_view toml_text, const std::filesystem::path& source);

}  // namespace teleopsim::physics
