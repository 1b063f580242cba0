terranav_add_layer(NAME core DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS Eigen3::Eigen yaml-cpp)

# The revision the binary is built from (run_info.hpp: buildRevision, buildId), refreshed on
# every build; the generated file changes only when the revision or the diff does.
set(_build_id_cpp "${CMAKE_CURRENT_BINARY_DIR}/generated/build_id.cpp")
add_custom_target(terranav_build_id
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${_build_id_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/TerranavBuildId.cmake
  BYPRODUCTS ${_build_id_cpp}
  COMMENT "Recording the source revision")
target_sources(terranav_core PRIVATE ${_build_id_cpp})
add_dependencies(terranav_core terranav_build_id)

# The AVX2 packet kernels (eigen_packet_math_avx2.cpp) are built for AVX2 without FMA, in a
# translation unit of their own, and run only on CPUs that have AVX2.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND NOT TERRANAV_NATIVE)
  set_source_files_properties(eigen_packet_math_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma")
endif()
