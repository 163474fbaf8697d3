# Benchmarks (Release builds): not tests; they print tables with medians and ratios measured in one run.
find_package(Threads REQUIRED)
foreach(b bench_partition bench_trace)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE staircast::staircast Threads::Threads)
endforeach()
