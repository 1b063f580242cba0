# Local controllers (MPPI with its presets, DWA); no OMPL.
terranav_add_layer(NAME controllers DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS terranav::costs terranav::robot
  PRIVATE_DEPS yaml-cpp Threads::Threads)
