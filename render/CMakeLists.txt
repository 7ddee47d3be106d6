# render/: GL context seam, scene, renderer, HUD, PNG/video sinks and image comparison. It draws
# a plain scene description and never includes control or physics. Its sources arrive with the
# renderer issue; the target already carries OSMesa, Dear ImGui and stb.
add_library(teleopsim_render INTERFACE)
target_link_libraries(teleopsim_render INTERFACE teleopsim_options PkgConfig::OSMESA
                      PkgConfig::IMGUI PkgConfig::STB)
