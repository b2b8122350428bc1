# Each bench/bench_<name>.cpp is one Google Benchmark binary bench_<name>;
# scripts/bench builds and runs them all.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # tests/support: the test models benchmarks share with the tests (e.g. the
  # biped with coupled knee axes).
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(${name} PRIVATE predgait predgait_support benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE PREDGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE -Wall -Wextra)
endforeach()
