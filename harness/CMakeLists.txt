file(GLOB CODELEVEL_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codelevel_harness STATIC ${CODELEVEL_HARNESS_SOURCES})
target_link_libraries(codelevel_harness PUBLIC codelevel_common codelevel_algos codelevel_envs
                      SQLite::SQLite3 tomlplusplus::tomlplusplus)
