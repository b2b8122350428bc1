# libFuzzer targets: each reads one input format from untrusted bytes. Any
# predgait::Error is the expected refusal of bad input; every other
# exception, a crash, a sanitizer report or a hang is a finding.
foreach(target fuzz_model_parser fuzz_osim_importer fuzz_problem_file fuzz_storage_file fuzz_study_file
               fuzz_model_edit_file)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE predgait)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
