# The fuzz targets, each replayed on its kept corpus by every build (fuzz.*_replay) and, with
# STAIRCAST_BUILD_FUZZERS=ON and clang, built as a libFuzzer binary for fuzzing: fuzz_tr1 (the tracers
# against the exact oracle) and fuzz_readers (the file readers on arbitrary bytes).
file(GLOB corpus CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/corpus/*")
add_executable(fuzz_tr1_replay fuzz_tr1.cpp regression_main.cpp)
target_link_libraries(fuzz_tr1_replay PRIVATE staircast::staircast Threads::Threads)
if(NOT corpus)
  message(FATAL_ERROR "tests/fuzz/corpus is empty")
endif()
add_test(NAME fuzz.corpus_replay COMMAND fuzz_tr1_replay ${corpus})
# The bytes of regression-1 decoded by hand (docs/robustness.md: the table, in reading order): rectangle
# [0, 3e300] x [-2, 0] and the ray from (-2, 0) along (2^-1070, 0), the axis-parallel case that once made a
# NaN. Every compiler must decode it so (the reads are sequenced), not only the one that recorded it.
add_test(NAME fuzz.decoding COMMAND fuzz_tr1_replay --print ${CMAKE_CURRENT_SOURCE_DIR}/corpus/regression-1)
set_tests_properties(fuzz.decoding PROPERTIES PASS_REGULAR_EXPRESSION
  "rect 0x0p\\+0 -0x1p\\+1 0x1.1eb2d66005835p\\+998 0x0p\\+0\n  ray -0x1p\\+1 0x0p\\+0 0x0.000000000001p-1022 0x0p\\+0")

file(GLOB readers_corpus CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/readers_corpus/*")
add_executable(fuzz_readers_replay fuzz_readers.cpp regression_main.cpp)
target_link_libraries(fuzz_readers_replay PRIVATE staircast::io)
add_test(NAME fuzz.readers_replay COMMAND fuzz_readers_replay ${readers_corpus})

if(STAIRCAST_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STAIRCAST_BUILD_FUZZERS needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_executable(fuzz_tr1 fuzz_tr1.cpp)
  target_compile_options(fuzz_tr1 PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                                          -D_GLIBCXX_ASSERTIONS -g -O1)
  target_compile_definitions(fuzz_tr1 PRIVATE STAIRCAST_LIBFUZZER STAIRCAST_CHECKED)
  target_link_options(fuzz_tr1 PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_tr1 PRIVATE staircast::staircast Threads::Threads)
  add_executable(fuzz_readers fuzz_readers.cpp)
  target_compile_options(fuzz_readers PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                                              -D_GLIBCXX_ASSERTIONS -g -O1)
  target_compile_definitions(fuzz_readers PRIVATE STAIRCAST_LIBFUZZER STAIRCAST_CHECKED)
  target_link_options(fuzz_readers PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_readers PRIVATE staircast::io)
endif()
