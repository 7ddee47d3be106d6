# render/: GL context seam, scene, renderer, HUD, PNG/video sinks and image comparison. It draws
# a plain scene description and never includes control or physics. GL entry points come from
# libOSMesa itself (never link libGL next to it).
add_library(teleopsim_render STATIC
  camera.cpp
  gl_context.cpp
  hud.cpp
  image_compare.cpp
  imgui_gl_renderer.cpp
  mesh_builder.cpp
  osmesa_context.cpp
  png_sink.cpp
  renderer.cpp
  scene_mesh.cpp
  shaders.cpp
  transform.cpp
  video_sink.cpp)
target_link_libraries(teleopsim_render PUBLIC teleopsim_options PkgConfig::OSMESA PkgConfig::IMGUI
                      PkgConfig::STB)
