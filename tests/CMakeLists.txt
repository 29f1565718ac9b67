# One GoogleTest executable per library folder; each tests/<folder>/*.cpp is part of it.
function(codelevel_test_folder folder)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(_srcs)
    add_executable(${folder}_tests ${_srcs})
    target_link_libraries(${folder}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_include_directories(${folder}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    codelevel_precompile(${folder}_tests <gtest/gtest.h>)
    gtest_discover_tests(${folder}_tests DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# The folders whose tests run the codelevel command get its path and build it first; the others
# build without it (the float64 CI step builds algos_tests alone).
function(codelevel_test_runs_binary target)
  target_compile_definitions(${target} PRIVATE CODELEVEL_BINARY="$<TARGET_FILE:codelevel>")
  add_dependencies(${target} codelevel)
endfunction()

codelevel_test_folder(common codelevel_common)
target_compile_definitions(common_tests PRIVATE
  CODELEVEL_CMAKE_COMMAND="${CMAKE_COMMAND}"
  CODELEVEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CODELEVEL_NUMERICS_ARGS_FILE="${CMAKE_BINARY_DIR}/common/numerics_version_args.txt")
codelevel_test_folder(envs codelevel_envs mujoco::mujoco)
codelevel_test_folder(algos codelevel_algos)
codelevel_test_folder(stats codelevel_stats)
codelevel_test_folder(results codelevel_results codelevel_harness)
codelevel_test_runs_binary(results_tests)
codelevel_test_folder(harness codelevel_harness)
codelevel_test_runs_binary(harness_tests)
codelevel_test_folder(report codelevel_report)
# Every test that runs the codelevel command, whatever part of it the test is about; the fixtures
# of the harness and report tests are shared from their folders.
codelevel_test_folder(apps codelevel_harness codelevel_report)
codelevel_test_runs_binary(apps_tests)
target_sources(apps_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/report/synthetic_store.cpp)
# The fuzz targets' corpora replayed through their entry functions (tests/fuzz; the libFuzzer
# mains themselves are built only with CODELEVEL_FUZZ=ON).
codelevel_test_folder(fuzz codelevel_harness codelevel_report)
target_compile_definitions(fuzz_tests PRIVATE
  CODELEVEL_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")
