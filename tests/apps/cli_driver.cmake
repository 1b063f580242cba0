# Runs one command-line test case of the terranav program (cmake -P).
# Inputs: TERRANAV (the binary), CASE (the case name), WORK_DIR (a fresh folder for its files).
cmake_minimum_required(VERSION 3.22)

foreach(_var TERRANAV CASE WORK_DIR)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "cli_driver.cmake needs -D${_var}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# run(<expected exit code> args...): runs terranav in WORK_DIR (behind ${RUN_PREFIX}, e.g.
# "cmake -E env VAR=value", when set); sets RUN_OUT and RUN_ERR.
function(run expected)
  execute_process(COMMAND ${RUN_PREFIX} "${TERRANAV}" ${ARGN}
                  WORKING_DIRECTORY "${WORK_DIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT "${rc}" STREQUAL "${expected}")
    message(FATAL_ERROR "terranav ${ARGN}: exit code ${rc}, expected ${expected}\n"
                        "stdout:\n${out}\nstderr:\n${err}")
  endif()
  set(RUN_OUT "${out}" PARENT_SCOPE)
  set(RUN_ERR "${err}" PARENT_SCOPE)
endfunction()

# expect_contains(<text> <what> <substring>...): text (named `what` in the failure) contains each.
function(expect_contains text what)
  foreach(part ${ARGN})
    string(FIND "${text}" "${part}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${what} does not contain '${part}':\n${text}")
    endif()
  endforeach()
endfunction()

# expect_one_error_line(<substring>...): stderr is one line "terranav: ..." containing each.
function(expect_one_error_line)
  string(REGEX REPLACE "\n$" "" err "${RUN_ERR}")
  if(err STREQUAL "")
    message(FATAL_ERROR "expected an error line on stderr, got nothing")
  endif()
  string(FIND "${err}" "\n" newline)
  if(NOT newline EQUAL -1)
    message(FATAL_ERROR "expected one line on stderr, got:\n${RUN_ERR}")
  endif()
  if(NOT err MATCHES "^terranav: ")
    message(FATAL_ERROR "stderr does not start with 'terranav: ': ${err}")
  endif()
  expect_contains("${err}" "stderr" ${ARGN})
endfunction()

# expect_png(<file> <min size in bytes>): the file exists, has the PNG signature and some size.
function(expect_png file min_bytes)
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "missing ${file}")
  endif()
  file(READ "${file}" signature LIMIT 8 HEX)
  if(NOT signature STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${file} is not a PNG (signature ${signature})")
  endif()
  file(SIZE "${file}" bytes)
  if(bytes LESS min_bytes)
    message(FATAL_ERROR "${file} has only ${bytes} bytes")
  endif()
endfunction()

# write_task_scenario(<file>): 4 x 3 m flat ground at 5 cm with a 0.5 m block across y = 1.5 m
# and two tasks around it whose start and goal are free at every heading.
function(write_task_scenario file)
  file(WRITE "${file}" "name: blocktasks
terrain:
  size: [4.0, 3.0]
  origin: [0.0, 0.0]
  resolution: 0.05
  primitives:
    - {type: box, min: [1.8, 0.8], max: [2.2, 2.2], top: 0.5}
tasks:
  list:
    - {start: [0.5, 1.5], goal: [3.5, 1.5]}
    - {start: [0.5, 0.4], goal: [3.5, 2.6]}
")
endfunction()

# count_lines(<file> <variable>): number of lines of a text file.
function(count_lines file variable)
  file(STRINGS "${file}" lines)
  list(LENGTH lines n)
  set(${variable} ${n} PARENT_SCOPE)
endfunction()

# expect_out(<substring>...): stdout of the last run contains each.
function(expect_out)
  expect_contains("${RUN_OUT}" "stdout" ${ARGN})
endfunction()

# An asymmetric 8 x 6 cell map (0.5 m cells, x in [0, 4], y in [0, 3]) with a 0.6 m block in
# its north-east corner and one unknown cell.
set(MAP "${WORK_DIR}/small.asc")
file(WRITE "${MAP}" "ncols 8
nrows 6
xllcorner 0.0
yllcorner 0.0
cellsize 0.5
NODATA_value -9999
0 0 0 0 0 0 0.6 0.6
0 0 0 0 0 0 0.6 0.6
0 0 0.05 0.1 0 0 0 0
0 0 0.1 0.2 0.1 0 0 0
0 0 0.05 0.1 0 0 0 -9999
0 0 0 0 0 0 0 0
")

if(CASE STREQUAL "help")
  run(0 --help)
  foreach(word Usage render analyze)
    string(FIND "${RUN_OUT}" "${word}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "terranav --help does not mention ${word}:\n${RUN_OUT}")
    endif()
  endforeach()
  # Every subcommand listed in the main help (and their own subcommands, such as
  # `bench table1`) answers --help with its own usage and exit code 0.
  set(count 0)
  set(queue ".")
  while(queue)
    list(POP_FRONT queue prefix)
    string(REPLACE "." ";" words "${prefix}")
    list(FILTER words EXCLUDE REGEX "^$")
    run(0 ${words} --help)
    if(NOT RUN_OUT MATCHES "Subcommands:\n")
      continue()
    endif()
    string(REGEX REPLACE ".*Subcommands:\n" "" listing "${RUN_OUT}")
    string(REPLACE "\n" ";" lines "${listing}")
    foreach(line IN LISTS lines)
      # Subcommand lines are indented by two spaces; wrapped descriptions by many more.
      if(NOT line MATCHES "^  ([a-z][a-z0-9_-]*)( |$)")
        continue()
      endif()
      set(name "${CMAKE_MATCH_1}")
      set(command ${words} ${name})
      run(0 ${command} --help)
      list(JOIN command " " shown)
      string(FIND "${RUN_OUT}" "terranav ${shown}" usage_at)
      if(usage_at EQUAL -1)
        message(FATAL_ERROR "terranav ${shown} --help is not its own help:\n${RUN_OUT}")
      endif()
      message(STATUS "checked terranav ${shown} --help")
      math(EXPR count "${count} + 1")
      list(APPEND queue "${prefix}.${name}")
    endforeach()
  endwhile()
  run(0 --help)
  if(count LESS 2)
    message(FATAL_ERROR "found only ${count} subcommands in:\n${RUN_OUT}")
  endif()
  run(0 render --help)
  foreach(option --output --untraversable --tasks --task --path --title --width)
    string(FIND "${RUN_OUT}" "${option}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "render --help lacks ${option}")
    endif()
  endforeach()
  run(0 analyze --help)
  foreach(option --export --radius --delta --lambda --alpha)
    string(FIND "${RUN_OUT}" "${option}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "analyze --help lacks ${option}")
    endif()
  endforeach()
  # No subcommand, or an unknown one, is an error.
  run(2)
  expect_one_error_line("subcommand")
  run(2 rendr x.asc)
  expect_one_error_line("rendr" "render")

elseif(CASE STREQUAL "render_map")
  run(0 render "${MAP}" -o "${WORK_DIR}/out/small.png" --width 400 --untraversable)
  expect_png("${WORK_DIR}/out/small.png" 2000)
  string(FIND "${RUN_OUT}" "400 x" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "render did not report the figure size: ${RUN_OUT}")
  endif()

elseif(CASE STREQUAL "render_scenario_overlays")
  file(WRITE "${WORK_DIR}/tiny.yaml" "name: tiny
description: a small cone with two tasks
terrain:
  size: [4.0, 3.0]
  resolution: 0.1
  primitives:
    - {type: cone, center: [0.0, 0.0], base_diameter: 2.0, top_diameter: 0.5, height: 0.5}
tasks:
  list:
    - {start: [-1.5, -1.0], goal: [1.5, 1.0]}
    - {start: [-1.5, 1.0], goal: [1.5, -1.0]}
")
  file(WRITE "${WORK_DIR}/a.csv" "x,y,yaw\n-1.5,-1.0,0\n0,-1.3,0.3\n1.5,1.0,0.8\n")
  file(WRITE "${WORK_DIR}/b.csv" "t,x,y\n0,-1.5,1.0\n1,0,1.3\n2,1.5,-1.0\n")
  run(0 render tiny.yaml -o tiny.png --tasks --path a.csv b.csv --title "two paths")
  expect_png("${WORK_DIR}/tiny.png" 5000)
  string(FIND "${RUN_OUT}" "2 task(s), 2 path(s)" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "render did not report tasks and paths: ${RUN_OUT}")
  endif()
  run(0 render tiny.yaml -o one.png --task 1)
  expect_png("${WORK_DIR}/one.png" 5000)
  run(2 render tiny.yaml -o none.png --task 7)
  expect_one_error_line("tiny.yaml" "--task" "7")
  run(2 render small.asc -o none.png --tasks)
  expect_one_error_line("small.asc" "no tasks")

elseif(CASE STREQUAL "analyze_export")
  run(0 analyze "${MAP}" --export "${WORK_DIR}/layers" --radius 0.5 --delta 0.5 --lambda 4
      --alpha 0.5 --width 400 --summary "${WORK_DIR}/summary.md")
  file(READ "${WORK_DIR}/summary.md" summary)
  if(NOT summary MATCHES "\\| traversable \\| " OR summary MATCHES "analysis time")
    message(FATAL_ERROR "analyze --summary wrote a wrong table:\n${summary}")
  endif()
  foreach(word "8 x 6 cells" "4.00 m x 3.00 m" "resolution" "-0.000 .. 0.600 m" "known"
          "97.9 %" "traversable" "slope" "p50" "p90" "p99" "max" "roughness" "step height"
          "analysis time")
    string(FIND "${RUN_OUT}" "${word}" at)
    if(at EQUAL -1)
      string(FIND "${RUN_OUT}" "0.000 .. 0.600 m" at2)
      if(NOT (word STREQUAL "-0.000 .. 0.600 m" AND NOT at2 EQUAL -1))
        message(FATAL_ERROR "analyze summary lacks '${word}':\n${RUN_OUT}")
      endif()
    endif()
  endforeach()
  foreach(layer elevation slope_rad roughness_m sock_score traversability traversable
          distance_to_untraversable_m step_height_m)
    expect_png("${WORK_DIR}/layers/${layer}.png" 2000)
    if(NOT EXISTS "${WORK_DIR}/layers/${layer}.asc")
      message(FATAL_ERROR "missing ${layer}.asc")
    endif()
    file(STRINGS "${WORK_DIR}/layers/${layer}.asc" header LIMIT_COUNT 2)
    if(NOT header MATCHES "ncols +8" OR NOT header MATCHES "nrows +6")
      message(FATAL_ERROR "${layer}.asc has an unexpected header: ${header}")
    endif()
  endforeach()
  # The exported elevation reads back with the map's heights: the north-east block is 0.6 m.
  file(STRINGS "${WORK_DIR}/layers/elevation.asc" rows)
  list(LENGTH rows row_count)
  if(NOT row_count EQUAL 12)
    message(FATAL_ERROR "elevation.asc has ${row_count} lines, expected 6 header + 6 rows")
  endif()
  list(GET rows 6 north)
  if(NOT north MATCHES "0\\.6[0-9]* +0\\.6[0-9]* *$")
    message(FATAL_ERROR "elevation.asc first data row (north) is '${north}'")
  endif()
  run(2 analyze "${MAP}" --radius -1)
  expect_one_error_line("radius" "-1")

elseif(CASE STREQUAL "error_missing_file")
  run(2 render "${WORK_DIR}/does_not_exist.asc" -o x.png)
  expect_one_error_line("does_not_exist.asc")
  run(2 analyze "${WORK_DIR}/does_not_exist.yaml")
  expect_one_error_line("does_not_exist.yaml")

elseif(CASE STREQUAL "error_malformed_map")
  file(WRITE "${WORK_DIR}/broken.asc" "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 0.1\n1 2 3\n4 five 6\n")
  run(2 render broken.asc -o x.png)
  expect_one_error_line("broken.asc")
  run(2 analyze broken.asc)
  expect_one_error_line("broken.asc")
  file(WRITE "${WORK_DIR}/broken.xml" "<map><resolution>0.05</resolution><width>")
  run(2 analyze broken.xml)
  expect_one_error_line("broken.xml")
  if(EXISTS "${WORK_DIR}/x.png")
    message(FATAL_ERROR "a failed render left x.png behind")
  endif()

elseif(CASE STREQUAL "error_unknown_option")
  run(2 render "${MAP}" -o x.png --no-such-option)
  expect_one_error_line("--no-such-option")
  run(2 analyze "${MAP}" --radius notanumber)
  expect_one_error_line("notanumber")
  run(2 render "${MAP}")
  expect_one_error_line("--output")

elseif(CASE STREQUAL "navigate_start_goal")
  # navigate and follow on a start and goal of any map (here a scenario without using its
  # tasks): the closed loop goes round the block; a start or goal off the map, on the block or
  # on an unknown cell (given or from a task), a missing half, a clash with --task and bad
  # options of navigate and bench table2 each give one error line and exit code 2.
  write_task_scenario("${WORK_DIR}/tasks.yaml")
  file(READ "${WORK_DIR}/tasks.yaml" scenario)
  string(REPLACE "{start: [0.5, 1.5]" "{start: [2.0, 1.5]" scenario "${scenario}")
  file(WRITE "${WORK_DIR}/on_block.yaml" "${scenario}")
  run(0 navigate tasks.yaml --start 0.5,1.5 --goal 3.5,1.5 --csv run.csv -o run.png)
  expect_out("blocktasks start-goal:" "reached, waypoints 1/1" "wrote run.png")
  expect_png("${WORK_DIR}/run.png" 2000)
  count_lines("${WORK_DIR}/run.csv" rows)
  if(rows LESS 20)
    message(FATAL_ERROR "run.csv has only ${rows} lines")
  endif()
  run(0 follow tasks.yaml --start 0.5,0.4 --goal 3.5,0.4 -o follow.png)
  expect_out("blocktasks start-goal with" "reached")
  foreach(command navigate follow)
    run(2 ${command} tasks.yaml --start -1,1.5 --goal 3.5,1.5)
    expect_one_error_line("tasks.yaml" "--start" "off the map" "-1,1.5")
    run(2 ${command} tasks.yaml --start 2.0,1.5 --goal 3.5,1.5)
    expect_one_error_line("tasks.yaml" "--start" "not a valid pose" "2,1.5")
    run(2 ${command} tasks.yaml --start 0.5,1.5 --goal 2.0,1.2)
    expect_one_error_line("tasks.yaml" "--goal" "of the goal is valid" "at any heading" "2,1.2")
    run(2 ${command} on_block.yaml --task 0)
    expect_one_error_line("on_block.yaml" "--task" "the start is not a valid pose" "2,1.5")
    run(2 ${command} tasks.yaml --start 0.5,1.5)
    expect_one_error_line("--start/--goal" "give both")
    run(2 ${command} tasks.yaml --start 0.5,1.5 --goal 3.5,x)
    expect_one_error_line("--goal" "3.5,x")
    run(2 ${command} "${MAP}" --start 3.75,0.75 --goal 0.5,0.5)
    expect_one_error_line("small.asc" "--start" "unknown")
  endforeach()
  run(2 navigate tasks.yaml --start 0.5,1.5 --goal 3.5,1.5 --task 0)
  expect_one_error_line("give exactly one")
  run(2 navigate tasks.yaml)
  expect_one_error_line("give exactly one")
  run(2 navigate tasks.yaml --task 0 --planner nosuchplanner)
  expect_one_error_line("--planner" "nosuchplanner")
  run(2 navigate tasks.yaml --task 7)
  expect_one_error_line("tasks.yaml" "--task" "7")
  run(2 navigate tasks.yaml --route)
  expect_one_error_line("tasks.yaml" "--route" "no route")
  run(2 bench table2 --methods teb --output out)
  expect_one_error_line("--methods" "teb")
  run(2 bench table2 --seeds 0 --output out)
  expect_one_error_line("--seeds" "0")

elseif(CASE STREQUAL "error_scenario_unknown_key")
  file(WRITE "${WORK_DIR}/bad.yaml" "name: bad
terrain:
  size: [2.0, 2.0]
  resolution: 0.1
  bogus_key: 3
")
  run(2 render bad.yaml -o x.png)
  expect_one_error_line("bad.yaml" "bogus_key")
  run(2 analyze bad.yaml)
  expect_one_error_line("bad.yaml" "bogus_key")

elseif(CASE STREQUAL "error_bad_path_csv")
  file(WRITE "${WORK_DIR}/bad.csv" "x,y\n0,0\n1,oops\n")
  run(2 render "${MAP}" -o x.png --path bad.csv)
  expect_one_error_line("bad.csv" "line 3" "oops")
  file(WRITE "${WORK_DIR}/noheader.csv" "0,0\n1,1\n")
  run(2 render "${MAP}" -o x.png --path noheader.csv)
  expect_one_error_line("noheader.csv" "header")

elseif(CASE STREQUAL "plan")
  # 4 x 3 m flat ground at 5 cm with a 0.5 m block across the straight line.
  file(WRITE "${WORK_DIR}/block.yaml" "terrain:
  size: [4.0, 3.0]
  origin: [0.0, 0.0]
  resolution: 0.05
  primitives:
    - {type: box, min: [1.8, 0.8], max: [2.2, 2.2], top: 0.5}
")
  run(0 plan block.yaml --planner thetastar --start 0.5,1.5 --goal 3.5,1.5 -o path.csv
      --png path.png)
  if(NOT RUN_OUT MATCHES "status solved" OR NOT RUN_OUT MATCHES "re-check valid")
    message(FATAL_ERROR "plan did not report a valid solved path:\n${RUN_OUT}")
  endif()
  file(STRINGS "${WORK_DIR}/path.csv" rows)
  list(LENGTH rows n)
  if(n LESS 4)  # header, start, at least one turn around the block, goal
    message(FATAL_ERROR "path.csv has ${n} lines; a detour needs at least 4")
  endif()
  expect_png("${WORK_DIR}/path.png" 5000)
  # Flat ground has no untraversable cell: the path's clearance is infinite, and the result
  # still travels back from the planning process.
  file(WRITE "${WORK_DIR}/flat.yaml" "terrain:
  size: [4.0, 3.0]
  origin: [0.0, 0.0]
  resolution: 0.05
  primitives: []
")
  foreach(planner thetastar rrtstar)
    run(0 plan flat.yaml --planner ${planner} --start 0.5,1.5 --goal 3.5,1.5 --time-limit 0.2)
    expect_out("status solved" "clearance inf")
  endforeach()
  run(2 plan block.yaml --start 9.0,1.5 --goal 3.5,1.5)
  expect_one_error_line("block.yaml" "--start" "9,1.5")
  run(2 plan block.yaml --start 0.5,1.5 --goal 2.0,1.5)
  expect_one_error_line("block.yaml" "--goal" "2,1.5")
  run(2 plan block.yaml --planner nosuchplanner --start 0.5,1.5 --goal 3.5,1.5)
  expect_one_error_line("nosuchplanner")
  # A planner that kills its process (OMPL 1.5.2's AIT* and ABIT* can) is one error line, exit 1.
  set(RUN_PREFIX "${CMAKE_COMMAND}" -E env TERRANAV_ABORT_IN_PLANNER=rrtstar)
  run(1 plan block.yaml --planner rrtstar --start 0.5,1.5 --goal 3.5,1.5)
  unset(RUN_PREFIX)
  expect_one_error_line("rrtstar" "crashed")

elseif(CASE STREQUAL "bench_ompl")
  # One map, one query, one grid and one sampling planner: two experiments, 1 + 2 runs.
  write_task_scenario("${WORK_DIR}/tasks.yaml")
  set(bench bench ompl --scenarios tasks.yaml --planners thetastar,rrtconnect --queries 1
      --runs 2 --time-limit 0.2 --output-dir out)
  run(0 ${bench})
  expect_out("[1/2] blocktasks query 0 (task 0), grid" "[2/2] blocktasks query 0 (task 0), sampling"
             "2 experiments: 0 resumed, 2 run, 0 failed")
  file(GLOB logs "${WORK_DIR}/out/logs/*.log")
  list(LENGTH logs n)
  if(NOT n EQUAL 2)
    message(FATAL_ERROR "expected 2 OMPL logs, found ${n}: ${logs}")
  endif()
  foreach(log ${logs})
    file(STRINGS "${log}" first LIMIT_COUNT 1)
    if(NOT first STREQUAL "OMPL version 1.5.2")
      message(FATAL_ERROR "${log} starts with '${first}', expected 'OMPL version 1.5.2'")
    endif()
    file(READ "${log}" text)
    foreach(property "path cost REAL" "min clearance REAL" "max slope REAL"
            "time to first solution REAL")
      string(FIND "${text}" "\n${property}\n" at)
      if(at EQUAL -1)
        message(FATAL_ERROR "${log} lacks the property '${property}'")
      endif()
    endforeach()
  endforeach()
  file(READ "${WORK_DIR}/out/summary_blocktasks.md" summary)
  foreach(planner thetastar rrtconnect)
    if(NOT summary MATCHES "\n\\| ${planner} \\| ")
      message(FATAL_ERROR "summary_blocktasks.md has no row for ${planner}:\n${summary}")
    endif()
  endforeach()
  expect_png("${WORK_DIR}/out/costs_blocktasks.png" 2000)
  count_lines("${WORK_DIR}/out/runs.tsv" rows)
  if(NOT rows EQUAL 4)  # header + 1 grid run + 2 sampling runs
    message(FATAL_ERROR "runs.tsv has ${rows} lines, expected 4")
  endif()
  file(GLOB cached RELATIVE "${WORK_DIR}/out/.runs" "${WORK_DIR}/out/.runs/*")
  foreach(group grid sampling)
    if(NOT cached MATCHES "(^|;)blocktasks_q0_${group}_[0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f]\\.tsv(;|$)")
      message(FATAL_ERROR "no .runs file for the ${group} experiment: ${cached}")
    endif()
  endforeach()
  file(READ "${WORK_DIR}/out/runs.tsv" first_tsv)

  # The same call reuses both experiments and writes the same rows.
  run(0 ${bench})
  expect_out("grid: 1 planners x 1 runs (resumed)" "sampling: 1 planners x 2 runs (resumed)"
             "2 experiments: 2 resumed, 0 run, 0 failed")
  file(READ "${WORK_DIR}/out/runs.tsv" second_tsv)
  if(NOT second_tsv STREQUAL first_tsv)
    message(FATAL_ERROR "a resumed call changed runs.tsv:\n${first_tsv}\nthen\n${second_tsv}")
  endif()
  # An experiment whose log is missing runs again (a crashed one leaves no .runs file).
  file(REMOVE "${WORK_DIR}/out/logs/blocktasks_q0_grid.log")
  run(0 ${bench})
  expect_out("grid: 1 planners x 1 runs\n" "sampling: 1 planners x 2 runs (resumed)"
             "2 experiments: 1 resumed, 1 run, 0 failed")
  # --no-resume, and a changed option, run everything again; stale .runs files are replaced.
  run(0 ${bench} --no-resume)
  expect_out("2 experiments: 0 resumed, 2 run, 0 failed")
  run(0 ${bench} --seed 2)
  expect_out("2 experiments: 0 resumed, 2 run, 0 failed")
  count_lines("${WORK_DIR}/out/runs.tsv" rows)
  file(GLOB cached "${WORK_DIR}/out/.runs/*")
  list(LENGTH cached n)
  if(NOT rows EQUAL 4 OR NOT n EQUAL 2)
    message(FATAL_ERROR "after reruns: runs.tsv has ${rows} lines (expected 4), .runs holds ${n} "
                        "files (expected 2): ${cached}")
  endif()

  # A planner that kills its experiment's process: the others run again without it, and its
  # runs are kept as crashed (TERRANAV_ABORT_IN_PLANNER makes the named planner abort).
  set(crash bench ompl --scenarios tasks.yaml --planners thetastar,rrtconnect,rrtstar --queries 1
      --runs 2 --time-limit 0.2 --output-dir crash)
  set(RUN_PREFIX "${CMAKE_COMMAND}" -E env TERRANAV_ABORT_IN_PLANNER=rrtconnect)
  run(0 ${crash})
  unset(RUN_PREFIX)
  expect_out("failed (killed by signal 6 in rrtconnect, run 0); running the other 1 planners "
             "again without rrtconnect" "2 experiments: 0 resumed, 2 run, 0 failed")
  file(READ "${WORK_DIR}/crash/summary_blocktasks.md" summary)
  if(NOT summary MATCHES "\n\\| rrtconnect \\| 2 \\| 0 \\| " OR
     NOT summary MATCHES "\n\\| rrtstar \\| 2 \\| 100 \\| " OR
     NOT summary MATCHES "rrtconnect killed the experiment process on query 0")
    message(FATAL_ERROR "the summary does not report the crash as expected:\n${summary}")
  endif()
  count_lines("${WORK_DIR}/crash/runs.tsv" rows)
  if(NOT rows EQUAL 6)  # header + 1 grid run + 2 rrtstar runs + 2 crashed rrtconnect runs
    message(FATAL_ERROR "runs.tsv has ${rows} lines, expected 6")
  endif()
  run(0 ${crash})
  expect_out("2 experiments: 2 resumed, 0 run, 0 failed")

  run(2 bench ompl --scenarios missing.yaml --output-dir out)
  expect_one_error_line("missing.yaml" "--scenarios" "file not found")
  run(2 bench ompl --scenarios tasks.yaml --planners nosuchplanner --output-dir out)
  expect_one_error_line("--planners" "nosuchplanner")
  run(2 bench ompl --scenarios tasks.yaml --runs 0 --output-dir out)
  expect_one_error_line("--runs" "0")

elseif(CASE STREQUAL "map")
  # Scans along the task's line over flat ground with a block: the fused map matches the truth.
  write_task_scenario("${WORK_DIR}/tasks.yaml")
  # The camera 1 m up sees the block's top as well as the ground.
  run(0 map tasks.yaml --scans 4 --camera-height 1.0 -o fused.asc --png fused.png
      --summary fused.md)
  expect_out("4 scans from" "scan 4/4: " "known cells" "RMS" "wrote fused.md")
  string(REGEX MATCH "95th percentile ([0-9.]+) mm" _ "${RUN_OUT}")
  if(NOT CMAKE_MATCH_1 OR CMAKE_MATCH_1 GREATER 10)
    message(FATAL_ERROR "95th percentile height error '${CMAKE_MATCH_1}' mm is missing or above "
                        "10 mm:\n${RUN_OUT}")
  endif()
  expect_png("${WORK_DIR}/fused.png" 5000)
  file(READ "${WORK_DIR}/fused.asc" asc)
  expect_contains("${asc}" "fused.asc" "ncols" "NODATA_value")
  file(READ "${WORK_DIR}/fused.md" md)
  # The provenance names every argument as given and the build of the binary.
  expect_contains("${md}" "fused.md"
                  "- command: `terranav map tasks.yaml --scans 4 --camera-height 1.0 -o fused.asc --png fused.png --summary fused.md`"
                  "- built from: `" "| known cells |")
  # The same seed gives the same map.
  run(0 map tasks.yaml --scans 4 --camera-height 1.0 -o again.asc)
  file(READ "${WORK_DIR}/again.asc" again)
  if(NOT asc STREQUAL again)
    message(FATAL_ERROR "two runs with the same seed wrote different maps")
  endif()
  run(2 map tasks.yaml --scans 0)
  expect_one_error_line("--scans" "0")
  run(2 map tasks.yaml --start 9.0,1.5 --goal 1.0,1.5)
  expect_one_error_line("tasks.yaml" "--start" "9,1.5")
  run(2 map tasks.yaml --camera-pitch 2)
  expect_one_error_line("--camera-pitch" "2")
  run(2 map tasks.yaml --task 99)
  expect_one_error_line("tasks.yaml" "--task" "99")
  file(WRITE "${WORK_DIR}/mapper.yaml" "max_range_m: 2.0\n")
  run(0 map tasks.yaml --scans 2 --mapper-params mapper.yaml --summary ranged.md)
  file(READ "${WORK_DIR}/ranged.md" ranged)
  expect_contains("${ranged}" "ranged.md" "--mapper-params mapper.yaml")
  file(WRITE "${WORK_DIR}/typo.yaml" "max_rnage_m: 2.0\n")
  run(2 map tasks.yaml --mapper-params typo.yaml)
  expect_one_error_line("typo.yaml" "max_rnage_m")

elseif(CASE STREQUAL "fuse")
  # Scans saved by map, fused again from their files; then a hand-written .xyz and bad input.
  write_task_scenario("${WORK_DIR}/tasks.yaml")
  file(MAKE_DIRECTORY "${WORK_DIR}/clouds")
  run(0 map tasks.yaml --start 0.3,1.5 --goal 2.5,1.5 --scans 3 --camera-height 1.0
      --save-clouds clouds)
  file(GLOB clouds "${WORK_DIR}/clouds/*.pcd")
  list(LENGTH clouds n)
  if(NOT n EQUAL 3)
    message(FATAL_ERROR "map --save-clouds wrote ${n} clouds, expected 3")
  endif()
  run(0 fuse --poses clouds/trajectory.txt --sensor-to-robot 0,0,1,0,0.45,0 clouds/scan_001.pcd
      clouds/scan_002.pcd clouds/scan_003.pcd -o fused.asc --png fused.png)
  expect_out("clouds/scan_003.pcd (t = 3 s): " "fused" "known cells" "wrote fused.asc")
  expect_png("${WORK_DIR}/fused.png" 5000)
  file(WRITE "${WORK_DIR}/three.xyz" "# x y z\n0.02 0.02 0.1\n0.07 0.02 0.2\n0.02 0.07 0.3\n")
  run(0 fuse three.xyz --sensor 0,0,1 -o three.asc)
  expect_out("3 points: 0 fused, 3 initialised" "known cells 3 of 4")
  run(2 fuse three.xyz -o x.asc)
  expect_one_error_line("three.xyz" "--sensor")
  file(WRITE "${WORK_DIR}/bad.xyz" "0 0 0\n1 2\n")
  run(2 fuse bad.xyz --sensor 0,0,1 -o x.asc)
  expect_one_error_line("bad.xyz" "line 2" "1 2")
  file(WRITE "${WORK_DIR}/empty.xyz" "")
  run(2 fuse empty.xyz --sensor 0,0,1 -o x.asc)
  expect_one_error_line("empty.xyz" "no points")
  run(2 fuse three.xyz --sensor 0,0,1 --resolution 1e-6 -o x.asc)
  expect_one_error_line("--resolution" "coarser")
  file(WRITE "${WORK_DIR}/mapper.yaml" "noise: {sigma_min_m: 0, sigma_per_m2: 0}\n")
  run(2 fuse three.xyz --sensor 0,0,1 --mapper-params mapper.yaml -o x.asc)
  expect_one_error_line("mapper.yaml" "noise.sigma_min_m" "0")
  run(2 fuse three.xyz --sensor 0,0,1 --max-points 2 -o x.asc)
  expect_one_error_line("three.xyz" "limit" "2")

elseif(CASE STREQUAL "geotiff")
  # GeoTIFF in and out through GDAL's own tools (gdal-bin): a DEM made by gdal_translate is
  # analysed with its CRS, its layers exported as GeoTIFF; a geographic DEM is refused or
  # resampled; a fused map is written as GeoTIFF with a CRS.
  find_program(GDAL_TRANSLATE gdal_translate)
  find_program(GDALINFO gdalinfo)
  if(NOT GDAL_TRANSLATE OR NOT GDALINFO)
    message("TERRANAV_TEST_SKIPPED: gdal-bin not installed (scripts/install-deps.sh)")
    return()
  endif()
  execute_process(COMMAND "${GDAL_TRANSLATE}" -q -a_srs EPSG:32632 small.asc dem.tif
                  WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE rc)
  run(0 analyze dem.tif --export layers --export-format tif --radius 0.5)
  expect_out("8 x 6 cells" "CRS:" "UTM zone 32N" "layers/slope_rad.tif")
  execute_process(COMMAND "${GDALINFO}" layers/slope_rad.tif WORKING_DIRECTORY "${WORK_DIR}"
                  OUTPUT_VARIABLE info)
  expect_contains("${info}" "gdalinfo slope_rad.tif" "Size is 8, 6" "UTM zone 32N"
                  "Pixel Size = (0.500000000000000,-0.500000000000000)"
                  "Description = slope_rad")
  run(2 analyze dem.tif --band 2)
  expect_one_error_line("dem.tif" "--band" "1 band(s)")
  execute_process(COMMAND "${GDAL_TRANSLATE}" -q -a_srs EPSG:4326 -a_ullr 9 47.0003 9.0004 47
                          small.asc lonlat.tif WORKING_DIRECTORY "${WORK_DIR}")
  run(2 render lonlat.tif -o x.png)
  expect_one_error_line("lonlat.tif" "geographic" "--resample")
  run(0 analyze lonlat.tif --resample 2)
  expect_out("UTM zone 32N" "resolution:" "2.000 m")
  file(WRITE "${WORK_DIR}/three.xyz" "0.02 0.02 0.1\n0.07 0.02 0.2\n0.02 0.07 0.3\n")
  run(0 fuse three.xyz --sensor 0,0,1 --crs EPSG:32632 -o fused.tif)
  execute_process(COMMAND "${GDALINFO}" fused.tif WORKING_DIRECTORY "${WORK_DIR}"
                  OUTPUT_VARIABLE info)
  expect_contains("${info}" "gdalinfo fused.tif" "Size is 2, 2" "UTM zone 32N"
                  "Description = elevation" "Description = variance" "NoData Value=-9999")
  run(2 fuse three.xyz --sensor 0,0,1 --crs EPSG:4326 -o fused.tif)
  expect_one_error_line("--crs" "geographic")

elseif(CASE STREQUAL "fuse_poses")
  # A simulated run saved as a recorded one (camera-frame clouds + TUM trajectory) and fused
  # again through fuse --poses gives the map `terranav map` made, byte for byte.
  write_task_scenario("${WORK_DIR}/tasks.yaml")
  file(MAKE_DIRECTORY "${WORK_DIR}/run")
  run(0 map tasks.yaml --start 0.3,1.5 --goal 2.5,1.5 --scans 5 --camera-height 1.0 -o mapped.asc
      --save-clouds run)
  expect_out("wrote 5 poses to run/trajectory.txt" "the same map again: terranav fuse --poses")
  file(STRINGS "${WORK_DIR}/run/trajectory.txt" again REGEX "^# the same map again: ")
  string(REGEX REPLACE "^# the same map again: terranav " "" again "${again}")
  file(GLOB scans RELATIVE "${WORK_DIR}" "${WORK_DIR}/run/scan_*.pcd")
  list(LENGTH scans n)
  if(NOT n EQUAL 5)
    message(FATAL_ERROR "map --save-clouds wrote ${n} clouds, expected 5")
  endif()
  # The shell would expand run/scan_*.pcd; here the files are listed, newest first, to show
  # that fuse orders recorded clouds by time.
  list(REVERSE scans)
  list(JOIN scans " " scan_args)
  string(REPLACE "run/scan_*.pcd" "${scan_args}" again "${again}")
  separate_arguments(args UNIX_COMMAND "${again}")
  run(0 ${args})
  expect_out("poses run/trajectory.txt: 5 poses, 1 .. 5 s" "run/scan_001.pcd (t = 1 s)"
             "wrote fused.asc" "wrote fused.provenance.md")
  file(READ "${WORK_DIR}/mapped.asc" mapped)
  file(READ "${WORK_DIR}/fused.asc" fused)
  if(NOT mapped STREQUAL fused)
    message(FATAL_ERROR "fuse --poses of the saved run differs from the map of terranav map")
  endif()
  file(READ "${WORK_DIR}/fused.provenance.md" provenance)
  expect_contains("${provenance}" "fused.provenance.md" "- command: `terranav fuse --poses"
                  "- poses: `run/trajectory.txt` (5 poses, 1 .. 5 s)" "pcd binary"
                  "1 s (PCD header)")
  # A cloud at a time the trajectory does not cover, one without a time, bad combinations.
  file(WRITE "${WORK_DIR}/late_9.xyz" "0.5 0.5 0.1\n")
  run(2 fuse --poses run/trajectory.txt late_9.xyz -o x.asc)
  expect_one_error_line("late_9.xyz" "timestamp" "--max-time-diff" "9")
  file(WRITE "${WORK_DIR}/nostamp.xyz" "0.5 0.5 0.1\n")
  run(2 fuse --poses run/trajectory.txt nostamp.xyz -o x.asc)
  expect_one_error_line("nostamp.xyz" "timestamp" "# timestamp SECONDS")
  run(2 fuse --poses run/trajectory.txt --sensor 0,0,1 run/scan_001.pcd -o x.asc)
  expect_one_error_line("--sensor" "--poses")
  run(2 fuse --sensor-to-robot 0,0,1,0,0,0 run/scan_001.pcd -o x.asc)
  expect_one_error_line("--sensor-to-robot" "needs --poses")
  file(WRITE "${WORK_DIR}/bad.txt" "1 0 0 0 0 0 0 1\n2 0 0 0 0 0\n")
  run(2 fuse --poses bad.txt run/scan_001.pcd -o x.asc)
  expect_one_error_line("bad.txt" "line 2" "8 numbers")
  run(2 fuse --poses run/trajectory.txt --extent 0,0,4.01,3 run/scan_001.pcd -o x.asc)
  expect_one_error_line("--extent" "whole cells")
  # An xyz cloud in the sensor frame, stamped by its name: placed by the interpolated pose.
  file(WRITE "${WORK_DIR}/probe_1.5.xyz" "0 0 0\n")
  run(0 fuse --poses run/trajectory.txt --max-time-diff 0.6 probe_1.5.xyz -o probe.asc)
  expect_out("probe_1.5.xyz (t = 1.5 s): 1 points")

elseif(CASE STREQUAL "robot_radius")
  # One robot: plan, follow and analyze of sim_world all use sim_robot's 0.2 m footprint, and a
  # preset's robot_overrides is the only way to change it (printed).
  set(world "$ENV{TERRANAV_SOURCE_DIR}/scenarios/sim_world.yaml")
  run(0 plan "${world}" --planner thetastar --task 0)
  if(NOT RUN_OUT MATCHES "robot: sim_robot [^\n]*footprint radius 0.2 m; overrides: none")
    message(FATAL_ERROR "plan did not use sim_robot's radius:\n${RUN_OUT}")
  endif()
  run(0 follow "${world}" --task 0 --controller authors_sr -o follow.png)
  if(NOT RUN_OUT MATCHES "robot: sim_robot [^\n]*footprint radius 0.2 m; overrides: none")
    message(FATAL_ERROR "follow did not use sim_robot's radius:\n${RUN_OUT}")
  endif()
  run(0 analyze "${world}")
  if(NOT RUN_OUT MATCHES "radius 0.200 m \\(robot sim_robot\\)")
    message(FATAL_ERROR "analyze did not use sim_robot's radius:\n${RUN_OUT}")
  endif()
  file(WRITE "${WORK_DIR}/wide.yaml" "name: wide\nrobot_overrides: {footprint_radius_m: 0.3}\n")
  run(0 plan "${world}" --planner thetastar --task 0 --costs "${WORK_DIR}/wide.yaml")
  if(NOT RUN_OUT MATCHES "footprint radius 0.3 m; overrides: footprint_radius_m 0.2 -> 0.3")
    message(FATAL_ERROR "plan --costs did not apply and print the override:\n${RUN_OUT}")
  endif()
  file(WRITE "${WORK_DIR}/tuned.yaml" "name: tuned\nrobot: {footprint_radius_m: 0.3}\n")
  run(2 follow "${world}" --task 0 --controller "${WORK_DIR}/tuned.yaml")
  expect_one_error_line("tuned.yaml" "sim_robot.yaml" "footprint_radius_m")
elseif(CASE STREQUAL "plan_params")
  write_task_scenario("${WORK_DIR}/tasks.yaml")
  set(plan plan tasks.yaml --planner rrtconnect --task 0 --time-limit 0.2)
  file(WRITE "${WORK_DIR}/good.yaml" "rrtconnect:\n  range: 0.5\n")
  run(0 ${plan} --planner-params good.yaml)
  expect_out("status solved")
  file(WRITE "${WORK_DIR}/bad_key.yaml" "rrtconnect:\n  range: 0.5\n  bogus_range: 1\n")
  run(2 ${plan} --planner-params bad_key.yaml)
  expect_one_error_line("bad_key.yaml" "rrtconnect.bogus_range" "intermediate_states")
  file(WRITE "${WORK_DIR}/bad_value.yaml" "rrtstar:\n  number_sampling_attempts: abc\n")
  run(2 plan tasks.yaml --planner rrtstar --task 0 --time-limit 0.2 --planner-params bad_value.yaml)
  expect_one_error_line("bad_value.yaml" "rrtstar.number_sampling_attempts" "abc")
  file(WRITE "${WORK_DIR}/bad_real.yaml" "rrtconnect:\n  range: abc\n")
  run(2 ${plan} --planner-params bad_real.yaml)
  expect_one_error_line("bad_real.yaml" "rrtconnect.range" "abc")
  # A section for another planner than --planner is checked too.
  file(WRITE "${WORK_DIR}/other.yaml" "rrtconnect:\n  range: 0.5\nrrtstar:\n  bogus: 1\n")
  run(2 ${plan} --planner-params other.yaml)
  expect_one_error_line("other.yaml" "rrtstar.bogus")
  file(WRITE "${WORK_DIR}/bad_planner.yaml" "rrtconnects:\n  range: 0.5\n")
  run(2 ${plan} --planner-params bad_planner.yaml)
  expect_one_error_line("bad_planner.yaml" "rrtconnects" "valid keys" "thetastar")

elseif(CASE STREQUAL "authors_map_1")
  if("$ENV{TERRANAV_AUTHORS_DATA}" STREQUAL "")
    message("TERRANAV_TEST_SKIPPED: TERRANAV_AUTHORS_DATA is empty (the authors' data is not here)")
    return()
  endif()
  set(data "$ENV{TERRANAV_AUTHORS_DATA}")
  run(0 analyze "${data}/data/map_1.xml")
  foreach(word "200 x 200 cells" "10.00 m x 10.00 m" "0.050 m" "0.000 .. 2.500 m")
    string(FIND "${RUN_OUT}" "${word}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "analyze map_1.xml lacks '${word}':\n${RUN_OUT}")
    endif()
  endforeach()
  run(0 render "$ENV{TERRANAV_SOURCE_DIR}/scenarios/authors_map_1.yaml" --authors-data "${data}"
      -o map_1.png --tasks --untraversable)
  expect_png("${WORK_DIR}/map_1.png" 20000)
  string(FIND "${RUN_OUT}" "100 task(s)" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "render of authors_map_1 did not draw the 100 tasks: ${RUN_OUT}")
  endif()

else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()
