# Stand-alone studies and benchmarks (not part of the tests).
add_executable(bench_weld bench_weld.cpp)
target_link_libraries(bench_weld PRIVATE dustagg_growth)
