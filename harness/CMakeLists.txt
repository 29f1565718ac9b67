find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
file(GLOB CODELEVEL_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The store schema is compiled into the binary from schema.sql (re-configured when it changes).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/schema.sql)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/schema.sql CODELEVEL_STORE_SCHEMA_SQL)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/store_schema.inc.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/harness/store_schema.inc @ONLY)
add_library(codelevel_harness STATIC ${CODELEVEL_HARNESS_SOURCES})
target_include_directories(codelevel_harness PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(codelevel_harness PUBLIC codelevel_common codelevel_algos codelevel_envs
                      codelevel_stats
                      SQLite::SQLite3 tomlplusplus::tomlplusplus Threads::Threads ZLIB::ZLIB)
