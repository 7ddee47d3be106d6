#include "render/hud.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>
#include <vector>

#include "render/palette.h"

namespace teleopsim::render {
namespace {

constexpr float kBaseFont_px = 13.0F;  // ProggyClean's design size
constexpr double kKmhPerMps = 3.6;
constexpr float kItemGap_em = 1.2F;     // gap between telemetry items, in text heights
constexpr float kPlotHeight_em = 3.5F;  // strip plot, in text heights
constexpr float kPlotWidth_em = 24.0F;  // widest strip plot, in text heights
constexpr float kPlotMaxWidthFraction = 0.45F;
constexpr float kSwatchWidth_em = 1.6F;
constexpr float kMinCteRange_m = 0.5F;  // strip plot shows at least +-0.5 m
constexpr ImGuiWindowFlags kFixedWindow =
    ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
    ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove |
    ImGuiWindowFlags_NoBringToFrontOnFocus;
const ImVec4 kLabelColor{0.62F, 0.68F, 0.76F, 1.0F};

ImU32 ToImU32(Rgba c) {
  return IM_COL32(c.r, c.g, c.b, c.a);
}

// every value is cut to what fits this buffer, as the HUD has always drawn it
constexpr std::size_t kValueChars = 48;

TelemetryItem MakeItem(const char* label, const char* format, double value) {
  char buffer[kValueChars];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return {label, buffer};
}

TelemetryItem MakeTextItem(const char* label, const std::string& text) {
  char buffer[kValueChars];
  std::snprintf(buffer, sizeof(buffer), "%s", text.empty() ? "-" : text.c_str());
  return {label, buffer};
}

float ItemWidth(const TelemetryItem& item) {
  return ImGui::CalcTextSize(item.label.c_str()).x + ImGui::GetStyle().ItemInnerSpacing.x +
         ImGui::CalcTextSize(item.value.c_str()).x;
}

void PlaceWindow(ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
}

// Telemetry items flowed left to right across the top, wrapping at the display width.
void TelemetryBar(const FrameScene& frame) {
  const std::vector<TelemetryItem> items = TelemetryItems(frame);
  const ImGuiStyle& style = ImGui::GetStyle();
  const float display_w = ImGui::GetIO().DisplaySize.x;
  const float gap = kItemGap_em * ImGui::GetFontSize();
  const float avail = display_w - 2.0F * style.WindowPadding.x;
  // lay out once to know the height: a new line whenever the next item does not fit
  std::vector<char> new_line(items.size(), 0);
  int lines = 1;
  float x = 0.0F;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const float w = ItemWidth(items[i]);
    if (i > 0 && x + gap + w > avail) {
      new_line[i] = 1;
      ++lines;
      x = w;
    } else {
      x += (i > 0 ? gap : 0.0F) + w;
    }
  }
  const float height = 2.0F * style.WindowPadding.y +
                       static_cast<float>(lines) * ImGui::GetTextLineHeightWithSpacing() -
                       style.ItemSpacing.y;
  PlaceWindow({0.0F, 0.0F}, {display_w, height});
  ImGui::Begin("##telemetry", nullptr, kFixedWindow);
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0 && !new_line[i]) {
      ImGui::SameLine(0.0F, gap);
    }
    ImGui::TextColored(kLabelColor, "%s", items[i].label.c_str());
    ImGui::SameLine(0.0F, style.ItemInnerSpacing.x);
    ImGui::TextUnformatted(items[i].value.c_str());
  }
  ImGui::End();
}

// Recent cross-track error, symmetric about zero, bottom-left.
void CtePlot(const HudValues& h) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float em = ImGui::GetFontSize();
  const float plot_w = std::min(kPlotWidth_em * em, kPlotMaxWidthFraction * display.x);
  const float plot_h = kPlotHeight_em * em;
  const ImVec2 size{plot_w + 2.0F * style.WindowPadding.x,
                    plot_h + ImGui::GetTextLineHeightWithSpacing() + 2.0F * style.WindowPadding.y};
  PlaceWindow({0.0F, display.y - size.y}, size);
  ImGui::Begin("##cte_plot", nullptr, kFixedWindow);
  float range = kMinCteRange_m;
  for (const float e : h.cte_history_m) {
    range = std::max(range, std::abs(e));
  }
  range = std::ceil(range / kMinCteRange_m) * kMinCteRange_m;
  ImGui::TextColored(kLabelColor, "cte %.0f s, +-%.1f m", h.cte_history_span_s,
                     static_cast<double>(range));
  const int count = static_cast<int>(h.cte_history_m.size());
  ImGui::PlotLines("##cte", h.cte_history_m.data(), count, 0, nullptr, -range, range,
                   {plot_w, plot_h});
  const ImVec2 lo = ImGui::GetItemRectMin();
  const ImVec2 hi = ImGui::GetItemRectMax();
  const float mid = std::floor((lo.y + hi.y) / 2.0F) + 0.5F;
  ImGui::GetWindowDrawList()->AddLine({lo.x, mid}, {hi.x, mid}, IM_COL32(255, 255, 255, 90));
  ImGui::End();
}

