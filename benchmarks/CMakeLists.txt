find_package(benchmark REQUIRED)

# Every benchmarks/*_bench.cpp is one Google Benchmark program linked against all layers.
# Each prints the build flags it was compiled with (TERRANAV_BUILD_FLAGS) beside its figures.
get_property(_layers GLOBAL PROPERTY TERRANAV_LAYER_TARGETS)
set(_flags "${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS_RELEASE}")
if(TERRANAV_NATIVE)
  string(APPEND _flags " -march=native")
endif()
file(GLOB _bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(_source ${_bench_sources})
  get_filename_component(_name "${_source}" NAME_WE)
  add_executable(${_name} ${_source})
  target_link_libraries(${_name} PRIVATE ${_layers} benchmark::benchmark)
  target_compile_definitions(${_name} PRIVATE TERRANAV_BUILD_FLAGS="${_flags}"
                                              TERRANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  terranav_set_build_flags(${_name})
endforeach()
