# Benchmarks (Release builds): not tests; they print tables with medians and ratios measured in one run.
find_package(Threads REQUIRED)
foreach(b bench_facade bench_methods bench_partition bench_pieces bench_trace memory_latency work_per_ray)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE staircast::staircast Threads::Threads)
endforeach()
# bench/ab/ab_trace.sh builds its own binary from two revisions' headers (a same-process A/B of TR1).
