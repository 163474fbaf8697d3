# Benchmarks (Release builds): not tests; they print tables with medians and ratios measured in one run.
find_package(Threads REQUIRED)
foreach(b bench_facade bench_methods bench_partition bench_pieces bench_trace memory_latency work_per_ray)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE staircast::staircast Threads::Threads)
endforeach()
# bench/ab/ab_trace.sh builds its own binary from two revisions' headers (a same-process A/B of TR1).
# bench_methods compares with Embree when it is there (the report's peer, apps/peers/Embree_tracer.cpp).
target_compile_definitions(bench_methods PRIVATE STAIRCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_sources(bench_methods PRIVATE ${PROJECT_SOURCE_DIR}/apps/peers/Embree_tracer.cpp)
find_package(embree 3 QUIET)
if(embree_FOUND)
  target_link_libraries(bench_methods PRIVATE embree)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/apps/peers/Embree_tracer.cpp TARGET_DIRECTORY bench_methods PROPERTIES COMPILE_DEFINITIONS STAIRCAST_HAVE_EMBREE)
endif()
