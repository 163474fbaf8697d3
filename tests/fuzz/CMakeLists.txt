# The differential fuzz target: replayed on the kept corpus by every build (fuzz.corpus_replay), and, with
# STAIRCAST_BUILD_FUZZERS=ON and clang, built as a libFuzzer binary (fuzz_tr1) for fuzzing.
file(GLOB corpus CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/corpus/*")
add_executable(fuzz_tr1_replay fuzz_tr1.cpp regression_main.cpp)
target_link_libraries(fuzz_tr1_replay PRIVATE staircast::staircast Threads::Threads)
if(NOT corpus)
  message(FATAL_ERROR "tests/fuzz/corpus is empty")
endif()
add_test(NAME fuzz.corpus_replay COMMAND fuzz_tr1_replay ${corpus})

if(STAIRCAST_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STAIRCAST_BUILD_FUZZERS needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_executable(fuzz_tr1 fuzz_tr1.cpp)
  target_compile_options(fuzz_tr1 PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                                          -D_GLIBCXX_ASSERTIONS -g -O1)
  target_compile_definitions(fuzz_tr1 PRIVATE STAIRCAST_LIBFUZZER)
  target_link_options(fuzz_tr1 PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_tr1 PRIVATE staircast::staircast Threads::Threads)
endif()
