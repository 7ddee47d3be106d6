#pragma once

#include <imgui.h>

#include <string>
#include <vector>

#include "render/scene.h"

namespace teleopsim::render {

// The heads-up display drawn with Dear ImGui: a telemetry panel, a strip plot of the recent
// cross-track error and the legend of the overlay colours. Every window has a fixed position
// and size computed from the display and font size, so a frame never depends on the previous
// one (ImGui's auto-fit would). The same code serves the offscreen video and the GUI.

struct HudConfig {
  bool show_panel = true;          // telemetry panel and cross-track-error strip plot
  bool show_legend = true;         // overlay colour legend
  bool show_region_labels = true;  // region letters on the track
  double font_px = 0.0;            // text height, px; 0: 13 px x round(height / 720), at least 13
};

struct HudFonts {
  ImFont* text = nullptr;   // panel and legend
  ImFont* label = nullptr;  // region letters, twice the text size
};

// Text height for a framebuffer height when HudConfig::font_px is 0, px.
float AutoHudFontPx(int framebuffer_height);
// Adds the HUD fonts (ImGui's built-in ProggyClean, no asset) to an atlas not yet built.
HudFonts AddHudFonts(ImFontAtlas* atlas, float text_px);
// Compact translucent dark style scaled for a text height.
void ApplyHudStyle(ImGuiStyle* style, float text_px);

// One item of the telemetry panel exactly as drawn: its label and its formatted value.
struct TelemetryItem {
  std::string label;  // e.g. "speed"
  std::string value;  // e.g. "25.4 km/h"

  friend bool operator==(const TelemetryItem&, const TelemetryItem&) = default;
};
// The telemetry panel's items for a frame, in drawing order: mode, region, t, V_ref, speed,
// steer (steering wheel), tau1, tau2, cte, and grip when the frame has a capacity estimate.
std::vector<TelemetryItem> TelemetryItems(const FrameScene& frame);

// Builds the HUD windows in the current ImGui frame (between NewFrame and Render).
void BuildHud(const FrameScene& frame, const HudConfig& config, const HudFonts& fonts);

// Text centred on a pixel position (origin top-left), drawn behind every HUD window.
struct ScreenLabel {
  std::string text;
  float x = 0.0F;  // px
  float y = 0.0F;  // px
};
void DrawScreenLabels(const std::vector<ScreenLabel>& labels, const HudFonts& fonts);

}  // namespace teleopsim::render
