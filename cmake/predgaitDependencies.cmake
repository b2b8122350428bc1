# Dependencies of predgait, all from Debian 12 packages (scripts/install-deps).
# Shared by the build and by the installed package config, so that a consumer
# of find_package(predgait) resolves the same targets.
include(CMakeFindDependencyMacro)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Simbody REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PREDGAIT_IPOPT_PC REQUIRED IMPORTED_TARGET ipopt)
if(NOT PREDGAIT_CONSUMER AND NOT TARGET predgait_ipopt)
  # A named interface target so the install export can carry Ipopt's flags.
  add_library(predgait_ipopt INTERFACE)
  target_link_libraries(predgait_ipopt INTERFACE PkgConfig::PREDGAIT_IPOPT_PC)
endif()
if(NOT PREDGAIT_CONSUMER)
  # Needed only to build predgait itself (private dependencies).
  find_package(tinyxml2 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(urdfdom REQUIRED)
  # MUMPS (sequential), the linear solver behind Debian's Ipopt, called
  # directly for the sensitivities' KKT factorisation (solver/symmetric_factorization.hpp).
  find_path(PREDGAIT_MUMPS_INCLUDE_DIR dmumps_c.h REQUIRED)
  find_library(PREDGAIT_DMUMPS_SEQ dmumps_seq REQUIRED)
  find_library(PREDGAIT_MUMPS_COMMON_SEQ mumps_common_seq REQUIRED)
  if(NOT TARGET predgait_mumps)
    add_library(predgait_mumps INTERFACE)
    target_include_directories(predgait_mumps SYSTEM INTERFACE ${PREDGAIT_MUMPS_INCLUDE_DIR})
    target_link_libraries(predgait_mumps INTERFACE ${PREDGAIT_DMUMPS_SEQ} ${PREDGAIT_MUMPS_COMMON_SEQ})
  endif()
  if(NOT TARGET predgait_urdfdom)
    add_library(predgait_urdfdom INTERFACE)
    target_include_directories(predgait_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
    target_link_libraries(predgait_urdfdom INTERFACE ${urdfdom_LIBRARIES})
  endif()
endif()
