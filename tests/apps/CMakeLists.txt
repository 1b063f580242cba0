# Integration tests of the terranav program: each test runs the built binary through a small
# CMake script (cli_driver.cmake) that writes its inputs into its own work folder and checks
# exit codes, stderr and the files written.
if(NOT TARGET terranav)
  return()
endif()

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
  authors_map_1)
foreach(_case ${_cases})
  add_test(NAME apps.cli.${_case}
           COMMAND ${CMAKE_COMMAND}
                   -DTERRANAV=$<TARGET_FILE:terranav>
                   -DCASE=${_case}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work/${_case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_driver.cmake)
  set_tests_properties(apps.cli.${_case} PROPERTIES LABELS integration
                       ENVIRONMENT "${TERRANAV_TEST_ENV}" TIMEOUT 120
                       SKIP_REGULAR_EXPRESSION "TERRANAV_TEST_SKIPPED")
endforeach()
