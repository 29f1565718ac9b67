file(GLOB CODELEVEL_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codelevel_common STATIC ${CODELEVEL_COMMON_SOURCES})
target_include_directories(codelevel_common PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(codelevel_common PUBLIC
  CODELEVEL_DATA_DIR="${CODELEVEL_DATA_DIR}" CODELEVEL_GIT_COMMIT="${CODELEVEL_GIT_COMMIT}")
target_link_libraries(codelevel_common PUBLIC fmt::fmt)
