file(GLOB CODELEVEL_STATS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(CODELEVEL_STATS_SOURCES)
  add_library(codelevel_stats STATIC ${CODELEVEL_STATS_SOURCES})
  set(_vis PUBLIC)
else()
  add_library(codelevel_stats INTERFACE)  # folder not populated yet
  set(_vis INTERFACE)
endif()
target_link_libraries(codelevel_stats ${_vis} codelevel_common Boost::headers
                      tomlplusplus::tomlplusplus)
