find_package(GTest REQUIRED)
include(GoogleTest)

# Instrumented code (TERRANAV_SANITIZE) runs several times slower: the script tests' limits and
# the planners' wall-clock budgets in tests (TERRANAV_TEST_TIME_SCALE, read by
# tests/terrain/test_support.hpp) grow by this factor.
if(TERRANAV_SANITIZE)
  set(TERRANAV_TEST_SLOWDOWN 5)
else()
  set(TERRANAV_TEST_SLOWDOWN 1)
endif()

# One test program per layer folder: tests/<layer>/*_test.cpp (label unit) and
# *_itest.cpp (label integration). Tests find the authors' data and the scenarios through
# environment variables set here, so a test can also be run by hand from any folder.
set(TERRANAV_TEST_ENV
  "TERRANAV_AUTHORS_DATA=${TERRANAV_AUTHORS_DATA}"
  "TERRANAV_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "TERRANAV_TEST_TIME_SCALE=${TERRANAV_TEST_SLOWDOWN}")

function(terranav_add_test_program layer)
  cmake_parse_arguments(T "" "" "DEPS" ${ARGN})
  foreach(kind test itest)
    file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_${kind}.cpp")
    if(NOT _sources)
      continue()
    endif()
    string(REPLACE "/" "_" _name "${layer}")
    set(_target terranav_${_name}_${kind}s)
    add_executable(${_target} ${_sources} ${PROJECT_SOURCE_DIR}/tests/support/private_temp_dir.cpp)
    target_link_libraries(${_target} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${_target} PRIVATE
      TERRANAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    terranav_set_build_flags(${_target})
    if(kind STREQUAL "test")
      set(_label unit)
    else()
      set(_label integration)
    endif()
    gtest_discover_tests(${_target} PROPERTIES LABELS ${_label} ENVIRONMENT "${TERRANAV_TEST_ENV}"
                         DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

# A layer's tests: its own tests/<layer>/CMakeLists.txt when it needs more, else the glob above.
foreach(_layer core terrain mapping robot costs planners controllers sim viz navigation experiments apps)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_layer}/CMakeLists.txt")
    add_subdirectory(${_layer})
  elseif(TARGET terranav::${_layer})
    terranav_add_test_program(${_layer} DEPS terranav::${_layer})
  endif()
endforeach()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/install/CMakeLists.txt")
  add_subdirectory(install)
endif()

# Bad inputs: every case of tests/bad_inputs/cases.txt runs the terranav binary under a memory cap
# and a time limit (tests/bad_inputs/run_cases.sh).
if(TARGET terranav)
  add_test(NAME bad_inputs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/run_cases.sh $<TARGET_FILE:terranav>
                   ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/cases.txt
                   ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/cases 2)
  math(EXPR _bad_inputs_timeout "600 * ${TERRANAV_TEST_SLOWDOWN}")
  math(EXPR _case_seconds "20 * ${TERRANAV_TEST_SLOWDOWN}")
  set(_bad_inputs_env ${TERRANAV_TEST_ENV} "TERRANAV_BAD_INPUT_SECONDS=${_case_seconds}")
  if(TERRANAV_SANITIZE)
    # ASan's shadow memory exceeds any virtual-memory cap, and its own use the 200 MB peak
    # check; the release suite checks the memory of every case.
    list(APPEND _bad_inputs_env "TERRANAV_BAD_INPUT_MEMORY_KB=unlimited"
         "TERRANAV_BAD_INPUT_RSS_KB=1048576")
  endif()
  set_tests_properties(bad_inputs PROPERTIES LABELS unit PROCESSORS 2 TIMEOUT ${_bad_inputs_timeout}
                       ENVIRONMENT "${_bad_inputs_env}")
endif()
