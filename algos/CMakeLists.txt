file(GLOB CODELEVEL_ALGOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codelevel_algos STATIC ${CODELEVEL_ALGOS_SOURCES})
target_link_libraries(codelevel_algos PUBLIC codelevel_common codelevel_envs Eigen3::Eigen
                      tomlplusplus::tomlplusplus)
