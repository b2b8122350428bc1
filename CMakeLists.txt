cmake_minimum_required(VERSION 3.20)
project(predgait VERSION 0.2.0 LANGUAGES CXX)

# predgait: predictive, muscle-driven 3D gait simulation by direct collocation.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Installed binaries find libpredgait beside them in ../lib.

option(PREDGAIT_BUILD_TESTS "Build the ctest suite" ON)
option(PREDGAIT_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(PREDGAIT_BUILD_EXAMPLES "Build the example binaries" ON)

# Memory and undefined-behaviour checking (scripts/sanitize): AddressSanitizer
# and UndefinedBehaviorSanitizer over the library, the tests and the tools,
# any UB report fatal so a test fails on it.
option(PREDGAIT_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer targets in fuzz/ (clang only; scripts/fuzz): the library is then
# built with coverage instrumentation for the fuzzer.
option(PREDGAIT_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(PREDGAIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Simbody's row views of a Mat trip the object-size check in Simbody's own
  # headers (cmake/sanitize-ignorelist.txt says why): clang can leave those
  # headers out; gcc cannot, so there the object-size check is off.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/cmake/sanitize-ignorelist.txt)
  else()
    add_compile_options(-fno-sanitize=object-size)
  endif()
endif()
if(PREDGAIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PREDGAIT_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
# Installed binaries find libpredgait beside them in ../lib.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
include(cmake/predgaitDependencies.cmake)

# ---------------------------------------------------------------- library
# Every concept lives in one folder under include/predgait/ and src/ and is
# its own shared library, predgait_<concept>, linked only to the concepts
# below it (the table below, data flowing down the list). Shared libraries
# are linked with --no-undefined, so a call into a concept that is not
# listed among a concept's dependencies (a cycle, a layer skipped upwards)
# fails the build. predgait::predgait is all of them.
# Developers working on one part may set PREDGAIT_ONLY to a list of concept
# folders (e.g. "core;numdiff;solver;ocp"): only those are built, with their
# test folders; the command line, examples and benchmarks are left out.
set(PREDGAIT_ONLY "" CACHE STRING "Developer option: build only these concepts (empty: all)")
if(PREDGAIT_ONLY)
  set(PREDGAIT_BUILD_EXAMPLES OFF)
  set(PREDGAIT_BUILD_BENCH OFF)
endif()

set(PREDGAIT_CONCEPTS "")
# predgait_concept(NAME DEPENDS concepts... [PUBLIC targets...] [PRIVATE targets...])
function(predgait_concept name)
  cmake_parse_arguments(C "" "" "DEPENDS;PUBLIC;PRIVATE" ${ARGN})
  if(PREDGAIT_ONLY AND NOT name IN_LIST PREDGAIT_ONLY)
    return()
  endif()
  foreach(dep ${C_DEPENDS})
    if(NOT TARGET predgait_${dep})
      message(FATAL_ERROR "PREDGAIT_ONLY: concept ${name} needs ${dep}; add it to the list")
    endif()
  endforeach()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/predgait/${name}/*.hpp
       ${PROJECT_SOURCE_DIR}/src/${name}/*.hpp)
  add_library(predgait_${name} SHARED ${sources} ${headers})
  add_library(predgait::${name} ALIAS predgait_${name})
  target_include_directories(predgait_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set(deps "")
  foreach(dep ${C_DEPENDS})
    list(APPEND deps predgait_${dep})
  endforeach()
  target_link_libraries(predgait_${name} PUBLIC ${deps} Eigen3::Eigen ${C_PUBLIC} PRIVATE ${C_PRIVATE})
  # (Not with sanitizers or the fuzzer: clang leaves their runtimes to the
  # executable, so a shared library has undefined symbols by design.)
  if(NOT PREDGAIT_SANITIZE AND NOT PREDGAIT_FUZZ)
    target_link_options(predgait_${name} PRIVATE -Wl,--no-undefined)
  endif()
  target_compile_options(predgait_${name} PRIVATE -Wall -Wextra)
  set_target_properties(predgait_${name} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  set(PREDGAIT_CONCEPTS ${PREDGAIT_CONCEPTS} predgait_${name} PARENT_SCOPE)
endfunction()

predgait_concept(core PUBLIC Threads::Threads $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> PRIVATE tinyxml2::tinyxml2)
predgait_concept(numdiff DEPENDS core)
predgait_concept(multibody DEPENDS core)
predgait_concept(analysis DEPENDS core)
predgait_concept(muscle DEPENDS core)
predgait_concept(actuator DEPENDS core)
predgait_concept(contact DEPENDS core)
predgait_concept(solver DEPENDS core numdiff PUBLIC predgait_ipopt PRIVATE $<BUILD_INTERFACE:predgait_mumps>)
predgait_concept(ocp DEPENDS core solver)
predgait_concept(model DEPENDS core multibody muscle actuator contact
  PUBLIC SimTKsimbody SimTKmath SimTKcommon
  PRIVATE $<BUILD_INTERFACE:predgait_urdfdom> tinyxml2::tinyxml2)
predgait_concept(geometry DEPENDS core numdiff multibody muscle model)
predgait_concept(opensim DEPENDS core multibody muscle model PRIVATE tinyxml2::tinyxml2)
predgait_concept(io DEPENDS core model)
predgait_concept(simulation DEPENDS core multibody contact model io)
predgait_concept(view DEPENDS core multibody model geometry io PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
include(cmake/viewerAssets.cmake)  # view.html's three.js bundle, built with npm into the build tree
# The gait formulation: no file formats, no viewer, no studies.
predgait_concept(gait DEPENDS core multibody muscle actuator contact model geometry ocp analysis)
# The problem-file layer: problem files, model variants and edits, the
# results folder and its outputs; the only layer above gait that needs io
# and view. It opens model files, choosing the reader (URDF or OpenSim).
predgait_concept(run DEPENDS core multibody muscle model opensim geometry solver ocp io view gait)
# Studies: many runs of one problem (kinds, the local and Slurm runners)
# and the comparison reports of their results.
predgait_concept(study DEPENDS core analysis model io gait run)
# Post-optimal sensitivities of a solved run (docs/sensitivity.md).
predgait_concept(sensitivity DEPENDS core model geometry solver ocp io gait run)

add_library(predgait INTERFACE)
add_library(predgait::predgait ALIAS predgait)
target_link_libraries(predgait INTERFACE ${PREDGAIT_CONCEPTS})

# predgait's own development support (not installed): the reference-data
# folder, the example programs' command line, the synthetic test problem.
set(support_sources ${PROJECT_SOURCE_DIR}/support/predgait_support/reference_data.cpp)
if(TARGET predgait_ocp)
  list(APPEND support_sources ${PROJECT_SOURCE_DIR}/support/predgait_support/synthetic_gait_problem.cpp)
endif()
if(TARGET predgait_gait)
  list(APPEND support_sources ${PROJECT_SOURCE_DIR}/support/predgait_support/example_command.cpp)
endif()
add_library(predgait_support STATIC ${support_sources})
target_include_directories(predgait_support PUBLIC ${PROJECT_SOURCE_DIR}/support)
target_link_libraries(predgait_support PUBLIC predgait PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(predgait_support PRIVATE PREDGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(predgait_support PRIVATE -Wall -Wextra)

# Where the shipped models are found: the build tree first, then the install.
set(PREDGAIT_SOURCE_MODEL_DIR "${PROJECT_SOURCE_DIR}/models")
set(PREDGAIT_INSTALLED_MODEL_DIR "${CMAKE_INSTALL_FULL_DATADIR}/predgait/models")
configure_file(cmake/config.hpp.in ${PROJECT_BINARY_DIR}/include/predgait/config.hpp @ONLY)

# ---------------------------------------------------------------- command line
if(NOT PREDGAIT_ONLY)
  file(GLOB PREDGAIT_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/predgait/*.cpp)
  add_executable(predgait_cli ${PREDGAIT_CLI_SOURCES})
  set_target_properties(predgait_cli PROPERTIES OUTPUT_NAME predgait)
  target_link_libraries(predgait_cli PRIVATE predgait nlohmann_json::nlohmann_json)
  target_compile_options(predgait_cli PRIVATE -Wall -Wextra)
  install(TARGETS predgait_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# ---------------------------------------------------------------- install
install(TARGETS predgait ${PREDGAIT_CONCEPTS} predgait_ipopt EXPORT predgaitTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/predgait DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/predgait/config.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/predgait)
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/predgait/models
  PATTERN "__pycache__" EXCLUDE)
# The licence (Apache-2.0, section 4: redistributions carry it and NOTICE) and the citation.
install(FILES LICENSE NOTICE CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(EXPORT predgaitTargets NAMESPACE predgait:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/predgait)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/predgaitConfig.cmake.in
  ${PROJECT_BINARY_DIR}/predgaitConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/predgait
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/predgaitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/predgaitConfig.cmake ${PROJECT_BINARY_DIR}/predgaitConfigVersion.cmake
  cmake/predgaitDependencies.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/predgait)

if(PREDGAIT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PREDGAIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PREDGAIT_FUZZ)
  add_subdirectory(fuzz)
endif()
if(PREDGAIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
