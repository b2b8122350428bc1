# Smoke tests of the shipped programs: every example binary of examples/ and
# every `predgait` command README.md shows, run for real on a tiny problem by
# one driver (smoke.py CASE: the test programs.CASE), in a fresh folder
# build/programs-test/CASE. Label "programs" (`ctest -L programs`): each a
# second to ~20 s, the set ~25-35 s on 2 cores; a case taking minutes would
# be "programs_slow" (left out by `-LE slow`): none so far.
# The tests of reference-data programs skip (exit 77) where the folder is
# absent: $PREDGAIT_REFERENCE_DATA, else ../shared/reference beside the
# source tree (support/predgait_support/reference_data.cpp).
if(PREDGAIT_ONLY OR NOT PREDGAIT_BUILD_EXAMPLES OR NOT TARGET predgait_cli)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_FOUND)
  message(STATUS "tests/programs: no python3, so no smoke tests of the programs")
  return()
endif()

get_filename_component(reference_default "${PROJECT_SOURCE_DIR}/../shared/reference" ABSOLUTE)
set(smoke ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/smoke.py
  --build ${PROJECT_BINARY_DIR} --source ${PROJECT_SOURCE_DIR} --reference ${reference_default})

# programs.CASE with the label and timeout; PROCESSORS for a case running two solves at once.
function(predgait_program_test case label timeout)
  add_test(NAME programs.${case} COMMAND ${smoke} ${case})
  set_tests_properties(programs.${case} PROPERTIES LABELS "${label}" TIMEOUT ${timeout} SKIP_RETURN_CODE 77 ${ARGN})
endfunction()

foreach(example tinamou_run tinamou_walk tinamou_run_simple tinamou_max_speed coelophysis_run
                coelophysis_max_speed planar_walker_walk planar_walker_drop biped3d_walk biped3d_run opensim_2d_walk)
  predgait_program_test(example_${example} programs 300)
endforeach()
foreach(command info fit_muscles solve_biped3d_walk solve_moco_2d_walk solve_predsim_falisse2022_walk
                check_derivatives study convert_osim_to_urdf convert_urdf_to_osim view compare sensitivity)
  predgait_program_test(predgait_${command} programs 300)
endforeach()
# README's study: all 13 runs of the tail tests on the tiny mesh, two at a
# time (4 s; 15-20 s with no MTU-polynomial caches of the variants yet).
predgait_program_test(predgait_study_coelophysis_tail_tests programs 600 PROCESSORS 2)

# README.md names exactly the options each example program's and each
# predgait command's --help lists (about 2 s: --help only).
predgait_program_test(readme_lists_every_option programs 120)

# CITATION.cff's version is CMakeLists.txt's project version; LICENSE, NOTICE
# and README's "Licence and citation" are there (reads files only: < 1 s).
predgait_program_test(citation_matches_version programs 60)

# README.md's programs and examples/'s targets each have a test above.
add_test(NAME programs.every_program_has_a_smoke_test
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_coverage.py
    --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR} --ctest ${CMAKE_CTEST_COMMAND})
set_tests_properties(programs.every_program_has_a_smoke_test PROPERTIES LABELS programs TIMEOUT 60)
