// Track files: what loads, and the message each kind of bad file gets.
#include <gtest/gtest.h>

#include <fstream>

#include "physics/track.h"
#include "tests/scratch_dir.h"

namespace teleopsim::physics {
namespace {

const std::filesystem::path kAssets = TELEOPSIM_ASSET_DIR;

constexpr const char* kHeader = R"(name = "t"
width_m = 4.0
regions = ["A", "B"]
)";

constexpr const char* kGoodSegments = R"(
[[segment]]
region = "A"
type = "straight"
length_m = 10.0

[[segment]]
region = "B"
type = "clothoid"
length_m = 5.0
curvature_start = 0.0
curvature_end = 0.1
)";

struct BadFile {
  const char* name;
  std::string toml;
  const char* expected;  // substring of the message after "<file>: "
};

// `n` short straights of region A, then one of region B
std::string ManySegments(int n) {
  std::string toml;
  for (int i = 0; i < n; ++i)
    toml += "[[segment]]\nregion = \"" + std::string(i + 1 < n ? "A" : "B") +
            "\"\ntype = \"straight\"\nlength_m = 1.0\n";
  return toml;
}

std::vector<BadFile> BadFiles() {
  const std::string h = kHeader;
  return {
      {"unknown_top_key", h + "widht_m = 3.0\n" + kGoodSegments, "unknown key 'widht_m'"},
      {"unknown_segment_key",
       h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = 1.0\nlenght_m = 2.0\n",
       "segment 1 (region A): unknown key 'lenght_m'"},
      {"negative_length", h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = -5.0\n",
       "segment 1 (region A): key 'length_m' must be in (0, 5000] m, got -5"},
      {"zero_length", h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = 0\n",
       "segment 1 (region A): key 'length_m' must be in (0, 5000] m, got 0"},
      {"missing_length", h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\n",
       "segment 1 (region A): missing key 'length_m'"},
      {"curvature_jump",
       h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = 1.0\n"
           "[[segment]]\nregion = \"B\"\ntype = \"arc\"\nlength_m = 1.0\ncurvature = 0.1\n",
       "segment 2 (region B): curvature is discontinuous"},
      {"clothoid_start_mismatch",
       h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = 1.0\n"
           "[[segment]]\nregion = \"B\"\ntype = \"clothoid\"\nlength_m = 1.0\n"
           "curvature_start = 0.05\ncurvature_end = 0.1\n",
       "segment 2 (region B): key 'curvature_start': curvature is discontinuous"},
      {"unknown_region", h + "[[segment]]\nregion = \"Z\"\ntype = \"straight\"\nlength_m = 1.0\n",
       "segment 1 (region Z): unknown region 'Z'"},
      {"region_out_of_order",
       h + "[[segment]]\nregion = \"B\"\ntype = \"straight\"\nlength_m = 1.0\n"
           "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = 1.0\n",
       "segment 1 (region B): region 'B' out of order: expected 'A'"},
      {"region_without_segments",
       h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = 1.0\n",
       "region 'B' has no segments"},
      {"mu_zero", h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = 1.0\nmu = 0\n",
       "segment 1 (region A): key 'mu' must be in (0, 1.5], got 0"},
      {"mu_too_high",
       h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = 1.0\nmu = 1.6\n",
       "segment 1 (region A): key 'mu' must be in (0, 1.5], got 1.6"},
      {"mu_base", std::string(kHeader) + "mu_base = -1.0\n" + kGoodSegments,
       "key 'mu_base' must be in (0, 1.5], got -1"},
      {"unknown_type", h + "[[segment]]\nregion = \"A\"\ntype = \"spiral\"\nlength_m = 1.0\n",
       "segment 1 (region A): key 'type' must be \"straight\", \"clothoid\" or \"arc\""},
      {"arc_with_clothoid_key",
       h + "[[segment]]\nregion = \"A\"\ntype = \"arc\"\nlength_m = 1.0\ncurvature = 0.1\n"
           "curvature_end = 0.1\n",
       "segment 1 (region A): key 'curvature_end' does not apply to a arc segment"},
      {"string_for_number",
       h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = \"ten\"\n",
       "segment 1 (region A): key 'length_m' must be a number"},
      {"gust_outside_segment",
       h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = 10.0\n"
           "gust = { peak_mps = 20.0, length_m = 15.0, center_m = 12.0, from = \"left\" }\n",
       "segment 1 (region A): gust: key 'center_m' must lie on the segment"},
      {"gust_side",
       h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = 10.0\n"
           "gust = { peak_mps = 20.0, length_m = 15.0, from = \"up\" }\n",
       "gust: key 'from' must be \"left\" or \"right\""},
      {"cone_outside_segment",
       h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = 10.0\n"
           "cones = [{ s_m = 11.0, offset_m = 1.0 }]\n",
       "segment 1 (region A): cone 1: key 's_m' must be in [0, length_m]"},
      {"syntax_error", h + "[[segment]\nregion = \"A\"\n", "line 4"},
      {"no_segments", h, "no segments"},
      {"duplicate_region", "name = \"t\"\nwidth_m = 4.0\nregions = [\"A\", \"A\"]\n",
       "key 'regions' names 'A' twice"},
      // names go unquoted into CSV files: one with a comma would shift every later column
      {"comma_in_region", "name = \"t\"\nwidth_m = 4.0\nregions = [\"a,b\"]\n",
       "key 'regions': each name must be 1-64 characters of A-Z a-z 0-9 _ . + - and inner spaces, "
       "got 'a,b' (',' at character 2)"},
      {"control_byte_in_name", "name = \"t\\u0001x\"\nwidth_m = 4.0\nregions = [\"A\"]\n",
       "key 'name' must be 1-64 characters of A-Z a-z 0-9 _ . + - and inner spaces, got "
       "'t\\x01x' ('\\x01' at character 2)"},
      {"quote_in_region", "name = \"t\"\nwidth_m = 4.0\nregions = [\"\\\"A\"]\n",
       "'\"' at character 1"},
      // sizes: a centreline sample per 5 mm at most, so the length bounds the memory
      {"huge_segment", h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = 1e12\n",
       "segment 1 (region A): key 'length_m' must be in (0, 5000] m, got 1e+12"},
      {"long_track",
       h + "[[segment]]\nregion = \"A\"\ntype = \"straight\"\nlength_m = 3000\n"
           "[[segment]]\nregion = \"B\"\ntype = \"straight\"\nlength_m = 3000\n",
       "the segments' 'length_m' add up to 6000 m (allowed: at most 5000 m)"},
      {"many_segments", h + ManySegments(1001),
       "key 'segment' has 1001 segments (allowed: at most 1000)"},
  };
}

