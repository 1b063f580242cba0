terranav_add_layer(NAME sim DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS terranav::robot terranav::terrain
  PRIVATE_DEPS PkgConfig::TERRANAV_BULLET)
