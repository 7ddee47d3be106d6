// Fuzzes a track file (assets/tracks/*.toml) as physics::Track::Load reads it: the TOML text
// parsed and validated (ParseTrackDef), then laid out and sampled at the default spacing, and the
// queries a run starts with: the global projection of the start pose, the centreline, surface and
// wind at both ends.
#include <cstdint>
#include <string_view>

#include "physics/track.h"
#include "physics/track_def.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace physics = teleopsim::physics;
  try {
    const physics::Track track(physics::ParseTrackDef(
        std::string_view(reinterpret_cast<const char*>(data), size), "track.toml"));
    const physics::CenterlinePoint start = track.At(0.0);
    track.Project(start.p_W, start.heading);
    for (const double s : {0.0, track.length()}) {
      track.At(s);
      track.RegionAt(s);
      track.MuAt(s);
      track.WindAt(s);
    }
  } catch (const physics::TrackError&) {
    // an invalid track file: the message names the segment and the key
  }
  return 0;
}
