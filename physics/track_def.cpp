#include "physics/track_def.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

namespace teleopsim::physics {
namespace {

constexpr double kCurvatureJumpTolerance = 1e-6;  // 1/m; files round 1/R to ~10 digits
constexpr double kMaxMu = 1.5;
constexpr double kMaxConeOffset = 20.0;  // m
// Longer than any real circuit (the Nordschleife is 20.8 km); bounds the samples a Track holds,
// 10 M at the finest spacing the configuration allows (0.005 m), and keeps their count an int.
constexpr double kMaxTrackLength = 50000.0;  // m

// Collects the context of a message: "FILE: segment 3 (region B): ".
class Where {
 public:
  explicit Where(const std::filesystem::path& file) : prefix_(file.string() + ": ") {}
  Where Segment(int index_1based, const std::string& region) const {
    Where w = *this;
    w.prefix_ += "segment " + std::to_string(index_1based);
    if (!region.empty())
      w.prefix_ += " (region " + region + ")";
    w.prefix_ += ": ";
    return w;
  }
  Where Sub(const std::string& what) const {
    Where w = *this;
    w.prefix_ += what + ": ";
    return w;
  }
  [[noreturn]] void Fail(const std::string& message) const { throw TrackError(prefix_ + message); }

 private:
  std::string prefix_;
};

std::string Quote(std::string_view key) {
  return "key '" + std::string(key) + "'";
}

void RejectUnknownKeys(const toml::table& table, const std::set<std::string>& allowed,
                       const Where& where) {
  for (const auto& [key, value] : table) {
    if (!allowed.contains(std::string(key.str()))) {
      std::string list;
      for (const auto& a : allowed)
        list += (list.empty() ? "" : ", ") + a;
      where.Fail("unknown " + Quote(key.str()) + " (allowed: " + list + ")");
    }
  }
}

double RequireNumber(const toml::table& table, std::string_view key, const Where& where) {
  const toml::node* node = table.get(key);
  if (node == nullptr)
    where.Fail("missing " + Quote(key));
  if (auto v = node->value<double>(); v && node->is_number()) {
    if (!std::isfinite(*v))
      where.Fail(Quote(key) + " must be a finite number");
    return *v;
  }
  where.Fail(Quote(key) + " must be a number");
}

double OptionalNumber(const toml::table& table, std::string_view key, double fallback,
                      const Where& where) {
  return table.contains(key) ? RequireNumber(table, key, where) : fallback;
}

std::string RequireString(const toml::table& table, std::string_view key, const Where& where) {
  const toml::node* node = table.get(key);
  if (node == nullptr)
    where.Fail("missing " + Quote(key));
  if (auto v = node->value<std::string>(); v && node->is_string())
    return *v;
  where.Fail(Quote(key) + " must be a string");
}

const toml::table& RequireTable(const toml::node& node, std::string_view what, const Where& where) {
  if (const toml::table* t = node.as_table())
    return *t;
  where.Fail(std::string(what) + " must be a table");
}

void CheckMu(double mu, std::string_view key, const Where& where) {
  if (!(mu > 0.0 && mu <= kMaxMu)) {
    std::ostringstream msg;
    msg << Quote(key) << " must be in (0, 1.5], got " << mu;
    where.Fail(msg.str());
  }
}

GustDef ParseGust(const toml::node& node, double segment_length, const Where& where) {
  const toml::table& t = RequireTable(node, "key 'gust'", where);
  RejectUnknownKeys(t, {"peak_mps", "base_mps", "length_m", "center_m", "from"}, where);
  GustDef g;
  g.peak_mps = RequireNumber(t, "peak_mps", where);
  g.base_mps = OptionalNumber(t, "base_mps", 0.0, where);
  g.length_m = RequireNumber(t, "length_m", where);
  g.center_m = OptionalNumber(t, "center_m", 0.5 * segment_length, where);
  const std::string from = RequireString(t, "from", where);
  if (from == "left") {
    g.from_side = +1;
  } else if (from == "right") {
    g.from_side = -1;
  } else {
    where.Fail("key 'from' must be \"left\" or \"right\", got \"" + from + "\"");
  }
  if (!(g.length_m > 0.0))
    where.Fail("key 'length_m' must be > 0");
  if (g.peak_mps < 0.0 || g.base_mps < 0.0 || g.peak_mps > 60.0 || g.base_mps > 60.0) {
    where.Fail("keys 'peak_mps' and 'base_mps' must be in [0, 60] m/s");
  }
  if (g.center_m < 0.0 || g.center_m > segment_length) {
    where.Fail("key 'center_m' must lie on the segment, in [0, length_m]");
  }
  return g;
}

std::vector<ConeDef> ParseCones(const toml::node& node, double segment_length, const Where& where) {
  const toml::array* array = node.as_array();
  if (array == nullptr)
    where.Fail("key 'cones' must be an array of {s_m, offset_m} tables");
  std::vector<ConeDef> cones;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const Where w = where.Sub("cone " + std::to_string(i + 1));
    const toml::table& t = RequireTable((*array)[i], "a cone", w);
    RejectUnknownKeys(t, {"s_m", "offset_m"}, w);
    ConeDef c{RequireNumber(t, "s_m", w), RequireNumber(t, "offset_m", w)};
    if (c.s_m < 0.0 || c.s_m > segment_length)
      w.Fail("key 's_m' must be in [0, length_m]");
    if (std::abs(c.offset_m) > kMaxConeOffset)
      w.Fail("key 'offset_m' must be in [-20, 20] m");
    cones.push_back(c);
  }
  return cones;
}

SegmentDef ParseSegment(const toml::table& t, const TrackDef& track, const Where& file_where,
                        int index) {
  const std::string region = t.contains("region") ? t["region"].value_or(std::string()) : "";
  const Where where = file_where.Segment(index, region);
  RejectUnknownKeys(t,
                    {"region", "type", "length_m", "curvature", "curvature_start", "curvature_end",
                     "mu", "gust", "cones"},
                    where);
  SegmentDef seg;
  seg.region = RequireString(t, "region", where);
  const std::string type = RequireString(t, "type", where);
  seg.length_m = RequireNumber(t, "length_m", where);
  if (!(seg.length_m > 0.0)) {
    std::ostringstream msg;
    msg << "key 'length_m' must be > 0, got " << seg.length_m;
    where.Fail(msg.str());
  }
  auto forbid = [&](std::initializer_list<std::string_view> keys) {
    for (std::string_view k : keys) {
      if (t.contains(k))
        where.Fail(Quote(k) + " does not apply to a " + type + " segment");
    }
  };
  if (type == "straight") {
    seg.type = SegmentType::kStraight;
    forbid({"curvature", "curvature_start", "curvature_end"});
  } else if (type == "arc") {
    seg.type = SegmentType::kArc;
    forbid({"curvature_start", "curvature_end"});
    seg.curvature_start = seg.curvature_end = RequireNumber(t, "curvature", where);
    if (seg.curvature_start == 0.0)
      where.Fail("key 'curvature' of an arc must not be 0");
  } else if (type == "clothoid") {
    seg.type = SegmentType::kClothoid;
    forbid({"curvature"});
    seg.curvature_start = RequireNumber(t, "curvature_start", where);
    seg.curvature_end = RequireNumber(t, "curvature_end", where);
  } else {
    where.Fail("key 'type' must be \"straight\", \"clothoid\" or \"arc\", got \"" + type + "\"");
  }
  seg.mu = OptionalNumber(t, "mu", track.mu_base, where);
  CheckMu(seg.mu, "mu", where);
  if (const toml::node* g = t.get("gust"))
    seg.gust = ParseGust(*g, seg.length_m, where.Sub("gust"));
  if (const toml::node* c = t.get("cones"))
    seg.cones = ParseCones(*c, seg.length_m, where);
  return seg;
}

void CheckRegions(const TrackDef& track, const Where& where) {
  std::size_t next = 0;  // index into track.regions of the region expected next
  for (std::size_t i = 0; i < track.segments.size(); ++i) {
    const std::string& r = track.segments[i].region;
    const Where w = where.Segment(static_cast<int>(i + 1), r);
    auto it = std::find(track.regions.begin(), track.regions.end(), r);
    if (it == track.regions.end())
      w.Fail("unknown region '" + r + "' (not in 'regions')");
    const auto index = static_cast<std::size_t>(it - track.regions.begin());
    if (next > 0 && index == next - 1)
      continue;
    if (index != next) {
      w.Fail("region '" + r + "' out of order: expected '" +
             (next < track.regions.size() ? track.regions[next] : track.regions.back()) + "'");
    }
    ++next;
  }
  if (next != track.regions.size()) {
    where.Fail("region '" + track.regions[next] + "' has no segments");
  }
}

void CheckCurvatureContinuity(const TrackDef& track, const Where& where) {
  for (std::size_t i = 1; i < track.segments.size(); ++i) {
    const SegmentDef& prev = track.segments[i - 1];
    const SegmentDef& seg = track.segments[i];
    const double jump = seg.curvature_start - prev.curvature_end;
    if (std::abs(jump) > kCurvatureJumpTolerance) {
      std::ostringstream msg;
      msg << "curvature is discontinuous: it starts at " << seg.curvature_start
          << " 1/m but segment " << i << " ends at " << prev.curvature_end
          << " 1/m (insert a clothoid)";
      where.Segment(static_cast<int>(i + 1), seg.region)
          .Fail(seg.type == SegmentType::kClothoid ? "key 'curvature_start': " + msg.str()
                                                   : msg.str());
    }
  }
}

}  // namespace

