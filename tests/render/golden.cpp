#include "tests/render/golden.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/gl_context.h"
#include "render/png_sink.h"

namespace teleopsim::render::test {
namespace {

const std::filesystem::path kGoldenDir = TELEOPSIM_GOLDEN_DIR;
const std::filesystem::path kFailureDir = TELEOPSIM_RENDER_ARTIFACT_DIR;
constexpr int kDiffGain = 16;  // a one-step difference shows as 16 levels

constexpr const char* kUpdateHowTo =
    "UPDATE_GOLDENS=1 UPDATE_GOLDENS_CONFIRM=yes (then review the new images before committing)";

std::string RendererText() {
  const GlInfo info = CurrentGlInfo();
  return "GL_RENDERER: " + info.renderer + "\nGL_VERSION: " + info.version + "\n";
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

GoldenAction GoldenActionFor(const char* update, const char* confirm) {
  const std::string u = update == nullptr ? "" : update;
  if (u.empty() || u == "0") {
    return GoldenAction::kCompare;
  }
  const bool confirmed = confirm != nullptr && std::string(confirm) == "yes";
  return u == "1" && confirmed ? GoldenAction::kRewrite : GoldenAction::kRefuse;
}

::testing::AssertionResult MatchesGolden(const Image& actual, const std::string& name,
                                         const CompareTolerance& tolerance) {
  const std::filesystem::path golden = kGoldenDir / (name + ".png");
  const char* update = std::getenv("UPDATE_GOLDENS");
  const char* confirm = std::getenv("UPDATE_GOLDENS_CONFIRM");
  switch (GoldenActionFor(update, confirm)) {
    case GoldenAction::kCompare:
      break;
    case GoldenAction::kRefuse:
      return ::testing::AssertionFailure()
             << "UPDATE_GOLDENS=" << update
             << " with UPDATE_GOLDENS_CONFIRM=" << (confirm == nullptr ? "(unset)" : confirm)
             << ": refusing to rewrite " << golden
             << " and refusing to compare; to rewrite the goldens run with " << kUpdateHowTo;
    case GoldenAction::kRewrite:
      WritePng(golden, actual);
      std::ofstream(kGoldenDir / "RENDERER.txt") << RendererText();
      return ::testing::AssertionSuccess() << "rewrote " << golden;
  }
  if (!std::filesystem::exists(golden)) {
    const ComparisonFiles files = WriteComparisonImages(kFailureDir, name, actual, Image(), 1);
    return ::testing::AssertionFailure()
           << "missing golden " << golden << " (actual image: " << files.actual << "); run with "
           << kUpdateHowTo << " to create it";
  }
  const Image expected = ReadPng(golden);
  const CompareResult r = CompareImages(actual, expected, tolerance);
  if (r.matches) {
    return ::testing::AssertionSuccess();
  }
  const ComparisonFiles files =
      WriteComparisonImages(kFailureDir, name, actual, expected, kDiffGain);
  return ::testing::AssertionFailure()
         << name << ": " << r.Summary() << ", allowed " << 100.0 * tolerance.max_differing_fraction
         << "% beyond " << tolerance.channel_tolerance << " levels\n  actual:   " << files.actual
         << "\n  expected: " << files.expected << "\n  diff x" << kDiffGain << ": " << files.diff
         << "\n  goldens made with:\n"
         << ReadText(kGoldenDir / "RENDERER.txt") << "  this run:\n"
         << RendererText();
}

}  // namespace teleopsim::render::test
