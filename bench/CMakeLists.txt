# Benchmarks (Release builds): not tests; they print tables with medians and ratios measured in one run.
add_executable(bench_partition bench_partition.cpp)
target_link_libraries(bench_partition PRIVATE staircast::staircast)
add_executable(bench_trace bench_trace.cpp)
target_link_libraries(bench_trace PRIVATE staircast::staircast)
