# render/: GL context seam, scene, renderer, HUD, PNG/video sinks and image comparison. It draws
# a plain scene description and never includes control or physics. The renderer calls GL entry
# points directly and links no GL library itself: whoever makes the context provides them, either
# libOSMesa (teleopsim_render_osmesa, headless) or libGL (the GUI), never both.
add_library(teleopsim_render STATIC
  camera.cpp
  gl_context.cpp
  hud.cpp
  image_compare.cpp
  imgui_gl_renderer.cpp
  mesh_builder.cpp
  png_sink.cpp
  renderer.cpp
  scene_mesh.cpp
  shaders.cpp
  transform.cpp
  video_sink.cpp)
target_link_libraries(teleopsim_render PUBLIC teleopsim_options PkgConfig::IMGUI PkgConfig::STB)

# The headless context: Mesa's OSMesa, which also exports every GL function the renderer calls.
add_library(teleopsim_render_osmesa STATIC osmesa_context.cpp)
target_link_libraries(teleopsim_render_osmesa PUBLIC teleopsim_render PkgConfig::OSMESA)