TEST(TrackDef, EachBadFileGetsItsMessage) {
  const std::filesystem::path dir = testing_files::ScratchDir() / "bad_tracks";
  std::filesystem::create_directories(dir);
  const auto cases = BadFiles();
  ASSERT_GE(cases.size(), 10u);
  for (const BadFile& bad : cases) {
    const std::filesystem::path file = dir / (std::string(bad.name) + ".toml");
    std::ofstream(file) << bad.toml;
    try {
      LoadTrackDef(file);
      ADD_FAILURE() << bad.name << ": loaded without error";
    } catch (const TrackError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << bad.name << ": " << message;
      EXPECT_NE(message.find(bad.expected), std::string::npos)
          << bad.name << ": got \"" << message << "\", expected it to contain \"" << bad.expected
          << "\"";
    }
  }
}

TEST(TrackDef, UnreadableFilesSayWhy) {
  try {
    LoadTrackDef("/nonexistent/track.toml");
    ADD_FAILURE() << "a missing file loaded";
  } catch (const TrackError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/track.toml: cannot open track file: No such file or directory");
  }
  // a directory, not "missing key 'name'" from reading it as an empty file
  try {
    LoadTrackDef(kAssets / "tracks");
    ADD_FAILURE() << "a directory loaded";
  } catch (const TrackError& e) {
    EXPECT_EQ(std::string(e.what()),
              (kAssets / "tracks").string() + ": is a directory, not a track file");
  }
}

TEST(TrackDef, ThousandSegmentsLoad) {
  EXPECT_EQ(ParseTrackDef(std::string(kHeader) + ManySegments(1000), "t").segments.size(), 1000u);
}

TEST(TrackDef, GoodFileDefaultsAndValues) {
  const TrackDef def = ParseTrackDef(std::string(kHeader) + "mu_base = 0.8\n" + kGoodSegments, "t");
  ASSERT_EQ(def.segments.size(), 2u);
  EXPECT_DOUBLE_EQ(def.segments[0].mu, 0.8) << "segments inherit mu_base";
  EXPECT_EQ(def.segments[1].type, SegmentType::kClothoid);
  EXPECT_DOUBLE_EQ(def.segments[1].curvature_end, 0.1);
}

TEST(TrackDef, ShippedTracksLoad) {
  for (const char* name : {"paper.toml", "figure8.toml"}) {
    EXPECT_NO_THROW(Track::Load(kAssets / "tracks" / name)) << name;
  }
}

}  // namespace
}  // namespace teleopsim::physics
