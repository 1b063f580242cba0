# The command-line program: one executable with subcommands, each in its own *_command.cpp.
file(GLOB _app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(terranav ${_app_sources})
get_property(_layers GLOBAL PROPERTY TERRANAV_LAYER_TARGETS)
target_link_libraries(terranav PRIVATE ${_layers})
target_include_directories(terranav PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
terranav_set_build_flags(terranav)
install(TARGETS terranav RUNTIME DESTINATION bin)
