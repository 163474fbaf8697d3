# The test suite: one Catch2 executable (few translation units: each CGAL kernel instantiation is costly),
# registered with CTest as named groups, one test per degenerate fixture, plus CLI and install tests.
find_package(Catch2 2 REQUIRED)

add_executable(staircast_tests test_main.cpp test_kernel_and_io.cpp test_tracers.cpp test_partition.cpp test_tr1.cpp test_robustness.cpp
                               test_peers.cpp test_simulate.cpp test_sqrt_kernel.cpp test_facade.cpp test_judge.cpp ${PROJECT_SOURCE_DIR}/apps/report/judge.cpp)
find_package(Threads REQUIRED)
target_link_libraries(staircast_tests PRIVATE staircast::staircast staircast::simulate staircast::io Catch2::Catch2 Threads::Threads)
target_compile_definitions(staircast_tests PRIVATE STAIRCAST_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_compile_options(staircast_tests PRIVATE -Wall -Wextra)

foreach(group kernel io data oracle cross double al1 arrangement kernels keys mf tr1 peers simulate simulate_sqrt facade auto judge)
  add_test(NAME unit.${group} COMMAND staircast_tests "[${group}]" -w NoTests)
endforeach()

foreach(case ulp_grid ulp_turn side_lines exact_transforms extreme_magnitudes suite)
  add_test(NAME robustness.${case} COMMAND staircast_tests "[${case}]" -w NoTests)
endforeach()

file(GLOB fixtures CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/data/degenerate/*.json")
foreach(f IN LISTS fixtures)
  get_filename_component(name "${f}" NAME_WE)
  add_test(NAME fixture.${name} COMMAND staircast_tests "[fixture]" --fixture ${name} -w NoTests)
endforeach()

if(TARGET staircast_cli)
  add_test(NAME cli.bad_input COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.sh" $<TARGET_FILE:staircast_cli>
                                      "${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_test(NAME cli.verify_generated COMMAND staircast_cli verify --generate grid --n 300 --size 24 --seeds 20)
  add_test(NAME cli.verify_paper COMMAND staircast_cli verify --generate paper --n 2000 --seeds 5 --json)
  file(GLOB real_scenes "${PROJECT_SOURCE_DIR}/scenes/real/*.csv")
  add_test(NAME cli.verify_real_scenes COMMAND staircast_cli verify ${real_scenes})
  add_test(NAME cli.robustness COMMAND staircast_cli robustness --out-dir ${CMAKE_CURRENT_BINARY_DIR}/robustness_maps)
  add_test(NAME cli.trace_methods_agree COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_trace_agree.sh"
                                                $<TARGET_FILE:staircast_cli>)
  foreach(script output_files numbers simulate judge)
    add_test(NAME cli.${script} COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_${script}.sh" $<TARGET_FILE:staircast_cli>)
  endforeach()
endif()

# The partition's prefetch requests survive into the object code (tests/prefetch_emitted.sh).
add_test(NAME build.prefetch_emitted COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/prefetch_emitted.sh" ${CMAKE_CXX_COMPILER}
                                              "${PROJECT_SOURCE_DIR}")
# Install the package into a scratch prefix and build a small outside project against it.
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)

add_subdirectory(fuzz)
