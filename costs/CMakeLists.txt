terranav_add_layer(NAME costs DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS terranav::terrain terranav::robot PRIVATE_DEPS yaml-cpp)
