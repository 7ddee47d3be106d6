// The GUI's state and windows under ImGui's null backend (a context, a built font atlas, frames
// that are built and never drawn): a live run, the human modes, the replay of a saved run, the
// view options and a bad setup, with no window system and no GL.
#include "app/gui/gui_app.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>

#include "app/config/config_keys.h"
#include "app/config/run_setup.h"
#include "app/config/vehicle_keys.h"
#include "app/io/csv_cursor.h"
#include "app/io/run_csv.h"
#include "physics/units.h"
#include "tests/temp_dir_test.h"

namespace teleopsim::app::gui {
namespace {

// the app tests' data, one directory up
const std::filesystem::path kShort =
    (std::filesystem::path(TELEOPSIM_TEST_DATA_DIR) / "../../data/short.toml").lexically_normal();
constexpr double kFrame_s = 1.0 / 60.0;

// ImGui's null backend: the GUI builds its windows every frame exactly as in teleopsim-gui.
class GuiAppTest : public testing_files::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1600, 900);
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  void TearDown() override {
    ImGui::DestroyContext(context_);
    TempDirTest::TearDown();
  }

  GuiApp MakeApp(const std::string& mode) const {
    GuiApp::Options options;
    options.sets = {"track.file=" + kShort.string()};
    options.save_root = dir_ / "runs";
    GuiApp app(options);
    app.form().mode = mode;
    app.form().speed_kmh = 18.0F;
    app.form().seed = 5;
    return app;
  }

  // One display frame: input, the windows, the scene.
  std::optional<render::FrameScene> Frame(GuiApp* app, const HumanControls& controls = {}) {
    ImGui::GetIO().DeltaTime = static_cast<float>(kFrame_s);
    app->Update(kFrame_s, controls);
    ImGui::NewFrame();
    app->BuildUi(1180.0F, 1600.0F, 900.0F);
    ImGui::Render();
    return app->Scene();
  }

  // Frames as fast as possible until the run ends and is saved (or 5000 frames).
  void RunUntilSaved(GuiApp* app) {
    app->SetRate(0.0F);
    for (int n = 0; n < 5000 && !app->last_saved(); ++n)
      Frame(app);
  }

  ImGuiContext* context_ = nullptr;
};

TEST_F(GuiAppTest, ALiveRunIsTheBatchRunAndIsSavedWhenItEnds) {
  GuiApp app = MakeApp("delay-stanley");
  ASSERT_TRUE(app.Start()) << app.status();
  app.SetRate(0.0F);  // as fast as possible
  for (int n = 0; n < 5000 && !app.last_saved(); ++n) {
    const auto scene = Frame(&app);
    ASSERT_TRUE(scene.has_value());
    EXPECT_TRUE(scene->delayed_pose.has_value());
  }
  ASSERT_TRUE(app.last_saved()) << app.status();
  const std::filesystem::path dir = *app.last_saved();
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.json"));
  // the same configuration as a batch run gives the same timeseries
  const Config config = ResolveWithVehicle(BuildSchema(), dir / "config.resolved.toml", {});
  const RunSetup setup = PrepareRun(config);
  const RunResult batch = RunClosedLoop(setup.track, setup.vehicle, setup.settings, false);
  EXPECT_EQ(ReadText(dir / "timeseries.csv"), FormatTimeseries(batch.timeseries));
}

TEST_F(GuiAppTest, PauseStepAndRateControlTheSimulatedTime) {
  GuiApp app = MakeApp("nodelay-lookahead");
  ASSERT_TRUE(app.Start());
  app.SetRate(2.0F);
  for (int n = 0; n < 30; ++n)
    Frame(&app);
  // 30 frames of 1/60 s at 2x: one simulated second
  EXPECT_NEAR(app.live()->time(), 1.0, 0.01);
  app.SetPaused(true);
  Frame(&app);
  const double paused_at = app.live()->time();
  Frame(&app);
  EXPECT_EQ(app.live()->time(), paused_at);
  app.StepOnce();
  EXPECT_NEAR(app.live()->time(), paused_at + 1.0 / 30.0, 1.5e-3);
  app.Reset();
  EXPECT_EQ(app.live()->time(), 0.0);
}

