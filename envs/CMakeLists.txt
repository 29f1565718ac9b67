file(GLOB CODELEVEL_ENVS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codelevel_envs STATIC ${CODELEVEL_ENVS_SOURCES})
target_link_libraries(codelevel_envs PUBLIC codelevel_common mujoco::mujoco)
