terranav_add_layer(NAME experiments DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS terranav::navigation terranav::planners terranav::controllers terranav::mapping
       terranav::viz terranav::terrain
  PRIVATE_DEPS Threads::Threads SQLite::SQLite3)
