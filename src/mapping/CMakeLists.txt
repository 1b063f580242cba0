terranav_add_layer(NAME mapping DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS terranav::terrain)
