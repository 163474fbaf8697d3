# Examples: small programs a CGAL user would write, each run as a test that checks its own answer.
find_package(Threads REQUIRED)
foreach(example visibility_floor_plan vlsi_spacing layer_crossings hall_of_mirrors trace_scene_file)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE staircast::staircast staircast::simulate staircast::io Threads::Threads)
  target_compile_definitions(example_${example} PRIVATE STAIRCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(example_${example} PRIVATE -Wall -Wextra)
  add_test(NAME example.${example} COMMAND example_${example})
endforeach()