// Swatch and name of every overlay present in the frame, bottom-right.
void Legend(const FrameScene& frame) {
  std::vector<std::pair<const char*, Rgba>> entries;
  if (frame.delayed_pose) {
    entries.emplace_back("delayed pose", palette::kDelayedPose);
  }
  if (frame.predicted_pose) {
    entries.emplace_back("predicted pose", palette::kPredictedPose);
  }
  if (frame.reference_pose) {
    entries.emplace_back("reference pose", palette::kReferencePose);
  }
  if (!frame.nmpc_path.empty()) {
    entries.emplace_back("NMPC path", palette::kNmpcPath);
  }
  if (!frame.trail.empty()) {
    entries.emplace_back("driven trail", palette::kTrail);
  }
  if (frame.compared_pose) {
    entries.emplace_back("compared run", palette::kComparedPose);
  }
  if (entries.empty()) {
    return;
  }
  const ImGuiStyle& style = ImGui::GetStyle();
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float em = ImGui::GetFontSize();
  const float swatch_w = kSwatchWidth_em * em;
  float text_w = 0.0F;
  for (const auto& e : entries) {
    text_w = std::max(text_w, ImGui::CalcTextSize(e.first).x);
  }
  const ImVec2 size{swatch_w + style.ItemSpacing.x + text_w + 2.0F * style.WindowPadding.x,
                    static_cast<float>(entries.size()) * ImGui::GetTextLineHeightWithSpacing() -
                        style.ItemSpacing.y + 2.0F * style.WindowPadding.y};
  PlaceWindow({display.x - size.x, display.y - size.y}, size);
  ImGui::Begin("##legend", nullptr, kFixedWindow);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (const auto& [name, color] : entries) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float y = std::floor(p.y + 0.5F * em);
    draw->AddRectFilled({p.x, y - 0.15F * em}, {p.x + swatch_w, y + 0.15F * em}, ToImU32(color));
    ImGui::Dummy({swatch_w, em});
    ImGui::SameLine();
    ImGui::TextUnformatted(name);
  }
  ImGui::End();
}

}  // namespace

std::vector<TelemetryItem> TelemetryItems(const FrameScene& frame) {
  const HudValues& h = frame.hud;
  std::vector<TelemetryItem> items = {
      MakeTextItem("mode", h.mode),
      MakeTextItem("region", h.region),
      MakeItem("t", "%.2f s", frame.t),
      MakeItem("V_ref", "%.1f km/h", h.v_ref_mps * kKmhPerMps),
      MakeItem("speed", "%.1f km/h", h.speed_mps * kKmhPerMps),
      MakeItem("steer", "%+.1f deg", h.steering_wheel_rad * 180.0 / std::numbers::pi),
      MakeItem("tau1", "%.0f ms", h.tau1_s * 1000.0),
      MakeItem("tau2", "%.0f ms", h.tau2_s * 1000.0),
      MakeItem("cte", "%+.2f m", h.cross_track_error_m),
  };
  if (h.lateral_capacity_mps2) {
    items.push_back(std::isfinite(*h.lateral_capacity_mps2)
                        ? MakeItem("grip", "%.1f m/s^2", *h.lateral_capacity_mps2)
                        : MakeTextItem("grip", "off"));
  }
  return items;
}

float AutoHudFontPx(int framebuffer_height) {
  return kBaseFont_px * std::max(1.0F, std::round(static_cast<float>(framebuffer_height) / 720.0F));
}

HudFonts AddHudFonts(ImFontAtlas* atlas, float text_px) {
  ImFontConfig config;
  config.SizePixels = text_px;
  HudFonts fonts;
  fonts.text = atlas->AddFontDefault(&config);
  config.SizePixels = 2.0F * text_px;
  fonts.label = atlas->AddFontDefault(&config);
  return fonts;
}

void ApplyHudStyle(ImGuiStyle* style, float text_px) {
  ImGui::StyleColorsDark(style);
  style->WindowRounding = 0.0F;
  style->WindowBorderSize = 0.0F;
  style->WindowPadding = {6.0F, 4.0F};
  style->ItemSpacing = {6.0F, 1.0F};
  style->ItemInnerSpacing = {5.0F, 4.0F};
  style->FramePadding = {2.0F, 2.0F};
  style->Colors[ImGuiCol_WindowBg] = {0.05F, 0.06F, 0.08F, 0.62F};
  style->Colors[ImGuiCol_FrameBg] = {0.0F, 0.0F, 0.0F, 0.35F};
  style->Colors[ImGuiCol_PlotLines] = {1.0F, 0.55F, 0.2F, 1.0F};
  style->ScaleAllSizes(text_px / kBaseFont_px);
}

void BuildHud(const FrameScene& frame, const HudConfig& config, const HudFonts& fonts) {
  ImGui::PushFont(fonts.text);
  if (config.show_panel) {
    TelemetryBar(frame);
    CtePlot(frame.hud);
  }
  if (config.show_legend) {
    Legend(frame);
  }
  ImGui::PopFont();
}

void DrawScreenLabels(const std::vector<ScreenLabel>& labels, const HudFonts& fonts) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  ImFont* font = fonts.label;
  const float size = font->FontSize;
  for (const ScreenLabel& label : labels) {
    const ImVec2 extent = font->CalcTextSizeA(size, 1e9F, 0.0F, label.text.c_str());
    // whole pixels keep the glyphs crisp and the frame reproducible
    const ImVec2 pos{std::round(label.x - extent.x / 2.0F), std::round(label.y - extent.y / 2.0F)};
    const float o = std::max(1.0F, std::round(size / 16.0F));  // shadow offset, px
    draw->AddText(font, size, {pos.x + o, pos.y + o}, IM_COL32(0, 0, 0, 200), label.text.c_str());
    draw->AddText(font, size, pos, IM_COL32(255, 255, 255, 255), label.text.c_str());
  }
}

}  // namespace teleopsim::render
