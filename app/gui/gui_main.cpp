// teleopsim-gui: watch, steer and compare teleoperation runs live. A GLFW window with the same
// renderer, scene and HUD as the headless video, a Dear ImGui sidebar (GuiApp), keyboard and
// gamepad input for the human modes. `--headless-smoke` steps a run for a fixed number of frames
// at a fixed frame time and saves a screenshot (the CI smoke test under Xvfb).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <limits>
#include <memory>

#include "app/gui/glfw_context.h"
#include "app/gui/gui_app.h"
#include "render/gl_api.h"
#include "render/imgui_gl_renderer.h"
#include "render/png_sink.h"
#include "render/renderer.h"

namespace teleopsim::app::gui {
namespace {

constexpr int kSidebar_px = 420;
constexpr double kSmokeFrame_s = 1.0 / 30.0;  // the smoke test's fixed frame time
constexpr int kMsaaSamples = 4;

struct Args {
  std::string config_file;
  std::vector<std::string> sets;
  std::string open_dir;
  std::string ghost_dir;
  std::string mode;
  double speed_kmh = 0.0;
  double rate = 1.0;
  std::string save_root = "gui_runs";
  int width = 1600;
  int height = 900;
  bool smoke = false;
  int frames = 120;
  std::string screenshot;
  bool no_hud = false;
};

HumanControls ReadControls(GLFWwindow* window) {
  HumanControls c;
  if (ImGui::GetIO().WantCaptureKeyboard)
    return c;  // typing in a text field steers nothing
  const auto down = [window](int key) { return glfwGetKey(window, key) == GLFW_PRESS; };
  c.left = down(GLFW_KEY_LEFT) || down(GLFW_KEY_A);
  c.right = down(GLFW_KEY_RIGHT) || down(GLFW_KEY_D);
  GLFWgamepadstate pad;
  if (glfwJoystickIsGamepad(GLFW_JOYSTICK_1) && glfwGetGamepadState(GLFW_JOYSTICK_1, &pad)) {
    c.axis = pad.axes[GLFW_GAMEPAD_AXIS_LEFT_X];
  } else if (glfwJoystickPresent(GLFW_JOYSTICK_1)) {
    int count = 0;
    const float* axes = glfwGetJoystickAxes(GLFW_JOYSTICK_1, &count);
    if (count > 0)
      c.axis = axes[0];
  }
  return c;
}

int Run(const Args& args) {
  glfwSetErrorCallback([](int code, const char* text) {
    std::fprintf(stderr, "teleopsim-gui: GLFW error %d: %s\n", code, text);
  });
  if (glfwInit() == GLFW_FALSE) {
    std::fprintf(stderr,
                 "teleopsim-gui: cannot open a display (is DISPLAY set? in a headless "
                 "shell use xvfb-run)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(args.width, args.height, "teleopsim", nullptr, nullptr);
  if (window == nullptr) {
    std::fprintf(stderr, "teleopsim-gui: cannot create a GL 3.3 core window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(args.smoke ? 0 : 1);
  GlfwContext context(window, kSidebar_px);

  ImGuiContext* ui = ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to remember
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  int status = 0;
  {
    render::ImGuiGlRenderer ui_renderer;
    GuiApp::Options options;
    if (!args.config_file.empty())
      options.scenario = args.config_file;
    options.sets = args.sets;
    options.save_root = args.save_root;
    if (args.smoke)
      options.frame_budget_s = std::numeric_limits<double>::infinity();
    GuiApp app(options);
    if (!args.mode.empty())
      app.form().mode = args.mode;
    if (args.speed_kmh > 0.0)
      app.form().speed_kmh = static_cast<float>(args.speed_kmh);
    app.SetRate(static_cast<float>(args.rate));
    if (!args.ghost_dir.empty() && !app.SetGhost(args.ghost_dir))
      std::fprintf(stderr, "teleopsim-gui: %s\n", app.status().c_str());
    if (!args.open_dir.empty())
      app.Open(args.open_dir);
    else if (args.smoke)
      app.Start();
    if (args.smoke && !app.live() && !app.replay()) {
      std::fprintf(stderr, "teleopsim-gui: %s\n", app.status().c_str());
      status = 1;
    }

    std::unique_ptr<render::Renderer> renderer;
    int renderer_w = 0, renderer_h = 0, track_version = -1;
    auto last = std::chrono::steady_clock::now();
    for (int frame = 0; status == 0 && glfwWindowShouldClose(window) == GLFW_FALSE; ++frame) {
      glfwPollEvents();
      const auto now = std::chrono::steady_clock::now();
      const double wall_s =
          args.smoke ? kSmokeFrame_s : std::chrono::duration<double>(now - last).count();
      last = now;
      app.Update(std::min(wall_s, 0.1), ReadControls(window));

      // the 3D view and its HUD, drawn by the same renderer as the video
      const int view_w = context.width(), view_h = context.height();
      if (!renderer || renderer_w != view_w || renderer_h != view_h) {
        render::RenderConfig config;
        config.width = renderer_w = view_w;
        config.height = renderer_h = view_h;
        config.msaa_samples = kMsaaSamples;
        config.hud.show_panel = config.hud.show_legend = !args.no_hud;
        renderer = std::make_unique<render::Renderer>(&context, config);
        track_version = -1;
      }
      if (track_version != app.track_version()) {
        renderer->SetTrack(app.track_scene());
        track_version = app.track_version();
      }
      const int fb_w = context.framebuffer_width();
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, fb_w, view_h);
      glClearColor(0.1F, 0.11F, 0.13F, 1.0F);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      if (const std::optional<render::FrameScene> scene = app.Scene())
        renderer->Render(*scene, app.view().camera);

      // the sidebar on top, in the GUI's own ImGui context
      ImGui::SetCurrentContext(ui);
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      const ImGuiIO& io = ImGui::GetIO();
      const float scale = io.DisplaySize.x / static_cast<float>(std::max(fb_w, 1));
      app.BuildUi(static_cast<float>(view_w) * scale, io.DisplaySize.x, io.DisplaySize.y);
      if (!io.WantCaptureKeyboard && ImGui::IsKeyPressed(GLFW_KEY_SPACE))
        app.SetPaused(!app.paused());
      if (!io.WantCaptureKeyboard && ImGui::IsKeyPressed(GLFW_KEY_N))
        app.StepOnce();
      ImGui::Render();
      glViewport(0, 0, fb_w, view_h);
      ui_renderer.Render(*ImGui::GetDrawData(), fb_w, view_h);

      if (args.smoke && frame + 1 >= args.frames) {
        if (!args.screenshot.empty()) {
          render::Image image;
          render::ReadDefaultFramebuffer(fb_w, view_h, &image);
          render::WritePng(args.screenshot, image);
          std::printf("wrote %s (%dx%d) at t = %.2f s\n", args.screenshot.c_str(), fb_w, view_h,
                      app.live() ? app.live()->time() : app.replay()->time());
        }
        break;
      }
      context.SwapBuffers();
    }
    renderer.reset();
  }
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(ui);
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}

}  // namespace
}  // namespace teleopsim::app::gui

int main(int argc, char** argv) {
  teleopsim::app::gui::Args args;
  CLI::App cli{"teleopsim-gui: watch, steer and compare vehicle teleoperation runs"};
  cli.add_option("--config", args.config_file, "scenario file (assets/scenarios/*.toml)")
      ->check(CLI::ExistingFile);
  cli.add_option("--set", args.sets, "override one key, key=value (repeatable)")->take_all();
  cli.add_option("--mode", args.mode, "mode to start with");
  cli.add_option("--speed", args.speed_kmh, "V_ref to start with, km/h")
      ->check(CLI::Range(0.1, 60.0));
  cli.add_option("--rate", args.rate,
                 "simulated over wall time, 0.25..8, or 0: as fast as possible")
      ->check(CLI::IsMember({0.0, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0}));
  cli.add_option("--open", args.open_dir, "replay this run directory")
      ->check(CLI::ExistingDirectory);
  cli.add_option("--ghost", args.ghost_dir, "show this finished run's car as a ghost")
      ->check(CLI::ExistingDirectory);
  cli.add_option("--save-root", args.save_root, "where finished runs are saved (default gui_runs)");
  cli.add_option("--width", args.width, "window width, px")->check(CLI::Range(640, 8192));
  cli.add_option("--height", args.height, "window height, px")->check(CLI::Range(360, 8192));
  cli.add_flag("--headless-smoke", args.smoke,
               "start the run, step it --frames frames of 1/30 s and exit (CI)");
  cli.add_option("--frames", args.frames, "frames of --headless-smoke")
      ->check(CLI::Range(1, 100000));
  cli.add_option("--screenshot", args.screenshot, "--headless-smoke: save the last frame as PNG");
  cli.add_flag("--no-hud", args.no_hud, "draw the 3D view without the HUD");
  CLI11_PARSE(cli, argc, argv);
  try {
    return teleopsim::app::gui::Run(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleopsim-gui: %s\n", e.what());
    return 1;
  }
}
