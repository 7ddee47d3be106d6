// The GUI's windows: run setup, controls, view options, live plots and the replay of a run
// directory, in a sidebar right of the 3D view.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>

#include "app/gui/gui_app.h"

namespace teleopsim::app::gui {

namespace {

constexpr ImGuiWindowFlags kSidebar =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse;
constexpr float kPlotHeight = 56.0F;
const ImVec4 kError{1.0F, 0.45F, 0.4F, 1.0F};
const ImVec4 kSecondLine{0.35F, 0.75F, 1.0F, 1.0F};

// A combo over file paths that shows their file names.
void FileCombo(const char* label, std::string* value, const std::vector<std::string>& files) {
  const std::string shown = std::filesystem::path(*value).filename().string();
  if (!ImGui::BeginCombo(label, shown.c_str()))
    return;
  for (const std::string& f : files) {
    const bool selected = f == *value;
    if (ImGui::Selectable(std::filesystem::path(f).filename().string().c_str(), selected))
      *value = f;
  }
  ImGui::EndCombo();
}

void StringCombo(const char* label, std::string* value, const std::vector<std::string>& items) {
  if (!ImGui::BeginCombo(label, value->c_str()))
    return;
  for (const std::string& item : items) {
    if (ImGui::Selectable(item.c_str(), item == *value))
      *value = item;
  }
  ImGui::EndCombo();
}

// One or two series on a shared scale, the second drawn over the first.
void Plot(const char* label, const std::vector<float>& a, const std::vector<float>* b,
          const char* overlay) {
  if (a.empty())
    return;
  float lo = *std::min_element(a.begin(), a.end());
  float hi = *std::max_element(a.begin(), a.end());
  if (b != nullptr && !b->empty()) {
    lo = std::min(lo, *std::min_element(b->begin(), b->end()));
    hi = std::max(hi, *std::max_element(b->begin(), b->end()));
  }
  const float pad = std::max(0.05F * (hi - lo), 1e-3F);
  lo -= pad;
  hi += pad;
  const ImVec2 size(ImGui::GetContentRegionAvail().x, kPlotHeight);
  const ImVec2 at = ImGui::GetCursorScreenPos();
  char text[96];
  std::snprintf(text, sizeof text, "%s %.2f", label, a.back());
  ImGui::PlotLines("##a", a.data(), static_cast<int>(a.size()), 0, text, lo, hi, size);
  if (b != nullptr && !b->empty()) {
    const ImVec2 after = ImGui::GetCursorScreenPos();
    ImGui::SetCursorScreenPos(at);
    ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0, 0, 0, 0));
    ImGui::PushStyleColor(ImGuiCol_PlotLines, kSecondLine);
    std::snprintf(text, sizeof text, "\n%s %.2f", overlay, b->back());
    ImGui::PlotLines("##b", b->data(), static_cast<int>(b->size()), 0, text, lo, hi, size);
    ImGui::PopStyleColor(2);
    ImGui::SetCursorScreenPos(after);
  }
}

}  // namespace

void GuiApp::BuildUi(float view_width, float display_width, float display_height) {
  ImGui::SetNextWindowPos(ImVec2(view_width, 0.0F), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(display_width - view_width, display_height), ImGuiCond_Always);
  ImGui::Begin("teleopsim", nullptr, kSidebar);
  if (!status_.empty()) {
    if (status_error_)
      ImGui::PushStyleColor(ImGuiCol_Text, kError);
    ImGui::TextWrapped("%s", status_.c_str());
    if (status_error_)
      ImGui::PopStyleColor();
  }
  SetupPanel();
  ControlPanel();
  ViewPanel();
  PlotPanel();
  ReplayPanel();
  ComparePanel();
  ImGui::End();
}

void GuiApp::SetupPanel() {
  if (!ImGui::CollapsingHeader("Run setup", ImGuiTreeNodeFlags_DefaultOpen))
    return;
  FileCombo("track", &form_.track_file, tracks_);
  FileCombo("vehicle", &form_.vehicle_file, vehicles_);
  StringCombo("mode", &form_.mode, modes_);
  ImGui::SliderFloat("V_ref km/h", &form_.speed_kmh, 1.0F, 60.0F, "%.1f");
  ImGui::InputInt("seed", &form_.seed);
  form_.seed = std::max(form_.seed, 0);
  if (ImGui::TreeNode("network delay")) {
    StringCombo("downlink", &form_.downlink_kind, {"gev", "constant"});
    if (form_.downlink_kind == "gev") {
      ImGui::InputFloat("GEV mu s", &form_.downlink_gev_mu_s, 0.0F, 0.0F, "%.4f");
      ImGui::InputFloat("GEV sigma s", &form_.downlink_gev_sigma_s, 0.0F, 0.0F, "%.4f");
      ImGui::InputFloat("GEV xi", &form_.downlink_gev_xi, 0.0F, 0.0F, "%.3f");
    } else {
      ImGui::InputFloat("downlink s", &form_.downlink_constant_s, 0.0F, 0.0F, "%.4f");
    }
    ImGui::InputFloat("uplink s", &form_.uplink_constant_s, 0.0F, 0.0F, "%.4f");
    ImGui::SliderFloat("scale", &form_.delay_scale, 0.05F, 4.0F, "%.2f");
    ImGui::TreePop();
  }
  if (ImGui::Button(live_ ? "Restart" : "Start"))
    Start();
}

