// teleopsim-gui in a real window under Xvfb (Mesa llvmpipe through libGL): the smoke run steps
// delay-srpt for 120 frames and saves a screenshot, once with the HUD and once without, and the
// binary links libGL, never libOSMesa.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "render/png_sink.h"
#include "tests/scratch_dir.h"

namespace teleopsim {
namespace {

struct Output {
  int exit_code = -1;
  std::string text;
};

Output Shell(const std::string& command) {
  Output out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr)
    out.text += buffer;
  const int status = pclose(pipe);
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

constexpr int kWidth = 1600, kHeight = 900, kSidebar = 420;

render::Image Smoke(const std::string& name, const std::string& extra) {
  const std::filesystem::path dir = testing_files::ScratchDir() / "gui_smoke";
  std::filesystem::create_directories(dir);
  const std::filesystem::path png = dir / (name + ".png");
  std::filesystem::remove(png);
  const Output out =
      Shell(std::string(TELEOPSIM_XVFB_RUN) + " -a -s '-screen 0 1920x1080x24' " +
            TELEOPSIM_GUI_BINARY + " --headless-smoke --frames 120 --mode delay-srpt " +
            "--width 1600 --height 900 --save-root " + (dir / "runs").string() + " --screenshot " +
            png.string() + " " + extra);
  EXPECT_EQ(out.exit_code, 0) << out.text;
  EXPECT_NE(out.text.find("at t = 4.0"), std::string::npos) << out.text;  // 120 x 1/30 s
  return render::ReadPng(png);
}

// share of pixels in [x0, x1) x [y0, y1) that differ by more than `tolerance` in any channel
double Differing(const render::Image& a, const render::Image& b, int x0, int y0, int x1, int y1,
                 int tolerance = 8) {
  int differ = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const render::Rgba p = a.at(x, y), q = b.at(x, y);
      differ += std::abs(p.r - q.r) > tolerance || std::abs(p.g - q.g) > tolerance ||
                        std::abs(p.b - q.b) > tolerance
                    ? 1
                    : 0;
    }
  }
  return static_cast<double>(differ) / ((x1 - x0) * (y1 - y0));
}

TEST(GuiSmoke, AWindowStepsARunAndItsScreenshotShowsTheSceneTheHudAndTheSidebar) {
  const render::Image hud = Smoke("hud", "");
  const render::Image bare = Smoke("bare", "--no-hud");
  ASSERT_EQ(hud.width, kWidth);
  ASSERT_EQ(hud.height, kHeight);
  ASSERT_EQ(bare.width, kWidth);
  // not blank: the view holds sky, grass, road and car in many shades
  std::set<std::uint32_t> colours;
  for (int y = 0; y < kHeight; y += 3) {
    for (int x = 0; x < kWidth - kSidebar; x += 3) {
      const render::Rgba p = hud.at(x, y);
      colours.insert((p.r >> 3) << 10 | (p.g >> 3) << 5 | (p.b >> 3));
    }
  }
  EXPECT_GT(colours.size(), 60u);
  const int view = kWidth - kSidebar;
  // the HUD: its telemetry bar across the top of the view and the legend at its bottom right
  EXPECT_GT(Differing(hud, bare, 0, 0, view, 20), 0.2);
  EXPECT_GT(Differing(hud, bare, view - 160, kHeight - 40, view, kHeight), 0.05);
  // and nothing else: the same run drawn alike in the middle of the view
  EXPECT_LT(Differing(hud, bare, view / 4, kHeight / 3, 3 * view / 4, 2 * kHeight / 3), 0.01);
  // the sidebar carries the GUI's windows: text on its background
  std::set<std::uint32_t> sidebar;
  for (int y = 0; y < kHeight; y += 2) {
    for (int x = view; x < kWidth; x += 2) {
      const render::Rgba p = hud.at(x, y);
      sidebar.insert(p.r << 16 | p.g << 8 | p.b);
    }
  }
  EXPECT_GT(sidebar.size(), 20u);
}

TEST(GuiSmoke, TheBinaryLinksLibGlNeverOsMesa) {
  const Output ldd = Shell(std::string("ldd ") + TELEOPSIM_GUI_BINARY);
  ASSERT_EQ(ldd.exit_code, 0) << ldd.text;
  EXPECT_EQ(ldd.text.find("OSMesa"), std::string::npos) << ldd.text;
  EXPECT_NE(ldd.text.find("libglfw"), std::string::npos) << ldd.text;
  EXPECT_TRUE(ldd.text.find("libOpenGL") != std::string::npos ||
              ldd.text.find("libGL.so") != std::string::npos)
      << ldd.text;
}

TEST(GuiSmoke, WithoutADisplayItSaysSo) {
  const Output out = Shell(std::string("env -u DISPLAY -u WAYLAND_DISPLAY ") +
                           TELEOPSIM_GUI_BINARY + " --headless-smoke --frames 1");
  EXPECT_EQ(out.exit_code, 1) << out.text;
  EXPECT_NE(out.text.find("cannot open a display"), std::string::npos) << out.text;
}

}  // namespace
}  // namespace teleopsim
