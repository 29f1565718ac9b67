file(GLOB CODELEVEL_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The code version stored beside every result: the git commit at build time (regenerated on every
# build; the file changes only when the commit does), suffixed with the network precision.
set(CODELEVEL_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/code_version.cpp)
add_custom_target(codelevel_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CODELEVEL_VERSION_CPP}
          -DPRECISION=${CODELEVEL_PRECISION}
          -P ${CMAKE_SOURCE_DIR}/cmake/code_version.cmake
  BYPRODUCTS ${CODELEVEL_VERSION_CPP}
  COMMENT "code version")

add_library(codelevel_common STATIC ${CODELEVEL_COMMON_SOURCES} ${CODELEVEL_VERSION_CPP})
add_dependencies(codelevel_common codelevel_version)
target_include_directories(codelevel_common PUBLIC ${CMAKE_SOURCE_DIR})
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/data_path.cpp PROPERTIES
  COMPILE_DEFINITIONS "CODELEVEL_DATA_DIR=\"${CODELEVEL_DATA_DIR}\"")
target_link_libraries(codelevel_common PUBLIC fmt::fmt)
