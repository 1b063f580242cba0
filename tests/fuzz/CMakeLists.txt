# libFuzzer targets (preset `fuzz`, clang only): one per reader family, each driving the same
# path-based reader the command line uses. scripts/fuzz.sh builds, seeds and runs them.
set(_fuzz_targets
  authors_xml=terranav::terrain
  ascii_grid=terranav::terrain
  png_heightmap=terranav::terrain
  movingai=terranav::planners
  point_cloud=terranav::mapping
  tum_trajectory=terranav::mapping
  yaml_options=terranav::navigation,terranav::mapping)
add_custom_target(fuzzers)
foreach(_entry ${_fuzz_targets})
  string(REPLACE "=" ";" _parts "${_entry}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _deps)
  string(REPLACE "," ";" _deps "${_deps}")
  add_executable(fuzz_${_name} fuzz_${_name}.cpp fuzz_budget.cpp)
  target_link_libraries(fuzz_${_name} PRIVATE ${_deps})
  target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
  terranav_set_build_flags(fuzz_${_name})
  add_dependencies(fuzzers fuzz_${_name})
endforeach()
