#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/human_stick.h"
#include "app/gui/live_session.h"
#include "app/gui/replay_session.h"
#include "app/io/run_comparison.h"
#include "app/io/scene_builder.h"
#include "render/camera.h"
#include "render/scene.h"

namespace teleopsim::app::gui {

// What a run is made of, as the setup panel edits it; turned into --set assignments on top of
// the scenario file, so the GUI accepts exactly what `teleopsim run` accepts.
struct RunForm {
  std::string mode = "delay-srpt";
  float speed_kmh = 20.0F;  // V_ref
  int seed = 1;
  std::string track_file;
  std::string vehicle_file;
  std::string downlink_kind = "gev";  // gev or constant
  float downlink_gev_mu_s = 0.2F;
  float downlink_gev_sigma_s = 0.009F;
  float downlink_gev_xi = 0.29F;
  float downlink_constant_s = 0.2F;
  float uplink_constant_s = 0.06F;
  float delay_scale = 1.0F;  // both links

  std::vector<std::string> Sets() const;
  // The fields as a resolved configuration shows them.
  static RunForm From(const Config& config);
};

// Which overlays are drawn and from where.
struct ViewOptions {
  render::CameraMode camera = render::CameraMode::kChase;
  bool delayed = true;
  bool predicted = true;
  bool reference = true;
  bool nmpc_path = true;
  bool trail = true;
  bool compared = true;  // the ghost of the run chosen under "Compare runs"
  // Human modes: the camera and car follow what the person sees (the newest delayed frame),
  // never the car's true pose.
  bool operator_view = true;
};

// The GUI's state and windows, free of any window system: teleopsim-gui feeds it input and
// draws its scene; tests drive it under ImGui's null backend.
class GuiApp {
 public:
  struct Options {
    std::optional<std::filesystem::path> scenario;  // --config
    std::vector<std::string> sets;                  // --set, on top of the form
    std::filesystem::path save_root = "gui_runs";   // run directories are written under it
    // Wall time one display frame may spend stepping the run, s; what does not fit is dropped so
    // the window stays responsive. Infinite: every frame steps all its simulated time, however
    // slow the machine (the smoke test, whose result must not depend on load).
    double frame_budget_s = 0.030;
  };
  // Rate choices of simulated to wall time; 0 is as fast as possible.
  static constexpr float kRates[] = {0.25F, 0.5F, 1.0F, 2.0F, 4.0F, 8.0F, 0.0F};

  explicit GuiApp(Options options);

  // Actions of the buttons (public for teleopsim-gui's flags and for tests).
  bool Start();  // a new live run from the form; false (and the error shown) if it is invalid
  void SetPaused(bool paused) { paused_ = paused; }
  void StepOnce();
  void Reset() { Start(); }
  std::optional<std::filesystem::path> SaveLive();  // ends the live run and writes it
  bool Open(const std::filesystem::path& dir);      // replays a run directory
  void SetRate(float rate) { rate_ = rate; }
  // Shows a finished run's car as a ghost outline at the same simulated time, on the same track.
  bool SetGhost(const std::filesystem::path& dir);
  void ClearGhost() { ghost_.reset(); }

  // Once per display frame: the person's input and the live run or replay moved on.
  void Update(double wall_s, const HumanControls& controls);
  // The windows, in the current ImGui frame; the 3D view is [0, view_width) px wide.
  void BuildUi(float view_width, float display_width, float display_height);

  // The scene of this frame (nullopt before anything is started or opened).
  std::optional<render::FrameScene> Scene();
  // The track of the current run; track_version() changes whenever it does.
  const render::TrackScene& track_scene() const { return track_scene_; }
  int track_version() const { return track_version_; }

  RunForm& form() { return form_; }
  ViewOptions& view() { return view_; }
  bool paused() const { return paused_; }
  const LiveSession* live() const { return live_.get(); }
  ReplaySession* replay() { return replay_.get(); }
  double human_steer() const { return stick_.value(); }
  const std::string& status() const { return status_; }
  bool status_is_error() const { return status_error_; }
  const std::optional<std::filesystem::path>& last_saved() const { return last_saved_; }
  // The runs saved or opened in this session, for the comparison table.
  const std::vector<RunSummary>& compared() const { return compared_; }

 private:
  void Say(std::string text, bool error);
  // a human drive under way is saved before a restart or a replay replaces it
  void KeepHumanDrive();
  // runs one stepping call of the live run; an exception ends the run with its message shown
  void Guarded(const std::function<void()>& step);
  // the view options applied to a scene; `human`: a human mode (the operator's view applies)
  render::FrameScene ApplyView(render::FrameScene scene, bool human,
                               const std::string& track) const;
  void SetTrack(const physics::Track& track);
  void SetupPanel();
  void ControlPanel();
  void ViewPanel();
  void PlotPanel();
  void ReplayPanel();
  void ComparePanel();
  void AddToComparison(const std::filesystem::path& dir);

  Options options_;
  RunForm form_;
  ViewOptions view_;
  std::vector<std::string> modes_, tracks_, vehicles_;
  std::unique_ptr<LiveSession> live_;
  std::unique_ptr<ReplaySession> replay_;
  TrailState live_trail_;
  double live_trail_t_ = -1.0;  // time of the last sample given to the trail
  HumanStick stick_;
  float rate_ = 1.0F;
  bool paused_ = false;
  render::TrackScene track_scene_;
  int track_version_ = 0;
  std::string status_;
  bool status_error_ = false;
  std::optional<std::filesystem::path> last_saved_;
  std::string open_dir_;  // the replay panel's text field
  std::vector<RunSummary> compared_;
  std::optional<RecordedRun> ghost_;
};

}  // namespace teleopsim::app::gui
