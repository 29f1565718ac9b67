file(GLOB CODELEVEL_ENVS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(CODELEVEL_ENVS_SOURCES)
  add_library(codelevel_envs STATIC ${CODELEVEL_ENVS_SOURCES})
  set(_vis PUBLIC)
else()
  add_library(codelevel_envs INTERFACE)  # folder not populated yet
  set(_vis INTERFACE)
endif()
target_link_libraries(codelevel_envs ${_vis} codelevel_common ${_vis} mujoco::mujoco)