TrackDef ParseTrackDef(std::string_view toml_text, const std::filesystem::path& source) {
  const Where where(source);
  toml::table root;
  try {
    root = toml::parse(toml_text, source.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << "line " << e.source().begin.line << ", column " << e.source().begin.column << ": "
        << e.description();
    where.Fail(msg.str());
  }
  RejectUnknownKeys(root, {"name", "width_m", "mu_base", "regions", "start", "segment"}, where);
  TrackDef track;
  track.source = source;
  track.name = RequireString(root, "name", where);
  track.width_m = RequireNumber(root, "width_m", where);
  if (!(track.width_m > 0.0 && track.width_m <= 50.0)) {
    where.Fail("key 'width_m' must be in (0, 50] m");
  }
  track.mu_base = OptionalNumber(root, "mu_base", 1.0, where);
  CheckMu(track.mu_base, "mu_base", where);

  const toml::array* regions = root["regions"].as_array();
  if (regions == nullptr || regions->empty()) {
    where.Fail("key 'regions' must be a non-empty array of names");
  }
  for (const toml::node& r : *regions) {
    auto name = r.value<std::string>();
    if (!name || name->empty())
      where.Fail("key 'regions' must hold non-empty strings");
    if (std::find(track.regions.begin(), track.regions.end(), *name) != track.regions.end()) {
      where.Fail("key 'regions' names '" + *name + "' twice");
    }
    track.regions.push_back(*name);
  }

  if (const toml::node* start = root.get("start")) {
    const Where w = where.Sub("start");
    const toml::table& t = RequireTable(*start, "key 'start'", w);
    RejectUnknownKeys(t, {"x_m", "y_m", "heading_deg"}, w);
    track.start_x_m = OptionalNumber(t, "x_m", 0.0, w);
    track.start_y_m = OptionalNumber(t, "y_m", 0.0, w);
    // not * units::kRadPerDeg: for some headings that rounds differently, and results would change
    track.start_heading_rad = OptionalNumber(t, "heading_deg", 0.0, w) * std::numbers::pi / 180.0;
  }

  const toml::array* segments = root["segment"].as_array();
  if (segments == nullptr || segments->empty()) {
    where.Fail("no segments: add [[segment]] tables");
  }
  for (std::size_t i = 0; i < segments->size(); ++i) {
    const int index = static_cast<int>(i + 1);
    const toml::table& t =
        RequireTable((*segments)[i], "each [[segment]]", where.Segment(index, ""));
    track.segments.push_back(ParseSegment(t, track, where, index));
  }
  double length = 0.0;
  for (const SegmentDef& seg : track.segments)
    length += seg.length_m;
  if (!(length <= kMaxTrackLength)) {
    std::ostringstream msg;
    msg << "the segments' lengths add up to " << length << " m, more than the 50000 m allowed";
    where.Fail(msg.str());
  }
  CheckRegions(track, where);
  CheckCurvatureContinuity(track, where);
  return track;
}

TrackDef LoadTrackDef(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw TrackError(file.string() + ": cannot open track file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseTrackDef(text.str(), file);
}

}  // namespace teleopsim::physics
