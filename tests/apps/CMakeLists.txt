# Tests of the terranav program.
# Unit: the shared CLI helpers (src/apps/cli_common.cpp) compiled into a GoogleTest program.
# Integration: each test runs the built binary through a small CMake script (cli_driver.cmake)
# that writes its inputs into its own work folder and checks exit codes, stderr and the files.
if(NOT TARGET terranav)
  return()
endif()

get_property(_layers GLOBAL PROPERTY TERRANAV_LAYER_TARGETS)
add_executable(terranav_apps_tests cli_common_test.cpp ${PROJECT_SOURCE_DIR}/src/apps/cli_common.cpp
               ${PROJECT_SOURCE_DIR}/tests/support/private_temp_dir.cpp)
target_include_directories(terranav_apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/apps)
target_link_libraries(terranav_apps_tests PRIVATE ${_layers} GTest::gtest GTest::gtest_main)
terranav_set_build_flags(terranav_apps_tests)
gtest_discover_tests(terranav_apps_tests PROPERTIES LABELS unit ENVIRONMENT "${TERRANAV_TEST_ENV}"
                     DISCOVERY_TIMEOUT 60)

set(_cases
  help
  render_map
  render_scenario_overlays
  analyze_export
  error_missing_file
  error_malformed_map
  error_unknown_option
  error_scenario_unknown_key
  error_bad_path_csv
  plan
  plan_params
  navigate_start_goal
  robot_radius
  map
  fuse
  fuse_poses
  geotiff
  bench_ompl
  authors_map_1)
math(EXPR _cli_timeout "120 * ${TERRANAV_TEST_SLOWDOWN}")
foreach(_case ${_cases})
  add_test(NAME apps.cli.${_case}
           COMMAND ${CMAKE_COMMAND}
                   -DTERRANAV=$<TARGET_FILE:terranav>
                   -DCASE=${_case}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work/${_case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_driver.cmake)
  set_tests_properties(apps.cli.${_case} PROPERTIES LABELS integration
                       ENVIRONMENT "${TERRANAV_TEST_ENV}" TIMEOUT ${_cli_timeout}
                       SKIP_REGULAR_EXPRESSION "TERRANAV_TEST_SKIPPED")
endforeach()

# A study killed mid-run resumes with nothing lost and nothing run twice.
math(EXPR _kill_timeout "180 * ${TERRANAV_TEST_SLOWDOWN}")
add_test(NAME apps.study_kill_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_kill_resume.sh $<TARGET_FILE:terranav>)
set_tests_properties(apps.study_kill_resume PROPERTIES LABELS integration
                     ENVIRONMENT "${TERRANAV_TEST_ENV}" TIMEOUT ${_kill_timeout})

# Seeded results do not depend on which of glibc's CPU-dispatched libm variants runs (a property
# of the optimised binary: the sanitizer pass leaves it out).
if(NOT TERRANAV_SANITIZE)
  add_test(NAME apps.libm_code_paths
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/libm_paths_test.sh $<TARGET_FILE:terranav>)
  set_tests_properties(apps.libm_code_paths PROPERTIES LABELS integration
                       ENVIRONMENT "${TERRANAV_TEST_ENV}" TIMEOUT 120)
endif()

# A study as a Slurm job array on a one-node cluster started on loopback (root and the Slurm and
# munge packages needed, else skipped): scripts/slurm/ submits it, the merged shards must equal a
# single-process run. studies/smoke.yaml (32 trials, about 50 s); instrumented, a quarter of it.
if(TERRANAV_SANITIZE)
  set(_slurm_spec ${CMAKE_CURRENT_SOURCE_DIR}/slurm_study_small.yaml)
else()
  set(_slurm_spec ${PROJECT_SOURCE_DIR}/studies/smoke.yaml)
endif()
math(EXPR _slurm_timeout "180 * ${TERRANAV_TEST_SLOWDOWN}")
add_test(NAME apps.slurm_study
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_study_test.sh $<TARGET_FILE:terranav>
                 ${PROJECT_SOURCE_DIR} ${_slurm_spec})
set_tests_properties(apps.slurm_study PROPERTIES LABELS integration PROCESSORS 2
                     ENVIRONMENT "${TERRANAV_TEST_ENV}" TIMEOUT ${_slurm_timeout}
                     SKIP_RETURN_CODE 77)
