# The coverage benchmark of the reports' intervals: each shipped cell resampled from its empirical
# distribution (bench/interval_coverage/run.sh, RESULTS.md). It links codelevel_report for the
# per-agent trust-region statistics (report::trust_region_agent), so it measures the report's own.
add_executable(codelevel_interval_coverage interval_coverage.cpp run_coverage.cpp attribution_coverage.cpp
                                           verdict_error_rates.cpp ablation_coverage.cpp score_labels.cpp)
target_include_directories(codelevel_interval_coverage PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(codelevel_interval_coverage PRIVATE codelevel_stats codelevel_report fmt::fmt)
# The push study's intervals and verdicts (push_coverage.h, run_push.sh).
add_executable(codelevel_push_coverage push_coverage_main.cpp push_coverage.cpp score_labels.cpp)
target_include_directories(codelevel_push_coverage PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(codelevel_push_coverage PRIVATE codelevel_stats codelevel_report fmt::fmt)
