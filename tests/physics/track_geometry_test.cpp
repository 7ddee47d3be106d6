// Closed-form checks of the centreline layout and of the paper track's design properties.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "physics/track.h"

namespace teleopsim::physics {
namespace {

constexpr double kPi = std::numbers::pi;
// Gauss-Legendre per 0.1 m step: measured error < 1e-12 m over 100 m; allow round-off growth.
constexpr double kPositionTolerance = 1e-9;  // m
const std::filesystem::path kAssets = TELEOPSIM_ASSET_DIR;

Track FromToml(const std::string& toml) {
  return Track(ParseTrackDef(toml, "inline.toml"));
}

// Fresnel integrals C(t) = int_0^t cos(pi x^2 / 2), S(t) likewise with sin, by their power series
// (an independent method from the track's quadrature).
void Fresnel(double t, double* c, double* s) {
  *c = 0.0;
  *s = 0.0;
  double term = t;  // (-1)^n (pi/2)^(2n) t^(4n+1) / (2n)!, then the sin series interleaved
  const double a = kPi / 2.0 * t * t;
  for (int k = 0; k < 60; ++k) {
    // term_k = a^k t / k!, alternating into C (even k) and S (odd k)
    const double value = term / (2.0 * k + 1.0);
    const int sign = (k / 2) % 2 == 0 ? 1 : -1;
    if (k % 2 == 0) {
      *c += sign * value;
    } else {
      *s += sign * value;
    }
    term *= a / (k + 1.0);
  }
}

TEST(TrackGeometry, ArcMatchesCircle) {
  const double radius = 10.0;
  const Track track = FromToml(R"(
name = "arc"
width_m = 4.0
regions = ["R"]
[[segment]]
region = "R"
type = "arc"
length_m = 15.707963267948966
curvature = 0.1
)");
  for (double s = 0.0; s <= track.length(); s += 0.37) {
    const CenterlinePoint p = track.At(s);
    EXPECT_NEAR(p.p_W.x(), radius * std::sin(s / radius), kPositionTolerance) << s;
    EXPECT_NEAR(p.p_W.y(), radius * (1.0 - std::cos(s / radius)), kPositionTolerance) << s;
    EXPECT_NEAR(p.heading, s / radius, 1e-12);
  }
  const CenterlinePoint end = track.samples().back();
  EXPECT_NEAR(end.p_W.x(), 10.0, kPositionTolerance);
  EXPECT_NEAR(end.p_W.y(), 10.0, kPositionTolerance);
}

TEST(TrackGeometry, ClothoidMatchesFresnelIntegrals) {
  const double sharpness = 0.02;  // 1/m^2
  const double length = 12.0;
  const Track track = FromToml(R"(
name = "clothoid"
width_m = 4.0
regions = ["R"]
[start]
heading_deg = 0.0
[[segment]]
region = "R"
type = "clothoid"
length_m = 12.0
curvature_start = 0.0
curvature_end = 0.24
)");
  const double scale = std::sqrt(kPi / sharpness);
  for (double s = 0.0; s <= length; s += 0.53) {
    double c = 0.0, sn = 0.0;
    Fresnel(s / scale, &c, &sn);
    const CenterlinePoint p = track.At(s);
    EXPECT_NEAR(p.p_W.x(), scale * c, kPositionTolerance) << s;
    EXPECT_NEAR(p.p_W.y(), scale * sn, kPositionTolerance) << s;
    EXPECT_NEAR(p.heading, 0.5 * sharpness * s * s, 1e-12);
    EXPECT_NEAR(p.curvature, sharpness * s, 1e-12);
  }
}

TEST(TrackGeometry, SamplesAreDenseAndOnSegmentBoundaries) {
  const Track track = Track::Load(kAssets / "tracks/paper.toml", 0.1);
  const auto& samples = track.samples();
  for (std::size_t i = 1; i < samples.size(); ++i) {
    EXPECT_LE(samples[i].s - samples[i - 1].s, 0.1 + 1e-12);
    EXPECT_GT(samples[i].s, samples[i - 1].s);
  }
  for (std::size_t seg = 0; seg < track.def().segments.size(); ++seg) {
    const double s0 = track.segment_start(static_cast<int>(seg));
    const auto it = std::find_if(samples.begin(), samples.end(), [&](const CenterlinePoint& p) {
      return std::abs(p.s - s0) < 1e-9;
    });
    EXPECT_NE(it, samples.end()) << "no sample at the start of segment " << seg;
  }
}

TEST(PaperTrack, LengthRegionsAndContinuity) {
  const Track track = Track::Load(kAssets / "tracks/paper.toml");
  EXPECT_NEAR(track.length(), 438.0, 0.5);
  std::string order;
  for (const auto& r : track.regions())
    order += r.name;
  EXPECT_EQ(order, "ABCDEFGH");
  EXPECT_DOUBLE_EQ(track.regions().front().s_start, 0.0);
  for (std::size_t i = 1; i < track.regions().size(); ++i) {
    EXPECT_DOUBLE_EQ(track.regions()[i].s_start, track.regions()[i - 1].s_end);
  }
  // curvature continuous: between neighbouring samples it changes only by the clothoid's slope
  const auto& samples = track.samples();
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double ds = samples[i].s - samples[i - 1].s;
    EXPECT_LE(std::abs(samples[i].curvature - samples[i - 1].curvature), 0.0229 * ds + 1e-6)
        << "at s = " << samples[i].s;
  }
}

// Smallest radius and its mu per region: the friction-demand design of docs/design.md section 3.
TEST(PaperTrack, CornersAndSurfaces) {
  const Track track = Track::Load(kAssets / "tracks/paper.toml");
  struct Expect {
    std::string region;
    double radius;
    double mu;
  };
  for (const Expect& e : std::vector<Expect>{
           {"A", 15.0, 1.0}, {"B", 8.0, 0.7}, {"D", 12.0, 0.5}, {"G", 10.0, 0.33}}) {
    double k_max = 0.0;
    double mu_min = 2.0;
    for (const auto& p : track.samples()) {
      if (track.regions()[track.RegionAt(p.s)].name != e.region)
        continue;
      k_max = std::max(k_max, std::abs(p.curvature));
      mu_min = std::min(mu_min, track.MuAt(p.s));
    }
    EXPECT_NEAR(1.0 / k_max, e.radius, 1e-3) << e.region;
    EXPECT_DOUBLE_EQ(mu_min, e.mu) << e.region;
  }
  // the U-turn of G turns the track round (the file rounds arc lengths to 1 mm: 1e-4 rad)
  const TrackRegion& g = track.regions()[6];
  EXPECT_NEAR(track.At(g.s_end).heading - track.At(g.s_start).heading, kPi, 1e-4);
}

TEST(PaperTrack, DoubleLaneChangeAndSlalomGeometry) {
  const Track track = Track::Load(kAssets / "tracks/paper.toml");
  const TrackRegion& c = track.regions()[2];
  const CenterlinePoint entry = track.At(c.s_start);
  const Eigen::Vector2d left(-std::sin(entry.heading), std::cos(entry.heading));
  double offset = 0.0;
  for (const auto& p : track.samples()) {
    if (p.s >= c.s_start && p.s <= c.s_end) {
      offset = std::max(offset, (p.p_W - entry.p_W).dot(left));
    }
  }
  EXPECT_NEAR(offset, 3.5, 0.05) << "lane change offset";
  EXPECT_NEAR(WrapAngle(track.At(c.s_end).heading - entry.heading), 0.0, 1e-9);
  EXPECT_NEAR((track.At(c.s_end).p_W - entry.p_W).dot(left), 0.0, 1e-6);

  // the five slalom cones stand on one line, and the path passes each at 1.1-1.25 m
  std::vector<TrackCone> slalom;
  int c_cones = 0;
  for (const TrackCone& cone : track.cones()) {
    const std::string& region = track.regions()[track.RegionAt(cone.s)].name;
    if (region == "H")
      slalom.push_back(cone);
    if (region == "C")
      ++c_cones;
  }
  EXPECT_EQ(c_cones, 16);
  ASSERT_EQ(slalom.size(), 5u);
  const Eigen::Vector2d dir = (slalom[3].p_W - slalom[1].p_W).normalized();
  const Eigen::Vector2d normal(-dir.y(), dir.x());
  for (const TrackCone& cone : slalom) {
    EXPECT_NEAR((cone.p_W - slalom[1].p_W).dot(normal), 0.0, 0.03) << "cone at s " << cone.s;
    EXPECT_GE(std::abs(cone.offset_m), 1.1);
    EXPECT_LE(std::abs(cone.offset_m), 1.25);
  }
}

TEST(PaperTrack, GustsBlowAcrossTheRoadFromOppositeSides) {
  const Track track = Track::Load(kAssets / "tracks/paper.toml");
  ASSERT_EQ(track.gusts().size(), 2u);
  const TrackGust& e = track.gusts()[0];
  const TrackGust& f = track.gusts()[1];
  EXPECT_EQ(track.regions()[track.RegionAt(e.center_s)].name, "E");
  EXPECT_EQ(track.regions()[track.RegionAt(f.center_s)].name, "F");
  const CenterlinePoint pe = track.At(e.center_s);
  const Eigen::Vector2d left(-std::sin(pe.heading), std::cos(pe.heading));
  const Eigen::Vector2d wind_e = track.WindAt(e.center_s);
  const Eigen::Vector2d wind_f = track.WindAt(f.center_s);
  // E blows from the left (toward the right), F the other way; each peaks near 20 m/s
  EXPECT_LT(wind_e.dot(left), -19.0);
  EXPECT_GT(wind_f.dot(left), 19.0);
  EXPECT_NEAR(wind_e.dot(Eigen::Vector2d(std::cos(pe.heading), std::sin(pe.heading))), 0.0, 1e-9);
  // Chinese hat: one decay length from the centre the gust is down to 1/e
  const double peak = e.def.peak_mps;
  EXPECT_NEAR(
      std::abs(track.WindAt(e.center_s - e.def.length_m).dot(left)),
      peak * std::exp(-1.0) -
          f.def.peak_mps * std::exp(-(f.center_s - e.center_s + e.def.length_m) / f.def.length_m),
      1e-9);
}

}  // namespace
}  // namespace teleopsim::physics
