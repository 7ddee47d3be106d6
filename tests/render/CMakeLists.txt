teleopsim_add_test(render_test
  golden.cpp
  golden_test.cpp
  hud_text_test.cpp
  image_compare_test.cpp
  png_sink_test.cpp
  render_golden_test.cpp
  render_probe_test.cpp
  render_test.cpp
  test_scene.cpp
  video_sink_test.cpp
  LIBS teleopsim_render_osmesa)
# goldens live in the source tree; failure images and scratch files go to the build folder
target_compile_definitions(render_test PRIVATE
  TELEOPSIM_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  TELEOPSIM_RENDER_ARTIFACT_DIR="${CMAKE_CURRENT_BINARY_DIR}/artifacts")