TEST_F(GuiAppTest, InHumanSrptTheKeysSteerTheReferenceOutline) {
  GuiApp app = MakeApp("human-srpt");
  ASSERT_TRUE(app.Start());
  app.SetRate(1.0F);
  app.view().operator_view = false;
  std::optional<render::FrameScene> scene;
  for (int n = 0; n < 60; ++n)  // one wall second holding Left
    scene = Frame(&app, {.left = true});
  EXPECT_DOUBLE_EQ(app.human_steer(), 1.0);
  ASSERT_TRUE(scene && scene->reference_pose);
  // the outline sits left of the car's heading
  const double dx = scene->reference_pose->x - scene->car.x;
  const double dy = scene->reference_pose->y - scene->car.y;
  EXPECT_GT(-std::sin(scene->car.yaw) * dx + std::cos(scene->car.yaw) * dy, 1.0);
  // released, the stick springs back to the centre
  for (int n = 0; n < 60; ++n)
    Frame(&app);
  EXPECT_DOUBLE_EQ(app.human_steer(), 0.0);
  // a restart keeps the drive so far: it is saved before the new run replaces it
  GuiApp other = MakeApp("human-direct");
  ASSERT_TRUE(other.Start());
  for (int n = 0; n < 30; ++n)
    Frame(&other, {.right = true});
  ASSERT_TRUE(other.Start());
  ASSERT_TRUE(other.last_saved());
  EXPECT_TRUE(std::filesystem::exists(*other.last_saved() / "human_input.csv"));
  // the operator's view puts the car where the person sees it: the delayed frame
  app.view().operator_view = true;
  scene = Frame(&app);
  ASSERT_TRUE(scene.has_value());
  EXPECT_FALSE(scene->delayed_pose.has_value());
  const auto saved = app.SaveLive();
  ASSERT_TRUE(saved) << app.status();
  const std::string input = ReadText(*saved / "human_input.csv");
  EXPECT_EQ(input.rfind("t,steer\n", 0), 0u);
  EXPECT_NE(input.find(",1\n"), std::string::npos);  // full left lock was sent
}

TEST_F(GuiAppTest, ASavedRunReplaysAndScrubs) {
  GuiApp app = MakeApp("delay-srpt");
  ASSERT_TRUE(app.Start());
  RunUntilSaved(&app);
  ASSERT_TRUE(app.last_saved()) << app.status();
  ASSERT_TRUE(app.Open(*app.last_saved())) << app.status();
  ASSERT_EQ(app.compared().size(), 1u);  // saved and opened: one run to compare
  EXPECT_EQ(app.compared().front().mode, "delay-srpt");
  ReplaySession* replay = app.replay();
  ASSERT_NE(replay, nullptr);
  replay->Seek(6.25);
  const auto scene = Frame(&app);
  ASSERT_TRUE(scene.has_value());
  EXPECT_DOUBLE_EQ(scene->t, 6.25);
  TrailState trail;
  const render::FrameScene expected =
      BuildFrameScene(replay->run().SampleAt(6.25), replay->run().vehicle(), replay->run().mode(),
                      replay->run().track(), &trail);
  EXPECT_DOUBLE_EQ(scene->car.x, expected.car.x);
  EXPECT_DOUBLE_EQ(scene->car.y, expected.car.y);
  EXPECT_FALSE(scene->nmpc_path.empty());
  EXPECT_FALSE(replay->plots().empty());
  EXPECT_NEAR(replay->plots().points().back().t, 6.24, 0.011);
  // playing moves the play head at the chosen rate; backwards scrubbing rebuilds the history
  app.SetPaused(false);
  app.SetRate(4.0F);
  Frame(&app);
  EXPECT_NEAR(replay->time(), 6.25 + 4.0 * kFrame_s, 1e-9);
  replay->Seek(1.0);
  EXPECT_LE(replay->plots().points().back().t, 1.0);
}

