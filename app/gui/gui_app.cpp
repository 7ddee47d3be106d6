#include "app/gui/gui_app.h"

#include <algorithm>
#include <cstdio>

#include "app/config/config_keys.h"
#include "app/config/data_dir.h"
#include "app/config/vehicle_keys.h"

namespace teleopsim::app::gui {

namespace {

std::string Set(const std::string& key, double value) {
  char text[96];
  std::snprintf(text, sizeof text, "%s=%.9g", key.c_str(), value);
  return text;
}

std::vector<std::string> TomlFiles(const std::filesystem::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".toml")
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::vector<std::string> RunForm::Sets() const {
  std::vector<std::string> sets = {
      "run.mode=" + mode,
      Set("run.speed_kmh", speed_kmh),
      "run.seed=" + std::to_string(seed),
      "delay.downlink.kind=" + downlink_kind,
      Set("delay.downlink.gev_mu_s", downlink_gev_mu_s),
      Set("delay.downlink.gev_sigma_s", downlink_gev_sigma_s),
      Set("delay.downlink.gev_xi", downlink_gev_xi),
      Set("delay.downlink.constant_s", downlink_constant_s),
      Set("delay.uplink.constant_s", uplink_constant_s),
      Set("delay.downlink.scale", delay_scale),
      Set("delay.uplink.scale", delay_scale),
  };
  if (!track_file.empty())
    sets.push_back("track.file=" + track_file);
  if (!vehicle_file.empty())
    sets.insert(sets.begin(), "vehicle.file=" + vehicle_file);
  return sets;
}

RunForm RunForm::From(const Config& config) {
  RunForm f;
  const auto get = [&](const char* key) { return static_cast<float>(config.GetFloat(key)); };
  f.mode = config.GetString("run.mode");
  f.speed_kmh = get("run.speed_kmh");
  f.seed = static_cast<int>(config.GetInt("run.seed"));
  f.track_file = config.GetPath("track.file").string();
  f.vehicle_file = config.GetPath("vehicle.file").string();
  f.downlink_kind = config.GetString("delay.downlink.kind");
  f.downlink_gev_mu_s = get("delay.downlink.gev_mu_s");
  f.downlink_gev_sigma_s = get("delay.downlink.gev_sigma_s");
  f.downlink_gev_xi = get("delay.downlink.gev_xi");
  f.downlink_constant_s = get("delay.downlink.constant_s");
  f.uplink_constant_s = get("delay.uplink.constant_s");
  f.delay_scale = get("delay.downlink.scale");
  return f;
}

GuiApp::GuiApp(Options options) : options_(std::move(options)) {
  for (const ModeInfo& m : Modes())
    modes_.emplace_back(m.name);
  tracks_ = TomlFiles(AssetDir() / "tracks");
  vehicles_ = TomlFiles(AssetDir() / "vehicles");
  try {
    form_ = RunForm::From(ResolveWithVehicle(BuildSchema(), options_.scenario, options_.sets));
  } catch (const std::exception& e) {
    Say(e.what(), true);
  }
}

void GuiApp::Say(std::string text, bool error) {
  status_ = std::move(text);
  status_error_ = error;
}

void GuiApp::SetTrack(const physics::Track& track) {
  track_scene_ = BuildTrackScene(track);
  ++track_version_;
}

void GuiApp::KeepHumanDrive() {
  if (live_ && live_->human() && !live_->saved() && live_->time() > 0.0)
    SaveLive();
}

bool GuiApp::Start() {
  // the form first, then the command line's own --set, as `teleopsim run` layers them
  std::vector<std::string> sets = form_.Sets();
  sets.insert(sets.end(), options_.sets.begin(), options_.sets.end());
  KeepHumanDrive();
  try {
    auto session =
        std::make_unique<LiveSession>(ResolveWithVehicle(BuildSchema(), options_.scenario, sets));
    live_ = std::move(session);
  } catch (const std::exception& e) {
    Say(e.what(), true);
    return false;
  }
  replay_.reset();
  live_trail_ = TrailState{};
  live_trail_t_ = -1.0;
  stick_.Reset();
  SetTrack(live_->setup().track);
  Say(std::string("running ") + live_->setup().settings.mode.name, false);
  return true;
}

void GuiApp::StepOnce() {
  paused_ = true;
  if (live_)
    Guarded([&] { live_->StepOperatorPeriod(); });
}

void GuiApp::Guarded(const std::function<void()>& step) {
  try {
    step();
  } catch (const std::exception& e) {
    // a run that threw is in no state to go on: say where it stopped and drop it
    char at[64];
    std::snprintf(at, sizeof at, "run stopped at t = %.3f s: ", live_->time());
    Say(at + std::string(e.what()), true);
    live_.reset();
  }
}

std::optional<std::filesystem::path> GuiApp::SaveLive() {
  if (!live_ || live_->saved())
    return std::nullopt;
  const RunSettings& s = live_->setup().settings;
  char name[96];
  std::snprintf(name, sizeof name, "%s_%gkmh_seed%llu", s.mode.name, s.speed_kmh,
                static_cast<unsigned long long>(s.seed));
  std::filesystem::path dir = options_.save_root / name;
  for (int n = 2; std::filesystem::exists(dir); ++n)
    dir = options_.save_root / (std::string(name) + "_" + std::to_string(n));
  try {
    const std::string summary = live_->Save(dir);
    Say("saved " + dir.string() + ": " + summary, false);
  } catch (const std::exception& e) {
    Say(e.what(), true);
    return std::nullopt;
  }
  last_saved_ = dir;
  AddToComparison(dir);
  return dir;
}

bool GuiApp::Open(const std::filesystem::path& dir) {
  KeepHumanDrive();
  try {
    replay_ = std::make_unique<ReplaySession>(dir);
  } catch (const std::exception& e) {
    Say(e.what(), true);
    return false;
  }
  live_.reset();
  SetTrack(replay_->run().track());
  open_dir_ = dir.string();
  AddToComparison(dir);
  paused_ = true;
  Say("opened " + dir.string(), false);
  return true;
}

void GuiApp::AddToComparison(const std::filesystem::path& dir) {
  const auto same = [&](const RunSummary& r) { return std::filesystem::equivalent(r.dir, dir); };
  if (std::any_of(compared_.begin(), compared_.end(), same))
    return;
  try {
    RunSummary run = ReadRunSummary(dir);
    // only runs on the current track compare region by region
    if (!compared_.empty() && compared_.front().track != run.track)
      compared_.clear();
    compared_.push_back(std::move(run));
  } catch (const std::exception& e) {
    Say(e.what(), true);
  }
}

bool GuiApp::SetGhost(const std::filesystem::path& dir) {
  try {
    ghost_.emplace(RecordedRun::Read(dir));
  } catch (const std::exception& e) {
    Say(e.what(), true);
    return false;
  }
  Say("ghost: " + ghost_->mode() + " from " + dir.string(), false);
  return true;
}

void GuiApp::Update(double wall_s, const HumanControls& controls) {
  stick_.Update(controls, wall_s);
  if (replay_) {
    if (!paused_)
      replay_->Play(wall_s, rate_ > 0.0F ? rate_ : 8.0F);
    return;
  }
  if (!live_ || live_->saved())
    return;
  live_->SetHumanSteer(stick_.value());
  if (!paused_)
    Guarded([&] { live_->Advance(wall_s, rate_, options_.frame_budget_s); });
  // a run that has ended is saved at once, so a human drive is never lost
  if (live_ && live_->done())
    SaveLive();
}

std::optional<render::FrameScene> GuiApp::Scene() {
  if (replay_) {
    const RecordedRun& run = replay_->run();
    // the replay's trail runs up to the play head; drawing must not extend it
    TrailState trail = *replay_->trail();
    render::FrameScene scene =
        BuildFrameScene(replay_->sample(), run.vehicle(), run.mode(), run.track(), &trail);
    return ApplyView(std::move(scene), run.mode().rfind("human-", 0) == 0, run.track_name());
  }
  if (!live_)
    return std::nullopt;
  const FrameSample& sample = live_->latest();
  // the trail takes each sample once, in time order
  TrailState once = live_trail_;
  TrailState* trail = sample.t > live_trail_t_ ? &live_trail_ : &once;
  live_trail_t_ = std::max(live_trail_t_, sample.t);
  render::FrameScene scene =
      BuildFrameScene(sample, live_->setup().vehicle, live_->setup().settings.mode.name,
                      live_->setup().track, trail);
  return ApplyView(std::move(scene), live_->human(), live_->setup().track.def().name);
}

render::FrameScene GuiApp::ApplyView(render::FrameScene scene, bool human,
                                     const std::string& track) const {
  if (view_.compared && ghost_ && ghost_->track_name() == track && scene.t <= ghost_->sim_time_s())
    scene.compared_pose = MidWheelbase(ghost_->SampleAt(scene.t).X_WV, ghost_->vehicle());
  if (human && view_.operator_view && scene.delayed_pose) {
    // the person sees the newest delayed frame, not the car itself
    scene.car = *scene.delayed_pose;
    scene.delayed_pose.reset();
    scene.trail.clear();
  }
  if (!view_.delayed)
    scene.delayed_pose.reset();
  if (!view_.predicted)
    scene.predicted_pose.reset();
  if (!view_.reference)
    scene.reference_pose.reset();
  if (!view_.nmpc_path)
    scene.nmpc_path.clear();
  if (!view_.trail)
    scene.trail.clear();
  return scene;
}

}  // namespace teleopsim::app::gui
