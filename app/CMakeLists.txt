# app/: one library per role, each depending only on the ones before it.
#   sim     the closed loop of one run, its settings, the vehicle maneuvers
#   config  the schema, TOML layers and keys, and turning them into the settings of sim
#   io      files: atomic writes, CSV reading and writing, run directories, reports, scenes
#   video   offscreen frames of a run through OSMesa: video and snapshots
#   cli     the teleopsim binary: one *_command.cpp per command
#   gui     the GUI (its own CMakeLists)
add_subdirectory(sim)
add_subdirectory(config)
add_subdirectory(io)
add_subdirectory(video)
add_subdirectory(cli)
add_subdirectory(gui)
