file(GLOB CODELEVEL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(codelevel ${CODELEVEL_APP_SOURCES})
target_link_libraries(codelevel PRIVATE codelevel_envs codelevel_algos codelevel_stats
                      codelevel_results codelevel_harness codelevel_report codelevel_physics_limit
                      Boost::program_options fmt::fmt)
