file(GLOB CODELEVEL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(CODELEVEL_BENCH_SOURCES)
  add_executable(codelevel_bench ${CODELEVEL_BENCH_SOURCES})
  target_link_libraries(codelevel_bench PRIVATE codelevel_envs codelevel_algos codelevel_stats
                        mujoco::mujoco benchmark::benchmark)
endif()
add_subdirectory(peers)
add_subdirectory(physics_limit)
add_subdirectory(check_calibration)
