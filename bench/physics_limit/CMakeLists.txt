# The physics-limit benchmark as a library: `codelevel bench physics-limit` parses, calls it and
# prints.
add_library(codelevel_physics_limit STATIC physics_limit.cpp)
target_include_directories(codelevel_physics_limit PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(codelevel_physics_limit PUBLIC codelevel_algos codelevel_envs
                      mujoco::mujoco)
