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
