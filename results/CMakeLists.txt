# results: study definitions, cells, the result store and everything that reads or writes it
# (status, digests, merge, export/import, the report's reader). The one place that runs SQL.
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
file(GLOB CODELEVEL_RESULTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The write of a trainer's metrics (Store::update_run) needs the trainer's types: its own library.
set(CODELEVEL_RESULTS_TRAINING_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/run_update.cpp)
list(REMOVE_ITEM CODELEVEL_RESULTS_SOURCES ${CODELEVEL_RESULTS_TRAINING_SOURCES})
# The store schema is compiled into the binary from schema.sql (re-configured when it changes).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/schema.sql)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/schema.sql CODELEVEL_STORE_SCHEMA_SQL)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/store_schema.inc.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/results/store_schema.inc @ONLY)
add_library(codelevel_results STATIC ${CODELEVEL_RESULTS_SOURCES})
target_include_directories(codelevel_results PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(codelevel_results PUBLIC codelevel_common codelevel_stats
                      SQLite::SQLite3 tomlplusplus::tomlplusplus fmt::fmt Threads::Threads
                      ZLIB::ZLIB)
add_library(codelevel_results_training STATIC ${CODELEVEL_RESULTS_TRAINING_SOURCES})
target_link_libraries(codelevel_results_training PUBLIC codelevel_results codelevel_algos)
