terranav_add_layer(NAME planners DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS terranav::costs terranav::robot terranav_ext::ompl
  PRIVATE_DEPS yaml-cpp)
