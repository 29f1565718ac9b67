# The calibration benchmark of `report --check` against a reference store: false alarms by subset
# resampling of the reference and power against shifted subsets (scripts/check-calibration.sh).
add_executable(codelevel_check_calibration check_calibration.cpp)
target_include_directories(codelevel_check_calibration PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(codelevel_check_calibration PRIVATE codelevel_report codelevel_stats
                      fmt::fmt)
