# Helpers that give every terranav target the same build settings.

# Warnings and optional -march=native for our own code only (PRIVATE: never forced on consumers).
function(terranav_set_build_flags target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(TERRANAV_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
endfunction()

# terranav_add_layer(NAME <name> DIR <folder> [DEPS <targets...>] [PRIVATE_DEPS <targets...>])
# One library per layer: sources are the folder's *.cpp files (recursively), public headers live
# in <folder>/include/terranav/... and install under include/.
function(terranav_add_layer)
  cmake_parse_arguments(L "" "NAME;DIR" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE _sources CONFIGURE_DEPENDS "${L_DIR}/*.cpp")
  set(_target terranav_${L_NAME})
  add_library(${_target} ${_sources})
  add_library(terranav::${L_NAME} ALIAS ${_target})
  set_target_properties(${_target} PROPERTIES EXPORT_NAME ${L_NAME} OUTPUT_NAME terranav_${L_NAME}
                                              POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${_target} PUBLIC
    $<BUILD_INTERFACE:${L_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_compile_features(${_target} PUBLIC cxx_std_17)
  target_link_libraries(${_target} PUBLIC ${L_DEPS} PRIVATE ${L_PRIVATE_DEPS})
  terranav_set_build_flags(${_target})
  set_property(GLOBAL APPEND PROPERTY TERRANAV_LAYER_TARGETS ${_target})
  install(DIRECTORY "${L_DIR}/include/" DESTINATION include)
endfunction()
