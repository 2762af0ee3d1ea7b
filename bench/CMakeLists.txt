find_package(benchmark REQUIRED)

# metrics
add_executable(bench_metrics bench_metrics.cpp)
target_include_directories(bench_metrics PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # metrics/test_shapes.hpp
target_link_libraries(bench_metrics PRIVATE dustagg_metrics benchmark::benchmark_main)

# engine
add_executable(cutoff_study cutoff_study.cpp)
target_link_libraries(cutoff_study PRIVATE dustagg_experiments)
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE dustagg_experiments dustagg_io benchmark::benchmark_main)
target_compile_definitions(bench_engine PRIVATE DUSTAGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # the grown aggregates
add_executable(settle_study settle_study.cpp)
target_link_libraries(settle_study PRIVATE dustagg_io dustagg_growth)
add_executable(timestep_study timestep_study.cpp)
target_link_libraries(timestep_study PRIVATE dustagg_io dustagg_growth)
add_executable(settle_criteria settle_criteria.cpp)
target_link_libraries(settle_criteria PRIVATE dustagg_io dustagg_growth)
add_executable(closure_study closure_study.cpp)
target_link_libraries(closure_study PRIVATE dustagg_io dustagg_growth)
add_executable(creep_study creep_study.cpp)
target_link_libraries(creep_study PRIVATE dustagg_io dustagg_growth)
