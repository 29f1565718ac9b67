file(GLOB CODELEVEL_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(CODELEVEL_HARNESS_SOURCES)
  add_library(codelevel_harness STATIC ${CODELEVEL_HARNESS_SOURCES})
  set(_vis PUBLIC)
else()
  add_library(codelevel_harness INTERFACE)  # folder not populated yet
  set(_vis INTERFACE)
endif()
target_link_libraries(codelevel_harness ${_vis} codelevel_common codelevel_algos codelevel_envs
                      SQLite::SQLite3 tomlplusplus::tomlplusplus)
