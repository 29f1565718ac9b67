find_package(Threads REQUIRED)
file(GLOB CODELEVEL_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codelevel_harness STATIC ${CODELEVEL_HARNESS_SOURCES})
target_link_libraries(codelevel_harness PUBLIC codelevel_common codelevel_algos codelevel_envs
                      codelevel_stats codelevel_results codelevel_results_training
                      tomlplusplus::tomlplusplus Threads::Threads)
