find_package(benchmark REQUIRED)

# engine
add_executable(cutoff_study cutoff_study.cpp)
target_link_libraries(cutoff_study PRIVATE dustagg_experiments)
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE dustagg_experiments benchmark::benchmark_main)
