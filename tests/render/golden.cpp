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

bool UpdateRequested() {
  const char* v = std::getenv("UPDATE_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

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

::testing::AssertionResult MatchesGolden(const Image& actual, const std::string& name,
                                         const CompareTolerance& tolerance) {
  const std::filesystem::path golden = kGoldenDir / (name + ".png");
  if (UpdateRequested()) {
    WritePng(golden, actual);
    std::ofstream(kGoldenDir / "RENDERER.txt") << RendererText();
    return ::testing::AssertionSuccess() << "rewrote " << golden;
  }
  if (!std::filesystem::exists(golden)) {
    const ComparisonFiles files = WriteComparisonImages(kFailureDir, name, actual, Image(), 1);
    return ::testing::AssertionFailure()
           << "missing golden " << golden << " (actual image: " << files.actual
           << "); run with UPDATE_GOLDENS=1 to create it";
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
