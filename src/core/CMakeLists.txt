terranav_add_layer(NAME core DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS Eigen3::Eigen yaml-cpp)
