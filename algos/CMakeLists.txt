file(GLOB CODELEVEL_ALGOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(CODELEVEL_ALGOS_SOURCES)
  add_library(codelevel_algos STATIC ${CODELEVEL_ALGOS_SOURCES})
  set(_vis PUBLIC)
else()
  add_library(codelevel_algos INTERFACE)  # folder not populated yet
  set(_vis INTERFACE)
endif()
target_link_libraries(codelevel_algos ${_vis} codelevel_common codelevel_envs Eigen3::Eigen
                      tomlplusplus::tomlplusplus)
# RunningStat::std_into's loop of std::sqrt vectorises only without errno semantics (the
# argument is a variance, never negative).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/running_stat.cpp PROPERTIES
                            COMPILE_OPTIONS -fno-math-errno)