TEST_F(GuiAppTest, AComparedRunRidesAlongAsAGhost) {
  GuiApp app = MakeApp("delay-stanley");
  ASSERT_TRUE(app.Start());
  RunUntilSaved(&app);
  ASSERT_TRUE(app.last_saved());
  ASSERT_TRUE(app.SetGhost(*app.last_saved())) << app.status();
  app.form().mode = "human-direct";
  ASSERT_TRUE(app.Start());
  app.SetRate(1.0F);
  app.view().operator_view = false;
  std::optional<render::FrameScene> scene;
  for (int n = 0; n < 90; ++n)
    scene = Frame(&app);
  ASSERT_TRUE(scene && scene->compared_pose);
  const RecordedRun ghost = RecordedRun::Read(*app.last_saved());
  const render::Pose2 expected = MidWheelbase(ghost.SampleAt(scene->t).X_WV, ghost.vehicle());
  EXPECT_DOUBLE_EQ(scene->compared_pose->x, expected.x);
  EXPECT_DOUBLE_EQ(scene->compared_pose->y, expected.y);
  app.view().compared = false;
  EXPECT_FALSE(Frame(&app)->compared_pose.has_value());
  app.view().compared = true;
  app.ClearGhost();
  EXPECT_FALSE(Frame(&app)->compared_pose.has_value());
}

TEST_F(GuiAppTest, OutlineTogglesRemoveTheirOverlays) {
  GuiApp app = MakeApp("smith-lookahead");
  ASSERT_TRUE(app.Start());
  for (int n = 0; n < 20; ++n)
    Frame(&app);
  auto scene = Frame(&app);
  ASSERT_TRUE(scene && scene->predicted_pose && scene->delayed_pose);
  EXPECT_FALSE(scene->trail.empty());
  app.view().predicted = false;
  app.view().delayed = false;
  app.view().trail = false;
  scene = Frame(&app);
  EXPECT_FALSE(scene->predicted_pose.has_value());
  EXPECT_FALSE(scene->delayed_pose.has_value());
  EXPECT_TRUE(scene->trail.empty());
}

TEST_F(GuiAppTest, ABadSetupIsShownNotThrown) {
  GuiApp app = MakeApp("delay-srpt");
  app.form().downlink_gev_mu_s = 0.001F;  // a GEV whose lower bound is negative
  EXPECT_FALSE(app.Start());
  EXPECT_TRUE(app.status_is_error());
  EXPECT_NE(app.status().find("delay.downlink"), std::string::npos) << app.status();
  EXPECT_EQ(app.live(), nullptr);
  Frame(&app);  // the windows still build
  EXPECT_FALSE(app.Open(dir_ / "no_such_run"));
  EXPECT_NE(app.status().find("no_such_run"), std::string::npos) << app.status();
}

TEST(HumanStick, KeysRampAndSpringBackTheStickSetsItDirectly) {
  HumanStick stick;
  EXPECT_DOUBLE_EQ(stick.Update({.left = true}, 0.25), 0.5);
  EXPECT_DOUBLE_EQ(stick.Update({.left = true}, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(stick.Update({}, 0.25), 0.5);
  EXPECT_DOUBLE_EQ(stick.Update({.right = true}, 1.0), -1.0);
  EXPECT_DOUBLE_EQ(stick.Update({.axis = 0.05}, 0.1), -0.8);  // in the dead zone: keys rule
  EXPECT_DOUBLE_EQ(stick.Update({.axis = 1.0}, 0.1), -1.0);   // stick right: steer right
  EXPECT_NEAR(stick.Update({.axis = -0.54}, 0.1), 0.5, 1e-12);
}

TEST(PlotHistory, SamplesOnItsGridAndRestartsWhenTimeGoesBack) {
  PlotHistory plots;
  FrameSample s;
  for (int n = 0; n <= 2000; ++n) {  // 2 s of 1 ms samples
    s.t = n * 1e-3;
    s.steer_wheel = s.t;  // 1 rad/s
    plots.Add(s, 1.5);
  }
  EXPECT_EQ(plots.points().size(), 101u);
  EXPECT_NEAR(plots.points().back().steer_rate_dps, units::kDegPerRad, 1e-3);
  EXPECT_EQ(plots.points().back().solve_ms, 1.5F);
  s.t = 0.5;
  plots.Add(s, std::nullopt);
  EXPECT_EQ(plots.points().size(), 1u);
  EXPECT_EQ(plots.points().back().solve_ms, 0.0F);
}

}  // namespace
}  // namespace teleopsim::app::gui
