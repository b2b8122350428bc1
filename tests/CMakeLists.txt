# One GoogleTest executable per folder of tests/: tests/<topic>/test_*.cpp
# become test_<topic>; tests/<topic>/slow_*.cpp become test_<topic>_slow and
# carry the ctest label "<topic>_slow" (ctest -L and -LE take regular
# expressions: `-LE slow` leaves them out, `-L <topic>` includes them; a
# list of labels cannot pass through gtest_discover_tests intact).
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(predgait_test_support INTERFACE)
target_include_directories(predgait_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(predgait_test_support INTERFACE
  PREDGAIT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PREDGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Tests that read model files independently of predgait (e.g. OpenSim files) use tinyxml2.
target_link_libraries(predgait_test_support INTERFACE predgait predgait_support GTest::gtest GTest::gtest_main tinyxml2::tinyxml2)

function(predgait_add_test_folder topic)
  file(GLOB fast CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${topic}/test_*.cpp)
  file(GLOB slow CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${topic}/slow_*.cpp)
  if(fast)
    add_executable(test_${topic} ${fast})
    target_link_libraries(test_${topic} PRIVATE predgait_test_support)
    target_compile_options(test_${topic} PRIVATE -Wall -Wextra)
    gtest_discover_tests(test_${topic} TEST_PREFIX "${topic}." DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS "${topic}" ENVIRONMENT "PREDGAIT_BINARY_DIR=${PROJECT_BINARY_DIR}")
  endif()
  if(slow)
    add_executable(test_${topic}_slow ${slow})
    target_link_libraries(test_${topic}_slow PRIVATE predgait_test_support)
    target_compile_options(test_${topic}_slow PRIVATE -Wall -Wextra)
    gtest_discover_tests(test_${topic}_slow TEST_PREFIX "${topic}.slow." DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS "${topic}_slow" ENVIRONMENT "PREDGAIT_BINARY_DIR=${PROJECT_BINARY_DIR}")
  endif()
endfunction()

file(GLOB topics LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(topic ${topics})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${topic} AND NOT topic STREQUAL "support"
     AND NOT topic STREQUAL "data" AND NOT topic STREQUAL "consumer" AND NOT topic STREQUAL "programs")
    if(NOT PREDGAIT_ONLY OR topic IN_LIST PREDGAIT_ONLY)
      predgait_add_test_folder(${topic})
    endif()
  endif()
endforeach()

# Smoke tests of every shipped program: the example binaries and the
# predgait commands README.md shows (tests/programs/CMakeLists.txt).
add_subdirectory(programs)

# The out-of-tree consumer: install predgait into a scratch prefix, then
# configure and build tests/consumer against it with find_package(predgait).
if(NOT PREDGAIT_ONLY)
add_test(NAME install.consumer_builds_against_installed_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer-test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install.consumer_builds_against_installed_package PROPERTIES LABELS "install" TIMEOUT 900)
endif()

# `predgait check-derivatives` on problem files that compose goals: every
# goal and constraint at once, PredSim's 3D-walking objective, and a model
# changed by model edits (docs/model-edits.md); with --hessian, the exact
# Hessian of the Lagrangian too.
if(NOT PREDGAIT_ONLY)
  foreach(problem every_goal predsim_style model_edits)
    add_test(NAME gait.cli_check_derivatives_${problem}
      COMMAND predgait_cli check-derivatives ${CMAKE_CURRENT_SOURCE_DIR}/data/problems/${problem}_biped3d.json --hessian)
    set_tests_properties(gait.cli_check_derivatives_${problem} PROPERTIES LABELS "gait" TIMEOUT 300)
  endforeach()
endif()

# The command-line tests run the predgait program itself.
if(TARGET test_cli AND TARGET predgait_cli)
  add_dependencies(test_cli predgait_cli)
endif()
if(TARGET test_cli AND TARGET planar_walker_drop AND TARGET tinamou_max_speed)
  add_dependencies(test_cli planar_walker_drop tinamou_max_speed)
endif()

# The viewer page in headless chromium (tests/view/browser_test.py): the
# page of a prescribed tinamou cycle, written by test_view's fixture test;
# skipped (exit 77) where chromium is not installed.
if(TARGET test_view)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    add_test(NAME view.browser_fixture COMMAND test_view --gtest_filter=ViewBrowserFixture.*)
    set_tests_properties(view.browser_fixture PROPERTIES LABELS "view" FIXTURES_SETUP view_browser_page
      ENVIRONMENT "PREDGAIT_VIEW_FIXTURE=${PROJECT_BINARY_DIR}/view-browser-fixture")
    add_test(NAME view.browser_renders_the_page COMMAND ${Python3_EXECUTABLE}
      ${CMAKE_CURRENT_SOURCE_DIR}/view/browser_test.py ${PROJECT_BINARY_DIR}/view-browser-fixture/view.html)
    set_tests_properties(view.browser_renders_the_page PROPERTIES LABELS "view" FIXTURES_REQUIRED view_browser_page
      SKIP_RETURN_CODE 77 TIMEOUT 300)
  endif()
endif()

# The study tests run the predgait program (the runner and its workers).
if(TARGET test_study AND TARGET predgait_cli)
  add_dependencies(test_study predgait_cli)
endif()

# A study through a real one-node Slurm on this machine (installs slurm-wlm
# and munge if missing; needs root): `ctest -L slurm`, not in `-LE slow`.
if(TARGET predgait_cli)
  add_test(NAME slurm.study_through_sbatch COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-slurm ${PROJECT_BINARY_DIR})
  set_tests_properties(slurm.study_through_sbatch PROPERTIES LABELS "slurm_slow" TIMEOUT 900)
endif()
