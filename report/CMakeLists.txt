file(GLOB CODELEVEL_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(CODELEVEL_REPORT_SOURCES)
  add_library(codelevel_report STATIC ${CODELEVEL_REPORT_SOURCES})
  set(_vis PUBLIC)
else()
  add_library(codelevel_report INTERFACE)  # folder not populated yet
  set(_vis INTERFACE)
endif()
target_link_libraries(codelevel_report ${_vis} codelevel_common codelevel_stats codelevel_results
                      tomlplusplus::tomlplusplus fmt::fmt)
