terranav_add_layer(NAME robot DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS terranav::terrain fcl
  PRIVATE_DEPS yaml-cpp)
