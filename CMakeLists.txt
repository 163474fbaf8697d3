# staircast: header-only C++17 library, exact first-hit ray shooting among axis-parallel rectangles.
cmake_minimum_required(VERSION 3.16)
project(staircast VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STAIRCAST_BUILD_APPS "Build the staircast command-line tool" ON)
option(STAIRCAST_BUILD_TESTS "Build the Catch2 test suite" ${PROJECT_IS_TOP_LEVEL})
option(STAIRCAST_BUILD_BENCHMARKS "Build the benchmarks" OFF)
option(STAIRCAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STAIRCAST_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(STAIRCAST_BUILD_EXAMPLES "Build the examples of docs/manual.md and run them as tests" ${STAIRCAST_BUILD_TESTS})

# include(CTest) must come before find_package(CGAL): CGAL 5.5 otherwise switches testing off silently.
if(STAIRCAST_BUILD_TESTS)
  include(CTest)
  enable_testing()  # also when a cached BUILD_TESTING=OFF (left by CGAL in an older build tree) says otherwise
endif()

find_package(CGAL 5.5 REQUIRED)

if(STAIRCAST_SANITIZE)
  # -fno-sanitize=vptr: CGAL 5.5's Arrangement_2 iterators downcast list nodes to the DCEL face type before
  # the object is complete (Arrangement_2_iterators.h:293), which the vptr check reports inside CGAL's own code.
  # pointer-overflow is named although -fsanitize=undefined implies it: an index formed outside an array, even
  # one only handed to a prefetch, must stop the suite. _GLIBCXX_ASSERTIONS bounds-checks std::vector's [].
  add_compile_options(-fsanitize=address,undefined,pointer-overflow -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=all -D_GLIBCXX_ASSERTIONS)
  # The library's own index checks (kernel/internal/Checks.h) stay on under NDEBUG.
  add_compile_definitions(STAIRCAST_CHECKED)
  add_link_options(-fsanitize=address,undefined,pointer-overflow)
endif()

# Headers live in the top-level folders, one per layer, each including only the layers before it:
#   kernel/     traits over a CGAL kernel, the value types (rectangle, scene, query ray, hit), number conversions
#   partition/  the staircase partition as plain data and its build
#   trace/      the tracers, point location, the walk and its memory-access schemes
#   simulate/   materials, emitters, lights, the simulator
#   io/         scene, ray and optical-scene files; FILE:LINE errors (the only layer that needs nlohmann-json)
#   validate/   generators, the Arrangement_2 cross-check, the robustness cases
#   facade/     Ray_shooting_2, the interface in CGAL's types (included as <staircast/Ray_shooting_2.h>)
# They are included as <staircast/FOLDER/...>, in the build tree through a directory of links, after
# installation from include/.
set(STAIRCAST_HEADER_DIRS kernel partition trace simulate io validate facade)
set(staircast_build_include "${CMAKE_CURRENT_BINARY_DIR}/include")
file(MAKE_DIRECTORY "${staircast_build_include}/staircast")
foreach(dir IN LISTS STAIRCAST_HEADER_DIRS)
  file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/${dir}" "${staircast_build_include}/staircast/${dir}" SYMBOLIC)
endforeach()
file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/facade/Ray_shooting_2.h" "${staircast_build_include}/staircast/Ray_shooting_2.h" SYMBOLIC)

# staircast::staircast: kernel, partition, trace, validate (CGAL alone).
add_library(staircast INTERFACE)
add_library(staircast::staircast ALIAS staircast)
target_compile_features(staircast INTERFACE cxx_std_17)
target_include_directories(staircast INTERFACE
  $<BUILD_INTERFACE:${staircast_build_include}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(staircast INTERFACE CGAL::CGAL)

# staircast::simulate: the simulator on top of the tracers.
add_library(staircast_simulate INTERFACE)
add_library(staircast::simulate ALIAS staircast_simulate)
set_target_properties(staircast_simulate PROPERTIES EXPORT_NAME simulate)
target_link_libraries(staircast_simulate INTERFACE staircast)

# staircast::io: the file readers (nlohmann-json's SAX parser keeps line numbers and number literals).
find_package(nlohmann_json 3 REQUIRED)
add_library(staircast_io INTERFACE)
add_library(staircast::io ALIAS staircast_io)
set_target_properties(staircast_io PROPERTIES EXPORT_NAME io)
target_link_libraries(staircast_io INTERFACE staircast staircast_simulate nlohmann_json::nlohmann_json)

set(CMAKE_CXX_EXTENSIONS OFF)

if(STAIRCAST_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  add_executable(staircast_cli apps/main.cpp apps/kernel_double.cpp apps/kernel_epick.cpp apps/kernel_epeck.cpp
                               apps/kernel_exact.cpp apps/kernel_epeck_sqrt.cpp apps/verify.cpp apps/robustness.cpp apps/simulate.cpp apps/judge.cpp
                               apps/report/report.cpp apps/report/claims.cpp apps/report/judge.cpp apps/report/peers.cpp apps/report/picture.cpp
                               apps/peers/Embree_tracer.cpp)
  set_target_properties(staircast_cli PROPERTIES OUTPUT_NAME staircast)
  find_package(Threads REQUIRED)
  target_link_libraries(staircast_cli PRIVATE staircast::staircast staircast::simulate staircast::io CLI11::CLI11 Threads::Threads)
  target_compile_definitions(staircast_cli PRIVATE STAIRCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Embree 3 is a comparison peer of `staircast report` only (Debian libembree-dev); without it the report
  # says so and leaves its column empty.
  find_package(embree 3 QUIET)
  if(embree_FOUND)
    target_link_libraries(staircast_cli PRIVATE embree)
    set_source_files_properties(apps/peers/Embree_tracer.cpp PROPERTIES COMPILE_DEFINITIONS STAIRCAST_HAVE_EMBREE)
  else()
    message(STATUS "Embree 3 not found: staircast report runs without its Embree column")
  endif()
  target_compile_options(staircast_cli PRIVATE -Wall -Wextra)
  install(TARGETS staircast_cli RUNTIME DESTINATION bin)
endif()

if(STAIRCAST_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(STAIRCAST_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# ---- installation: headers under include/staircast/, a package config for find_package(staircast) -------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
foreach(dir IN LISTS STAIRCAST_HEADER_DIRS)
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/staircast/${dir} FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES facade/Ray_shooting_2.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/staircast)
install(TARGETS staircast staircast_simulate staircast_io EXPORT staircastTargets)
install(EXPORT staircastTargets NAMESPACE staircast:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/staircast)
configure_package_config_file(cmake/staircastConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/staircastConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/staircast)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/staircastConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/staircastConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/staircastConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/staircast)

if(STAIRCAST_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Reference documentation from the public headers (Doxygen; docs/Doxyfile.in fails on any warning).
find_program(DOXYGEN_EXECUTABLE doxygen)
if(DOXYGEN_EXECUTABLE)
  configure_file(docs/Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)
  add_custom_target(doc COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/doc"
                        COMMAND ${DOXYGEN_EXECUTABLE} "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
                        WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" COMMENT "Doxygen: the public headers" VERBATIM)
endif()