void GuiApp::ControlPanel() {
  if (!ImGui::CollapsingHeader("Controls", ImGuiTreeNodeFlags_DefaultOpen))
    return;
  if (ImGui::Button(paused_ ? "Run" : "Pause"))
    paused_ = !paused_;
  ImGui::SameLine();
  if (ImGui::Button("Step"))
    StepOnce();
  ImGui::SameLine();
  if (ImGui::Button("Reset"))
    Reset();
  ImGui::SameLine();
  if (ImGui::Button("Stop & save"))
    SaveLive();
  ImGui::TextDisabled("Space run/pause, N step; replay at max plays at 8x");
  ImGui::TextUnformatted("rate");
  for (const float r : kRates) {
    ImGui::SameLine();
    char label[16];
    std::snprintf(label, sizeof label, r > 0.0F ? "%gx" : "max", r);
    if (ImGui::RadioButton(label, rate_ == r))
      rate_ = r;
  }
  if (live_ && !live_->done()) {
    ImGui::Text("t %.2f s, %.2fx real time", live_->time(), live_->achieved_rate());
    if (live_->human()) {
      ImGui::Text("steer %+.2f (Left/Right or A/D, gamepad stick)", stick_.value());
      ImGui::ProgressBar(0.5F + 0.5F * static_cast<float>(stick_.value()), ImVec2(-1, 0), "");
    }
  }
}

void GuiApp::ViewPanel() {
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen))
    return;
  for (const render::CameraMode mode :
       {render::CameraMode::kChase, render::CameraMode::kTop, render::CameraMode::kOverview}) {
    if (mode != render::CameraMode::kChase)
      ImGui::SameLine();
    if (ImGui::RadioButton(std::string(render::CameraModeName(mode)).c_str(), view_.camera == mode))
      view_.camera = mode;
  }
  ImGui::Checkbox("delayed", &view_.delayed);
  ImGui::SameLine();
  ImGui::Checkbox("predicted", &view_.predicted);
  ImGui::SameLine();
  ImGui::Checkbox("reference", &view_.reference);
  ImGui::Checkbox("NMPC path", &view_.nmpc_path);
  ImGui::SameLine();
  ImGui::Checkbox("trail", &view_.trail);
  ImGui::SameLine();
  ImGui::Checkbox("operator's view", &view_.operator_view);
  ImGui::Checkbox("compared run (ghost)", &view_.compared);
}

void GuiApp::PlotPanel() {
  if (!ImGui::CollapsingHeader("Plots", ImGuiTreeNodeFlags_DefaultOpen))
    return;
  const PlotHistory* plots = replay_ ? &replay_->plots() : live_ ? &live_->plots() : nullptr;
  if (plots == nullptr || plots->empty())
    return;
  using P = PlotHistory::Point;
  Plot("cte m", plots->Channel(&P::cte_m), nullptr, "");
  const std::vector<float> v_ref = plots->Channel(&P::v_ref_kmh);
  Plot("speed km/h", plots->Channel(&P::speed_kmh), &v_ref, "V_ref");
  Plot("steer deg", plots->Channel(&P::steer_deg), nullptr, "");
  Plot("steer rate deg/s", plots->Channel(&P::steer_rate_dps), nullptr, "");
  const std::vector<float> tau2 = plots->Channel(&P::tau2_ms);
  Plot("tau1 ms", plots->Channel(&P::tau1_ms), &tau2, "tau2");
  Plot("NMPC solve ms", plots->Channel(&P::solve_ms), nullptr, "");
  Plot("NMPC grip m/s^2", plots->Channel(&P::grip_mps2), nullptr, "");
}

void GuiApp::ReplayPanel() {
  if (!ImGui::CollapsingHeader("Replay a run directory"))
    return;
  ImGui::InputText("dir", &open_dir_);
  if (ImGui::Button("Open"))
    Open(open_dir_);
  if (last_saved_) {
    ImGui::SameLine();
    if (ImGui::Button("Open last saved"))
      Open(*last_saved_);
  }
  if (!replay_)
    return;
  float t = static_cast<float>(replay_->time());
  if (ImGui::SliderFloat("t s", &t, 0.0F, static_cast<float>(replay_->duration()), "%.2f"))
    replay_->Seek(t);
  ImGui::Text("%s, %s, %s", replay_->run().mode().c_str(), replay_->run().track_name().c_str(),
              replay_->run().vehicle_name().c_str());
}

void GuiApp::ComparePanel() {
  if (compared_.empty() || !ImGui::CollapsingHeader("Compare runs"))
    return;
  const int columns = static_cast<int>(compared_.size()) + 1;
  constexpr ImGuiTableFlags kFlags =
      ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollX | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("##compare", columns, kFlags))
    return;
  ImGui::TableSetupColumn("RMS cte m / time s");
  for (const RunSummary& r : compared_)
    ImGui::TableSetupColumn(RunLabel(r).c_str());
  ImGui::TableHeadersRow();
  const std::size_t regions = compared_.front().regions.size();
  for (std::size_t i = 0; i <= regions; ++i) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(i < regions ? compared_.front().regions[i].region.c_str() : "lap");
    for (const RunSummary& r : compared_) {
      ImGui::TableNextColumn();
      const RegionMetrics* m =
          i < regions ? (i < r.regions.size() ? &r.regions[i] : nullptr) : &r.lap;
      if (m != nullptr)
        ImGui::Text("%.3f %.1f%s", m->rms_cte_m, m->time_s, m->reset ? " R" : "");
    }
  }
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted("ghost");
  for (std::size_t i = 0; i < compared_.size(); ++i) {
    ImGui::TableNextColumn();
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::SmallButton("show"))
      SetGhost(compared_[i].dir);
    ImGui::PopID();
  }
  ImGui::EndTable();
  if (ImGui::Button("Clear")) {
    compared_.clear();
    ClearGhost();
  }
}

}  // namespace teleopsim::app::gui
