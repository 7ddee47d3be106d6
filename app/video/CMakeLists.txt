# Offscreen frames of a run (OSMesa): the video and snapshots of `run --video` and `render`. The
# GUI draws with the same renderer through its own context and never links this.
add_library(teleopsim_video STATIC video_output.cpp)
target_link_libraries(teleopsim_video PUBLIC teleopsim_io teleopsim_render_osmesa)
