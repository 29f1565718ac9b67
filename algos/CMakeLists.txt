file(GLOB CODELEVEL_ALGOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codelevel_algos STATIC ${CODELEVEL_ALGOS_SOURCES})
target_link_libraries(codelevel_algos PUBLIC codelevel_common codelevel_envs Eigen3::Eigen
                      tomlplusplus::tomlplusplus)
# RunningStat::std_into's loop of std::sqrt vectorises only without errno semantics (the
# argument is a variance, never negative).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/running_stat.cpp PROPERTIES
                            COMPILE_OPTIONS -fno-math-errno)
