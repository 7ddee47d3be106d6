#pragma once

#include "render/camera.h"
#include "render/mesh_builder.h"
#include "render/scene.h"

namespace teleopsim::render {

// Sizes of the drawn scene elements; top-down cameras widen thin elements to a minimum pixel
// size so that they stay visible when zoomed out.
struct SceneStyle {
  double edge_width_m = 0.15;         // road edge lines, m
  double centerline_width_m = 0.12;   // dashed centreline, m
  double dash_length_m = 1.5;         // m
  double dash_gap_m = 1.5;            // m
  double cone_radius_m = 0.18;        // base radius, m
  double cone_height_m = 0.5;         // m
  double outline_width_m = 0.12;      // delayed / predicted / reference pose outlines, m
  double path_width_m = 0.15;         // NMPC path and driven trail, m
  double wind_arrow_scale_s = 0.25;   // arrow length per wind speed, m per (m/s)
  double wind_arrow_width_m = 0.25;   // m
  double gust_marker_length_m = 6.0;  // static arrow at each gust centre, m
  double ground_margin_m = 400.0;     // grass beyond the track box, m
  double min_line_px = 1.5;           // narrowest line on a top-down camera, px
  double min_cone_radius_px = 2.0;    // smallest cone on a top-down camera, px
};

// The scene as three triangle lists drawn in this order: `ground` flat on z = 0 in painter's
// order without depth test (nothing can fight there), `solid` 3-D objects with depth test, and
// `overlay` pose outlines on top of everything so the operator's view is never hidden.
struct SceneMeshes {
  MeshBuilder ground;
  MeshBuilder solid;
  MeshBuilder overlay;
};

// Static track geometry (ground quad, road, markings, gust markers, cones) for one camera.
void BuildTrackMeshes(const TrackScene& track, const SceneStyle& style, const Camera& camera,
                      SceneMeshes* out);
// Per-frame geometry, drawn after the track's in each layer: trail, NMPC path, wind, car and
// pose outlines.
void BuildFrameMeshes(const FrameScene& frame, const SceneStyle& style, const Camera& camera,
                      SceneMeshes* out);

// Road colour for a friction coefficient.
Rgba RoadColor(double mu);

}  // namespace teleopsim::render
