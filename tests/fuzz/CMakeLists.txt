# The libFuzzer targets fuzz_<name>, one per parser of outside input (tests/fuzz/fuzz_entries.h),
# included only with CODELEVEL_FUZZ=ON (clang). Their seed corpora are corpus/<name>/; the gcc
# build replays them in fuzz_tests (corpus_replay_test.cpp).
set(CODELEVEL_FUZZ_TARGETS csv_text study results_import foreign_runs actions data_file
    train_config)
add_library(codelevel_fuzz_entries STATIC ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_entries.cpp)
target_link_libraries(codelevel_fuzz_entries PUBLIC codelevel_harness codelevel_report)
foreach(name ${CODELEVEL_FUZZ_TARGETS})
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/libfuzzer/fuzz_main.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE CODELEVEL_FUZZ_ENTRY=fuzz_one_${name})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE codelevel_fuzz_entries)
endforeach()
list(TRANSFORM CODELEVEL_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE _fuzz_executables)
add_custom_target(fuzz_all DEPENDS ${_fuzz_executables})
