file(GLOB CODELEVEL_STATS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codelevel_stats STATIC ${CODELEVEL_STATS_SOURCES})
target_link_libraries(codelevel_stats PUBLIC codelevel_common Boost::headers
                      tomlplusplus::tomlplusplus)
