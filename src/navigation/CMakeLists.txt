terranav_add_layer(NAME navigation DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS terranav::controllers terranav::planners terranav::sim terranav::mapping terranav::viz
       terranav::terrain
  PRIVATE_DEPS Threads::Threads yaml-cpp)
