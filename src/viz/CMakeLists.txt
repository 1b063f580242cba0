terranav_add_layer(NAME viz DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS terranav::terrain
  PRIVATE_DEPS PkgConfig::TERRANAV_CAIRO)
